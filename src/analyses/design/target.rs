//! What `redimu optimize TARGET` names: a paper system or an array file. A
//! one-parameter family (axes depending on α) is minimised exactly by the accuracy
//! analysis; otherwise, or with `--sphere`, the target is the first start of a search
//! over the sphere — a family at the angle that minimises the objective over it.

use super::baseline::best_angle;
use super::objective::Objective;
use super::report::GivenRoute;
use crate::algebra::sym3::unit_rows;
use crate::analyses::accuracy_report::{accuracy, AccuracyReport};
use crate::array::file::UserArray;
use crate::array::systems::SYSTEM_NAMES;
use crate::array::SensorArray;
use crate::error::{Error, Result};

/// A paper system or a user's array.
#[derive(Clone, Debug)]
pub enum Target {
    /// One of the paper's ten systems.
    System(SensorArray),
    /// An array file.
    File(Box<UserArray>),
}

impl Target {
    /// A system name, else a file path (read and checked).
    pub fn open(text: &str) -> Result<Target> {
        if SYSTEM_NAMES.contains(&text) {
            return crate::array::system(text)
                .map(Target::System)
                .map_err(|e| Error::Usage(e.to_string()));
        }
        let path = std::path::Path::new(text);
        if !path.exists() {
            return Err(Error::Usage(format!(
                "'{text}' is neither a system ({}) nor a file",
                SYSTEM_NAMES.join(" ")
            )));
        }
        Ok(Target::File(Box::new(crate::array::file::read(path)?)))
    }

    /// Its name.
    pub fn name(&self) -> String {
        match self {
            Target::System(s) => s.name.clone(),
            Target::File(f) => f.name.clone(),
        }
    }

    /// Its number of sensors.
    pub fn n(&self) -> usize {
        match self {
            Target::System(s) => s.n(),
            Target::File(f) => f.n(),
        }
    }

    /// Whether its axes depend on α.
    pub fn is_family(&self) -> bool {
        match self {
            Target::System(s) => s.is_parametric(),
            Target::File(f) => f.parametric,
        }
    }

    /// The exact accuracy report of a family: every E_R(n,m)² and its exact minimisers.
    pub fn exact_accuracy(&self) -> Result<AccuracyReport> {
        match self {
            Target::System(s) => accuracy(s),
            Target::File(f) => crate::analyses::analyze::exact_accuracy(f)?
                .ok_or_else(|| Error::Usage(format!("'{}': a family needs exact axes", f.name))),
        }
    }

    /// Unit axes at α (degrees).
    fn at(&self, deg: f64) -> Vec<[f64; 3]> {
        match self {
            Target::System(s) => unit_rows(&s.h_f64(deg.to_radians())),
            Target::File(f) => f.unit_axes_at(deg),
        }
    }

    /// The start it gives a search for `objective`: its unit axes, a family at the α
    /// that minimises the objective over it (and that α). The search assumes sensors of
    /// equal noise, so a file with different σ is refused.
    pub fn start(&self, objective: &Objective) -> Result<(Vec<[f64; 3]>, Option<f64>)> {
        if let Target::File(f) = self {
            if f.sigma_f64.iter().any(|&x| x != f.sigma_f64[0]) {
                return Err(Error::Usage(format!(
                    "'{}': the search assumes sensors of equal noise; the file gives \
                     different sigma",
                    f.name
                )));
            }
        }
        let n = self.n();
        objective.check(n).map_err(Error::Usage)?;
        if !self.is_family() {
            return Ok((self.at(45.0), None));
        }
        let table = objective.table(n, &self.parts()).map_err(Error::Usage)?;
        let (deg, _, _) = best_angle(&|d| objective.evaluate(&table, &self.at(d)));
        Ok((self.at(deg), Some(deg)))
    }

    /// The sensors of each part that fails as one (a file's failure groups; empty for a
    /// system: each sensor alone).
    pub fn parts(&self) -> Vec<Vec<usize>> {
        match self {
            Target::File(f) => f.parts().into_iter().map(|p| p.sensors).collect(),
            Target::System(_) => Vec::new(),
        }
    }

    /// The objective of the array as written, certified (docs/numeric.md): a paper
    /// system or a file of exact entries exactly ([`super::exact_value`]; a family at
    /// the rational point of the circle near `alpha_deg`), a file of decimals at those
    /// decimals ([`super::certified::value_at`]). `None` where no route applies (a
    /// family file of decimals) or certifies it.
    pub fn certified_value(
        &self,
        objective: &Objective,
        alpha_deg: Option<f64>,
    ) -> Option<(crate::numeric::certify::Bounded, GivenRoute)> {
        let table = objective.table(self.n(), &self.parts()).ok()?;
        let exact = |arr: &SensorArray| {
            super::exact_value::system_value(objective, &table, arr, alpha_deg)
                .0
                .map(|v| (v, GivenRoute::Exact))
        };
        match self {
            Target::System(s) => exact(s),
            Target::File(f) => match (&f.exact, &f.decimals) {
                (Some(e), _) => exact(&e.array),
                (None, Some(d)) if !f.parametric => {
                    super::certified::value_at(objective, &table, &d.axes)
                        .map(|v| (v, GivenRoute::FileDecimals))
                }
                _ => None,
            },
        }
    }
}
