//! Quiet logs for conditions that last: a reading refused sample after
//! sample, a cable slack, a command at its limit. A [`Condition`] is told
//! at every sample whether its cause is present; it reports when the
//! condition starts and when it ends (with how many samples it lasted),
//! and never more than one line per `min_interval` of simulated time: what
//! happens in between (a condition that flickers on and off) is summed up
//! in the next line.
//!
//! ```
//! use fmi_export::conditions::{Condition, Report};
//! let mut c = Condition::new(1.0);
//! assert_eq!(c.update(0.0, true), Some(Report::Started { t: 0.0 }));
//! assert_eq!(c.update(0.01, true), None);
//! assert_eq!(c.update(0.02, false), None); // ended, but a line went out 0.02 s ago
//! assert_eq!(
//!     c.update(1.0, false),
//!     Some(Report::Ended { since: 0.0, until: 0.02, samples: 2 })
//! );
//! ```

use short_float::Short;

/// What to log about a condition now.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Report {
    /// The condition started at `t`.
    Started { t: f64 },
    /// The condition that started at `since` ended at `until` after
    /// `samples` samples.
    Ended {
        since: f64,
        until: f64,
        samples: u64,
    },
    /// Since the last line the condition came and went `episodes` times
    /// between `since` and `until`, for `samples` samples in all; `active`
    /// says whether it is present now.
    Repeated {
        episodes: u64,
        samples: u64,
        since: f64,
        until: f64,
        active: bool,
    },
    /// At the end of the run the condition is still present, since `since`
    /// for `samples` samples.
    StillActive { since: f64, samples: u64 },
}

/// Ended episodes not reported yet.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
struct Pending {
    ended: u64,
    samples: u64,
    since: f64,
    until: f64,
    /// The first of them had its start reported.
    first_announced: bool,
}

/// The state of one condition (serialisable with the FMU state).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Condition {
    min_interval: f64,
    active: bool,
    since: f64,
    samples: u64,
    /// The start of the current episode was reported.
    announced: bool,
    last_line: Option<f64>,
    pending: Option<Pending>,
}

impl Condition {
    /// A condition logged at most once per `min_interval` seconds.
    pub fn new(min_interval: f64) -> Self {
        Condition {
            min_interval,
            active: false,
            since: 0.0,
            samples: 0,
            announced: false,
            last_line: None,
            pending: None,
        }
    }

    /// Whether the condition is present (as of the last update).
    pub fn is_active(&self) -> bool {
        self.active
    }

    /// Samples of the current episode.
    pub fn samples(&self) -> u64 {
        self.samples
    }

    /// The shortest time between two lines (s).
    pub fn min_interval(&self) -> f64 {
        self.min_interval
    }

    /// Whether this is bookkeeping that updates can leave (a restored FMU
    /// state is checked with it): a positive interval, finite times, counts
    /// far from overflowing.
    pub fn is_consistent(&self) -> bool {
        const FAR: u64 = 1 << 53;
        let finite = |t: f64| t.is_finite();
        self.min_interval.is_finite()
            && self.min_interval > 0.0
            && finite(self.since)
            && self.samples < FAR
            && self.last_line.is_none_or(finite)
            && self.pending.is_none_or(|p| {
                (1..FAR).contains(&p.ended) && p.samples < FAR && finite(p.since) && finite(p.until)
            })
    }

    fn may_log(&self, t: f64) -> bool {
        self.last_line
            .is_none_or(|l| t - l >= self.min_interval * (1.0 - 1e-9))
    }

    /// The sample at `t`: is the cause present?
    pub fn update(&mut self, t: f64, present: bool) -> Option<Report> {
        match (self.active, present) {
            (false, true) => {
                self.active = true;
                self.since = t;
                self.samples = 1;
                self.announced = false;
            }
            (true, true) => self.samples += 1,
            (true, false) => {
                self.active = false;
                let first_announced = self.pending.is_none() && self.announced;
                let p = self.pending.get_or_insert(Pending {
                    ended: 0,
                    samples: 0,
                    since: self.since,
                    until: t,
                    first_announced,
                });
                p.ended += 1;
                p.samples += self.samples;
                p.until = t;
            }
            (false, false) => {}
        }
        if self.may_log(t) {
            self.flush(t)
        } else {
            None
        }
    }

    /// What is to be said at `t`, if anything.
    fn flush(&mut self, t: f64) -> Option<Report> {
        let announce = self.active && !self.announced;
        let report = match self.pending.take() {
            None if announce => Some(Report::Started { t: self.since }),
            None => None,
            Some(p) if p.ended == 1 && p.first_announced && !announce => Some(Report::Ended {
                since: p.since,
                until: p.until,
                samples: p.samples,
            }),
            Some(p) => Some(Report::Repeated {
                episodes: p.ended,
                samples: p.samples,
                since: p.since,
                until: p.until,
                active: self.active,
            }),
        };
        if announce {
            self.announced = true;
        }
        if report.is_some() {
            self.last_line = Some(t);
        }
        report
    }

    /// At the end of the run (`fmi2Terminate`): what is still pending and
    /// what is still present, regardless of the interval.
    pub fn finish(&mut self, t: f64) -> Vec<Report> {
        let mut out = Vec::new();
        if self.pending.is_some() {
            out.extend(self.flush(t));
        }
        if self.active {
            out.push(Report::StillActive {
                since: self.since,
                samples: self.samples,
            });
            self.last_line = Some(t);
        }
        out
    }

    /// The usual wording of a report for a condition described by `what`
    /// (e.g. "cable 1 slack"), with `detail` of its start.
    pub fn describe(report: &Report, what: &str, detail: &str) -> String {
        let detail = if detail.is_empty() {
            String::new()
        } else {
            format!(": {detail}")
        };
        match *report {
            Report::Started { t } => format!("{what} at t = {} s{detail}", Short(t)),
            Report::Ended {
                since,
                until,
                samples,
            } => format!(
                "{what} ended at t = {} s after {samples} sample(s) (since t = {} s)",
            Short(until), Short(since)),
            Report::Repeated {
                episodes,
                samples,
                since,
                until,
                active,
            } => format!(
                "{what} {episodes} time(s) between t = {} s and t = {} s, {samples} sample(s) in all{}{detail}",
                Short(since), Short(until),
                if active { "; present now" } else { "; over now" }
            ),
            Report::StillActive { since, samples } => format!(
                "{what} still present at the end of the run, since t = {} s ({samples} sample(s))",
            Short(since)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn consistency_of_restored_bookkeeping() {
        let mut c = Condition::new(1.0);
        assert!(c.is_consistent());
        c.update(0.0, true);
        c.update(0.5, false);
        assert!(c.is_consistent() && c.pending.is_some());
        let mut bad = c.clone();
        bad.min_interval = 0.0;
        assert!(!bad.is_consistent());
        let mut bad = c.clone();
        bad.last_line = Some(f64::NAN);
        assert!(!bad.is_consistent());
        let mut bad = c.clone();
        bad.samples = u64::MAX;
        assert!(!bad.is_consistent());
        let mut bad = c;
        bad.pending.as_mut().unwrap().ended = 0;
        assert!(!bad.is_consistent());
    }

    /// Lines of a condition driven by `present(k)` over `n` samples of 10 ms.
    fn run(n: usize, present: impl Fn(usize) -> bool) -> Vec<(f64, Report)> {
        let mut c = Condition::new(1.0);
        let mut out = Vec::new();
        for k in 0..n {
            let t = k as f64 * 0.01;
            if let Some(r) = c.update(t, present(k)) {
                out.push((t, r));
            }
        }
        for r in c.finish(n as f64 * 0.01) {
            out.push((n as f64 * 0.01, r));
        }
        out
    }

    fn at_most_one_line_per_second(lines: &[(f64, Report)], end: f64) {
        for w in lines.windows(2) {
            assert!(w[1].0 - w[0].0 >= 1.0 - 1e-9 || w[1].0 == end, "{lines:?}");
        }
    }

    #[test]
    fn a_long_episode_gives_a_start_and_an_end() {
        let lines = run(500, |k| (100..300).contains(&k));
        assert_eq!(
            lines.iter().map(|l| l.1).collect::<Vec<_>>(),
            vec![
                Report::Started { t: 1.0 },
                Report::Ended {
                    since: 1.0,
                    until: 3.0,
                    samples: 200
                }
            ]
        );
    }

    #[test]
    fn a_flickering_condition_is_summed_up_once_a_second() {
        // Present every other sample for 5 s: 250 episodes of one sample.
        let lines = run(500, |k| k % 2 == 0);
        at_most_one_line_per_second(&lines, 5.0);
        assert!(lines.len() <= 7, "{} lines", lines.len());
        assert_eq!(lines[0].1, Report::Started { t: 0.0 });
        // Every present sample is accounted for exactly once.
        let samples: u64 = lines
            .iter()
            .map(|l| match l.1 {
                Report::Repeated { samples, .. }
                | Report::Ended { samples, .. }
                | Report::StillActive { samples, .. } => samples,
                Report::Started { .. } => 0,
            })
            .sum();
        assert_eq!(samples, 250, "{lines:?}");
    }

    #[test]
    fn a_single_sample_is_reported_as_start_then_end() {
        let lines = run(300, |k| k == 50);
        assert_eq!(lines.len(), 2);
        assert_eq!(lines[0].1, Report::Started { t: 0.5 });
        assert_eq!(
            lines[1],
            (
                1.5,
                Report::Ended {
                    since: 0.5,
                    until: 0.51,
                    samples: 1
                }
            )
        );
    }

    #[test]
    fn still_present_at_the_end() {
        let lines = run(100, |k| k >= 10);
        assert_eq!(
            lines,
            vec![
                (0.1, Report::Started { t: 0.1 }),
                (
                    1.0,
                    Report::StillActive {
                        since: 0.1,
                        samples: 90
                    }
                )
            ]
        );
        let text = Condition::describe(&lines[1].1, "cable 1 slack", "");
        assert!(
            text.contains("still present") && text.contains("90 sample"),
            "{text}"
        );
    }
}
