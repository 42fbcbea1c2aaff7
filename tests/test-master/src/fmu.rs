//! One extracted FMU (its modelDescription.xml and the library of this
//! platform) and its instances, driven through the C functions.

use std::ffi::{c_int, CString};
use std::path::{Path, PathBuf};

use libloading::Library;

use crate::ffi::{self, Component, Status};
use crate::log::{self, Record, Records};
use crate::model_description::{ModelDescription, VarType};

/// The binaries folder and library extension of this build: FMI 2.0's
/// folder where the standard names one; for aarch64, which FMI 2.0 does
/// not name, the FMI 3.0 platform tuple.
pub const PLATFORM: (&str, &str) = if cfg!(windows) {
    ("win64", "dll")
} else if cfg!(target_arch = "aarch64") {
    ("aarch64-linux", "so")
} else {
    ("linux64", "so")
};

pub struct Fmu {
    pub dir: PathBuf,
    pub md: ModelDescription,
    lib: Library,
}

struct Functions {
    instantiate: ffi::Instantiate,
    free_instance: ffi::FreeInstance,
    setup_experiment: ffi::SetupExperiment,
    enter_initialization_mode: ffi::ComponentCall,
    exit_initialization_mode: ffi::ComponentCall,
    terminate: ffi::ComponentCall,
    get_real: ffi::GetReal,
    get_boolean: ffi::GetInteger,
    set_real: ffi::SetReal,
    set_integer: ffi::SetInteger,
    set_boolean: ffi::SetInteger,
    do_step: ffi::DoStep,
}

impl Fmu {
    /// Loads `<dir>/binaries/<platform>/<modelIdentifier>.<ext>`.
    pub fn load(dir: &Path) -> Result<Fmu, String> {
        let xml_path = dir.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&xml_path)
            .map_err(|e| format!("cannot read {}: {e}", xml_path.display()))?;
        let md = ModelDescription::parse(&xml)?;
        let lib_path = dir
            .join("binaries")
            .join(PLATFORM.0)
            .join(format!("{}.{}", md.model_identifier, PLATFORM.1));
        // SAFETY: loading the FMU runs its initialisers; that is what it is for.
        let lib = unsafe { Library::new(&lib_path) }
            .map_err(|e| format!("cannot load {}: {e}", lib_path.display()))?;
        Ok(Fmu {
            dir: dir.to_owned(),
            md,
            lib,
        })
    }

    fn symbol<T: Copy>(&self, name: &str) -> Result<T, String> {
        // SAFETY: each name is requested with its FMI 2.0 signature.
        unsafe { self.lib.get::<T>(name.as_bytes()) }
            .map(|s| *s)
            .map_err(|e| format!("{}: no {name}: {e}", self.md.model_identifier))
    }

    fn functions(&self) -> Result<Functions, String> {
        Ok(Functions {
            instantiate: self.symbol("fmi2Instantiate")?,
            free_instance: self.symbol("fmi2FreeInstance")?,
            setup_experiment: self.symbol("fmi2SetupExperiment")?,
            enter_initialization_mode: self.symbol("fmi2EnterInitializationMode")?,
            exit_initialization_mode: self.symbol("fmi2ExitInitializationMode")?,
            terminate: self.symbol("fmi2Terminate")?,
            get_real: self.symbol("fmi2GetReal")?,
            get_boolean: self.symbol("fmi2GetBoolean")?,
            set_real: self.symbol("fmi2SetReal")?,
            set_integer: self.symbol("fmi2SetInteger")?,
            set_boolean: self.symbol("fmi2SetBoolean")?,
            do_step: self.symbol("fmi2DoStep")?,
        })
    }

    /// `fmi2GetVersion`.
    pub fn version(&self) -> Result<String, String> {
        let f: ffi::GetVersion = self.symbol("fmi2GetVersion")?;
        // SAFETY: FMI 2.0 returns a static NUL-terminated string.
        Ok(unsafe { std::ffi::CStr::from_ptr(f()) }
            .to_string_lossy()
            .into_owned())
    }

    /// `fmi2Instantiate` (Co-Simulation, logging off).
    pub fn instantiate(&self, name: &str) -> Result<Instance<'_>, String> {
        let f = self.functions()?;
        let records: Box<Records> = Box::default();
        let callbacks = Box::new(ffi::CallbackFunctions {
            logger: Some(log::record),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*records as *const Records as *mut _,
        });
        let c_name = CString::new(name).map_err(|e| e.to_string())?;
        let guid = CString::new(self.md.guid.as_str()).map_err(|e| e.to_string())?;
        let resources =
            CString::new(file_uri(&self.dir.join("resources"))).map_err(|e| e.to_string())?;
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe {
            (f.instantiate)(
                c_name.as_ptr(),
                ffi::CO_SIMULATION,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        if c.is_null() {
            let log = records.lock().map(|r| r.clone()).unwrap_or_default();
            return Err(format!("fmi2Instantiate of {name} refused: {log:?}"));
        }
        Ok(Instance {
            fmu: self,
            f,
            c,
            name: name.to_owned(),
            records,
            _callbacks: callbacks,
        })
    }
}

/// `file:///...` of a local directory (forward slashes on Windows too).
fn file_uri(p: &Path) -> String {
    let s = p.display().to_string().replace('\\', "/");
    if s.starts_with('/') {
        format!("file://{s}")
    } else {
        format!("file:///{s}")
    }
}

pub struct Instance<'a> {
    pub fmu: &'a Fmu,
    f: Functions,
    c: Component,
    pub name: String,
    records: Box<Records>,
    _callbacks: Box<ffi::CallbackFunctions>,
}

impl Instance<'_> {
    fn check(&self, what: &str, status: Status) -> Result<(), String> {
        if status <= ffi::WARNING {
            Ok(())
        } else {
            Err(format!(
                "{}: {what} returned status {status}; log: {:?}",
                self.name,
                self.log()
            ))
        }
    }

    pub fn log(&self) -> Vec<Record> {
        self.records.lock().map(|r| r.clone()).unwrap_or_default()
    }

    pub fn setup(&self) -> Result<(), String> {
        // SAFETY: `c` is a live instance of this library; no pointers.
        let s = unsafe { (self.f.setup_experiment)(self.c, 0, 0.0, 0.0, 0, 0.0) };
        self.check("fmi2SetupExperiment", s)
    }

    pub fn enter_initialization(&self) -> Result<(), String> {
        // SAFETY: `c` is a live instance of this library.
        let s = unsafe { (self.f.enter_initialization_mode)(self.c) };
        self.check("fmi2EnterInitializationMode", s)
    }

    /// `fmi2ExitInitializationMode`, returning its status unchecked.
    pub fn exit_initialization_status(&self) -> Status {
        // SAFETY: `c` is a live instance of this library.
        unsafe { (self.f.exit_initialization_mode)(self.c) }
    }

    pub fn exit_initialization(&self) -> Result<(), String> {
        let s = self.exit_initialization_status();
        self.check("fmi2ExitInitializationMode", s)
    }

    /// Setup, initialisation with the given `(name, value)` start values
    /// (by name; Real, Integer or Boolean as the XML declares).
    pub fn initialize(&self, start: &[(&str, f64)]) -> Result<(), String> {
        self.setup()?;
        self.enter_initialization()?;
        for &(name, value) in start {
            let s = self.set_by_name(name, value)?;
            self.check(&format!("setting {name}"), s)?;
        }
        self.exit_initialization()
    }

    /// Sets one variable by name; returns the FMU's status.
    pub fn set_by_name(&self, name: &str, value: f64) -> Result<Status, String> {
        let v = self.fmu.md.variable(name)?;
        let vr = v.value_reference;
        Ok(match v.ty {
            // SAFETY: a live instance; one value reference and one value.
            VarType::Real => unsafe { (self.f.set_real)(self.c, &vr, 1, &value) },
            VarType::Integer | VarType::Enumeration => {
                let i = value as c_int;
                // SAFETY: as above.
                unsafe { (self.f.set_integer)(self.c, &vr, 1, &i) }
            }
            VarType::Boolean => {
                let b = c_int::from(value != 0.0);
                // SAFETY: as above.
                unsafe { (self.f.set_boolean)(self.c, &vr, 1, &b) }
            }
            VarType::String => return Err(format!("{name}: String is not settable here")),
        })
    }

    /// The value references of Real variables, by name.
    pub fn real_refs(&self, names: &[&str]) -> Result<Vec<u32>, String> {
        names
            .iter()
            .map(|n| {
                let v = self.fmu.md.variable(n)?;
                if v.ty == VarType::Real {
                    Ok(v.value_reference)
                } else {
                    Err(format!("{n} is not Real"))
                }
            })
            .collect()
    }

    pub fn get_reals(&self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: a live instance; both slices have `vrs.len()` elements.
        let s = unsafe { (self.f.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s)
    }

    /// One Boolean variable by name.
    pub fn get_bool(&self, name: &str) -> Result<bool, String> {
        let v = self.fmu.md.variable(name)?;
        let mut b: c_int = 0;
        // SAFETY: a live instance; one value reference and room for one value.
        let s = unsafe { (self.f.get_boolean)(self.c, &v.value_reference, 1, &mut b) };
        self.check("fmi2GetBoolean", s)?;
        Ok(b != 0)
    }

    pub fn set_reals(&self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: a live instance; both slices have `vrs.len()` elements.
        let s = unsafe { (self.f.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s)
    }

    /// `fmi2DoStep`, returning its status unchecked.
    pub fn do_step_status(&self, t: f64, h: f64) -> Status {
        // SAFETY: `c` is a live instance of this library.
        unsafe { (self.f.do_step)(self.c, t, h, 1) }
    }

    pub fn do_step(&self, t: f64, h: f64) -> Result<(), String> {
        let s = self.do_step_status(t, h);
        self.check(&format!("fmi2DoStep at t = {t}"), s)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // Terminate is refused after an error; freeing is always allowed.
        // SAFETY: `c` is a live instance of this library.
        let _ = unsafe { (self.f.terminate)(self.c) };
        // SAFETY: as above; not used again.
        unsafe { (self.f.free_instance)(self.c) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uris() {
        assert_eq!(file_uri(Path::new("/a/b")), "file:///a/b");
        assert_eq!(file_uri(Path::new("Z:\\a\\b")), "file:///Z:/a/b");
    }
}
