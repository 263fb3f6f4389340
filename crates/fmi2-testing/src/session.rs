//! An instance behind the generic C entry points, for in-process tests of
//! any FMU of the project (the Probe test model, FlexGear).
//!
//! The FMU-state methods take the `fmi2FMUstate` handles as the C API does,
//! raw, so that tests can also pass wrong ones: checking them is the job of
//! the layer under test, hence the lint allowance below.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use crate::log_capture::{LogCapture, LogRecord};
use fmi2_export::entry as e;
use fmi2_export::guid::guid;
use fmi2_export::types::*;
use fmi2_export::Fmi2Model;
use std::ffi::{c_char, CStr, CString};
use std::marker::PhantomData;

/// One instance of model `M` behind the C entry points (the generic
/// functions the exported `fmi2*` symbols call), with its own logger.
pub struct Session<M: Fmi2Model> {
    pub log: Box<LogCapture>,
    pub c: fmi2Component,
    model: PhantomData<M>,
}

pub fn cstring(s: &str) -> CString {
    CString::new(s).unwrap()
}

impl<M: Fmi2Model> Default for Session<M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<M: Fmi2Model> Session<M> {
    /// Instantiates with the correct GUID and debug logging off.
    pub fn new() -> Self {
        Self::with_logging(false)
    }

    pub fn with_logging(logging_on: bool) -> Self {
        let log = Box::new(LogCapture::new());
        let callbacks = log.callbacks();
        let name = cstring(M::info().model_identifier);
        let guid = cstring(&guid(M::info()));
        let c = unsafe {
            e::instantiate::<M>(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                &callbacks,
                0,
                logging_on as i32,
            )
        };
        assert!(!c.is_null(), "instantiate failed: {:?}", log.messages());
        Session {
            log,
            c,
            model: PhantomData,
        }
    }

    /// Instantiated, experiment set up from 0, initialization done.
    pub fn initialized() -> Self {
        let s = Self::new();
        s.initialize();
        s
    }

    /// Experiment set up from 0 and initialization done, each call `fmi2OK`.
    pub fn initialize(&self) {
        assert_eq!(self.setup(None, 0.0, None), fmi2Status::Ok);
        assert_eq!(self.enter(), fmi2Status::Ok);
        assert_eq!(self.exit(), fmi2Status::Ok);
    }

    pub fn setup(&self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            e::setup_experiment::<M>(
                self.c,
                tolerance.is_some() as i32,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn enter(&self) -> fmi2Status {
        unsafe { e::enter_initialization_mode::<M>(self.c) }
    }
    pub fn exit(&self) -> fmi2Status {
        unsafe { e::exit_initialization_mode::<M>(self.c) }
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { e::do_step::<M>(self.c, t, h, 0) }
    }
    pub fn set_real(&self, vr: u32, x: f64) -> fmi2Status {
        unsafe { e::set_real::<M>(self.c, &vr, 1, &x) }
    }
    pub fn get_real(&self, vr: u32) -> (fmi2Status, f64) {
        let mut x = f64::NAN;
        let status = unsafe { e::get_real::<M>(self.c, &vr, 1, &mut x) };
        (status, x)
    }
    pub fn set_integer(&self, vr: u32, x: i32) -> fmi2Status {
        unsafe { e::set_integer::<M>(self.c, &vr, 1, &x) }
    }
    pub fn get_integer(&self, vr: u32) -> (fmi2Status, i32) {
        let mut x = i32::MIN;
        let status = unsafe { e::get_integer::<M>(self.c, &vr, 1, &mut x) };
        (status, x)
    }
    pub fn set_boolean(&self, vr: u32, x: bool) -> fmi2Status {
        let x = x as fmi2Boolean;
        unsafe { e::set_boolean::<M>(self.c, &vr, 1, &x) }
    }
    pub fn get_boolean(&self, vr: u32) -> (fmi2Status, fmi2Boolean) {
        let mut x = -1;
        let status = unsafe { e::get_boolean::<M>(self.c, &vr, 1, &mut x) };
        (status, x)
    }
    pub fn set_string(&self, vr: u32, x: &str) -> fmi2Status {
        let x = cstring(x);
        let p = x.as_ptr();
        unsafe { e::set_string::<M>(self.c, &vr, 1, &p) }
    }
    pub fn get_string(&self, vr: u32) -> (fmi2Status, Option<String>) {
        let mut p: *const c_char = std::ptr::null();
        let status = unsafe { e::get_string::<M>(self.c, &vr, 1, &mut p) };
        let text =
            (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_owned());
        (status, text)
    }
    pub fn reset(&self) -> fmi2Status {
        unsafe { e::reset::<M>(self.c) }
    }
    pub fn terminate(&self) -> fmi2Status {
        unsafe { e::terminate::<M>(self.c) }
    }
    pub fn get_state(&self) -> (fmi2Status, fmi2FMUstate) {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let status = unsafe { e::get_fmu_state::<M>(self.c, &mut state) };
        (status, state)
    }
    pub fn set_state(&self, state: fmi2FMUstate) -> fmi2Status {
        unsafe { e::set_fmu_state::<M>(self.c, state) }
    }
    pub fn free_state(&self, mut state: fmi2FMUstate) -> fmi2Status {
        let status = unsafe { e::free_fmu_state::<M>(self.c, &mut state) };
        assert!(state.is_null() || status != fmi2Status::Ok);
        status
    }
    pub fn serialize(&self, state: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            unsafe { e::serialized_fmu_state_size::<M>(self.c, state, &mut size) },
            fmi2Status::Ok
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { e::serialize_fmu_state::<M>(self.c, state, bytes.as_mut_ptr().cast(), size) },
            fmi2Status::Ok
        );
        bytes
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let status = unsafe {
            e::deserialize_fmu_state::<M>(self.c, bytes.as_ptr().cast(), bytes.len(), &mut state)
        };
        (status, state)
    }
    pub fn real_status(&self, kind: i32) -> (fmi2Status, f64) {
        let mut x = f64::NAN;
        let status = unsafe { e::get_real_status::<M>(self.c, kind, &mut x) };
        (status, x)
    }
    pub fn boolean_status(&self, kind: i32) -> (fmi2Status, fmi2Boolean) {
        let mut x = -1;
        let status = unsafe { e::get_boolean_status::<M>(self.c, kind, &mut x) };
        (status, x)
    }
    /// Messages logged so far (taken).
    pub fn logged(&self) -> Vec<LogRecord> {
        self.log.take()
    }
    /// The messages of status `fmi2Warning` logged so far (taking all).
    pub fn warnings(&self) -> Vec<LogRecord> {
        self.logged()
            .into_iter()
            .filter(|r| r.status == fmi2Status::Warning)
            .collect()
    }
    /// The text of the last message with status `fmi2Error` (taking all).
    pub fn last_error(&self) -> String {
        self.logged()
            .into_iter()
            .rev()
            .find(|r| r.status == fmi2Status::Error)
            .map(|r| r.message)
            .unwrap_or_default()
    }
}

impl<M: Fmi2Model> Drop for Session<M> {
    fn drop(&mut self) {
        unsafe { e::free_instance::<M>(self.c) }
    }
}
