//! What several checkers share, computed once per run: the arrays, their
//! accuracy reports, the errors of their failure sets and the reliability reports
//! of the paper's systems.

use super::verdict::CheckError;
use crate::algebra::{Alpha, Surd};
use crate::analyses::accuracy::{all_set_errors, SetErrors};
use crate::analyses::accuracy_report::{accuracy, AccuracyReport, ByFailures};
use crate::analyses::reliability::{self, ReliabilityReport};
use crate::array::{system, SensorArray};
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

/// The errors of every failure set of one size of an array ([`Ctx::set_errors`]).
pub type Sets = Rc<Vec<SetErrors<Alpha<Surd>>>>;

/// A cache of exact results for one `verify` run.
#[derive(Default)]
pub struct Ctx {
    arrays: RefCell<HashMap<String, Rc<SensorArray>>>,
    reports: RefCell<HashMap<String, Rc<AccuracyReport>>>,
    set_errors: RefCell<HashMap<(String, usize), Sets>>,
    reliability: RefCell<HashMap<String, Rc<ReliabilityReport>>>,
}

impl Ctx {
    /// An empty cache.
    pub fn new() -> Ctx {
        Ctx::default()
    }
    /// One of the ten systems.
    pub fn array(&self, id: &str, name: &str) -> Result<Rc<SensorArray>, CheckError> {
        if let Some(a) = self.arrays.borrow().get(name) {
            return Ok(a.clone());
        }
        let a = Rc::new(system(name).map_err(|e| err(id, e))?);
        self.arrays.borrow_mut().insert(name.to_string(), a.clone());
        Ok(a)
    }
    /// The accuracy report of a system.
    pub fn accuracy(&self, id: &str, name: &str) -> Result<Rc<AccuracyReport>, CheckError> {
        if let Some(r) = self.reports.borrow().get(name) {
            return Ok(r.clone());
        }
        let a = self.array(id, name)?;
        let r = Rc::new(accuracy(&a).map_err(|e| err(id, e))?);
        self.reports
            .borrow_mut()
            .insert(name.to_string(), r.clone());
        Ok(r)
    }
    /// The errors of every set of m failures of a system as functions of α
    /// ([`all_set_errors`]), built once per run: §5's set dependence, §7's per-axis
    /// errors and Appendix 1 read the same ones.
    pub fn set_errors(&self, id: &str, name: &str, m: usize) -> Result<Sets, CheckError> {
        let key = (name.to_string(), m);
        if let Some(s) = self.set_errors.borrow().get(&key) {
            return Ok(s.clone());
        }
        let a = self.array(id, name)?;
        let s = Rc::new(all_set_errors(&a.h, m).map_err(|e| err(id, e))?);
        self.set_errors.borrow_mut().insert(key, s.clone());
        Ok(s)
    }
    /// The reliability report of one of the paper's systems ([`reliability::report`]),
    /// built once per run: Table 1, the abstract, Fig. 13 and the tolerance claims read
    /// the same ten reports 45 times.
    pub fn reliability(&self, id: &str, name: &str) -> Result<Rc<ReliabilityReport>, CheckError> {
        if let Some(r) = self.reliability.borrow().get(name) {
            return Ok(r.clone());
        }
        let r = Rc::new(reliability::report(name).map_err(|e| err(id, e))?);
        self.reliability
            .borrow_mut()
            .insert(name.to_string(), r.clone());
        Ok(r)
    }
    /// The accuracy of a system for m failures.
    pub fn by_failures(&self, id: &str, name: &str, m: usize) -> Result<ByFailures, CheckError> {
        let r = self.accuracy(id, name)?;
        r.by_failures
            .iter()
            .find(|b| b.m == m)
            .cloned()
            .ok_or_else(|| err(id, format!("{name} has no m = {m}")))
    }
}

/// A [`CheckError`] for claim `id`.
pub fn err(id: &str, e: impl std::fmt::Display) -> CheckError {
    CheckError {
        id: id.to_string(),
        message: e.to_string(),
    }
}
