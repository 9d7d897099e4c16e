//! Binding the standard's functions from a shared library.

use hydroarm_fmi2_abi::types::*;
use std::path::Path;

macro_rules! api {
    ($($name:ident : $ty:ident,)*) => {
        /// Every Co-Simulation function of FMI 2.0, bound from one library.
        #[allow(non_snake_case)]
        #[derive(Clone, Copy)]
        pub struct Api {
            $(pub $name: $ty,)*
        }

        impl Api {
            /// Bind `<prefix><name>` for every function; the first missing one is an error.
            ///
            /// # Safety
            /// The library must export these symbols with the standard's signatures.
            unsafe fn bind(lib: &libloading::Library, prefix: &str) -> Result<Api, String> {
                Ok(Api {
                    $($name: {
                        let symbol = format!("{prefix}{}", stringify!($name));
                        *lib.get::<$ty>(symbol.as_bytes()).map_err(|e| format!("missing function {symbol}: {e}"))?
                    },)*
                })
            }
        }
    };
}

api! {
    fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
    fmi2GetVersion: fmi2GetVersionTYPE,
    fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
    fmi2Instantiate: fmi2InstantiateTYPE,
    fmi2FreeInstance: fmi2FreeInstanceTYPE,
    fmi2SetupExperiment: fmi2SetupExperimentTYPE,
    fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
    fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
    fmi2Terminate: fmi2TerminateTYPE,
    fmi2Reset: fmi2ResetTYPE,
    fmi2GetReal: fmi2GetRealTYPE,
    fmi2GetInteger: fmi2GetIntegerTYPE,
    fmi2GetBoolean: fmi2GetBooleanTYPE,
    fmi2GetString: fmi2GetStringTYPE,
    fmi2SetReal: fmi2SetRealTYPE,
    fmi2SetInteger: fmi2SetIntegerTYPE,
    fmi2SetBoolean: fmi2SetBooleanTYPE,
    fmi2SetString: fmi2SetStringTYPE,
    fmi2GetFMUstate: fmi2GetFMUstateTYPE,
    fmi2SetFMUstate: fmi2SetFMUstateTYPE,
    fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
    fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
    fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
    fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
    fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
    fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
    fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
    fmi2DoStep: fmi2DoStepTYPE,
    fmi2CancelStep: fmi2CancelStepTYPE,
    fmi2GetStatus: fmi2GetStatusTYPE,
    fmi2GetRealStatus: fmi2GetRealStatusTYPE,
    fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
    fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
    fmi2GetStringStatus: fmi2GetStringStatusTYPE,
}

/// A loaded FMU library with its bound functions.
pub struct Library {
    pub api: Api,
    // Declared after `api` so the functions are never used after unloading.
    _lib: libloading::Library,
}

impl Library {
    /// Load `path` and bind `<prefix>fmi2*` (prefix "" for the standard's plain names).
    pub fn load(path: &Path, prefix: &str) -> Result<Library, String> {
        // SAFETY: loading an FMU runs its library initializers, as every FMI importer does.
        let lib = unsafe { libloading::Library::new(path) }.map_err(|e| format!("cannot load {}: {e}", path.display()))?;
        // SAFETY: an FMU exports these symbols with the standard's signatures.
        let api = unsafe { Api::bind(&lib, prefix) }?;
        Ok(Library { api, _lib: lib })
    }
}
