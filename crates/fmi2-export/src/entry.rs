//! The body of every FMI 2.0 function, generic over the model: arguments
//! through the [`guard`] helpers, semantics in [`Instance`](super::instance::Instance). The
//! `export_fmi2!` macro binds each `#[no_mangle]` symbol to one of these; tests
//! call them directly with any model type.
//!
//! Every function here is `unsafe` with the contract of the FMI 2.0 header:
//! each pointer is NULL or valid for the access the header describes, `c` is
//! NULL or a live instance of the same model type, used by one thread at a
//! time.
#![allow(clippy::missing_safety_doc)] // the module doc states the one contract

use std::ffi::{c_char, CStr};

use super::fmu_state::{deserialize, serialize};
use super::guard::{self, with_instance};
use super::model::Fmi2Model;
use super::state::Function;
use super::types::*;

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    VERSION.as_ptr()
}

pub unsafe fn set_debug_logging<M: Fmi2Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::SetDebugLogging, |i| {
            let pointers = guard::slice(categories, n_categories, "categories")?;
            let names = pointers
                .iter()
                .enumerate()
                .map(|(k, &p)| guard::c_str(p, &format!("categories[{k}]")))
                .collect::<Result<Vec<&CStr>, String>>()?;
            i.set_debug_logging(logging_on != FMI2_FALSE, &names)
        })
    }
}

/// `fmuResourceLocation` may be anything (this layer reads no resources) and
/// `visible` is irrelevant without a user interface.
pub unsafe fn instantiate<M: Fmi2Model>(
    instance_name: fmi2String,
    fmu_type: i32,
    fmu_guid: fmi2String,
    _fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    unsafe {
        guard::instantiate::<M>(
            instance_name,
            fmu_type,
            fmu_guid,
            functions,
            logging_on != FMI2_FALSE,
        )
    }
}

pub unsafe fn free_instance<M: Fmi2Model>(c: fmi2Component) {
    unsafe { guard::free_instance::<M>(c) }
}

pub unsafe fn setup_experiment<M: Fmi2Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let tolerance = (tolerance_defined != FMI2_FALSE).then_some(tolerance);
    let stop_time = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
    unsafe {
        with_instance::<M, _>(c, Function::SetupExperiment, |i| {
            i.setup_experiment(tolerance, start_time, stop_time)
        })
    }
}

pub unsafe fn enter_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::EnterInitializationMode, |i| {
            i.enter_initialization_mode()
        })
    }
}

pub unsafe fn exit_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::ExitInitializationMode, |i| {
            i.exit_initialization_mode()
        })
    }
}

pub unsafe fn terminate<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<M, _>(c, Function::Terminate, |i| i.terminate()) }
}

pub unsafe fn reset<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<M, _>(c, Function::Reset, |i| i.reset()) }
}

pub unsafe fn get_real<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::GetReal, |i| {
            let vr = guard::slice(vr, nvr, "vr")?;
            let value = guard::slice_mut(value, nvr, "value")?;
            i.get_real(vr, value)
        })
    }
}

pub unsafe fn get_integer<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::GetInteger, |i| {
            let vr = guard::slice(vr, nvr, "vr")?;
            let value = guard::slice_mut(value, nvr, "value")?;
            i.get_integer(vr, value)
        })
    }
}

pub unsafe fn get_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::GetBoolean, |i| {
            let vr = guard::slice(vr, nvr, "vr")?;
            let value = guard::slice_mut(value, nvr, "value")?;
            i.get_boolean(vr, value)
        })
    }
}

pub unsafe fn get_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::GetString, |i| {
            let vr = guard::slice(vr, nvr, "vr")?;
            let value = guard::slice_mut(value, nvr, "value")?;
            i.get_string(vr, value)
        })
    }
}

pub unsafe fn set_real<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::SetReal, |i| {
            let vr = guard::slice(vr, nvr, "vr")?;
            let value = guard::slice(value, nvr, "value")?;
            i.set_real(vr, value)
        })
    }
}

pub unsafe fn set_integer<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::SetInteger, |i| {
            let vr = guard::slice(vr, nvr, "vr")?;
            let value = guard::slice(value, nvr, "value")?;
            i.set_integer(vr, value)
        })
    }
}

pub unsafe fn set_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::SetBoolean, |i| {
            let vr = guard::slice(vr, nvr, "vr")?;
            let value = guard::slice(value, nvr, "value")?;
            i.set_boolean(vr, value)
        })
    }
}

pub unsafe fn set_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::SetString, |i| {
            let vr = guard::slice(vr, nvr, "vr")?;
            let pointers = guard::slice(value, nvr, "value")?;
            let texts = pointers
                .iter()
                .enumerate()
                .map(|(k, &p)| guard::text(p, &format!("value[{k}]")))
                .collect::<Result<Vec<&str>, String>>()?;
            i.set_string(vr, &texts)
        })
    }
}

pub unsafe fn get_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::GetFMUstate, |i| {
            guard::store_snapshot(state, i.snapshot())?;
            Ok(fmi2Status::Ok)
        })
    }
}

pub unsafe fn set_fmu_state<M: Fmi2Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::SetFMUstate, |i| {
            let snapshot = guard::snapshot::<M>(state)?;
            i.restore(snapshot)
        })
    }
}

pub unsafe fn free_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::FreeFMUstate, |_| {
            guard::free_snapshot::<M>(state)?;
            Ok(fmi2Status::Ok)
        })
    }
}

pub unsafe fn serialized_fmu_state_size<M: Fmi2Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::SerializedFMUstateSize, |_| {
            let snapshot = guard::snapshot::<M>(state)?;
            let size = guard::out(size, "size")?;
            *size = serialize(snapshot).len();
            Ok(fmi2Status::Ok)
        })
    }
}

pub unsafe fn serialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::SerializeFMUstate, |_| {
            let snapshot = guard::snapshot::<M>(state)?;
            let bytes = serialize(snapshot);
            if size != bytes.len() {
                return Err(format!(
                "size = {size} but the serialized state has {} bytes (see fmi2SerializedFMUstateSize)",
                bytes.len()
            ));
            }
            let target = guard::bytes_mut(serialized_state, size, "serializedState")?;
            target.copy_from_slice(&bytes);
            Ok(fmi2Status::Ok)
        })
    }
}

pub unsafe fn deserialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::DeSerializeFMUstate, |_| {
            let bytes = guard::bytes(serialized_state, size, "serializedState")?;
            let snapshot = deserialize::<M>(bytes).map_err(|e| e.to_string())?;
            guard::store_snapshot(state, snapshot)?;
            Ok(fmi2Status::Ok)
        })
    }
}

pub unsafe fn get_directional_derivative<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::GetDirectionalDerivative, |_| {
            Err("not supported by this FMU (providesDirectionalDerivative=false)".to_owned())
        })
    }
}

pub unsafe fn set_real_input_derivatives<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::SetRealInputDerivatives, |i| {
            let vr = guard::slice(vr, nvr, "vr")?;
            let order = guard::slice(order, nvr, "order")?;
            let value = guard::slice(value, nvr, "value")?;
            i.set_real_input_derivatives(vr, order, value)
        })
    }
}

pub unsafe fn get_real_output_derivatives<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::GetRealOutputDerivatives, |i| {
            let vr = guard::slice(vr, nvr, "vr")?;
            let order = guard::slice(order, nvr, "order")?;
            let value = guard::slice_mut(value, nvr, "value")?;
            i.get_real_output_derivatives(vr, order, value)
        })
    }
}

/// `noSetFMUStatePriorToCurrentPoint` is a promise by the importer that this
/// layer has no use for: saved states stay valid regardless.
pub unsafe fn do_step<M: Fmi2Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::DoStep, |i| {
            i.do_step(current_communication_point, communication_step_size)
        })
    }
}

pub unsafe fn cancel_step<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::CancelStep, |_| {
            Err("not supported: fmi2DoStep is synchronous (canRunAsynchronuously=false)".to_owned())
        })
    }
}

pub unsafe fn get_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: i32,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::GetStatus, |i| {
            guard::out(value, "value")?;
            i.unavailable_status("fmi2GetStatus", kind)
        })
    }
}

pub unsafe fn get_real_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: i32,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::GetRealStatus, |i| {
            let value = guard::out(value, "value")?;
            i.real_status(kind, value)
        })
    }
}

pub unsafe fn get_integer_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: i32,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::GetIntegerStatus, |i| {
            guard::out(value, "value")?;
            i.unavailable_status("fmi2GetIntegerStatus", kind)
        })
    }
}

pub unsafe fn get_boolean_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: i32,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::GetBooleanStatus, |i| {
            let value = guard::out(value, "value")?;
            i.boolean_status(kind, value)
        })
    }
}

pub unsafe fn get_string_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: i32,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M, _>(c, Function::GetStringStatus, |i| {
            guard::out(value, "value")?;
            i.unavailable_status("fmi2GetStringStatus", kind)
        })
    }
}
