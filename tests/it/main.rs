//! The one integration-test binary.
mod algebra;
mod docs;
mod figures;
mod numeric;
mod parity;
mod reliability;
