//! The C boundary: every exported function runs inside [`with_instance`] (or
//! [`instantiate`] / [`free_instance`]), and raw pointers become Rust values
//! only here.
//!
//! - `catch_unwind` at every entry: a panic becomes `fmi2Fatal`, its message
//!   is logged, and the instance refuses everything but `fmi2FreeInstance`.
//! - The state check of [`super::state::check`] runs before the body.
//! - An `Err(message)` from the body is logged as `"<function>: <message>"`
//!   in `logStatusError`, returns `fmi2Error` and moves the instance to
//!   `error` (FMI 2.0.4 §2.1.3), where only what the standard allows then is
//!   accepted.
//! - Array arguments: `(NULL, 0)` is an empty slice, `(NULL, n > 0)` an error
//!   naming the argument.

use std::any::Any;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::access::check_sorted;
use super::fmu_state::Snapshot;
use super::guid::static_guid;
use super::instance::Instance;
use super::logger::{Logger, LOG_CALLS, LOG_STATUS_ERROR, LOG_STATUS_FATAL};
use super::model::Fmi2Model;
use super::state::{self, Function, State};
use super::types::{
    fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Status, fmi2String, Fmi2Type,
};

/// The text of a panic payload.
fn panic_message(payload: &(dyn Any + Send)) -> &str {
    payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("(no message)")
}

/// Runs `body` on the instance `c` points to, with the state check, error
/// mapping and panic catching described in the module docs.
///
/// # Safety
/// `c` is NULL or a pointer returned by [`instantiate`] for the same `M` and
/// not yet freed, used by one thread at a time (FMI 2.0.4 §2.1.4).
pub unsafe fn with_instance<M, F>(c: fmi2Component, function: Function, body: F) -> fmi2Status
where
    M: Fmi2Model,
    F: FnOnce(&mut Instance<M>) -> Result<fmi2Status, String>,
{
    if c.is_null() {
        // No instance, so no logger to say why.
        return fmi2Status::Error;
    }
    // SAFETY: by this function's contract.
    let instance = unsafe { &mut *c.cast::<Instance<M>>() };
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        state::check(function, instance.run.state)?;
        instance.logger.log(
            fmi2Status::Ok,
            LOG_CALLS,
            format_args!("{}", function.name()),
        );
        body(instance)
    }));
    match outcome {
        Ok(Ok(status)) => status,
        Ok(Err(message)) => {
            instance.logger.log(
                fmi2Status::Error,
                LOG_STATUS_ERROR,
                format_args!("{}: {message}", function.name()),
            );
            if instance.run.state != State::Fatal {
                instance.run.state = State::Error;
            }
            fmi2Status::Error
        }
        Err(payload) => {
            instance.run.state = State::Fatal;
            instance.logger.log(
                fmi2Status::Fatal,
                LOG_STATUS_FATAL,
                format_args!(
                    "{}: internal error (panic): {}; the instance can only be freed",
                    function.name(),
                    panic_message(payload.as_ref())
                ),
            );
            fmi2Status::Fatal
        }
    }
}

/// `fmi2Instantiate`: a new instance, or NULL with the reason logged (when
/// the importer gave a logger).
///
/// # Safety
/// The pointers are NULL or valid for reads as the FMI 2.0 header describes.
pub unsafe fn instantiate<M: Fmi2Model>(
    instance_name: fmi2String,
    fmu_type: i32,
    fmu_guid: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: bool,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-NULL, and valid by this function's contract.
    let functions = unsafe { *functions };
    // SAFETY: by this function's contract.
    let name = unsafe { c_str(instance_name, "instanceName") };
    let logger = Logger::new(
        functions.logger,
        functions.component_environment,
        name.as_ref()
            .map_or_else(|_| CString::from(c"(NULL)"), |n| (*n).to_owned()),
        M::info().log_categories,
        logging_on,
    );
    let outcome = catch_unwind(|| {
        // SAFETY: by this function's contract.
        unsafe { check_instantiation::<M>(name, fmu_type, fmu_guid) }?;
        Ok(M::new())
    });
    let message = match outcome {
        Ok(Ok(model)) => return Box::into_raw(Box::new(Instance::new(logger, model))).cast(),
        Ok(Err(message)) => message,
        Err(payload) => format!(
            "internal error (panic): {}",
            panic_message(payload.as_ref())
        ),
    };
    logger.log(
        fmi2Status::Error,
        LOG_STATUS_ERROR,
        format_args!("fmi2Instantiate: {message}"),
    );
    std::ptr::null_mut()
}

/// The arguments of `fmi2Instantiate` this FMU insists on.
unsafe fn check_instantiation<M: Fmi2Model>(
    name: Result<&CStr, String>,
    fmu_type: i32,
    fmu_guid: fmi2String,
) -> Result<(), String> {
    // FMI 2.0.4 §2.1.5: instanceName is a non-empty string.
    let name = name?;
    if name.to_bytes().iter().all(u8::is_ascii_whitespace) {
        return Err(format!(
            "instanceName must not be empty or blank, got {name:?}"
        ));
    }
    check_sorted(M::info())?;
    match Fmi2Type::try_from(fmu_type) {
        Ok(Fmi2Type::CoSimulation) => {}
        Ok(other) => {
            return Err(format!(
                "fmuType {other:?} not supported: this FMU implements Co-Simulation only"
            ))
        }
        Err(raw) => return Err(format!("invalid fmuType {raw}")),
    }
    // SAFETY: by the caller's contract.
    let given = unsafe { c_str(fmu_guid, "fmuGUID") }?;
    let ours = static_guid(M::info());
    if given.to_bytes() == ours.as_bytes() {
        Ok(())
    } else {
        Err(format!(
            "fmuGUID {given:?} does not match this binary's GUID \"{ours}\" (modelDescription.xml of another build?)"
        ))
    }
}

/// `fmi2FreeInstance`: always accepted, even after `fmi2Fatal`.
///
/// # Safety
/// As for [`with_instance`]; `c` must not be used afterwards.
pub unsafe fn free_instance<M: Fmi2Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: by this function's contract the box came from `instantiate`.
    let instance = unsafe { Box::from_raw(c.cast::<Instance<M>>()) };
    instance.logger.log(
        fmi2Status::Ok,
        LOG_CALLS,
        format_args!("{}", Function::FreeInstance.name()),
    );
    // A panicking model destructor must not unwind into C; there is nobody
    // left to tell, so the payload is dropped.
    let _ = catch_unwind(AssertUnwindSafe(move || drop(instance)));
}

/// A C array as a slice.
///
/// # Safety
/// A non-NULL `ptr` points to `n` valid `T`s.
pub unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(format!("{what} is NULL but its length is {n}"))
    } else if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        Err(format!("{what}: length {n} is impossibly large"))
    } else {
        // SAFETY: by this function's contract.
        Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// A writable C array as a slice.
///
/// # Safety
/// A non-NULL `ptr` points to `n` writable `T`s not aliased elsewhere.
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(format!("{what} is NULL but its length is {n}"))
    } else if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        Err(format!("{what}: length {n} is impossibly large"))
    } else {
        // SAFETY: by this function's contract.
        Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

/// Serialized-state bytes (`fmi2Byte` is `char`) as `u8`s.
///
/// # Safety
/// As for [`slice()`].
pub unsafe fn bytes<'a>(ptr: *const c_char, n: usize, what: &str) -> Result<&'a [u8], String> {
    // SAFETY: c_char and u8 have the same size and alignment.
    unsafe { slice(ptr.cast::<u8>(), n, what) }
}

/// Writable bytes, as [`bytes`].
///
/// # Safety
/// As for [`slice_mut()`].
pub unsafe fn bytes_mut<'a>(
    ptr: *mut c_char,
    n: usize,
    what: &str,
) -> Result<&'a mut [u8], String> {
    // SAFETY: c_char and u8 have the same size and alignment.
    unsafe { slice_mut(ptr.cast::<u8>(), n, what) }
}

/// One out-parameter.
///
/// # Safety
/// A non-NULL `ptr` is valid for writes.
pub unsafe fn out<'a, T>(ptr: *mut T, what: &str) -> Result<&'a mut T, String> {
    // SAFETY: by this function's contract.
    unsafe { ptr.as_mut() }.ok_or_else(|| format!("{what} must not be NULL"))
}

/// A C string.
///
/// # Safety
/// A non-NULL `ptr` points to a NUL-terminated string.
pub unsafe fn c_str<'a>(ptr: fmi2String, what: &str) -> Result<&'a CStr, String> {
    if ptr.is_null() {
        Err(format!("{what} must not be NULL"))
    } else {
        // SAFETY: by this function's contract.
        Ok(unsafe { CStr::from_ptr(ptr) })
    }
}

/// A C string as UTF-8 text.
///
/// # Safety
/// As for [`c_str`].
pub unsafe fn text<'a>(ptr: fmi2String, what: &str) -> Result<&'a str, String> {
    // SAFETY: by this function's contract.
    let s = unsafe { c_str(ptr, what) }?;
    s.to_str()
        .map_err(|_| format!("{what} is not valid UTF-8: {s:?}"))
}

/// The snapshot an `fmi2FMUstate` points to.
///
/// # Safety
/// A non-NULL `state` came from [`store_snapshot`] for the same `M` and was
/// not freed.
pub unsafe fn snapshot<'a, M>(state: fmi2FMUstate) -> Result<&'a Snapshot<M>, String> {
    // SAFETY: by this function's contract.
    unsafe { state.cast::<Snapshot<M>>().as_ref() }
        .ok_or_else(|| "FMUstate must not be NULL".to_owned())
}

/// Stores `snapshot` in `*slot`: into the state already there when `*slot`
/// is not NULL (FMI 2.0.4 §2.1.8), else into a new allocation.
///
/// # Safety
/// `slot` is NULL or valid for reads and writes; a non-NULL `*slot` is as
/// for [`snapshot`].
pub unsafe fn store_snapshot<M>(
    slot: *mut fmi2FMUstate,
    snapshot: Snapshot<M>,
) -> Result<(), String> {
    // SAFETY: by this function's contract.
    let slot = unsafe { out(slot, "FMUstate") }?;
    // SAFETY: by this function's contract.
    match unsafe { slot.cast::<Snapshot<M>>().as_mut() } {
        Some(existing) => *existing = snapshot,
        None => *slot = Box::into_raw(Box::new(snapshot)).cast(),
    }
    Ok(())
}

/// Frees `*slot` (NULL is ignored) and sets it to NULL.
///
/// # Safety
/// As for [`store_snapshot`].
pub unsafe fn free_snapshot<M>(slot: *mut fmi2FMUstate) -> Result<(), String> {
    // SAFETY: by this function's contract.
    let slot = unsafe { out(slot, "FMUstate") }?;
    let state = std::mem::replace(slot, std::ptr::null_mut());
    if !state.is_null() {
        // SAFETY: by this function's contract the box came from store_snapshot.
        drop(unsafe { Box::from_raw(state.cast::<Snapshot<M>>()) });
    }
    Ok(())
}
