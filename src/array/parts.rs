//! Failure groups: the parts of an array that fail as one.
//!
//! A sensor with `group = "NAME"` (or a generator with it, for all its sensors)
//! belongs to the part NAME; a sensor outside any group is a part of its own,
//! named as the sensor. A part fails as one, at the failure rate λ its sensors
//! give (the file reader makes them agree), taking all its sensors with it.
//! Parts are listed in the order of their first sensor.

use crate::algebra::Q;

/// One part: the sensors that fail together.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// The group's name, or the sensor's name for a sensor outside any group.
    pub name: String,
    /// Its sensors (indices into the array), increasing.
    pub sensors: Vec<usize>,
    /// λ of the part (units of 1/t0).
    pub rate: Q,
    /// Whether it is a named group (false: one sensor failing alone).
    pub grouped: bool,
}

/// The parts of an array with sensor names `names`, groups `groups` and rates
/// `rates` (one entry per sensor). The rates of a group's sensors must agree;
/// the part takes the first.
///
/// # Examples
/// ```
/// use redimu::array::parts::parts;
/// use redimu::algebra::Q;
/// let names: Vec<String> = ["a", "b", "c", "d"].map(String::from).to_vec();
/// let g = [Some("imu".to_string()), None, Some("imu".to_string()), None];
/// let p = parts(&names, &g, &[Q::int(1), Q::int(1), Q::int(1), Q::int(1)]);
/// assert_eq!(p.len(), 3);
/// assert_eq!((p[0].name.as_str(), p[0].sensors.clone()), ("imu", vec![0, 2]));
/// assert_eq!((p[1].name.as_str(), p[1].grouped), ("b", false));
/// ```
pub fn parts(names: &[String], groups: &[Option<String>], rates: &[Q]) -> Vec<Part> {
    let mut out: Vec<Part> = Vec::new();
    for (j, g) in groups.iter().enumerate() {
        match g {
            Some(name) => match out.iter_mut().find(|p| p.grouped && &p.name == name) {
                Some(p) => p.sensors.push(j),
                None => out.push(Part {
                    name: name.clone(),
                    sensors: vec![j],
                    rate: rates[j].clone(),
                    grouped: true,
                }),
            },
            None => out.push(Part {
                name: names[j].clone(),
                sensors: vec![j],
                rate: rates[j].clone(),
                grouped: false,
            }),
        }
    }
    out
}

/// The sensors of the parts `failed` (indices into `parts`), increasing.
pub fn sensors_of(parts: &[Part], failed: &[usize]) -> Vec<usize> {
    let mut s: Vec<usize> = failed
        .iter()
        .flat_map(|&p| parts[p].sensors.iter().copied())
        .collect();
    s.sort_unstable();
    s
}

/// The sensors kept when the parts `failed` are lost, increasing.
pub fn kept_sensors(parts: &[Part], n: usize, failed: &[usize]) -> Vec<usize> {
    super::failure_sets::survivors(n, &sensors_of(parts, failed))
}
