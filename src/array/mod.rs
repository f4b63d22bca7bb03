//! Sensor arrays: named sensors and their input axes, fixed or as
//! functions of the angle α; the paper's ten systems; arrays from files.

pub mod failure_sets;
pub mod file;
pub mod generators;
pub mod parts;
pub mod sensor_array;
pub mod systems;

pub use sensor_array::SensorArray;
pub use systems::system;
