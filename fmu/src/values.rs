//! The per-instance value store, indexed by value reference.
//!
//! The plumbing owns it: `fmi2Get*`/`fmi2Set*` read and write it after checking the
//! variable table, and the models read their parameters and inputs from it and
//! write their outputs into it.

use crate::meta::info::ModelInfo;
use crate::meta::types::{Value, VarType, Vr};
use serde::{Deserialize, Serialize};

/// The current value of every variable, indexed by value reference.
#[derive(Debug, Clone, PartialEq)]
pub struct Values {
    slots: Vec<Value>,
}

impl Values {
    /// Start values for every variable (zero/false/empty where no start is given).
    pub fn from_start(info: &ModelInfo) -> Self {
        let slots = info
            .variables
            .iter()
            .map(|v| match &v.start {
                Some(s) => s.clone(),
                None => match v.ty {
                    VarType::Real => Value::Real(0.0),
                    VarType::Integer => Value::Integer(0),
                    VarType::Boolean => Value::Boolean(false),
                    VarType::String => Value::String(String::new()),
                },
            })
            .collect();
        Values { slots }
    }

    /// The value at `vr`.
    pub fn get(&self, vr: Vr) -> Option<&Value> {
        self.slots.get(vr as usize)
    }

    /// Replaces the value at `vr` (the caller has checked the type).
    pub fn put(&mut self, vr: Vr, value: Value) {
        if let Some(s) = self.slots.get_mut(vr as usize) {
            *s = value;
        }
    }

    /// The Real at `vr`; NaN if `vr` is not a Real (a model bug caught by its tests).
    pub fn real(&self, vr: Vr) -> f64 {
        match self.slots.get(vr as usize) {
            Some(Value::Real(x)) => *x,
            _ => f64::NAN,
        }
    }

    /// Sets the Real at `vr`.
    pub fn set_real(&mut self, vr: Vr, x: f64) {
        if let Some(Value::Real(s)) = self.slots.get_mut(vr as usize) {
            *s = x;
        }
    }

    /// The Integer at `vr` (0 if not an Integer).
    pub fn integer(&self, vr: Vr) -> i32 {
        match self.slots.get(vr as usize) {
            Some(Value::Integer(x)) => *x,
            _ => 0,
        }
    }

    /// Sets the Integer at `vr`.
    pub fn set_integer(&mut self, vr: Vr, x: i32) {
        if let Some(Value::Integer(s)) = self.slots.get_mut(vr as usize) {
            *s = x;
        }
    }

    /// The Boolean at `vr` (false if not a Boolean).
    pub fn boolean(&self, vr: Vr) -> bool {
        matches!(self.slots.get(vr as usize), Some(Value::Boolean(true)))
    }

    /// Sets the Boolean at `vr`.
    pub fn set_boolean(&mut self, vr: Vr, x: bool) {
        if let Some(Value::Boolean(s)) = self.slots.get_mut(vr as usize) {
            *s = x;
        }
    }

    /// The String at `vr` ("" if not a String).
    pub fn string(&self, vr: Vr) -> &str {
        match self.slots.get(vr as usize) {
            Some(Value::String(x)) => x,
            _ => "",
        }
    }

    /// A bit-exact, serializable copy (Reals as their IEEE bit patterns, so NaN
    /// and every last bit survive a round trip).
    pub fn to_snapshot(&self) -> Vec<SnapValue> {
        self.slots
            .iter()
            .map(|v| match v {
                Value::Real(x) => SnapValue::R(x.to_bits()),
                Value::Integer(i) => SnapValue::I(*i),
                Value::Boolean(b) => SnapValue::B(*b),
                Value::String(s) => SnapValue::S(s.clone()),
            })
            .collect()
    }

    /// Restores a snapshot taken by [`Values::to_snapshot`] of the same model;
    /// fails if its shape or types differ.
    pub fn from_snapshot(info: &ModelInfo, snap: &[SnapValue]) -> Result<Self, SnapshotError> {
        if snap.len() != info.variables.len() {
            return Err(SnapshotError::Count {
                found: snap.len(),
                expected: info.variables.len(),
            });
        }
        let mut slots = Vec::with_capacity(snap.len());
        for (var, s) in info.variables.iter().zip(snap) {
            let v = match s {
                SnapValue::R(bits) => Value::Real(f64::from_bits(*bits)),
                SnapValue::I(i) => Value::Integer(*i),
                SnapValue::B(b) => Value::Boolean(*b),
                SnapValue::S(x) => Value::String(x.clone()),
            };
            if v.ty() != var.ty {
                return Err(SnapshotError::Type(var.name.clone()));
            }
            slots.push(v);
        }
        Ok(Values { slots })
    }
}

/// One value in a serialized FMU state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum SnapValue {
    /// Real as IEEE-754 bits.
    R(u64),
    /// Integer.
    I(i32),
    /// Boolean.
    B(bool),
    /// String.
    S(String),
}

/// Why saved values do not fit a model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SnapshotError {
    /// Another number of variables.
    #[error("state holds {found} values, the model has {expected}")]
    Count {
        /// Values in the state.
        found: usize,
        /// Variables of the model.
        expected: usize,
    },
    /// A value of another type.
    #[error("state has a value of the wrong type for {0}")]
    Type(String),
}
