//! The FMI 2.0 Co-Simulation export layer of hydroarm.
//!
//! A model implements [`FmuModel`] (pure physics plus a [`variables::VariableTable`]);
//! [`export_fmu!`] then generates every C entry point of the standard, under both the plain
//! `fmi2*` names and the `<modelIdentifier>_fmi2*` names. This crate owns the state machine,
//! argument checks, logging, FMU states and `modelDescription.xml`; it knows no physics.

pub mod instance;
pub mod interface;
pub mod model;
pub mod params;
pub mod readme;
pub mod snapshot;
pub mod variables;

pub use hydroarm_fmi2_abi as abi;
pub use hydroarm_fmi2_schema as schema;
pub use interface::Interface;
pub use model::{Experiment, FmuModel, StepFailure};
pub use variables::{Dependencies, InitialDependencies, TableBuilder, ValueStore, VarId, VariableTable};

/// Define one exported C function under its standard name and, in module `prefixed`, under
/// `<modelIdentifier>_<name>`. Internal to [`export_fmu!`].
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_functions {
    ($model:ty, $id:literal, $( $name:ident ( $($arg:ident : $ty:ty),* ) $(-> $ret:ty)? => $imp:path; )*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
                $imp($($arg),*)
            }
        )*
        /// The same entry points under the `<modelIdentifier>_` prefix of the standard, so
        /// that one program can link several FMU libraries.
        pub mod prefixed {
            #[allow(unused_imports)]
            use super::*;
            $(
                #[export_name = concat!($id, "_", stringify!($name))]
                pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
                    $imp($($arg),*)
                }
            )*
        }
    };
}

/// Export `$model` as an FMI 2.0 Co-Simulation FMU whose modelIdentifier is `$id`.
///
/// Invoke once, at the root of a `cdylib` crate. `$id` must equal the interface's
/// `model_identifier` (checked by the packaging tool and the tests).
#[macro_export]
macro_rules! export_fmu {
    ($model:ty, $id:literal) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub mod fmi2_exports {
            use super::*;
            use $crate::abi::*;
            use $crate::instance as i;
            use ::std::ffi::c_char;
            type M = $model;
            $crate::__fmi2_functions! { M, $id,
                fmi2GetTypesPlatform() -> *const c_char => i::get_types_platform;
                fmi2GetVersion() -> *const c_char => i::get_version;
                fmi2SetDebugLogging(c: fmi2Component, logging_on: fmi2Boolean, n: usize, categories: *const fmi2String) -> fmi2Status => i::set_debug_logging::<M>;
                fmi2Instantiate(name: fmi2String, kind: fmi2Type, guid: fmi2String, resources: fmi2String, functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, logging_on: fmi2Boolean) -> fmi2Component => i::instantiate::<M>;
                fmi2FreeInstance(c: fmi2Component) => i::free_instance::<M>;
                fmi2SetupExperiment(c: fmi2Component, tolerance_defined: fmi2Boolean, tolerance: fmi2Real, start_time: fmi2Real, stop_time_defined: fmi2Boolean, stop_time: fmi2Real) -> fmi2Status => i::setup_experiment::<M>;
                fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status => i::enter_initialization_mode::<M>;
                fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status => i::exit_initialization_mode::<M>;
                fmi2Terminate(c: fmi2Component) -> fmi2Status => i::terminate::<M>;
                fmi2Reset(c: fmi2Component) -> fmi2Status => i::reset::<M>;
                fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Real) -> fmi2Status => i::get_real::<M>;
                fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Integer) -> fmi2Status => i::get_integer::<M>;
                fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Boolean) -> fmi2Status => i::get_boolean::<M>;
                fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2String) -> fmi2Status => i::get_string::<M>;
                fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Real) -> fmi2Status => i::set_real::<M>;
                fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Integer) -> fmi2Status => i::set_integer::<M>;
                fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Boolean) -> fmi2Status => i::set_boolean::<M>;
                fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2String) -> fmi2Status => i::set_string::<M>;
                fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status => i::get_fmu_state::<M>;
                fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status => i::set_fmu_state::<M>;
                fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status => i::free_fmu_state::<M>;
                fmi2SerializedFMUstateSize(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status => i::serialized_fmu_state_size::<M>;
                fmi2SerializeFMUstate(c: fmi2Component, state: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize) -> fmi2Status => i::serialize_fmu_state::<M>;
                fmi2DeSerializeFMUstate(c: fmi2Component, bytes: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate) -> fmi2Status => i::deserialize_fmu_state::<M>;
                fmi2GetDirectionalDerivative(c: fmi2Component, unknowns: *const fmi2ValueReference, n_unknowns: usize, knowns: *const fmi2ValueReference, n_knowns: usize, dv_known: *const fmi2Real, dv_unknown: *mut fmi2Real) -> fmi2Status => i::get_directional_derivative::<M>;
                fmi2SetRealInputDerivatives(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, value: *const fmi2Real) -> fmi2Status => i::set_real_input_derivatives::<M>;
                fmi2GetRealOutputDerivatives(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, value: *mut fmi2Real) -> fmi2Status => i::get_real_output_derivatives::<M>;
                fmi2DoStep(c: fmi2Component, current_communication_point: fmi2Real, communication_step_size: fmi2Real, no_set_fmu_state_prior_to_current_point: fmi2Boolean) -> fmi2Status => i::do_step::<M>;
                fmi2CancelStep(c: fmi2Component) -> fmi2Status => i::cancel_step::<M>;
                fmi2GetStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status => i::get_status::<M>;
                fmi2GetRealStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status => i::get_real_status::<M>;
                fmi2GetIntegerStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Integer) -> fmi2Status => i::get_integer_status::<M>;
                fmi2GetBooleanStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status => i::get_boolean_status::<M>;
                fmi2GetStringStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status => i::get_string_status::<M>;
            }

            /// `modelDescription.xml` of this FMU as a NUL-terminated UTF-8 string, owned by
            /// the library. The packaging tool writes the `.fmu` from this, so the file always
            /// matches the binary beside it.
            #[export_name = concat!($id, "_hydroarmModelDescription")]
            pub extern "C" fn hydroarmModelDescription() -> *const c_char {
                i::model_description_c_str::<M>()
            }

            /// Look up the value reference of the variable called `name` (NUL-terminated
            /// UTF-8, e.g. `"arm_left.q[1]"`) and store it in `*vr`. Returns 0 when found,
            /// -1 when `name` or `vr` is NULL or no variable has that name (`*vr` is then
            /// untouched). For programs that resolve names at run time instead of using the
            /// header's `<modelIdentifier>_VR_*` constants.
            #[export_name = concat!($id, "_hydroarmValueReference")]
            pub unsafe extern "C" fn hydroarmValueReference(name: *const c_char, vr: *mut fmi2ValueReference) -> ::std::ffi::c_int {
                i::value_reference_c::<M>(name, vr)
            }
        }
    };
}
