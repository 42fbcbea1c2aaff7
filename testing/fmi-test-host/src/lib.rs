//! An in-process FMI 2.0 host for an FMU crate's own tests and benchmarks
//! (test support, not part of the export layer's API).
//!
//! [`Host`] drives a model through the functions of [`fmi_export::abi`], which
//! the exported `fmi2*` symbols forward to one to one (the C ABI without
//! the dynamic loader): instantiate, parameters by name as a host reads them
//! from the XML, initialisation, steps, values. It has no logger, so what
//! it measures is the FMU's own work. A test that needs the log, or the
//! packaged binary, uses the C-ABI tests of `fmi-export` or fmpy.

use std::ffi::CString;
use std::marker::PhantomData;
use std::ptr;

use fmi_export::abi;
use fmi_export::types::{
    fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Status, fmi2ValueReference,
};
use fmi_export::{variables, Causality, CoSimModel, Kind, Variable};

/// An FMU state made by [`Host::get_state`], for the same host only.
pub struct SavedState(fmi2FMUstate);

/// One instance of the model `M`, freed when dropped.
pub struct Host<M: CoSimModel> {
    c: fmi2Component,
    vars: Vec<Variable>,
    _model: PhantomData<M>,
}

fn ok(what: &str, st: fmi2Status) {
    assert_eq!(st, fmi2Status::fmi2OK, "{what}");
}

impl<M: CoSimModel> Host<M> {
    /// A co-simulation instance named `name`; panics when instantiation
    /// fails (this is a test host).
    pub fn new(name: &str) -> Self {
        let name = CString::new(name).expect("an instance name without NUL");
        let guid = CString::new(fmi_export::guid::<M>()).expect("a GUID without NUL");
        let callbacks = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: ptr::null_mut(),
        };
        // SAFETY: valid NUL-terminated strings and callback struct; the
        // layer copies what it keeps.
        let c = unsafe {
            abi::instantiate::<M>(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                ptr::null(),
                &callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate failed");
        Self {
            c,
            vars: variables::<M>(),
            _model: PhantomData,
        }
    }

    /// The instance, for calls this host does not wrap.
    pub fn component(&self) -> fmi2Component {
        self.c
    }

    /// The value reference of the variable `name`; panics when there is
    /// none.
    pub fn vr(&self, name: &str) -> fmi2ValueReference {
        self.vars
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .vr
    }

    /// The value references of the variables of one kind and causality,
    /// in table order.
    pub fn vrs(&self, kind: Kind, causality: Causality) -> Vec<fmi2ValueReference> {
        self.vars
            .iter()
            .filter(|v| v.kind() == kind && v.causality == causality)
            .map(|v| v.vr)
            .collect()
    }

    /// `fmi2SetReal` of one variable by name.
    pub fn set_real(&self, name: &str, v: f64) -> fmi2Status {
        self.set_reals(&[self.vr(name)], &[v])
    }

    /// `fmi2SetInteger` of one variable by name.
    pub fn set_integer(&self, name: &str, v: i32) -> fmi2Status {
        let vr = self.vr(name);
        // SAFETY: one value reference and one value.
        unsafe { abi::set_integer::<M>(self.c, &vr, 1, &v) }
    }

    /// `fmi2SetBoolean` of one variable by name.
    pub fn set_boolean(&self, name: &str, v: bool) -> fmi2Status {
        let vr = self.vr(name);
        let v = i32::from(v);
        // SAFETY: one value reference and one value.
        unsafe { abi::set_boolean::<M>(self.c, &vr, 1, &v) }
    }

    /// `fmi2SetReal`.
    pub fn set_reals(&self, vrs: &[fmi2ValueReference], v: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), v.len());
        // SAFETY: the slices have the length passed.
        unsafe { abi::set_real::<M>(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }

    /// `fmi2GetReal`.
    pub fn get_reals(&self, vrs: &[fmi2ValueReference], out: &mut [f64]) -> fmi2Status {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: the slices have the length passed.
        unsafe { abi::get_real::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }

    /// One real by name.
    pub fn real(&self, name: &str) -> f64 {
        let mut v = [0.0];
        ok("fmi2GetReal", self.get_reals(&[self.vr(name)], &mut v));
        v[0]
    }

    /// `fmi2SetupExperiment` at `start`, then through initialisation mode
    /// (the parameters set so far are used).
    pub fn initialise(&self, start: f64) -> fmi2Status {
        // SAFETY: a live instance of this host.
        let st = unsafe { abi::setup_experiment::<M>(self.c, 0, 0.0, start, 0, 0.0) };
        if st != fmi2Status::fmi2OK {
            return st;
        }
        // SAFETY: as above.
        let st = unsafe { abi::enter_initialization_mode::<M>(self.c) };
        if st != fmi2Status::fmi2OK {
            return st;
        }
        // SAFETY: as above.
        unsafe { abi::exit_initialization_mode::<M>(self.c) }
    }

    /// `fmi2GetFMUstate`: a new state of this instance (freed with the
    /// instance unless [`Host::free_state`] frees it first).
    pub fn get_state(&self) -> SavedState {
        let mut state: fmi2FMUstate = ptr::null_mut();
        // SAFETY: a live instance and a place for the state.
        ok("fmi2GetFMUstate", unsafe {
            abi::get_fmu_state::<M>(self.c, &mut state)
        });
        SavedState(state)
    }

    /// `fmi2SetFMUstate` with a state [`Host::get_state`] returned.
    pub fn set_state(&self, state: &SavedState) -> fmi2Status {
        // SAFETY: a state this instance made and has not freed.
        unsafe { abi::set_fmu_state::<M>(self.c, state.0) }
    }

    /// `fmi2FreeFMUstate`.
    pub fn free_state(&self, state: SavedState) -> fmi2Status {
        let mut p = state.0;
        // SAFETY: a state this instance made, freed once (taken by value).
        unsafe { abi::free_fmu_state::<M>(self.c, &mut p) }
    }

    /// `fmi2SerializedFMUstateSize` and `fmi2SerializeFMUstate` of a state.
    pub fn serialize(&self, state: &SavedState) -> Vec<u8> {
        let mut n = 0usize;
        // SAFETY: a state this instance made; `n` is a local.
        ok("fmi2SerializedFMUstateSize", unsafe {
            abi::serialized_fmu_state_size::<M>(self.c, state.0, &mut n)
        });
        let mut bytes = vec![0u8; n];
        // SAFETY: as above; `bytes` has room for the `n` bytes.
        ok("fmi2SerializeFMUstate", unsafe {
            abi::serialize_fmu_state::<M>(self.c, state.0, bytes.as_mut_ptr().cast(), n)
        });
        bytes
    }

    /// `fmi2DeSerializeFMUstate` of `bytes`, then `fmi2SetFMUstate`: the
    /// status of the first that refuses (the state is freed again).
    pub fn restore(&self, bytes: &[u8]) -> fmi2Status {
        let mut state: fmi2FMUstate = ptr::null_mut();
        // SAFETY: a live instance; `bytes` has the length passed, `state` is a local.
        let st = unsafe {
            abi::de_serialize_fmu_state::<M>(self.c, bytes.as_ptr().cast(), bytes.len(), &mut state)
        };
        if st != fmi2Status::fmi2OK {
            return st;
        }
        let state = SavedState(state);
        let st = self.set_state(&state);
        ok("fmi2FreeFMUstate", self.free_state(state));
        st
    }

    /// `fmi2DoStep` from `t` over `h`.
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { abi::do_step::<M>(self.c, t, h, 1) }
    }
}

impl<M: CoSimModel> Drop for Host<M> {
    fn drop(&mut self) {
        // SAFETY: the instance is live and freed once.
        unsafe { abi::free_instance::<M>(self.c) }
    }
}
