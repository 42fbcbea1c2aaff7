//! A tiny reference model: a damped oscillator `m x'' + c x' + k x = F`
//! with every kind of variable the layer handles (fixed, tunable and
//! calculated parameters, Integer with range, Boolean, String, an output
//! with direct feedthrough, model-private state with a noise generator).
//! The layer's own tests and the packaging check use it.
//!
//! Test hooks on the input `F`: 4242 panics, 777 discards the step,
//! 555 fails with an error, 666 writes NaN into `a`, 111 warns; the
//! instance name "panic in instantiate" panics in `instantiate`.

use crate::model_info::{ModelInfo, Unit};
use crate::variables::*;
use crate::{CoSimModel, InstanceContext, Logger, ModelError, StateReader, StateWriter, Store};

// Real value references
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
// Integer
pub const SUBSTEPS: u32 = 0;
pub const SEED: u32 = 1;
pub const MODE: u32 = 2;
pub const STEPS: u32 = 3;
// Boolean
pub const NOISE_ON: u32 = 0;
pub const MOVING: u32 = 1;
pub const BRAKE: u32 = 2;
// String
pub const LABEL: u32 = 0;
pub const SUMMARY: u32 = 1;

/// The demo model's private state.
#[derive(Debug, Clone, PartialEq)]
pub struct Oscillator {
    x: f64,
    v: f64,
    rng: u64,
    steps: u64,
}

impl Oscillator {
    fn accel(&self, store: &Store, x: f64, v: f64) -> f64 {
        let force = match store.integer(MODE) {
            1 => 2.0 * store.real(F),
            2 => 0.0,
            _ => store.real(F),
        };
        let c = store.real(C) + if store.boolean(BRAKE) { 10.0 } else { 0.0 };
        (force - c * v - store.real(K) * x) / store.real(M)
    }

    /// xorshift64*, uniform in [-1, 1).
    fn noise(&mut self) -> f64 {
        self.rng ^= self.rng >> 12;
        self.rng ^= self.rng << 25;
        self.rng ^= self.rng >> 27;
        let r = self.rng.wrapping_mul(0x2545_f491_4f6c_dd1d);
        (r >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    fn write_outputs(&mut self, store: &mut Store) {
        let a = self.accel(store, self.x, self.v);
        let n = if store.boolean(NOISE_ON) {
            store.real(NOISE) * self.noise()
        } else {
            0.0
        };
        store.set_real(X, self.x);
        store.set_real(V, self.v);
        store.set_real(A, a);
        store.set_real(X_MEAS, self.x + n);
        store.set_real(OMEGA0, (store.real(K) / store.real(M)).sqrt());
        store.set_integer(STEPS, self.steps as i32);
        store.set_boolean(MOVING, self.v.abs() > 1e-3);
        let summary = format!("{}: step {}", store.string(LABEL), self.steps);
        store.set_string(SUMMARY, summary);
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

    fn variables() -> Vec<Variable> {
        vec![
            real("F", F)
                .input()
                .unit("N")
                .start(0.0)
                .describe("External force"),
            real("x", X).output().unit("m").describe("Position"),
            real("v", V).output().unit("m/s").describe("Velocity"),
            real("a", A)
                .output()
                .unit("m/s2")
                .depends_on(&["F"])
                .describe("Acceleration (direct feedthrough of F)"),
            real("x_meas", X_MEAS)
                .output()
                .unit("m")
                .describe("Position with uniform noise"),
            real("m", M)
                .parameter()
                .unit("kg")
                .start(1.0)
                .describe("Mass"),
            real("k", K)
                .parameter()
                .unit("N/m")
                .start(4.0)
                .describe("Stiffness"),
            real("c", C)
                .tunable_parameter()
                .unit("N.s/m")
                .start(0.5)
                .min(0.0)
                .describe("Damping"),
            real("x0", X0)
                .parameter()
                .unit("m")
                .start(1.0)
                .describe("Initial position"),
            real("v0", V0)
                .parameter()
                .unit("m/s")
                .start(0.0)
                .describe("Initial velocity"),
            real("noise", NOISE)
                .tunable_parameter()
                .unit("m")
                .start(0.001)
                .min(0.0)
                .describe("Noise amplitude"),
            real("omega0", OMEGA0)
                .calculated_parameter()
                .unit("rad/s")
                .display_unit("deg/s")
                .describe("Undamped natural frequency sqrt(k/m)"),
            integer("substeps", SUBSTEPS)
                .parameter()
                .start(10)
                .min(1)
                .max(1000)
                .describe("RK4 steps per communication step"),
            integer("seed", SEED)
                .parameter()
                .start(42)
                .describe("Noise seed"),
            integer("mode", MODE)
                .tunable_parameter()
                .start(0)
                .min(0)
                .max(2)
                .describe("Force mode: 0 as given, 1 doubled, 2 ignored"),
            integer("steps", STEPS)
                .output()
                .describe("Communication steps taken"),
            boolean("noise_on", NOISE_ON)
                .parameter()
                .start(true)
                .describe("Add noise to x_meas"),
            boolean("moving", MOVING).output().describe("|v| > 1 mm/s"),
            boolean("brake", BRAKE)
                .input()
                .start(false)
                .describe("Extra damping of 10 N.s/m"),
            string("label", LABEL)
                .parameter()
                .start("demo")
                .describe("Label used in summary"),
            string("summary", SUMMARY)
                .output()
                .describe("Label and step count"),
        ]
    }

    fn instantiate(ctx: &InstanceContext) -> Self {
        if ctx.instance_name == "panic in instantiate" {
            panic!("demo model panics when instantiated under this name (test hook)");
        }
        Oscillator {
            x: 0.0,
            v: 0.0,
            rng: 0,
            steps: 0,
        }
    }

    fn exit_initialization(&mut self, store: &mut Store, _log: &Logger) -> Result<(), ModelError> {
        let m = store.real(M);
        if m.is_nan() || m <= 0.0 {
            return Err(ModelError::new(format!("'m' = {m} must be positive")));
        }
        let k = store.real(K);
        if k < 0.0 {
            return Err(ModelError::new(format!("'k' = {k} must not be negative")));
        }
        self.x = store.real(X0);
        self.v = store.real(V0);
        // A zero state would make xorshift stick at zero.
        self.rng = (store.integer(SEED) as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
        self.steps = 0;
        self.write_outputs(store);
        Ok(())
    }

    fn update_in_initialization(
        &mut self,
        store: &mut Store,
        _log: &Logger,
    ) -> Result<(), ModelError> {
        if store.real(M) > 0.0 {
            self.x = store.real(X0);
            self.v = store.real(V0);
            let a = self.accel(store, self.x, self.v);
            store.set_real(X, self.x);
            store.set_real(V, self.v);
            store.set_real(A, a);
            store.set_real(X_MEAS, self.x);
            store.set_real(OMEGA0, (store.real(K) / store.real(M)).sqrt());
        }
        Ok(())
    }

    fn update_outputs(&mut self, store: &mut Store, _log: &Logger) -> Result<(), ModelError> {
        // Only `a` depends on the inputs directly.
        let a = self.accel(store, self.x, self.v);
        store.set_real(A, a);
        Ok(())
    }

    fn do_step(
        &mut self,
        store: &mut Store,
        t: f64,
        h: f64,
        log: &Logger,
    ) -> Result<(), ModelError> {
        let f = store.real(F);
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
        let n = store.integer(SUBSTEPS).max(1);
        let dt = h / f64::from(n);
        for _ in 0..n {
            let (x, v) = (self.x, self.v);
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
            self.x += dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            self.v += dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        }
        self.steps += 1;
        self.write_outputs(store);
        if f == 666.0 {
            store.set_real(A, f64::NAN);
        }
        if f == 111.0 {
            log.warning("logStatusWarning", "F = 111 (test hook)");
            return Err(ModelError::warning("F = 111: warning (test hook)"));
        }
        Ok(())
    }

    fn reset(&mut self) {
        *self = Oscillator {
            x: 0.0,
            v: 0.0,
            rng: 0,
            steps: 0,
        };
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.put_f64(self.x);
        w.put_f64(self.v);
        w.put_u64(self.rng);
        w.put_u64(self.steps);
    }

    fn load_state(&mut self, r: &mut StateReader) -> Result<(), ModelError> {
        self.x = r.get_f64()?;
        self.v = r.get_f64()?;
        self.rng = r.get_u64()?;
        self.steps = r.get_u64()?;
        r.finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn demo_table_is_valid() {
        crate::validate_model(&Oscillator::info(), &Oscillator::variables()).unwrap();
    }
}
