//! A minimal FMI 2.0 host: calls the exported `fmi2*` functions of the
//! demo FMU exactly as an importing tool would, and records every log
//! message.
//!
//! The host's logger is variadic in C. Stable Rust cannot define a variadic
//! function, so the recorder is a non-variadic `extern "C"` function with
//! one extra `const char*` parameter, called through the variadic pointer
//! type. On the System V x86-64 and AAPCS64 Linux ABIs a variadic call
//! passes its arguments exactly as a non-variadic call with the same
//! argument types, so the recorder reads the single `%s` argument
//! correctly; the test binary is compiled only for those targets.

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

pub use fmi_export_demo::Oscillator;

/// The demo model's value references by name, as a host reads them from
/// the XML; `value_references_match_the_table` checks them.
pub mod demo {
    pub const F: u32 = 0;
    pub const X: u32 = 1;
    pub const V: u32 = 2;
    pub const A: u32 = 3;
    pub const X_MEAS: u32 = 4;
    pub const M: u32 = 5;
    pub const K: u32 = 6;
    pub const C: u32 = 7;
    pub const X0: u32 = 8;
    pub const V0: u32 = 9;
    pub const NOISE: u32 = 10;
    pub const OMEGA0: u32 = 11;
    pub const SUBSTEPS: u32 = 0;
    pub const SEED: u32 = 1;
    pub const MODE: u32 = 2;
    pub const STEPS: u32 = 3;
    pub const NOISE_ON: u32 = 0;
    pub const MOVING: u32 = 1;
    pub const BRAKE: u32 = 2;
    pub const LABEL: u32 = 0;
    pub const SUMMARY: u32 = 1;

    #[test]
    fn value_references_match_the_table() {
        use fmi_export::Kind;
        let vars = fmi_export::variables::<super::Oscillator>();
        let vr = |name: &str, kind: Kind| {
            let v = vars.iter().find(|v| v.name == name).unwrap();
            assert_eq!(v.kind(), kind, "{name}");
            v.vr
        };
        for (name, kind, expected) in [
            ("F", Kind::Real, F),
            ("x", Kind::Real, X),
            ("v", Kind::Real, V),
            ("a", Kind::Real, A),
            ("x_meas", Kind::Real, X_MEAS),
            ("m", Kind::Real, M),
            ("k", Kind::Real, K),
            ("c", Kind::Real, C),
            ("x0", Kind::Real, X0),
            ("v0", Kind::Real, V0),
            ("noise", Kind::Real, NOISE),
            ("omega0", Kind::Real, OMEGA0),
            ("substeps", Kind::Integer, SUBSTEPS),
            ("seed", Kind::Integer, SEED),
            ("mode", Kind::Integer, MODE),
            ("steps", Kind::Integer, STEPS),
            ("noise_on", Kind::Boolean, NOISE_ON),
            ("moving", Kind::Boolean, MOVING),
            ("brake", Kind::Boolean, BRAKE),
            ("label", Kind::String, LABEL),
            ("summary", Kind::String, SUMMARY),
        ] {
            assert_eq!(vr(name, kind), expected, "{name}");
        }
    }
}
pub use fmi_export::types::*;

pub use fmi_export_demo::__fmi2_exports::*;

pub use fmi2Status::*;

#[derive(Debug, Clone)]
pub struct Rec {
    pub instance_ptr: usize,
    pub instance: String,
    pub status: c_int,
    pub category: Option<String>,
    pub format: String,
    pub message: String,
}

fn text(p: *const c_char) -> Option<String> {
    // SAFETY: `p` is non-NULL here and points to a NUL-terminated string of the layer.
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: c_int,
    category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
    let log = unsafe { &*(env as *const Mutex<Vec<Rec>>) };
    let format = text(format).unwrap_or_default();
    // The recorder only understands "%s": anything else is recorded as is,
    // and the tests then fail on the format.
    let message = if format == "%s" {
        text(arg).unwrap_or_default()
    } else {
        format.clone()
    };
    log.lock().unwrap().push(Rec {
        instance_ptr: instance as usize,
        instance: text(instance).unwrap_or_default(),
        status,
        category: text(category),
        format,
        message,
    });
}

type Recorder = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    c_int,
    fmi2String,
    fmi2String,
    *const c_char,
);

pub fn recorder() -> fmi2CallbackLogger {
    // SAFETY: see the module documentation (ABI-compatible on the targets
    // this binary is built for).
    Some(unsafe {
        std::mem::transmute::<
            Recorder,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                c_int,
                fmi2String,
                fmi2String,
                ...
            ),
        >(record)
    })
}

pub fn guid() -> CString {
    CString::new(fmi_export::guid::<Oscillator>()).unwrap()
}

/// One instance of the demo FMU plus its log.
pub struct Host {
    pub log: Box<Mutex<Vec<Rec>>>,
    pub name: CString,
    pub c: fmi2Component,
}

pub struct Options<'a> {
    pub name: Option<&'a str>,
    pub guid: Option<CString>,
    pub fmu_type: c_int,
    pub resources: Option<&'a str>,
    pub logging_on: bool,
    pub with_logger: bool,
}

impl Default for Options<'_> {
    fn default() -> Self {
        Options {
            name: Some("demo"),
            guid: Some(guid()),
            fmu_type: fmi2CoSimulation,
            resources: Some("file:///tmp/resources"),
            logging_on: false,
            with_logger: true,
        }
    }
}

impl Host {
    pub fn new() -> Host {
        Host::with(Options::default())
    }

    pub fn named(name: &str) -> Host {
        Host::with(Options {
            name: Some(name),
            ..Options::default()
        })
    }

    /// Instantiates; `c` is NULL if refused.
    pub fn with(o: Options) -> Host {
        let log: Box<Mutex<Vec<Rec>>> = Box::new(Mutex::new(Vec::new()));
        let functions = fmi2CallbackFunctions {
            logger: if o.with_logger { recorder() } else { None },
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*log as *const Mutex<Vec<Rec>> as *mut c_void,
        };
        let name = CString::new(o.name.unwrap_or("")).unwrap();
        let res = o.resources.map(|r| CString::new(r).unwrap());
        // SAFETY: NUL-terminated strings (NULL where the options say so) and
        // a callback struct, alive during the call; the layer copies them.
        let c = unsafe {
            fmi2Instantiate(
                if o.name.is_some() {
                    name.as_ptr()
                } else {
                    std::ptr::null()
                },
                o.fmu_type,
                o.guid.as_ref().map_or(std::ptr::null(), |g| g.as_ptr()),
                res.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                &functions,
                fmi2False,
                i32::from(o.logging_on),
            )
        };
        Host { log, name, c }
    }

    pub fn logs(&self) -> Vec<Rec> {
        self.log.lock().unwrap().clone()
    }

    pub fn clear_log(&self) {
        self.log.lock().unwrap().clear();
    }

    /// All messages, one per line.
    pub fn log_text(&self) -> String {
        self.logs()
            .iter()
            .map(|r| r.message.clone())
            .collect::<Vec<_>>()
            .join("\n")
    }

    /// Panics unless some error message contains `needle`.
    #[track_caller]
    pub fn assert_error_logged(&self, needle: &str) {
        let logs = self.logs();
        assert!(
            logs.iter()
                .any(|r| r.status == fmi2Error as c_int && r.message.contains(needle)),
            "no error message containing {needle:?}; logged:\n{}",
            self.log_text()
        );
    }

    pub fn setup(&self, stop: Option<f64>) -> fmi2Status {
        // SAFETY: this host's live instance; no pointers.
        unsafe {
            fmi2SetupExperiment(
                self.c,
                fmi2False,
                0.0,
                0.0,
                i32::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    /// Setup, initialization with noise off, ready to step at t = 0.
    pub fn init(&self) -> &Self {
        assert_eq!(self.setup(None), fmi2OK);
        // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
        assert_eq!(unsafe { fmi2EnterInitializationMode(self.c) }, fmi2OK);
        assert_eq!(self.set_bool(demo::NOISE_ON, false), fmi2OK);
        assert_eq!(
            // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
            unsafe { fmi2ExitInitializationMode(self.c) },
            fmi2OK,
            "{}",
            self.log_text()
        );
        self
    }

    pub fn set_real(&self, vr: u32, v: f64) -> fmi2Status {
        // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
        unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
    }
    pub fn set_int(&self, vr: u32, v: i32) -> fmi2Status {
        // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
        unsafe { fmi2SetInteger(self.c, &vr, 1, &v) }
    }
    pub fn set_bool(&self, vr: u32, v: bool) -> fmi2Status {
        let b = i32::from(v);
        // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
        unsafe { fmi2SetBoolean(self.c, &vr, 1, &b) }
    }
    pub fn set_string(&self, vr: u32, v: &str) -> fmi2Status {
        let s = CString::new(v).unwrap();
        let p = s.as_ptr();
        // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
        unsafe { fmi2SetString(self.c, &vr, 1, &p) }
    }
    pub fn real(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(
            // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
            unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) },
            fmi2OK,
            "{}",
            self.log_text()
        );
        v
    }
    pub fn reals(&self, vrs: &[u32]) -> Vec<f64> {
        let mut v = vec![f64::NAN; vrs.len()];
        assert_eq!(
            // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
            unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
            fmi2OK
        );
        v
    }
    pub fn int(&self, vr: u32) -> i32 {
        let mut v = -1;
        assert_eq!(
            // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
            unsafe { fmi2GetInteger(self.c, &vr, 1, &mut v) },
            fmi2OK,
            "{}",
            self.log_text()
        );
        v
    }
    pub fn bool(&self, vr: u32) -> i32 {
        let mut v = -1;
        assert_eq!(
            // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
            unsafe { fmi2GetBoolean(self.c, &vr, 1, &mut v) },
            fmi2OK,
            "{}",
            self.log_text()
        );
        v
    }
    pub fn string(&self, vr: u32) -> String {
        let mut p: fmi2String = std::ptr::null();
        assert_eq!(
            // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
            unsafe { fmi2GetString(self.c, &vr, 1, &mut p) },
            fmi2OK,
            "{}",
            self.log_text()
        );
        text(p).expect("non-NULL string")
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }
    pub fn time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(
            // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
            unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) },
            fmi2OK
        );
        t
    }
    /// The Real outputs, compared bit for bit by several tests.
    pub fn outputs(&self) -> Vec<u64> {
        self.reals(&[demo::X, demo::V, demo::A, demo::X_MEAS])
            .iter()
            .map(|x| x.to_bits())
            .collect()
    }
    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
            unsafe { fmi2GetFMUstate(self.c, &mut s) },
            fmi2OK,
            "{}",
            self.log_text()
        );
        assert!(!s.is_null());
        s
    }
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(
            // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
            unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut n) },
            fmi2OK
        );
        let mut buf = vec![0u8; n];
        assert_eq!(
            // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
            unsafe { fmi2SerializeFMUstate(self.c, s, buf.as_mut_ptr().cast(), n) },
            fmi2OK
        );
        buf
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let st =
            // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
            unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s) };
        (st, s)
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        // SAFETY: this host's live instance; the pointers are locals of the lengths passed.
        unsafe { fmi2FreeInstance(self.c) };
    }
}
