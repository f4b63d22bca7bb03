//! Sensor arrays: named sensors and their input axes, fixed or as
//! functions of the angle α; the paper's ten systems; arrays from files.

pub mod failure_sets;
