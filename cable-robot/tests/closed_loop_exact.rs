//! The paper's experiments S1 and S2 with exact state feedback: the full
//! robot (`Simulator`, 10 ms zero-order hold) under the LQR designs of the
//! reduced variants, against the independent reference numbers of
//! `docs/scenarios.md`.

use cable_robot::model::DesignModel;
use cable_robot::{
    consistent_state, sensors, CableRobot, CableRobotParams, FixedTrolley, MinimalSway, StartPose,
    SynchronousCables,
};
use mbs_numerics::equilibrium::static_equilibrium;
use mbs_numerics::lqr::{descriptor_lti, maggi_lti};
use mbs_numerics::maggi;
use mbs_numerics::simulate::{SimSettings, Simulator};
use nalgebra::{SMatrix, SVector};

const TS: f64 = 0.01;

type Plant = Simulator<CableRobot, 6, 2, 3>;

fn diag<const N: usize>(v: [f64; N]) -> SMatrix<f64, N, N> {
    SMatrix::from_diagonal(&SVector::from(v))
}

fn plant() -> Plant {
    let m = CableRobot::new(CableRobotParams::default());
    let (y, yd) = consistent_state(&m, &StartPose::default()).unwrap();
    Simulator::new(m, SimSettings::default(), 0.0, y, yd)
}

/// `u = u_d - K (x - x_d)` in the coordinates of the design model `D`.
struct Law<D, const NY: usize, const NC: usize, const NU: usize, const NX: usize> {
    model: D,
    k: SMatrix<f64, NU, NX>,
    x_d: SVector<f64, NX>,
    u_d: SVector<f64, NU>,
}

/// The three drive commands of a law at the plant's state.
trait Command {
    fn command(&self, sim: &Plant) -> SVector<f64, 3>;
}

impl<D, const NY: usize, const NC: usize, const NU: usize, const NX: usize> Command
    for Law<D, NY, NC, NU, NX>
where
    D: DesignModel<NY, NC, NU>,
{
    fn command(&self, sim: &Plant) -> SVector<f64, 3> {
        let (y, yd) = self.model.reduce_state(&sim.y, &sim.yd);
        let x = maggi::join(&y, &yd);
        self.model
            .expand_input(&(self.u_d - self.k * (x - self.x_d)))
    }
}

fn s1_law(descriptor: bool) -> Law<FixedTrolley, 5, 2, 2, 10> {
    let p = CableRobotParams::default();
    let m = FixedTrolley::new(p, 16.0);
    let guess = SVector::<f64, 5>::new(5.35, 5.35, 16.0, 5.53, 0.0);
    let z = SVector::<f64, 2>::new(5.53, 5f64.to_radians());
    let eq = static_equilibrium(&m, &z, &guess).unwrap();
    let q = diag([1.87, 7.95, 6.03, 2.58, 2.03, 0.20, 1.59, 6.15, 2.68, 1.23]);
    let r = diag([8000.0, 8000.0]);
    let rest = SVector::<f64, 5>::zeros();
    let k = if descriptor {
        descriptor_lti(&m, &eq.y, &rest, &rest, &eq.lambda, &eq.u, &q, &r).unwrap()
    } else {
        maggi_lti::<_, 5, 2, 2, 3, 10, 6, 12>(&m, &eq.y, &rest, &eq.u, &q, &r).unwrap()
    };
    Law {
        model: m,
        k,
        x_d: maggi::join(&eq.y, &rest),
        u_d: eq.u,
    }
}

/// `delta_p(t)` in degrees on the 10 ms grid over 0-90 s.
fn s1_run(law: &impl Command) -> Vec<f64> {
    let mut sim = plant();
    let mut out = vec![sim.y[5].to_degrees()];
    for _ in 0..9000 {
        let u = law.command(&sim);
        sim.advance(&u, TS).unwrap();
        out.push(sim.y[5].to_degrees());
    }
    out
}

#[test]
fn s1_orientation_maggi_and_descriptor_agree_with_the_reference() {
    let maggi = s1_run(&s1_law(false));
    let desc = s1_run(&s1_law(true));
    for (name, d) in [("Maggi/QR", &maggi), ("descriptor", &desc)] {
        println!(
            "S1 {name}: delta_p = {:.3} deg at 10 s, {:.3} at 45 s, {:.3} at 80 s, max {:.3}",
            d[1000],
            d[4500],
            d[8000],
            d.iter().cloned().fold(f64::MIN, f64::max)
        );
        // docs/scenarios.md: 1.43 deg at 10 s, 3.87 at 45 s, 4.62 at 80 s.
        assert!((d[1000] - 1.43).abs() < 0.1, "{name} at 10 s: {}", d[1000]);
        assert!((d[4500] - 3.87).abs() < 0.1, "{name} at 45 s: {}", d[4500]);
        assert!((d[8000] - 4.62).abs() < 0.1, "{name} at 80 s: {}", d[8000]);
        // Rises without overshoot (up to the integration noise floor).
        assert!(d.iter().all(|&v| v <= 5.0 + 1e-6), "{name} overshoots");
        assert!(
            d.windows(2).all(|w| w[1] >= w[0] - 1e-6),
            "{name} not monotone"
        );
    }
    let worst = maggi
        .iter()
        .zip(&desc)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    println!("S1 largest difference Maggi vs descriptor: {worst:.2e} deg");
    assert!(worst < 0.25, "the two designs differ by {worst} deg");
}

/// S2: excitation, then the controller from `t_on = 5.5 s`; returns
/// (largest sway before t_on in deg, E_u, E_phi).
fn s2_run(ode: bool) -> (f64, f64, f64) {
    let p = CableRobotParams::default();
    let mut sim = plant();
    let t_on = 5.5;
    let mut law: Option<Box<dyn Command>> = None;
    let (mut sway, mut e_u, mut e_phi) = (0.0f64, 0.0, 0.0);
    for k in 0..4000 {
        let t = k as f64 * TS;
        let phi = sensors::sway_angle(&p, &sim.y);
        if t < t_on - 1e-9 {
            sway = sway.max(phi.abs().to_degrees());
        }
        if law.is_none() && t >= t_on - 1e-9 {
            // Latch the trolley position and cable length; hang at rest below.
            let (s_d, l_d) = (sim.y[0], 0.5 * (sim.y[1] + sim.y[2]));
            let z = SVector::<f64, 2>::new(s_d, l_d + p.h);
            law = Some(if ode {
                let m = MinimalSway::new(p);
                let eq =
                    static_equilibrium(&m, &z, &SVector::<f64, 3>::new(s_d, l_d, 0.0)).unwrap();
                let q = diag([0.0025, 2.168, 2.5274, 0.0024, 2.168, 0.0009]);
                let r = diag([0.019, 2.4023]);
                let rest = SVector::<f64, 3>::zeros();
                let k =
                    maggi_lti::<_, 3, 0, 2, 3, 6, 6, 8>(&m, &eq.y, &rest, &eq.u, &q, &r).unwrap();
                Box::new(Law {
                    model: m,
                    k,
                    x_d: maggi::join(&eq.y, &rest),
                    u_d: eq.u,
                })
            } else {
                let m = SynchronousCables::new(p);
                let guess = SVector::<f64, 4>::new(s_d, l_d, s_d, l_d + p.h);
                let eq = static_equilibrium(&m, &z, &guess).unwrap();
                let q = diag([1.87, 7.95, 6.03, 2.58, 0.2, 1.6, 6.15, 2.69]);
                let r = diag([30.0, 30.0]);
                let rest = SVector::<f64, 4>::zeros();
                let k =
                    maggi_lti::<_, 4, 1, 2, 3, 8, 6, 10>(&m, &eq.y, &rest, &eq.u, &q, &r).unwrap();
                Box::new(Law {
                    model: m,
                    k,
                    x_d: maggi::join(&eq.y, &rest),
                    u_d: eq.u,
                })
            });
        }
        let u = match &law {
            Some(l) => l.command(&sim),
            None => SVector::<f64, 3>::new(if t < 2.0 { -0.5 } else { 0.0 }, 0.0, 0.0),
        };
        if law.is_some() {
            // Both integrals over [t_on, 40 s]; the command is held.
            e_u += u[0] * u[0] * TS;
            e_phi += phi * phi * TS;
        }
        sim.advance(&u, TS).unwrap();
    }
    (sway, e_u, e_phi)
}

/// The descriptor LQR and the LQR on the Maggi/QR projection solve the same
/// problem on the constraint manifold: their gains agree to round-off, at
/// S1's reference and around it, from guesses that land on the same
/// equilibrium in different last bits (where an inaccurate basis of the
/// finite deflating subspace once showed as 4e-6).
#[test]
fn descriptor_and_maggi_gains_agree_around_s1() {
    let m = FixedTrolley::new(CableRobotParams::default(), 16.0);
    let q = diag([1.87, 7.95, 6.03, 2.58, 2.03, 0.20, 1.59, 6.15, 2.68, 1.23]);
    let r = diag([8000.0, 8000.0]);
    let rest = SVector::<f64, 5>::zeros();
    let mut worst: f64 = 0.0;
    for i in 0..21 {
        for (z_p, tilt) in [(5.0, 5.0), (5.53, 5.0), (5.53, 0.0), (5.8, -3.0)] {
            let d = (-10.0 + i as f64).to_radians();
            let guess = SVector::<f64, 5>::new(5.35, 5.35, 16.0, 5.53, d);
            let z = SVector::<f64, 2>::new(z_p, f64::to_radians(tilt));
            let eq = static_equilibrium(&m, &z, &guess).unwrap();
            let kd = descriptor_lti(&m, &eq.y, &rest, &rest, &eq.lambda, &eq.u, &q, &r).unwrap();
            let km =
                maggi_lti::<_, 5, 2, 2, 3, 10, 6, 12>(&m, &eq.y, &rest, &eq.u, &q, &r).unwrap();
            worst = worst.max((kd - km).amax() / km.amax());
        }
    }
    println!("descriptor against Maggi/QR gain, largest relative difference {worst:e}");
    assert!(worst < 1e-9, "{worst:e}");
}

/// The descriptor LQR on stack matrices of the pencil's size (as the
/// controller makes it) against the run-time sized one: the same method
/// with other factorisations (pivoted QR for the rank decisions and bases,
/// the cross term folded into a standard CARE), so the same gain to
/// round-off, around S1 and for the full and synchronous variants.
#[test]
fn descriptor_on_stack_matrices_agrees_with_the_run_time_sized_one() {
    use mbs_numerics::linearise::linearise_dae;
    use mbs_numerics::lqr::pencil::linearise_pencil;
    use mbs_numerics::lqr::PencilLqr;
    let p = CableRobotParams::default();
    let mut worst: f64 = 0.0;
    let rel = |kf: &[f64], kd: &[f64]| {
        let amax = kd.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let diff = kf
            .iter()
            .zip(kd)
            .fold(0.0f64, |a, (f, d)| a.max((f - d).abs()));
        diff / amax
    };
    let m = FixedTrolley::new(p, 16.0);
    let q = diag([1.87, 7.95, 6.03, 2.58, 2.03, 0.20, 1.59, 6.15, 2.68, 1.23]);
    let r = diag([8000.0, 8000.0]);
    let rest = SVector::<f64, 5>::zeros();
    for i in 0..11 {
        for (z_p, tilt) in [(5.0, 5.0), (5.53, 0.0), (5.8, -3.0)] {
            let d = (-10.0 + 2.0 * i as f64).to_radians();
            let guess = SVector::<f64, 5>::new(5.35, 5.35, 16.0, 5.53, d);
            let z = SVector::<f64, 2>::new(z_p, f64::to_radians(tilt));
            let eq = static_equilibrium(&m, &z, &guess).unwrap();
            let kd = descriptor_lti(&m, &eq.y, &rest, &rest, &eq.lambda, &eq.u, &q, &r).unwrap();
            let kf = m
                .descriptor(&eq.y, &rest, &rest, &eq.lambda, &eq.u, &q, &r)
                .unwrap();
            worst = worst.max(rel(kf.as_slice(), kd.as_slice()));
            // The pencil itself: the same dual-number derivatives.
            let sys = linearise_dae(&m, &eq.y, &rest, &rest, &eq.lambda, &eq.u);
            let (e, a, b) =
                linearise_pencil::<_, 5, 2, 2, 12>(&m, &eq.y, &rest, &rest, &eq.lambda, &eq.u);
            assert_eq!(e.as_slice(), sys.e.as_slice());
            assert_eq!(a.as_slice(), sys.a.as_slice());
            assert_eq!(b.as_slice(), sys.b.as_slice());
        }
    }
    println!("around S1, largest relative difference {worst:e}");
    assert!(worst < 1e-11, "{worst:e}");
    // The full robot's default weights make a worse conditioned CARE: both
    // designs are as far from the Maggi/QR gain as from each other.
    let full = CableRobot::new(p);
    let (y0, _) = consistent_state(&full, &StartPose::default()).unwrap();
    let q = diag([
        1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 0.1, 0.1, 0.1, 1.0, 1.0, 1.0,
    ]);
    let r = diag([1e-3, 1e-3, 1e-3]);
    let rest = SVector::<f64, 6>::zeros();
    for z in [
        [16.0, 5.53, 0.0],
        [6.0, 6.0, 0.0],
        [5.0, 4.5, 0.05],
        [4.5, 5.5, -0.05],
    ] {
        let eq = static_equilibrium(&full, &SVector::from(z), &y0).unwrap();
        let kd = descriptor_lti(&full, &eq.y, &rest, &rest, &eq.lambda, &eq.u, &q, &r).unwrap();
        let kf = full
            .descriptor(&eq.y, &rest, &rest, &eq.lambda, &eq.u, &q, &r)
            .unwrap();
        worst = worst.max(rel(kf.as_slice(), kd.as_slice()));
        let km = maggi_lti::<_, 6, 2, 3, 4, 12, 8, 15>(&full, &eq.y, &rest, &eq.u, &q, &r).unwrap();
        let (dm, fm) = ((kd - km).amax() / km.amax(), (kf - km).amax() / km.amax());
        println!(
            "full robot at {z:?}: run-time sized {dm:.1e}, stack {fm:.1e} from the Maggi/QR gain"
        );
        assert!(fm < 3.0 * dm + 1e-11, "{fm:e} against {dm:e}");
    }
    let sync = SynchronousCables::new(p);
    let q = diag([1.0, 1.0, 10.0, 10.0, 0.1, 0.1, 1.0, 1.0]);
    let r = diag([1e-3, 1e-3]);
    let rest = SVector::<f64, 4>::zeros();
    for z in [[16.0, 5.53], [6.0, 6.0], [5.0, 4.5]] {
        let guess = sync.guess(&[z[0], z[1], 0.0]);
        let eq = static_equilibrium(&sync, &SVector::from(z), &guess).unwrap();
        let kd = descriptor_lti(&sync, &eq.y, &rest, &rest, &eq.lambda, &eq.u, &q, &r).unwrap();
        let kf = sync
            .descriptor(&eq.y, &rest, &rest, &eq.lambda, &eq.u, &q, &r)
            .unwrap();
        worst = worst.max(rel(kf.as_slice(), kd.as_slice()));
    }
    println!("all variants, largest relative difference {worst:e}");
    assert!(worst < 5e-9, "{worst:e}");
}

#[test]
fn s2_sway_damping_dae_against_ode_matches_the_reference() {
    let (sway_dae, eu_dae, ephi_dae) = s2_run(false);
    let (sway_ode, eu_ode, ephi_ode) = s2_run(true);
    println!("S2 largest sway before t_on: {sway_dae:.2} deg");
    println!("S2 DAE: E_u = {eu_dae:.4}, E_phi = {ephi_dae:.5} (reference 0.173, 0.0151)");
    println!("S2 ODE: E_u = {eu_ode:.4}, E_phi = {ephi_ode:.5} (reference 0.509, 0.0056)");
    assert_eq!(sway_dae, sway_ode, "same excitation");
    assert!((sway_dae - 7.7).abs() < 0.3);
    let within = |x: f64, r: f64| (x - r).abs() <= 0.1 * r;
    assert!(within(eu_dae, 0.173), "DAE E_u = {eu_dae}");
    assert!(within(ephi_dae, 0.0151), "DAE E_phi = {ephi_dae}");
    assert!(within(eu_ode, 0.509), "ODE E_u = {eu_ode}");
    assert!(within(ephi_ode, 0.0056), "ODE E_phi = {ephi_ode}");
}

#[test]
fn ltv_design_on_a_constant_trajectory_is_the_lti_design() {
    use mbs_numerics::lqr::maggi_ltv;
    let p = CableRobotParams::default();
    let m = CableRobot::new(p);
    let (y0, _) = consistent_state(&m, &StartPose::default()).unwrap();
    let z = SVector::<f64, 3>::new(16.0, 5.53, 0.0);
    let eq = static_equilibrium(&m, &z, &y0).unwrap();
    let q = diag([
        1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 0.1, 0.1, 0.1, 1.0, 1.0, 1.0,
    ]);
    let r = diag([1.0, 1.0, 1.0]);
    let rest = SVector::<f64, 6>::zeros();
    let k_lti = maggi_lti::<_, 6, 2, 3, 4, 12, 8, 15>(&m, &eq.y, &rest, &eq.u, &q, &r).unwrap();
    let traj = vec![(eq.y, rest, eq.u); 201];
    let table = maggi_ltv::<_, 6, 2, 3, 4, 12, 8, 15>(&m, &traj, 0.0, TS, &q, &r).unwrap();
    for (k, g) in table.k.iter().enumerate() {
        let rel = (g - k_lti).amax() / k_lti.amax();
        assert!(rel < 1e-12, "K({k}) differs from the LTI gain by {rel:e}");
    }
    // Along a moving trajectory the gains vary smoothly (continuous basis).
    let traj: Vec<_> = (0..201)
        .map(|k| {
            let pose = StartPose {
                s: 16.0 + 0.002 * k as f64,
                x_p: 16.0 + 0.002 * k as f64,
                ..StartPose::default()
            };
            let (y, _) = consistent_state(&m, &pose).unwrap();
            (y, SVector::<f64, 6>::zeros(), eq.u)
        })
        .collect();
    let table = maggi_ltv::<_, 6, 2, 3, 4, 12, 8, 15>(&m, &traj, 0.0, TS, &q, &r).unwrap();
    let jump = table
        .k
        .windows(2)
        .map(|w| (w[1] - w[0]).amax())
        .fold(0.0, f64::max);
    assert!(jump < 1e-2 * k_lti.amax(), "gain jumps by {jump}");
    // The same design spread over samples (as the controller does for a
    // target from the inputs): 7 points or intervals at a time, twice in
    // the same buffers, gives the same table bit for bit without growing
    // them.
    use mbs_numerics::lqr::{GainTable, LtvSweep};
    let mut sweep = LtvSweep::<6, 4, 12, 8, 3>::with_capacity(traj.len());
    let mut sliced = GainTable {
        t0: 0.0,
        dt: 1.0,
        k: Vec::with_capacity(traj.len()),
    };
    for _ in 0..2 {
        sweep.start(0.0, TS);
        for chunk in traj.chunks(7) {
            for (y, yd, u) in chunk {
                sweep.push::<_, 2, 15>(&m, y, yd, u, &q);
            }
        }
        sweep.begin_back::<CableRobot>(&r).unwrap();
        let mut slices = 0;
        while !sweep.step_back::<CableRobot>(&r, 7).unwrap() {
            slices += 1;
        }
        assert_eq!(slices, 200 / 7, "intervals per slice");
        sweep.hand_over(&mut sliced);
        assert_eq!(sliced.k, table.k, "the sliced sweep differs");
        assert!(sliced.k.capacity() == traj.len());
    }
}

/// A point of an LTV trajectory `(y, y', u)`.
type Point = (SVector<f64, 6>, SVector<f64, 6>, SVector<f64, 3>);

/// A 1 s move of the platform by 0.5 m, 0.5 m from S3's start, from the
/// inverse model to one sample after its end as the controller tabulates
/// it.
fn short_move() -> Vec<Point> {
    use mbs_numerics::inverse::{solve_inverse, InverseSettings};
    use mbs_numerics::reference::RestToRest;
    let m = CableRobot::new(CableRobotParams::default());
    let z0 = SVector::<f64, 3>::new(4.0, 4.0, 0.0);
    let zf = SVector::<f64, 3>::new(4.5, 4.5, 0.0);
    let guess = SVector::<f64, 6>::new(4.0, 3.82, 3.82, 4.0, 4.0, 0.0);
    let eq = static_equilibrium(&m, &z0, &guess).unwrap();
    let law = RestToRest::new(z0, zf, 0.0, 1.0);
    let tab = solve_inverse(&m, &law, &eq.y, 0.0, 1.0 + TS, &InverseSettings::default()).unwrap();
    (0..tab.len())
        .map(|k| (tab.y[k], tab.yd[k], tab.u[k]))
        .collect()
}

fn ltv_weights() -> (SMatrix<f64, 12, 12>, SMatrix<f64, 3, 3>) {
    let q = diag([
        1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 0.1, 0.1, 0.1, 1.0, 1.0, 1.0,
    ]);
    (q, diag([1.0, 1.0, 1.0]))
}

fn rel(a: &SMatrix<f64, 3, 12>, b: &SMatrix<f64, 3, 12>) -> f64 {
    (a - b).amax() / b.amax()
}

/// The LTV table along `traj` by an `LtvSweep`, `per` intervals at a time,
/// and the number of intervals it had to step.
fn sliced_sweep(traj: &[Point], per: usize) -> (mbs_numerics::lqr::GainTable<3, 12>, usize) {
    use mbs_numerics::lqr::{GainTable, LtvSweep};
    let m = CableRobot::new(CableRobotParams::default());
    let (q, r) = ltv_weights();
    let mut sweep = LtvSweep::<6, 4, 12, 8, 3>::with_capacity(traj.len());
    sweep.start(0.0, TS);
    for (y, yd, u) in traj {
        sweep.push::<_, 2, 15>(&m, y, yd, u, &q);
    }
    assert_eq!(sweep.len(), traj.len());
    sweep.begin_back::<CableRobot>(&r).unwrap();
    let intervals = sweep.left();
    while !sweep.step_back::<CableRobot>(&r, per).unwrap() {}
    let mut table = GainTable {
        t0: 0.0,
        dt: 1.0,
        k: Vec::new(),
    };
    sweep.hand_over(&mut table);
    (table, intervals)
}

#[test]
fn ltv_design_holds_the_algebraic_gain_on_a_trailing_hold() {
    use mbs_numerics::lqr::maggi_ltv;
    let m = CableRobot::new(CableRobotParams::default());
    let (q, r) = ltv_weights();
    let mv = short_move();
    let hold = mv.len() - 1;
    // Held after the move to 2 s, as the controller's table to
    // `ltv_horizon`.
    let traj: Vec<Point> = (0..201).map(|k| mv[k.min(hold)]).collect();
    let ltv =
        |traj: &[Point]| maggi_ltv::<_, 6, 2, 3, 4, 12, 8, 15>(&m, traj, 0.0, TS, &q, &r).unwrap();
    let table = ltv(&traj);
    assert_eq!(table.k.len(), traj.len(), "the table keeps its grid");
    // Up to the hold it is the table of the move alone, bit for bit; on
    // the hold, the algebraic design's gain at the end point.
    let moving = ltv(&traj[..=hold]);
    assert_eq!(table.k[..=hold], moving.k[..], "the moving part differs");
    let (y, yd, u) = traj[hold];
    let k_lti = maggi_lti::<_, 6, 2, 3, 4, 12, 8, 15>(&m, &y, &yd, &u, &q, &r).unwrap();
    assert!(table.k[hold..].iter().all(|k| *k == table.k[hold]));
    let e = rel(&table.k[hold], &k_lti);
    assert!(
        e < 1e-12,
        "the hold's gain differs from the LTI design by {e:e}"
    );
    // The differential equation stepped along the hold (a 1-ulp change of
    // the drive commands at every other point makes each point a new one)
    // stays at the algebraic solution to rounding.
    let stepped: Vec<Point> = traj
        .iter()
        .enumerate()
        .map(|(k, &(y, yd, u))| match k > hold && k % 2 == 1 {
            true => (y, yd, u.map(|v| f64::from_bits(v.to_bits() + 1))),
            false => (y, yd, u),
        })
        .collect();
    let stepped = ltv(&stepped);
    let worst = (0..traj.len())
        .map(|k| rel(&table.k[k], &stepped.k[k]))
        .fold(0.0, f64::max);
    println!("held against stepped: {worst:e}");
    assert!(
        worst < 1e-11,
        "the held table departs from the stepped one by {worst:e}"
    );
    assert!(worst > 0.0, "the perturbed hold was not stepped");
    // The sliced sweep gives the same table bit for bit.
    let (sliced, intervals) = sliced_sweep(&traj, 3);
    assert_eq!(intervals, hold, "intervals to step");
    assert_eq!(sliced, table, "the sliced sweep differs");
}

#[test]
fn ltv_design_steps_through_a_hold_in_the_middle() {
    use mbs_numerics::lqr::maggi_ltv;
    let m = CableRobot::new(CableRobotParams::default());
    let (q, r) = ltv_weights();
    let mv = short_move();
    let hold = mv.len() - 1;
    // The move, 0.3 s at its end, and the same path back.
    let back = mv.iter().rev().map(|&(y, yd, u)| (y, -yd, u));
    let traj: Vec<Point> = mv
        .iter()
        .copied()
        .chain(std::iter::repeat_n(mv[hold], 30))
        .chain(back)
        .collect();
    let table = maggi_ltv::<_, 6, 2, 3, 4, 12, 8, 15>(&m, &traj, 0.0, TS, &q, &r).unwrap();
    assert_eq!(table.k.len(), traj.len());
    // Along the hold the gain anticipates the way back: not the algebraic
    // design's, and not constant.
    let (y, yd, u) = traj[hold];
    let k_lti = maggi_lti::<_, 6, 2, 3, 4, 12, 8, 15>(&m, &y, &yd, &u, &q, &r).unwrap();
    let late = rel(&table.k[hold + 30], &k_lti);
    let early = rel(&table.k[hold], &k_lti);
    println!("mid hold against the LTI gain: {early:e} at its start, {late:e} at its end");
    assert!(
        late > 1e-4,
        "the hold's last gain is the LTI one ({late:e})"
    );
    assert!(late > early, "the gain does not vary along the hold");
    // The sliced sweep agrees bit for bit, stepping every interval.
    let (sliced, intervals) = sliced_sweep(&traj, 7);
    assert_eq!(intervals, traj.len() - 1, "intervals to step");
    assert_eq!(sliced, table, "the sliced sweep differs");
}

#[test]
fn riccati_on_the_redundant_coordinates_has_no_stabilising_solution() {
    // The marginal modes normal to the constraint manifold are not
    // controllable: the solver must refuse, not return a gain.
    use mbs_numerics::linearise::linearise;
    use mbs_numerics::riccati::care;
    let p = CableRobotParams::default();
    let m = CableRobot::new(p);
    let (y0, _) = consistent_state(&m, &StartPose::default()).unwrap();
    let z = SVector::<f64, 3>::new(16.0, 5.53, 0.0);
    let eq = static_equilibrium(&m, &z, &y0).unwrap();
    let rest = SVector::<f64, 6>::zeros();
    let lin = linearise::<_, 6, 2, 3, 12, 15>(&m, &maggi::join(&eq.y, &rest), &eq.u, 0.0);
    let q = SMatrix::<f64, 12, 12>::identity();
    let r = SMatrix::<f64, 3, 3>::identity();
    let e = care(&lin.a, &lin.b, &q, &r, None).unwrap_err();
    println!("full redundant system refused: {e}");
    // On the tangent coordinates the same weights work.
    assert!(maggi_lti::<_, 6, 2, 3, 4, 12, 8, 15>(&m, &eq.y, &rest, &eq.u, &q, &r).is_ok());
}

/// The online design (mode 5) along S4's first move, (4, 4) to (6, 6) in
/// 10 s (the S3 move, which S4 follows until its second target at 6 s),
/// every 10 ms sample and 2 s at rest after it: warm-started from the
/// previous sample, it stops once Newton-Kleinman predicts the error of
/// `P` below 1e-11; its gain agrees with the cold design at the same
/// point (sign function and Newton-Kleinman to working precision, the
/// solver checked against SciPy in `numerics/tests/riccati_care.rs`) to
/// 1e-10 relative, in at most three steps.
#[test]
fn online_design_along_the_s4_move_agrees_with_the_cold_design() {
    use mbs_numerics::inverse::{solve_inverse, InverseSettings};
    use mbs_numerics::lqr::OnlineDesign;
    use mbs_numerics::reference::RestToRest;
    let m = CableRobot::new(CableRobotParams::default());
    let q = diag([
        1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 0.1, 0.1, 0.1, 1.0, 1.0, 1.0,
    ]);
    let r = diag([1.0, 1.0, 1.0]);
    let (z0, zf) = (
        SVector::<f64, 3>::new(4.0, 4.0, 0.0),
        SVector::<f64, 3>::new(6.0, 6.0, 0.0),
    );
    let guess = SVector::<f64, 6>::new(4.0, 3.82, 3.82, 4.0, 4.0, 0.0);
    let eq = static_equilibrium(&m, &z0, &guess).unwrap();
    let path = solve_inverse(
        &m,
        &RestToRest::new(z0, zf, 0.0, 10.0),
        &eq.y,
        0.0,
        12.0,
        &InverseSettings::default(),
    )
    .unwrap();
    let mut online = OnlineDesign::<6, 2, 3, 4, 12, 8, 15>::default();
    let (mut worst, mut most_steps): (f64, usize) = (0.0, 0);
    for k in 0..path.len() {
        let (y, yd, u) = (&path.y[k], &path.yd[k], &path.u[k]);
        let warm = *online.update(&m, y, yd, u, &q, &r).unwrap();
        let cold = maggi_lti::<_, 6, 2, 3, 4, 12, 8, 15>(&m, y, yd, u, &q, &r).unwrap();
        worst = worst.max((warm - cold).norm() / cold.norm());
        if k > 0 {
            most_steps = most_steps.max(online.newton_steps);
        }
    }
    println!(
        "{} samples: warm gain within {worst:.1e} of the cold one, at most {most_steps} steps",
        path.len()
    );
    assert!(path.len() >= 1200);
    assert!(worst <= 1e-10, "warm gain off by {worst:.2e}");
    assert!(most_steps <= 3, "{most_steps} Newton-Kleinman steps");
    assert_eq!(online.cold_starts, 1, "only the first design starts cold");
}
