//! The one integration-test binary.
mod algebra;
mod numeric;
mod parity;
mod reliability;
