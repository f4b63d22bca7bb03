//! The one integration-test binary.
mod algebra;
mod certificates;
mod numeric;
mod parity;
mod proofs;
mod reliability;
