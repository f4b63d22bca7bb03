//! What several checkers share, computed once per run: the arrays and
//! their accuracy reports.

use super::verdict::CheckError;
use crate::analyses::accuracy_report::{accuracy, AccuracyReport, ByFailures};
use crate::array::{system, SensorArray};
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

/// A cache of exact results for one `verify` run.
#[derive(Default)]
pub struct Ctx {
    arrays: RefCell<HashMap<String, Rc<SensorArray>>>,
    reports: RefCell<HashMap<String, Rc<AccuracyReport>>>,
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
