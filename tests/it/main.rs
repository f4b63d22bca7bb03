//! The one integration-test binary.
mod algebra;
mod analyze;
mod numeric;
mod parity;
mod reliability;
