//! One case of the parameter fuzz (tests/test_fuzz.py runs every case in
//! a process of its own, with a time and a memory limit): one parameter set
//! to one value in initialisation mode, then, if the FMU accepts it, the
//! FMU alone for 2 s and, with a partner, in closed loop for 2 s: the
//! controller with a plant (at its defaults, or with the same parameter:
//! the robot its model describes), the plant with a controller at its
//! defaults. The result is a list of lines `key<TAB>value`:
//!
//! * `set`, `exit`: the statuses of the set call and of
//!   fmi2ExitInitializationMode (`exit` only after an accepted set);
//! * `init_cpu_s`, `init_mb`: the CPU time of fmi2ExitInitializationMode
//!   and the growth of the peak resident memory over it;
//! * `alone_steps`, `alone_failed`, `alone_step_cpu_s`, `alone_nonfinite`:
//!   the steps taken alone, the status of a failed one, the longest step's
//!   CPU time, the number of non-finite Real outputs read;
//! * `loop_steps`, `loop_failed`, `loop_step_cpu_s`, `loop_nonfinite`,
//!   `valid_at`: the same in closed loop (a failed step of either FMU, the
//!   longest step of either, the non-finite outputs of both), and the
//!   first time the controller's estimate was valid (`none`);
//! * `plant_refused`: the plant refused the controller's value of a shared
//!   parameter (the loop ran with the default plant instead);
//! * `log`: every message the instances logged (status, message).
//!
//! Times are CPU times of this process, which a loaded machine disturbs
//! less than wall-clock times.

use crate::ffi::WARNING;
use crate::fmu::{Fmu, Instance};
use crate::model_description::VarType;
use crate::scenarios::H;

/// Steps of each run (2 s).
const STEPS: usize = 200;

const SENSORS: [&str; 8] = [
    "s_meas",
    "l1_meas",
    "l2_meas",
    "F1_meas",
    "F2_meas",
    "acc_x_meas",
    "acc_z_meas",
    "omega_meas",
];
const COMMANDS: [&str; 3] = ["u_s", "u_l1", "u_l2"];

/// CPU time of this process (s).
#[cfg(target_os = "linux")]
fn cpu_time() -> f64 {
    #[repr(C)]
    struct Timespec {
        tv_sec: i64,
        tv_nsec: i64,
    }
    extern "C" {
        fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
    }
    const CLOCK_PROCESS_CPUTIME_ID: i32 = 2;
    let mut ts = Timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: a valid pointer to a timespec of the platform's layout.
    unsafe { clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

#[cfg(not(target_os = "linux"))]
fn cpu_time() -> f64 {
    use std::sync::OnceLock;
    static START: OnceLock<std::time::Instant> = OnceLock::new();
    START
        .get_or_init(std::time::Instant::now)
        .elapsed()
        .as_secs_f64()
}

/// The peak resident memory of this process so far (MB; 0 where unknown).
fn peak_mb() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
        .map_or(0.0, |kb| kb / 1024.0)
}

/// What one run of `STEPS` steps met.
struct Run {
    steps: usize,
    failed: Option<i32>,
    step_cpu: f64,
    nonfinite: usize,
    valid_at: Option<f64>,
}

impl Run {
    fn lines(&self, prefix: &str, out: &mut Vec<String>) {
        out.push(format!("{prefix}_steps\t{}", self.steps));
        if let Some(s) = self.failed {
            out.push(format!("{prefix}_failed\t{s}"));
        }
        out.push(format!("{prefix}_step_cpu_s\t{:e}", self.step_cpu));
        out.push(format!("{prefix}_nonfinite\t{}", self.nonfinite));
    }
}

fn real_outputs(inst: &Instance) -> Vec<u32> {
    inst.fmu
        .md
        .real_outputs()
        .iter()
        .map(|v| v.value_reference)
        .collect()
}

fn count_nonfinite(inst: &Instance, refs: &[u32], buf: &mut [f64]) -> Result<usize, String> {
    inst.get_reals(refs, buf)?;
    Ok(buf.iter().filter(|x| !x.is_finite()).count())
}

/// The instance alone, its inputs at their start values.
fn alone(inst: &Instance) -> Result<Run, String> {
    let refs = real_outputs(inst);
    let mut buf = vec![0.0; refs.len()];
    let mut run = Run {
        steps: 0,
        failed: None,
        step_cpu: 0.0,
        nonfinite: count_nonfinite(inst, &refs, &mut buf)?,
        valid_at: None,
    };
    for k in 0..STEPS {
        let c0 = cpu_time();
        let s = inst.do_step_status(k as f64 * H, H);
        run.step_cpu = run.step_cpu.max(cpu_time() - c0);
        if s > WARNING {
            run.failed = Some(s);
            break;
        }
        run.steps += 1;
        run.nonfinite += count_nonfinite(inst, &refs, &mut buf)?;
    }
    Ok(run)
}

/// The controller and the plant as the scenarios couple them: at each
/// point the controller steps on the plant's sensors, then the plant on
/// the controller's commands. A failed step of either ends the run.
fn closed_loop(controller: &Instance, plant: &Instance) -> Result<Run, String> {
    let (meas_p, meas_c) = (plant.real_refs(&SENSORS)?, controller.real_refs(&SENSORS)?);
    let (cmd_c, cmd_p) = (
        controller.real_refs(&COMMANDS)?,
        plant.real_refs(&COMMANDS)?,
    );
    let (c_refs, p_refs) = (real_outputs(controller), real_outputs(plant));
    let (mut meas, mut cmd) = ([0.0; 8], [0.0; 3]);
    let (mut c_buf, mut p_buf) = (vec![0.0; c_refs.len()], vec![0.0; p_refs.len()]);
    let mut run = Run {
        steps: 0,
        failed: None,
        step_cpu: 0.0,
        nonfinite: 0,
        valid_at: None,
    };
    for k in 0..STEPS {
        let t = k as f64 * H;
        plant.get_reals(&meas_p, &mut meas)?;
        controller.set_reals(&meas_c, &meas)?;
        let c0 = cpu_time();
        let s = controller.do_step_status(t, H);
        let mut cpu = cpu_time() - c0;
        if s > WARNING {
            run.failed = Some(s);
            break;
        }
        if run.valid_at.is_none() && controller.get_bool("estimate_valid")? {
            run.valid_at = Some(t + H);
        }
        controller.get_reals(&cmd_c, &mut cmd)?;
        plant.set_reals(&cmd_p, &cmd)?;
        let c0 = cpu_time();
        let s = plant.do_step_status(t, H);
        cpu = cpu.max(cpu_time() - c0);
        run.step_cpu = run.step_cpu.max(cpu);
        if s > WARNING {
            run.failed = Some(s);
            break;
        }
        run.steps += 1;
        run.nonfinite += count_nonfinite(controller, &c_refs, &mut c_buf)?;
        run.nonfinite += count_nonfinite(plant, &p_refs, &mut p_buf)?;
    }
    Ok(run)
}

fn log_lines(inst: &Instance, out: &mut Vec<String>) {
    for r in inst.log() {
        let message = r.message.replace(['\n', '\t'], " ");
        out.push(format!("log\t{}\t{message}", r.status));
    }
}

/// The other FMU of the closed loop of a case.
#[derive(Clone, Copy)]
pub enum Partner<'a> {
    /// The target is the controller; the plant at its defaults, or
    /// (`shared`) with the same parameter set: the robot the controller's
    /// model describes.
    Plant { fmu: &'a Fmu, shared: bool },
    /// The target is the plant; the controller at its defaults.
    Controller(&'a Fmu),
}

/// The case `name = value` of the FMU `target` alone and, with a
/// partner, in closed loop with it.
pub fn case(
    target: &Fmu,
    name: &str,
    value: f64,
    partner: Option<Partner>,
) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    let ty = target.md.variable(name)?.ty;
    if ty == VarType::String {
        return Err(format!("{name} is a String"));
    }
    let inst = target.instantiate("fuzz")?;
    inst.setup()?;
    inst.enter_initialization()?;
    let set = inst.set_by_name(name, value)?;
    out.push(format!("set\t{set}"));
    if set > WARNING {
        log_lines(&inst, &mut out);
        return Ok(out);
    }
    let (m0, c0) = (peak_mb(), cpu_time());
    let exit = inst.exit_initialization_status();
    let init_cpu = cpu_time() - c0;
    out.push(format!("exit\t{exit}"));
    out.push(format!("init_cpu_s\t{init_cpu:e}"));
    out.push(format!("init_mb\t{}", peak_mb() - m0));
    if exit > WARNING {
        log_lines(&inst, &mut out);
        return Ok(out);
    }
    alone(&inst)?.lines("alone", &mut out);
    log_lines(&inst, &mut out);
    drop(inst);
    let Some(partner) = partner else {
        return Ok(out);
    };
    let set = [(name, value)];
    let (controller, plant) = match partner {
        Partner::Plant { fmu, shared } => {
            let controller = target.instantiate("fuzz_loop")?;
            controller.initialize(&set)?;
            let mut plant = fmu.instantiate("plant")?;
            let refused = if shared {
                plant.initialize(&set).err()
            } else {
                plant.initialize(&[])?;
                None
            };
            // A robot the plant refuses: the default plant instead.
            if let Some(why) = refused {
                out.push(format!("plant_refused\t{}", why.replace(['\n', '\t'], " ")));
                plant = fmu.instantiate("plant_default")?;
                plant.initialize(&[])?;
            }
            (controller, plant)
        }
        Partner::Controller(fmu) => {
            let plant = target.instantiate("fuzz_loop")?;
            plant.initialize(&set)?;
            let controller = fmu.instantiate("controller")?;
            controller.initialize(&[])?;
            (controller, plant)
        }
    };
    let run = closed_loop(&controller, &plant)?;
    run.lines("loop", &mut out);
    out.push(match run.valid_at {
        Some(t) => format!("valid_at\t{t}"),
        None => "valid_at\tnone".to_owned(),
    });
    log_lines(&controller, &mut out);
    log_lines(&plant, &mut out);
    Ok(out)
}
