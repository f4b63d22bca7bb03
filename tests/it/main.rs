//! The one integration-test binary.
mod algebra;
mod figures;
mod numeric;
mod parity;
mod reliability;
