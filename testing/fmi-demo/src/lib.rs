//! DemoOscillator, the reference model of `fmi-export` as an FMU: a damped
//! oscillator `m x'' + c x' + k x = F` with every kind of variable the
//! layer handles (fixed, tunable and calculated parameters, Integer with
//! range, Boolean, String, an output with direct feedthrough,
//! model-private state with a noise generator).
//! The layer's own tests (`fmi-export/tests/c_abi`, through the C symbols
//! this crate exports), the packaging check and the panic test under Wine
//! (`cargo xtask fmu --demo` packages it as `DemoOscillator.fmu`) use it.
//!
//! Test hooks on the input `F`: 4242 panics, 777 discards the step,
//! 555 fails with an error, 666 writes NaN into `a`, 111 warns; the
//! instance name "panic in instantiate" panics in `instantiate`.

use fmi_export::{
    boolean, enumeration, integer, real, string, Boolean, CoSimModel, EnumType, InstanceContext,
    Integer, Logger, ModelError, ModelInfo, Real, Restored, StateReader, StateWriter, Store, Str,
    Table, Unit,
};

/// The demo model's variables.
#[derive(Debug, Clone, Copy)]
pub struct Vars {
    pub f: Real,
    pub x: Real,
    pub v: Real,
    pub a: Real,
    pub x_meas: Real,
    pub m: Real,
    pub k: Real,
    pub c: Real,
    pub x0: Real,
    pub v0: Real,
    pub noise: Real,
    pub omega0: Real,
    pub substeps: Integer,
    pub seed: Integer,
    pub mode: Integer,
    pub steps: Integer,
    pub noise_on: Boolean,
    pub moving: Boolean,
    pub brake: Boolean,
    pub label: Str,
    pub summary: Str,
}

/// What the demo model keeps between steps.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
struct Motion {
    x: f64,
    v: f64,
    rng: u64,
    steps: u64,
}

/// The demo model: its handles and its private state.
#[derive(Debug, Clone)]
pub struct Oscillator {
    vars: Vars,
    s: Motion,
}

const REST: Motion = Motion {
    x: 0.0,
    v: 0.0,
    rng: 0,
    steps: 0,
};

impl Oscillator {
    fn accel(&self, store: &Store, x: f64, v: f64) -> f64 {
        let h = &self.vars;
        let force = match store.integer(h.mode) {
            1 => 2.0 * store.real(h.f),
            2 => 0.0,
            _ => store.real(h.f),
        };
        let c = store.real(h.c) + if store.boolean(h.brake) { 10.0 } else { 0.0 };
        (force - c * v - store.real(h.k) * x) / store.real(h.m)
    }

    /// xorshift64*, uniform in [-1, 1).
    fn noise(&mut self) -> f64 {
        let rng = &mut self.s.rng;
        *rng ^= *rng >> 12;
        *rng ^= *rng << 25;
        *rng ^= *rng >> 27;
        let r = rng.wrapping_mul(0x2545_f491_4f6c_dd1d);
        (r >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    fn write_outputs(&mut self, store: &mut Store) {
        let h = self.vars;
        let a = self.accel(store, self.s.x, self.s.v);
        let n = if store.boolean(h.noise_on) {
            store.real(h.noise) * self.noise()
        } else {
            0.0
        };
        store.set_real(h.x, self.s.x);
        store.set_real(h.v, self.s.v);
        store.set_real(h.a, a);
        store.set_real(h.x_meas, self.s.x + n);
        store.set_real(h.omega0, (store.real(h.k) / store.real(h.m)).sqrt());
        store.set_integer(h.steps, self.s.steps as i32);
        store.set_boolean(h.moving, self.s.v.abs() > 1e-3);
        let summary = format!("{}: step {}", store.string(h.label), self.s.steps);
        store.set_string(h.summary, summary);
    }
}

impl CoSimModel for Oscillator {
    fn info() -> ModelInfo {
        ModelInfo::new("DemoOscillator", "DemoOscillator")
            .describe(
                "Damped oscillator m x'' + c x' + k x = F (reference model of the export layer)",
            )
            .version("1.0")
            .default_experiment(0.0, Some(10.0), None, Some(0.01))
            .enumeration_type(
                EnumType::new("ForceMode", "How the external force acts")
                    .item("as_given", 0, "F as given")
                    .item("doubled", 1, "2 F")
                    .item("ignored", 2, "No force"),
            )
            .units([
                Unit::new("m").m(1),
                Unit::new("m/s").m(1).s(-1),
                Unit::new("m/s2").m(1).s(-2),
                Unit::new("N").kg(1).m(1).s(-2),
                Unit::new("kg").kg(1),
                Unit::new("N/m").kg(1).s(-2),
                Unit::new("N.s/m").kg(1).s(-1),
                Unit::new("rad/s")
                    .rad(1)
                    .s(-1)
                    .display("deg/s", 57.29577951308232, 0.0),
            ])
    }

    type Vars = Vars;

    fn declare(t: &mut Table) -> Vars {
        Vars {
            f: t.real(
                real("F")
                    .input()
                    .unit("N")
                    .start(0.0)
                    .describe("External force"),
            ),
            x: t.real(real("x").output().unit("m").describe("Position")),
            v: t.real(real("v").output().unit("m/s").describe("Velocity")),
            a: t.real(
                real("a")
                    .output()
                    .unit("m/s2")
                    .depends_on(&["F"])
                    .describe("Acceleration (direct feedthrough of F)"),
            ),
            x_meas: t.real(
                real("x_meas")
                    .output()
                    .unit("m")
                    .describe("Position with uniform noise"),
            ),
            m: t.real(real("m").parameter().unit("kg").start(1.0).describe("Mass")),
            k: t.real(
                real("k")
                    .parameter()
                    .unit("N/m")
                    .start(4.0)
                    .describe("Stiffness"),
            ),
            c: t.real(
                real("c")
                    .tunable_parameter()
                    .unit("N.s/m")
                    .start(0.5)
                    .min(0.0)
                    .describe("Damping"),
            ),
            x0: t.real(
                real("x0")
                    .parameter()
                    .unit("m")
                    .start(1.0)
                    .describe("Initial position"),
            ),
            v0: t.real(
                real("v0")
                    .parameter()
                    .unit("m/s")
                    .start(0.0)
                    .describe("Initial velocity"),
            ),
            noise: t.real(
                real("noise")
                    .tunable_parameter()
                    .unit("m")
                    .start(0.001)
                    .min(0.0)
                    .describe("Noise amplitude"),
            ),
            omega0: t.real(
                real("omega0")
                    .calculated_parameter()
                    .unit("rad/s")
                    .display_unit("deg/s")
                    .describe("Undamped natural frequency sqrt(k/m)"),
            ),
            substeps: t.integer(
                integer("substeps")
                    .parameter()
                    .start(10)
                    .min(1)
                    .max(1000)
                    .describe("RK4 steps per communication step"),
            ),
            seed: t.integer(integer("seed").parameter().start(42).describe("Noise seed")),
            mode: t.integer(
                enumeration("mode", "ForceMode")
                    .tunable_parameter()
                    .start(0)
                    .describe("How the force F acts"),
            ),
            steps: t.integer(
                integer("steps")
                    .output()
                    .describe("Communication steps taken"),
            ),
            noise_on: t.boolean(
                boolean("noise_on")
                    .parameter()
                    .start(true)
                    .describe("Add noise to x_meas"),
            ),
            moving: t.boolean(boolean("moving").output().describe("|v| > 1 mm/s")),
            brake: t.boolean(
                boolean("brake")
                    .input()
                    .start(false)
                    .describe("Extra damping of 10 N.s/m"),
            ),
            label: t.string(
                string("label")
                    .parameter()
                    .start("demo")
                    .describe("Label used in summary"),
            ),
            summary: t.string(string("summary").output().describe("Label and step count")),
        }
    }

    fn instantiate(ctx: &InstanceContext, vars: &Vars) -> Self {
        if ctx.instance_name == "panic in instantiate" {
            panic!("demo model panics when instantiated under this name (test hook)");
        }
        Oscillator {
            vars: *vars,
            s: REST,
        }
    }

    fn exit_initialization(&mut self, store: &mut Store, _log: &Logger) -> Result<(), ModelError> {
        let h = self.vars;
        let m = store.real(h.m);
        if m.is_nan() || m <= 0.0 {
            return Err(ModelError::new(format!("'m' = {m} must be positive")));
        }
        let k = store.real(h.k);
        if k < 0.0 {
            return Err(ModelError::new(format!("'k' = {k} must not be negative")));
        }
        self.s = Motion {
            x: store.real(h.x0),
            v: store.real(h.v0),
            // A zero state would make xorshift stick at zero.
            rng: (store.integer(h.seed) as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1,
            steps: 0,
        };
        self.write_outputs(store);
        Ok(())
    }

    fn update_in_initialization(
        &mut self,
        store: &mut Store,
        _log: &Logger,
    ) -> Result<(), ModelError> {
        let h = self.vars;
        if store.real(h.m) > 0.0 {
            self.s.x = store.real(h.x0);
            self.s.v = store.real(h.v0);
            let a = self.accel(store, self.s.x, self.s.v);
            store.set_real(h.x, self.s.x);
            store.set_real(h.v, self.s.v);
            store.set_real(h.a, a);
            store.set_real(h.x_meas, self.s.x);
            store.set_real(h.omega0, (store.real(h.k) / store.real(h.m)).sqrt());
        }
        Ok(())
    }

    fn update_outputs(&mut self, store: &mut Store, _log: &Logger) -> Result<(), ModelError> {
        // Only `a` depends on the inputs directly.
        let a = self.accel(store, self.s.x, self.s.v);
        store.set_real(self.vars.a, a);
        Ok(())
    }

    fn do_step(
        &mut self,
        store: &mut Store,
        t: f64,
        h: f64,
        log: &Logger,
    ) -> Result<(), ModelError> {
        let vars = self.vars;
        let f = store.real(vars.f);
        if f == 4242.0 {
            panic!("demo model panics on F = 4242 (test hook)");
        }
        if f == 777.0 {
            return Err(ModelError::discard(format!(
                "F = 777 at t = {t}: step discarded (test hook)"
            )));
        }
        if f == 555.0 {
            return Err(ModelError::new("F = 555: model error (test hook)"));
        }
        let n = store.integer(vars.substeps).max(1);
        let dt = h / f64::from(n);
        for _ in 0..n {
            let (x, v) = (self.s.x, self.s.v);
            let k1 = (v, self.accel(store, x, v));
            let k2 = (
                v + 0.5 * dt * k1.1,
                self.accel(store, x + 0.5 * dt * k1.0, v + 0.5 * dt * k1.1),
            );
            let k3 = (
                v + 0.5 * dt * k2.1,
                self.accel(store, x + 0.5 * dt * k2.0, v + 0.5 * dt * k2.1),
            );
            let k4 = (
                v + dt * k3.1,
                self.accel(store, x + dt * k3.0, v + dt * k3.1),
            );
            self.s.x += dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            self.s.v += dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        }
        self.s.steps += 1;
        self.write_outputs(store);
        if f == 666.0 {
            store.set_real(vars.a, f64::NAN);
        }
        if f == 111.0 {
            log.warning("logStatusWarning", "F = 111 (test hook)");
            return Err(ModelError::warning("F = 111: warning (test hook)"));
        }
        Ok(())
    }

    fn reset(&mut self) {
        self.s = REST;
    }

    fn save_state(&self, w: &mut StateWriter) -> Result<(), ModelError> {
        w.put(&self.s)
    }

    fn load_state(&mut self, r: &mut StateReader, _restored: &Restored) -> Result<(), ModelError> {
        self.s = r.get()?;
        Ok(())
    }
}

fmi_export::export_fmu!(Oscillator);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn demo_table_is_valid() {
        fmi_export::validate_model(&Oscillator::info(), &fmi_export::variables::<Oscillator>())
            .unwrap();
    }
}
