//! The one integration-test binary.
mod algebra;
mod docs;
mod numeric;
mod parity;
mod reliability;
