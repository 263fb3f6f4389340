//! An in-process importer's logger that records every message: for tests
//! and tools that call the `fmi2*` functions directly.
//!
//! `fmi2CallbackLogger` is C-variadic, and stable Rust cannot define a
//! variadic function. [`LogCapture::callbacks`] therefore passes a
//! non-variadic `extern "C" fn(env, name, status, category, format, arg)`
//! cast to the variadic type. That is sound for this use on x86_64 System V
//! (Linux), the platform of this project's FMUs: a variadic call passes the
//! named arguments and the first variadic pointer in the same registers as a
//! non-variadic call with one more pointer parameter (only `%al`, the vector
//! register count, is extra, and a non-variadic callee ignores it). The
//! layer always logs with format `"%s"` and exactly one string argument,
//! which is what the recorder reads. Hence the module exists only on that
//! target.

use std::ffi::{c_char, c_void, CStr};
use std::sync::Mutex;

use fmi2_export::types::{
    fmi2CallbackFunctions, fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status, LoggerFunction,
};

/// One logged message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LogRecord {
    pub instance_name: String,
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

/// Records every message of the instances given its [`LogCapture::callbacks`].
#[derive(Debug, Default)]
pub struct LogCapture {
    records: Mutex<Vec<LogRecord>>,
}

fn lossy(ptr: *const c_char) -> String {
    if ptr.is_null() {
        "(NULL)".to_owned()
    } else {
        // SAFETY: the layer passes NUL-terminated strings.
        unsafe { CStr::from_ptr(ptr) }
            .to_string_lossy()
            .into_owned()
    }
}

/// The recorder; see the module docs for why it is not variadic.
unsafe extern "C" fn record(
    environment: fmi2ComponentEnvironment,
    instance_name: *const c_char,
    status: fmi2Status,
    category: *const c_char,
    format: *const c_char,
    argument: *const c_char,
) {
    // SAFETY: `environment` is the `LogCapture` of `callbacks`, alive as long
    // as the instances that log to it (the caller's contract there).
    let capture = unsafe { &*environment.cast::<LogCapture>() };
    let message = if lossy(format) == "%s" {
        lossy(argument)
    } else {
        format!("(unexpected format {:?})", lossy(format))
    };
    let record = LogRecord {
        instance_name: lossy(instance_name),
        status,
        category: lossy(category),
        message,
    };
    if let Ok(mut records) = capture.records.lock() {
        records.push(record);
    }
}

impl LogCapture {
    pub fn new() -> Self {
        Self::default()
    }

    /// Callbacks for `fmi2Instantiate` that log into `self`; `self` must
    /// outlive every instance created with them.
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        type Recorder = unsafe extern "C" fn(
            fmi2ComponentEnvironment,
            *const c_char,
            fmi2Status,
            *const c_char,
            *const c_char,
            *const c_char,
        );
        let recorder: Recorder = record;
        // SAFETY: see the module docs (x86_64 System V, "%s" + one string).
        let logger: fmi2CallbackLogger =
            Some(unsafe { std::mem::transmute::<Recorder, LoggerFunction>(recorder) });
        fmi2CallbackFunctions {
            logger,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: (self as *const LogCapture).cast_mut().cast::<c_void>(),
        }
    }

    /// Everything logged so far, and clears the record.
    pub fn take(&self) -> Vec<LogRecord> {
        self.records
            .lock()
            .map(|mut r| std::mem::take(&mut *r))
            .unwrap_or_default()
    }

    /// The messages logged so far (without taking them).
    pub fn messages(&self) -> Vec<String> {
        self.records
            .lock()
            .map(|r| r.iter().map(|m| m.message.clone()).collect())
            .unwrap_or_default()
    }
}
