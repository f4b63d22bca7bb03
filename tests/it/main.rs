//! The one integration-test binary.
mod numeric;
mod parity;
mod reliability;
