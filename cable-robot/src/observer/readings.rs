//! What the readings can tell before the filter sees them: whether any
//! state of the robot could produce them, and the state they imply when the
//! robot hangs at rest.
//!
//! A reading is *implausible* when no pose of the robot can produce it:
//! not finite, a cable length `<= 0`, cable lengths that cannot close the
//! loop trolley - cable 1 - platform - cable 2 (one side of the
//! quadrilateral with sides `l1`, `l2`, `2a`, `2b` longer than the other
//! three together), a tension far below zero (a cable cannot push), or an
//! IMU specific force far from `g` in magnitude. Such readings are never
//! given to the filter, however long they come (a sensor unplugged or not
//! connected yet reads 0, which fails the cable-length test).
//!
//! [`hanging_state`] is the start of the observer: the trolley and the
//! cable lengths from the encoders, the platform in the static equilibrium
//! hanging below them (the pose where gravity and the two tensions
//! balance, found by [`mbs_numerics::equilibrium::static_equilibrium`]
//! with the encoder values as the prescribed outputs), at rest.

use nalgebra::{SMatrix, SVector};
use short_float::Short;

use mbs_numerics::equilibrium::static_equilibrium;
use mbs_numerics::model::{MultibodyModel, OutputModel, Scalar};

use crate::model::{idx, CableRobot, CableRobotParams};
use crate::sensors::{SensorReadings, SensorSigmas, SENSORS};

/// Margin on the loop-closure test, in encoder standard deviations, plus
/// one millimetre (so noise on a loop that just closes is not refused).
const LOOP_MARGIN_SIGMAS: f64 = 10.0;
/// A tension below `-(this many force sigmas + 5 % of the platform's
/// weight)` cannot be measured on a cable.
const TENSION_MARGIN_SIGMAS: f64 = 10.0;
/// The IMU's specific force must be within this fraction of `g` of `g`
/// (or within 1 m/s^2 when `g` is small).
const ACC_BAND: f64 = 0.5;

/// Why no state of the robot can produce these readings, naming the
/// sensor; `None` when they are plausible.
pub fn implausibility(
    p: &CableRobotParams,
    sigmas: &SensorSigmas,
    use_force_sensors: bool,
    z: &SensorReadings,
) -> Option<String> {
    let a = z.to_array();
    for (i, v) in a.iter().enumerate() {
        let used = use_force_sensors || !(i == 3 || i == 4);
        if used && !v.is_finite() {
            return Some(format!("{} = {v} is not a number", SENSORS[i].name));
        }
    }
    let name = |i: usize| SENSORS[i].name;
    for (i, l) in [(1, z.l1), (2, z.l2)] {
        let name = name(i);
        if !(l > 0.0) {
            return Some(format!("{name} = {l} m: a cable length must be positive"));
        }
    }
    let margin = LOOP_MARGIN_SIGMAS * sigmas.encoder + 1e-3;
    let sides = [z.l1, z.l2, 2.0 * p.a, 2.0 * p.b];
    let total: f64 = sides.iter().sum();
    if let Some(longest) = sides.iter().copied().reduce(f64::max) {
        if longest > total - longest + margin {
            return Some(format!(
                "{} = {} m and {} = {} m cannot both reach the platform from the trolley \
                 (cable exits {} m apart, attachment points {} m apart)",
                name(1),
                Short(z.l1),
                name(2),
                Short(z.l2),
                Short(2.0 * p.a),
                Short(2.0 * p.b)
            ));
        }
    }
    if use_force_sensors {
        let floor = -(TENSION_MARGIN_SIGMAS * sigmas.force + 0.05 * p.m_p * p.g);
        for (i, f) in [(3, z.f1), (4, z.f2)] {
            let name = name(i);
            if f < floor {
                return Some(format!(
                    "{name} = {} N: a cable cannot push (below {} N)",
                    Short(f),
                    Short(floor)
                ));
            }
        }
    }
    let acc = z.acc_x.hypot(z.acc_z);
    let band = (ACC_BAND * p.g).max(1.0);
    if (acc - p.g).abs() > band {
        return Some(format!(
            "|({}, {})| = {} m/s2 is far from g = {} m/s2",
            name(5),
            name(6),
            Short(acc),
            Short(p.g)
        ));
    }
    None
}

/// The robot seen through its drives: outputs `[s, l1, l2]`, so that the
/// static equilibrium for prescribed encoder values is the pose hanging
/// below them.
struct AtDrives(CableRobot);

impl MultibodyModel<6, 2, 3> for AtDrives {
    fn mass_matrix<T: Scalar>(&self, y: &SVector<T, 6>) -> SMatrix<T, 6, 6> {
        self.0.mass_matrix(y)
    }
    fn forces<T: Scalar>(&self, y: &SVector<T, 6>, yd: &SVector<T, 6>) -> SVector<T, 6> {
        self.0.forces(y, yd)
    }
    fn input_matrix<T: Scalar>(&self, y: &SVector<T, 6>) -> SMatrix<T, 6, 3> {
        self.0.input_matrix(y)
    }
    fn constraints<T: Scalar>(&self, y: &SVector<T, 6>) -> SVector<T, 2> {
        self.0.constraints(y)
    }
    fn constraint_jacobian<T: Scalar>(&self, y: &SVector<T, 6>) -> SMatrix<T, 2, 6> {
        self.0.constraint_jacobian(y)
    }
    fn convective<T: Scalar>(&self, y: &SVector<T, 6>, yd: &SVector<T, 6>) -> SVector<T, 2> {
        self.0.convective(y, yd)
    }
}

impl OutputModel<6, 2, 3> for AtDrives {
    fn outputs<T: Scalar>(&self, y: &SVector<T, 6>) -> SVector<T, 3> {
        SVector::<T, 3>::new(y[idx::S], y[idx::L1], y[idx::L2])
    }
}

/// The state `(y, y')` the encoder readings imply: trolley and cable
/// lengths as read, the platform hanging at rest in the static equilibrium
/// below them, all velocities zero. Fails, saying why, when no such
/// equilibrium with both cables pulling exists.
pub fn hanging_state(
    model: &CableRobot,
    z: &SensorReadings,
) -> Result<(SVector<f64, 6>, SVector<f64, 6>), String> {
    let p = &model.p;
    // A guess below the trolley, tilted towards the longer cable.
    let l = 0.5 * (z.l1 + z.l2);
    let tilt = if p.b > 0.0 {
        ((z.l2 - z.l1) / (2.0 * p.b)).clamp(-0.9, 0.9).asin()
    } else {
        0.0
    };
    let guess = SVector::<f64, 6>::from([z.s, z.l1, z.l2, z.s, l + p.h, tilt]);
    let target = SVector::<f64, 3>::new(z.s, z.l1, z.l2);
    let eq = static_equilibrium(&AtDrives(*model), &target, &guess).map_err(|e| {
        format!(
            "no pose of the platform hangs below s = {} m with l1 = {} m, l2 = {} m: {e}",
            Short(z.s),
            Short(z.l1),
            Short(z.l2)
        )
    })?;
    if let Some((i, t)) = eq.lambda.iter().enumerate().find(|(_, t)| !(**t > 0.0)) {
        return Err(format!(
            "the platform cannot hang below s = {} m with l1 = {} m, l2 = {} m: cable {} would push ({} N)",
            Short(z.s), Short(z.l1), Short(z.l2),
            i + 1,
        Short(*t)));
    }
    if eq.y[idx::ZP] <= 0.0 {
        return Err(format!(
            "the equilibrium for l1 = {} m, l2 = {} m is not below the trolley",
            Short(z.l1),
            Short(z.l2)
        ));
    }
    Ok((eq.y, SVector::zeros()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{consistent_state, StartPose};
    use crate::sensors;
    use mbs_numerics::maggi;

    fn readings_at(model: &CableRobot, pose: &StartPose) -> SensorReadings {
        let (y, yd) = consistent_state(model, pose).unwrap();
        let u = SVector::zeros();
        let r = maggi::rhs(model, &y, &yd, &u, 0.0);
        sensors::exact_readings(&model.p, &y, &yd, &r.ydd, &r.lambda)
    }

    #[test]
    fn the_hanging_state_of_an_equilibrium_is_that_equilibrium() {
        let model = CableRobot::default();
        // The default pose is an equilibrium (symmetric, at rest).
        let z = readings_at(&model, &StartPose::default());
        let (y, yd) = hanging_state(&model, &z).unwrap();
        let (y0, _) = consistent_state(&model, &StartPose::default()).unwrap();
        assert!((y - y0).amax() < 1e-9, "{y} vs {y0}");
        assert_eq!(yd.amax(), 0.0);
        assert!(model.constraints(&y).amax() < 1e-12);
    }

    #[test]
    fn unequal_cables_tilt_the_platform_and_both_pull() {
        let model = CableRobot::default();
        let z = SensorReadings {
            s: 4.0,
            l1: 3.7,
            l2: 3.8,
            ..readings_at(&model, &StartPose::default())
        };
        let (y, _) = hanging_state(&model, &z).unwrap();
        assert!(y[idx::DELTA] > 0.0, "cable 2 longer lowers the right side");
        assert_eq!((y[idx::S], y[idx::L1], y[idx::L2]), (4.0, 3.7, 3.8));
        assert!(model.constraints(&y).amax() < 1e-12);
        // Three forces in equilibrium meet in one point: the two cable
        // lines cross vertically above (or below) the centre of gravity.
        let cab = model.cables(y[idx::S], y[idx::XP], y[idx::ZP], y[idx::DELTA]);
        let a1 = [y[idx::S] - model.p.a, 0.0];
        let a2 = [y[idx::S] + model.p.a, 0.0];
        let (d1, d2) = (cab[0].d, cab[1].d);
        // a1 + s d1 = a2 + r d2
        let det = d1[0] * (-d2[1]) - d1[1] * (-d2[0]);
        let rhs = [a2[0] - a1[0], a2[1] - a1[1]];
        let s1 = (rhs[0] * (-d2[1]) - rhs[1] * (-d2[0])) / det;
        let cross_x = a1[0] + s1 * d1[0];
        assert!(
            (cross_x - y[idx::XP]).abs() < 1e-9,
            "{cross_x} vs {}",
            y[idx::XP]
        );
    }

    #[test]
    fn readings_no_robot_can_produce_are_named() {
        let model = CableRobot::default();
        let p = model.p;
        let sig = SensorSigmas::default();
        let good = readings_at(&model, &StartPose::default());
        assert_eq!(implausibility(&p, &sig, true, &good), None);
        let cases: [(SensorReadings, &str); 7] = [
            (SensorReadings::default(), "l1_meas = 0"),
            (SensorReadings { l2: -1.0, ..good }, "l2_meas = -1"),
            (
                SensorReadings {
                    f1: f64::NAN,
                    ..good
                },
                "F1_meas = NaN",
            ),
            (SensorReadings { l1: 20.0, ..good }, "cannot both reach"),
            (SensorReadings { f2: -100.0, ..good }, "F2_meas"),
            (
                SensorReadings {
                    acc_z: 0.0,
                    acc_x: 0.0,
                    ..good
                },
                "far from g",
            ),
            (
                SensorReadings {
                    acc_z: 98.1,
                    ..good
                },
                "far from g",
            ),
        ];
        for (z, needle) in cases {
            let why = implausibility(&p, &sig, true, &z).expect(needle);
            assert!(why.contains(needle), "{why} should contain {needle}");
        }
        // Without force sensors their readings do not count.
        let z = SensorReadings {
            f1: f64::NAN,
            f2: -1e6,
            ..good
        };
        assert_eq!(implausibility(&p, &sig, false, &z), None);
        // Zero tensions (a force sensor unplugged alone) are possible.
        let z = SensorReadings {
            f1: 0.0,
            f2: 0.0,
            ..good
        };
        assert_eq!(implausibility(&p, &sig, true, &z), None);
    }
}
