//! Logging through the importer's `fmi2CallbackLogger` only (FMI 2.0.4
//! §2.1.5): `logger(env, instanceName, status, category, "%s", message)`.
//!
//! Messages of status `fmi2Warning`, `fmi2Discard`, `fmi2Error` and
//! `fmi2Fatal` are always sent (they say why a call did not do what was
//! asked, or that its result needs attention, which the importer must learn
//! whether or not it enabled debug logging; FMI 2.0.4 §2.1.3 expects the
//! message of an `fmi2Warning` to have been shown to the user); every other
//! message only when debug logging is on for its category (or for
//! [`LOG_ALL`]). The gate is checked before the message is formatted, so a
//! silent logger allocates nothing. Warnings are sent once per cause and
//! instance ([`super::warning`]).

use std::ffi::{CStr, CString};
use std::fmt;

use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use super::variable::LogCategory;

/// Warnings of the FMU (always sent, once per cause: [`super::warning`]).
pub const LOG_STATUS_WARNING: &str = "logStatusWarning";
/// Why a call returned `fmi2Discard`.
pub const LOG_STATUS_DISCARD: &str = "logStatusDiscard";
/// Why a call returned `fmi2Error` (always sent).
pub const LOG_STATUS_ERROR: &str = "logStatusError";
/// Why a call returned `fmi2Fatal` (always sent).
pub const LOG_STATUS_FATAL: &str = "logStatusFatal";
/// A trace line per FMI call.
pub const LOG_CALLS: &str = "logCalls";
/// Switches every category on or off.
pub const LOG_ALL: &str = "logAll";

/// The categories the generic layer logs in; put them in
/// [`super::variable::ModelInfo::log_categories`] (a model may add its own).
pub const STANDARD_LOG_CATEGORIES: &[LogCategory] = &[
    LogCategory {
        name: LOG_STATUS_WARNING,
        description: "Warnings: the call succeeded but something needs attention",
    },
    LogCategory {
        name: LOG_STATUS_DISCARD,
        description:
            "Why a call returned fmi2Discard (e.g. the integrator could not complete a step)",
    },
    LogCategory {
        name: LOG_STATUS_ERROR,
        description: "Why a call returned fmi2Error (always logged)",
    },
    LogCategory {
        name: LOG_STATUS_FATAL,
        description: "Why a call returned fmi2Fatal (always logged)",
    },
    LogCategory {
        name: LOG_CALLS,
        description: "One line per FMI function call",
    },
    LogCategory {
        name: LOG_ALL,
        description: "All of the above and every model category",
    },
];

/// The category a message of `status` belongs to.
pub fn status_category(status: fmi2Status) -> &'static str {
    match status {
        fmi2Status::Ok | fmi2Status::Pending => LOG_CALLS,
        fmi2Status::Warning => LOG_STATUS_WARNING,
        fmi2Status::Discard => LOG_STATUS_DISCARD,
        fmi2Status::Error => LOG_STATUS_ERROR,
        fmi2Status::Fatal => LOG_STATUS_FATAL,
    }
}

/// The importer's logger for one instance, with its category switches.
#[derive(Debug)]
pub struct Logger {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    categories: &'static [LogCategory],
    /// `enabled[i]` switches `categories[i]`.
    enabled: Vec<bool>,
    /// Whether any category is on: with debug logging off (the usual case)
    /// a call's `logCalls` line is refused without a look at the names.
    any_enabled: bool,
}

impl Logger {
    /// A logger for `instance_name`; `logging_on` (of `fmi2Instantiate`)
    /// switches every category on.
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: CString,
        categories: &'static [LogCategory],
        logging_on: bool,
    ) -> Logger {
        Logger {
            callback,
            environment,
            instance_name,
            categories,
            enabled: vec![logging_on; categories.len()],
            any_enabled: logging_on && !categories.is_empty(),
        }
    }

    /// `fmi2SetDebugLogging`: with no names `on` applies to every category;
    /// with names, `on` enables exactly those and `!on` disables those. Every
    /// name must be one of the model's log categories (checked before
    /// anything changes).
    pub fn set_debug_logging(&mut self, on: bool, names: &[&CStr]) -> Result<(), String> {
        let mut indices = Vec::with_capacity(names.len());
        for name in names {
            let index = self
                .categories
                .iter()
                .position(|c| c.name.as_bytes() == name.to_bytes())
                .ok_or_else(|| {
                    let accepted: Vec<&str> = self.categories.iter().map(|c| c.name).collect();
                    format!(
                        "unknown log category {name:?}; accepted: {}",
                        accepted.join(", ")
                    )
                })?;
            indices.push(index);
        }
        if indices.is_empty() {
            self.enabled.fill(on);
        } else {
            if on {
                self.enabled.fill(false);
            }
            for index in indices {
                self.enabled[index] = on;
            }
        }
        self.any_enabled = self.enabled.contains(&true);
        Ok(())
    }

    fn is_enabled(&self, status: fmi2Status, category: &str) -> bool {
        status >= fmi2Status::Warning
            || self.any_enabled
                && self
                    .categories
                    .iter()
                    .zip(&self.enabled)
                    .any(|(c, &on)| on && (c.name == category || c.name == LOG_ALL))
    }

    /// Sends `message` in `category` if the gate lets it through.
    pub fn log(&self, status: fmi2Status, category: &str, message: fmt::Arguments<'_>) {
        let Some(callback) = self.callback else {
            return;
        };
        if !self.is_enabled(status, category) {
            return;
        }
        let category = c_string(category.to_owned());
        let message = c_string(message.to_string());
        // SAFETY: the importer handed us this callback and environment in
        // fmi2Instantiate; every string is NUL-terminated and outlives the
        // call; the format "%s" consumes exactly the one string argument.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// A C string of `text`, with any interior NUL shown as U+FFFD.
fn c_string(text: String) -> CString {
    CString::new(text).unwrap_or_else(|e| {
        let cleaned = String::from_utf8_lossy(&e.into_vec()).replace('\0', "\u{FFFD}");
        CString::new(cleaned).unwrap_or_default()
    })
}
