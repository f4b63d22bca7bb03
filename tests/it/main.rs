//! The one integration-test binary.
mod algebra;
