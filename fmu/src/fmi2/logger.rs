//! Logging through the master's callback, filtered by the categories of
//! `fmi2SetDebugLogging`.

use super::types::{Fmi2CallbackLogger, Fmi2ComponentEnvironment, Fmi2Status};
use std::ffi::CString;

/// The log categories declared in modelDescription.xml, with their descriptions.
pub const CATEGORIES: [(&str, &str); 7] = [
    (
        "logEvents",
        "Model events: collisions, arrival, mode switches",
    ),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusDiscard", "Calls that return fmi2Discard"),
    ("logStatusError", "Calls that return fmi2Error"),
    ("logStatusFatal", "Calls that return fmi2Fatal"),
    ("logCalls", "Every lifecycle call and every fmi2DoStep"),
    ("logAll", "All of the above"),
];

/// Index of a category in [`CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// `logEvents`.
    Events = 0,
    /// `logStatusWarning`.
    Warning = 1,
    /// `logStatusDiscard`.
    Discard = 2,
    /// `logStatusError`.
    Error = 3,
    /// `logStatusFatal`.
    Fatal = 4,
    /// `logCalls`.
    Calls = 5,
}

impl Category {
    /// The category that a message with `status` belongs to.
    pub fn for_status(status: Fmi2Status) -> Category {
        match status {
            Fmi2Status::Ok | Fmi2Status::Pending => Category::Calls,
            Fmi2Status::Warning => Category::Warning,
            Fmi2Status::Discard => Category::Discard,
            Fmi2Status::Error => Category::Error,
            Fmi2Status::Fatal => Category::Fatal,
        }
    }
}

/// The master's logger plus the enabled categories of one instance.
#[derive(Debug)]
pub struct Logger {
    callback: Fmi2CallbackLogger,
    env: Fmi2ComponentEnvironment,
    enabled: [bool; 6],
    instance_name: CString,
}

impl Logger {
    /// A logger. With `logging_on` every category is enabled; without it only the
    /// status categories (warnings, discards, errors), so that a master that never
    /// asked for debug logging still learns why a call failed.
    pub fn new(
        callback: Fmi2CallbackLogger,
        env: Fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let enabled = if logging_on {
            [true; 6]
        } else {
            [false, true, true, true, true, false]
        };
        Logger {
            callback,
            env,
            enabled,
            instance_name: to_cstring(instance_name),
        }
    }

    /// Whether messages of `cat` are passed on.
    pub fn enabled(&self, cat: Category) -> bool {
        self.enabled[cat as usize]
    }

    /// Implements `fmi2SetDebugLogging`: with no categories, switches all of them;
    /// otherwise the named ones (`logAll` means all). Returns the unknown names.
    pub fn set(&mut self, on: bool, categories: &[String]) -> Vec<String> {
        if categories.is_empty() {
            self.enabled = [on; 6];
            return Vec::new();
        }
        let mut unknown = Vec::new();
        for c in categories {
            if c == "logAll" {
                self.enabled = [on; 6];
            } else if let Some(i) = CATEGORIES.iter().position(|(n, _)| n == c) {
                self.enabled[i] = on;
            } else {
                unknown.push(c.clone());
            }
        }
        unknown
    }

    /// Sends `msg` to the master if `cat` is enabled and a callback exists.
    pub fn log(&self, status: Fmi2Status, cat: Category, msg: &str) {
        if !self.enabled(cat) {
            return;
        }
        if let Some(f) = self.callback {
            let category = to_cstring(CATEGORIES[cat as usize].0);
            let text = to_cstring(msg);
            // SAFETY: `f` is the master's logger from fmi2CallbackFunctions; every
            // pointer passed is a valid NUL-terminated string that outlives the
            // call, and the format "%s" consumes exactly the one vararg given.
            unsafe {
                f(
                    self.env,
                    self.instance_name.as_ptr(),
                    status,
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    text.as_ptr(),
                );
            }
        }
    }
}

/// A C string from `s`, with any interior NUL replaced so that nothing is lost silently.
pub fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{FFFD}")).unwrap_or_default()
}
