//! Exact algebra. Knows nothing about sensors.
