//! [`export_fmi2!`](crate::export_fmi2): the 34 `fmi2*` symbols of the FMI 2.0
//! common and Co-Simulation API for one model type.

/// Defines every `#[no_mangle] extern "C" fn fmi2*` of FMI 2.0 Co-Simulation
/// (25 common + 9 Co-Simulation functions) with the exact C signature of
/// `fmi2FunctionTypes.h`, each one line into [`crate::entry`].
///
/// Invoke it once, at the root of the crate that builds the FMU's cdylib:
///
/// ```text
/// fmi2_export::export_fmi2!(MyModel); // MyModel: fmi2_export::Fmi2Model
/// ```
///
/// Only one invocation may be linked into a binary (the symbols are global).
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            $crate::entry::get_types_platform()
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            $crate::entry::get_version()
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: $crate::types::fmi2Component,
            logging_on: $crate::types::fmi2Boolean,
            n_categories: usize,
            categories: *const $crate::types::fmi2String,
        ) -> $crate::types::fmi2Status {
            unsafe {
                $crate::entry::set_debug_logging::<$model>(c, logging_on, n_categories, categories)
            }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instance_name: $crate::types::fmi2String,
            fmu_type: ::std::ffi::c_int,
            fmu_guid: $crate::types::fmi2String,
            fmu_resource_location: $crate::types::fmi2String,
            functions: *const $crate::types::fmi2CallbackFunctions,
            visible: $crate::types::fmi2Boolean,
            logging_on: $crate::types::fmi2Boolean,
        ) -> $crate::types::fmi2Component {
            unsafe {
                $crate::entry::instantiate::<$model>(
                    instance_name,
                    fmu_type,
                    fmu_guid,
                    fmu_resource_location,
                    functions,
                    visible,
                    logging_on,
                )
            }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::types::fmi2Component) {
            unsafe { $crate::entry::free_instance::<$model>(c) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: $crate::types::fmi2Component,
            tolerance_defined: $crate::types::fmi2Boolean,
            tolerance: $crate::types::fmi2Real,
            start_time: $crate::types::fmi2Real,
            stop_time_defined: $crate::types::fmi2Boolean,
            stop_time: $crate::types::fmi2Real,
        ) -> $crate::types::fmi2Status {
            unsafe {
                $crate::entry::setup_experiment::<$model>(
                    c,
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(
            c: $crate::types::fmi2Component,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::enter_initialization_mode::<$model>(c) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(
            c: $crate::types::fmi2Component,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::exit_initialization_mode::<$model>(c) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Terminate(
            c: $crate::types::fmi2Component,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::terminate::<$model>(c) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Reset(
            c: $crate::types::fmi2Component,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::reset::<$model>(c) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetReal(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::types::fmi2Real,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::get_real::<$model>(c, vr, nvr, value) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetInteger(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::types::fmi2Integer,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::get_integer::<$model>(c, vr, nvr, value) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetBoolean(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::types::fmi2Boolean,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::get_boolean::<$model>(c, vr, nvr, value) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetString(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::types::fmi2String,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::get_string::<$model>(c, vr, nvr, value) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetReal(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::types::fmi2Real,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::set_real::<$model>(c, vr, nvr, value) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetInteger(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::types::fmi2Integer,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::set_integer::<$model>(c, vr, nvr, value) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetBoolean(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::types::fmi2Boolean,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::set_boolean::<$model>(c, vr, nvr, value) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetString(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::types::fmi2String,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::set_string::<$model>(c, vr, nvr, value) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: $crate::types::fmi2Component,
            state: *mut $crate::types::fmi2FMUstate,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::get_fmu_state::<$model>(c, state) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: $crate::types::fmi2Component,
            state: $crate::types::fmi2FMUstate,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::set_fmu_state::<$model>(c, state) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: $crate::types::fmi2Component,
            state: *mut $crate::types::fmi2FMUstate,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::free_fmu_state::<$model>(c, state) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: $crate::types::fmi2Component,
            state: $crate::types::fmi2FMUstate,
            size: *mut usize,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::serialized_fmu_state_size::<$model>(c, state, size) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: $crate::types::fmi2Component,
            state: $crate::types::fmi2FMUstate,
            serialized_state: *mut $crate::types::fmi2Byte,
            size: usize,
        ) -> $crate::types::fmi2Status {
            unsafe {
                $crate::entry::serialize_fmu_state::<$model>(c, state, serialized_state, size)
            }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: $crate::types::fmi2Component,
            serialized_state: *const $crate::types::fmi2Byte,
            size: usize,
            state: *mut $crate::types::fmi2FMUstate,
        ) -> $crate::types::fmi2Status {
            unsafe {
                $crate::entry::deserialize_fmu_state::<$model>(c, serialized_state, size, state)
            }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: $crate::types::fmi2Component,
            _v_unknown_ref: *const $crate::types::fmi2ValueReference,
            _n_unknown: usize,
            _v_known_ref: *const $crate::types::fmi2ValueReference,
            _n_known: usize,
            _dv_known: *const $crate::types::fmi2Real,
            _dv_unknown: *mut $crate::types::fmi2Real,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::get_directional_derivative::<$model>(c) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::types::fmi2Integer,
            value: *const $crate::types::fmi2Real,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::set_real_input_derivatives::<$model>(c, vr, nvr, order, value) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::types::fmi2Integer,
            value: *mut $crate::types::fmi2Real,
        ) -> $crate::types::fmi2Status {
            unsafe {
                $crate::entry::get_real_output_derivatives::<$model>(c, vr, nvr, order, value)
            }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::types::fmi2Component,
            current_communication_point: $crate::types::fmi2Real,
            communication_step_size: $crate::types::fmi2Real,
            no_set_fmu_state_prior_to_current_point: $crate::types::fmi2Boolean,
        ) -> $crate::types::fmi2Status {
            unsafe {
                $crate::entry::do_step::<$model>(
                    c,
                    current_communication_point,
                    communication_step_size,
                    no_set_fmu_state_prior_to_current_point,
                )
            }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2CancelStep(
            c: $crate::types::fmi2Component,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::cancel_step::<$model>(c) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetStatus(
            c: $crate::types::fmi2Component,
            kind: ::std::ffi::c_int,
            value: *mut $crate::types::fmi2Status,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::get_status::<$model>(c, kind, value) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: $crate::types::fmi2Component,
            kind: ::std::ffi::c_int,
            value: *mut $crate::types::fmi2Real,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::get_real_status::<$model>(c, kind, value) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: $crate::types::fmi2Component,
            kind: ::std::ffi::c_int,
            value: *mut $crate::types::fmi2Integer,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::get_integer_status::<$model>(c, kind, value) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: $crate::types::fmi2Component,
            kind: ::std::ffi::c_int,
            value: *mut $crate::types::fmi2Boolean,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::get_boolean_status::<$model>(c, kind, value) }
        }
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: $crate::types::fmi2Component,
            kind: ::std::ffi::c_int,
            value: *mut $crate::types::fmi2String,
        ) -> $crate::types::fmi2Status {
            unsafe { $crate::entry::get_string_status::<$model>(c, kind, value) }
        }
    };
}
