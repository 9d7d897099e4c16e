//! Import side of FMI 2.0 Co-Simulation: unpack a `.fmu`, bind every function of the
//! standard from its shared library (failing on the first one missing, as importers do),
//! and drive instances through the C ABI with the messages of the FMU's logger captured.

mod library;
mod logbook;

pub use library::{Api, Library};
pub use logbook::{LogRecord, Logbook};

use hydroarm_fmi2_abi::*;
use hydroarm_fmi2_schema::ModelDescription;
use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// An unpacked FMU: its model description and its bound library.
pub struct Fmu {
    pub model_description: ModelDescription,
    pub library: Library,
    pub unpacked: PathBuf,
}

impl Fmu {
    /// Unpack `fmu` into `dir` (created if needed) and load the linux64 binary.
    pub fn open(fmu: &Path, dir: &Path) -> Result<Fmu, String> {
        let file = std::fs::File::open(fmu).map_err(|e| format!("cannot open {}: {e}", fmu.display()))?;
        let mut archive = zip::ZipArchive::new(file).map_err(|e| format!("{} is not a zip archive: {e}", fmu.display()))?;
        archive.extract(dir).map_err(|e| format!("cannot unpack {}: {e}", fmu.display()))?;
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
            .map_err(|e| format!("{}: no modelDescription.xml: {e}", fmu.display()))?;
        let model_description =
            hydroarm_fmi2_schema::from_xml(&xml).map_err(|e| format!("{}: bad modelDescription.xml: {e}", fmu.display()))?;
        let id = &model_description.co_simulation.model_identifier;
        let so = dir.join("binaries").join("linux64").join(format!("{id}.so"));
        let library = Library::load(&so, "")?;
        Ok(Fmu { model_description, library, unpacked: dir.to_path_buf() })
    }

    /// `file:///.../resources` of the unpacked FMU, percent-encoded.
    pub fn resource_uri(&self) -> String {
        file_uri(&self.unpacked.join("resources"))
    }

    /// Value reference of a variable by name.
    pub fn vr(&self, name: &str) -> Option<fmi2ValueReference> {
        self.model_description.model_variables.variables.iter().find(|v| v.name == name).map(|v| v.value_reference)
    }
}

/// The FMU library `lib<model_identifier>.so` that cargo built for the running test or
/// benchmark. Test binaries live in `target/<profile>/deps/`; `cargo test` leaves the cdylib
/// there too, and `cargo build` copies it up to `target/<profile>/`. The one in `deps/` is
/// the one built with the test, so it is preferred.
pub fn built_library(model_identifier: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the path of the running executable");
    let deps = exe.parent().expect("target/<profile>/deps/<binary>");
    let name = format!("lib{model_identifier}.so");
    let beside = deps.join(&name);
    if beside.is_file() {
        beside
    } else {
        deps.parent().unwrap_or(deps).join(name)
    }
}

/// A `file:///` URI for a local absolute path, percent-encoding everything but unreserved
/// characters and `/`.
pub fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for b in path.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

/// A live FMU instance. Dropping it calls `fmi2FreeInstance`.
pub struct Instance<'a> {
    pub api: &'a Api,
    pub component: fmi2Component,
    pub log: Arc<Logbook>,
    // Keeps the callback struct alive for the instance's lifetime.
    _callbacks: Box<fmi2CallbackFunctions>,
}

/// An FMU state handed out by one instance. Not `Copy`: freeing consumes it, so the wrapper
/// cannot pass a freed state back to the FMU.
#[derive(Debug)]
pub struct FmuState(fmi2FMUstate);

impl FmuState {
    /// The raw pointer, for calls outside this wrapper.
    pub fn as_raw(&self) -> fmi2FMUstate {
        self.0
    }
}

/// A status that is not `fmi2OK`, with the messages logged during the call.
#[derive(Clone, Debug, PartialEq)]
pub struct CallError {
    pub function: &'static str,
    pub status: fmi2Status,
    pub messages: Vec<String>,
}

impl std::fmt::Display for CallError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} returned status {}: {}", self.function, self.status, self.messages.join("; "))
    }
}

impl std::error::Error for CallError {}

impl<'a> Instance<'a> {
    /// `fmi2Instantiate` as a Co-Simulation slave.
    pub fn new(api: &'a Api, name: &str, guid: &str, resource_uri: Option<&str>, logging_on: bool) -> Result<Self, String> {
        let log = Arc::new(Logbook::default());
        let callbacks = Box::new(log.callbacks());
        let name_c = CString::new(name).map_err(|e| e.to_string())?;
        let guid_c = CString::new(guid).map_err(|e| e.to_string())?;
        let res_c = resource_uri.map(CString::new).transpose().map_err(|e| e.to_string())?;
        // SAFETY: all pointers are valid NUL-terminated strings / a live callback struct.
        let c = unsafe {
            (api.fmi2Instantiate)(
                name_c.as_ptr(),
                fmi2CoSimulation,
                guid_c.as_ptr(),
                res_c.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()),
                &*callbacks,
                fmi2False,
                logging_on as fmi2Boolean,
            )
        };
        if c.is_null() {
            return Err(format!("fmi2Instantiate returned NULL: {}", log.take().iter().map(|r| r.message.clone()).collect::<Vec<_>>().join("; ")));
        }
        Ok(Instance { api, component: c, log, _callbacks: callbacks })
    }

    /// `Ok` for fmi2OK/fmi2Warning; otherwise the error with the messages logged so far
    /// (which are then removed from the logbook). Messages of successful calls stay.
    fn check(&self, function: &'static str, status: fmi2Status) -> Result<fmi2Status, CallError> {
        if status == fmi2OK || status == fmi2Warning {
            Ok(status)
        } else {
            let messages = self.log.take().into_iter().map(|r| r.message).collect();
            Err(CallError { function, status, messages })
        }
    }

    pub fn setup_experiment(&self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<fmi2Status, CallError> {
        let s = unsafe {
            (self.api.fmi2SetupExperiment)(
                self.component,
                tolerance.is_some() as fmi2Boolean,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s)
    }
    pub fn enter_initialization_mode(&self) -> Result<fmi2Status, CallError> {
        let s = unsafe { (self.api.fmi2EnterInitializationMode)(self.component) };
        self.check("fmi2EnterInitializationMode", s)
    }
    pub fn exit_initialization_mode(&self) -> Result<fmi2Status, CallError> {
        let s = unsafe { (self.api.fmi2ExitInitializationMode)(self.component) };
        self.check("fmi2ExitInitializationMode", s)
    }
    /// Setup, enter and exit initialization in one go.
    pub fn initialize(&self, start: f64, stop: Option<f64>) -> Result<(), CallError> {
        self.setup_experiment(None, start, stop)?;
        self.enter_initialization_mode()?;
        self.exit_initialization_mode()?;
        Ok(())
    }
    pub fn do_step(&self, t: f64, h: f64) -> Result<fmi2Status, CallError> {
        let s = unsafe { (self.api.fmi2DoStep)(self.component, t, h, fmi2True) };
        self.check("fmi2DoStep", s)
    }
    pub fn terminate(&self) -> Result<fmi2Status, CallError> {
        let s = unsafe { (self.api.fmi2Terminate)(self.component) };
        self.check("fmi2Terminate", s)
    }
    pub fn reset(&self) -> Result<fmi2Status, CallError> {
        let s = unsafe { (self.api.fmi2Reset)(self.component) };
        self.check("fmi2Reset", s)
    }
    pub fn get_real(&self, vrs: &[fmi2ValueReference]) -> Result<Vec<f64>, CallError> {
        let mut out = vec![0.0; vrs.len()];
        let s = unsafe { (self.api.fmi2GetReal)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s).map(|_| out)
    }
    pub fn set_real(&self, vrs: &[fmi2ValueReference], values: &[f64]) -> Result<fmi2Status, CallError> {
        assert_eq!(vrs.len(), values.len());
        let s = unsafe { (self.api.fmi2SetReal)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s)
    }
    pub fn get_integer(&self, vrs: &[fmi2ValueReference]) -> Result<Vec<i32>, CallError> {
        let mut out = vec![0; vrs.len()];
        let s = unsafe { (self.api.fmi2GetInteger)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetInteger", s).map(|_| out)
    }
    pub fn set_integer(&self, vrs: &[fmi2ValueReference], values: &[i32]) -> Result<fmi2Status, CallError> {
        assert_eq!(vrs.len(), values.len());
        let s = unsafe { (self.api.fmi2SetInteger)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetInteger", s)
    }
    pub fn get_boolean(&self, vrs: &[fmi2ValueReference]) -> Result<Vec<bool>, CallError> {
        let mut out = vec![0; vrs.len()];
        let s = unsafe { (self.api.fmi2GetBoolean)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetBoolean", s).map(|_| out.into_iter().map(|b| b != fmi2False).collect())
    }
    pub fn set_boolean(&self, vrs: &[fmi2ValueReference], values: &[bool]) -> Result<fmi2Status, CallError> {
        let v: Vec<fmi2Boolean> = values.iter().map(|&b| b as fmi2Boolean).collect();
        let s = unsafe { (self.api.fmi2SetBoolean)(self.component, vrs.as_ptr(), vrs.len(), v.as_ptr()) };
        self.check("fmi2SetBoolean", s)
    }
    pub fn get_string(&self, vrs: &[fmi2ValueReference]) -> Result<Vec<String>, CallError> {
        let mut out = vec![std::ptr::null(); vrs.len()];
        let s = unsafe { (self.api.fmi2GetString)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetString", s)?;
        Ok(out.into_iter().map(|p| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()).collect())
    }
    pub fn get_fmu_state(&self) -> Result<FmuState, CallError> {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let s = unsafe { (self.api.fmi2GetFMUstate)(self.component, &mut state) };
        self.check("fmi2GetFMUstate", s).map(|_| FmuState(state))
    }
    pub fn set_fmu_state(&self, state: &FmuState) -> Result<fmi2Status, CallError> {
        let s = unsafe { (self.api.fmi2SetFMUstate)(self.component, state.0) };
        self.check("fmi2SetFMUstate", s)
    }
    pub fn free_fmu_state(&self, state: FmuState) -> Result<fmi2Status, CallError> {
        let mut raw = state.0;
        let s = unsafe { (self.api.fmi2FreeFMUstate)(self.component, &mut raw) };
        self.check("fmi2FreeFMUstate", s)
    }
    pub fn serialize_fmu_state(&self, state: &FmuState) -> Result<Vec<u8>, CallError> {
        let mut size = 0usize;
        let s = unsafe { (self.api.fmi2SerializedFMUstateSize)(self.component, state.0, &mut size) };
        self.check("fmi2SerializedFMUstateSize", s)?;
        let mut bytes = vec![0u8; size];
        let s = unsafe { (self.api.fmi2SerializeFMUstate)(self.component, state.0, bytes.as_mut_ptr().cast(), size) };
        self.check("fmi2SerializeFMUstate", s).map(|_| bytes)
    }
    pub fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<FmuState, CallError> {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let s = unsafe { (self.api.fmi2DeSerializeFMUstate)(self.component, bytes.as_ptr().cast(), bytes.len(), &mut state) };
        self.check("fmi2DeSerializeFMUstate", s).map(|_| FmuState(state))
    }
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Result<fmi2Status, CallError> {
        let owned: Vec<CString> = categories.iter().map(|c| CString::new(*c).unwrap()).collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        let s = unsafe { (self.api.fmi2SetDebugLogging)(self.component, on as fmi2Boolean, ptrs.len(), ptrs.as_ptr()) };
        self.check("fmi2SetDebugLogging", s)
    }
    pub fn last_successful_time(&self) -> Result<f64, CallError> {
        let mut t = f64::NAN;
        let s = unsafe { (self.api.fmi2GetRealStatus)(self.component, fmi2LastSuccessfulTime, &mut t) };
        self.check("fmi2GetRealStatus", s).map(|_| t)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the component came from fmi2Instantiate of this api and is freed once.
        unsafe { (self.api.fmi2FreeInstance)(self.component) };
    }
}
