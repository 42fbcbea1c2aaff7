//! Shared helpers for the Riccati tests: a reader for the whitespace test
//! data format written by `tools/reference/riccati_reference.py`, and
//! small matrix checks. Included by the `riccati_*` tests with `#[path]`.
#![allow(dead_code)]

use std::collections::BTreeMap;

use nalgebra::DMatrix;

/// One `case ... end` block.
#[derive(Debug, Clone, Default)]
pub struct Case {
    pub name: String,
    pub matrices: BTreeMap<String, DMatrix<f64>>,
    pub scalars: BTreeMap<String, f64>,
}

impl Case {
    pub fn m(&self, key: &str) -> &DMatrix<f64> {
        self.matrices
            .get(key)
            .unwrap_or_else(|| panic!("case {}: no matrix {key}", self.name))
    }
    pub fn opt(&self, key: &str) -> Option<&DMatrix<f64>> {
        self.matrices.get(key)
    }
    pub fn s(&self, key: &str) -> f64 {
        *self
            .scalars
            .get(key)
            .unwrap_or_else(|| panic!("case {}: no scalar {key}", self.name))
    }
}

/// Parse the test data format (see the generator script's docstring).
pub fn parse_cases(text: &str) -> Vec<Case> {
    let mut cases = Vec::new();
    let mut cur: Option<Case> = None;
    let mut lines = text.lines().filter(|l| {
        let t = l.trim();
        !t.is_empty() && !t.starts_with('#')
    });
    while let Some(line) = lines.next() {
        let mut tok = line.split_whitespace();
        match tok.next().unwrap() {
            "case" => {
                assert!(cur.is_none(), "nested case");
                cur = Some(Case {
                    name: tok.next().expect("case name").to_string(),
                    ..Default::default()
                });
            }
            "scalar" => {
                let c = cur.as_mut().expect("scalar outside case");
                let name = tok.next().unwrap().to_string();
                let v: f64 = tok.next().unwrap().parse().unwrap();
                c.scalars.insert(name, v);
            }
            "matrix" => {
                let c = cur.as_mut().expect("matrix outside case");
                let name = tok.next().unwrap().to_string();
                let r: usize = tok.next().unwrap().parse().unwrap();
                let k: usize = tok.next().unwrap().parse().unwrap();
                let mut vals = Vec::with_capacity(r * k);
                for _ in 0..r {
                    let row = lines.next().expect("matrix row");
                    vals.extend(row.split_whitespace().map(|v| v.parse::<f64>().unwrap()));
                }
                assert_eq!(vals.len(), r * k, "matrix {name} size");
                c.matrices
                    .insert(name, DMatrix::from_row_slice(r, k, &vals));
            }
            "end" => cases.push(cur.take().expect("end outside case")),
            other => panic!("unknown keyword {other}"),
        }
    }
    assert!(cur.is_none(), "unterminated case");
    cases
}

/// `||a - b||_F / ||b||_F`.
pub fn rel_diff(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    let nb = b.norm();
    if nb == 0.0 {
        a.norm()
    } else {
        (a - b).norm() / nb
    }
}

/// Smallest eigenvalue of the symmetric part.
pub fn min_sym_eig(m: &DMatrix<f64>) -> f64 {
    let s = (m + m.transpose()) * 0.5;
    s.symmetric_eigenvalues()
        .iter()
        .cloned()
        .fold(f64::INFINITY, f64::min)
}

/// Largest real part of the eigenvalues, computed with faer (independent of
/// the nalgebra eigensolver used inside the library).
pub fn max_real_eig_faer(m: &DMatrix<f64>) -> f64 {
    let n = m.nrows();
    let fm = faer::Mat::<f64>::from_fn(n, n, |i, j| m[(i, j)]);
    let ev = fm.eigenvalues().expect("faer eigenvalues");
    ev.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max)
}

/// Eigenvalues (re, im) sorted by (re, im), computed with faer.
pub fn eigs_faer(m: &DMatrix<f64>) -> Vec<(f64, f64)> {
    let n = m.nrows();
    let fm = faer::Mat::<f64>::from_fn(n, n, |i, j| m[(i, j)]);
    let ev = fm.eigenvalues().expect("faer eigenvalues");
    let mut v: Vec<(f64, f64)> = ev.iter().map(|z| (z.re, z.im)).collect();
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v
}

/// Deterministic pseudo-random numbers in [-1, 1) (xorshift), for tests
/// that need generic matrices without adding dependencies.
pub struct XorShift(pub u64);

impl XorShift {
    pub fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
    pub fn matrix(&mut self, r: usize, c: usize) -> DMatrix<f64> {
        DMatrix::from_fn(r, c, |_, _| self.uniform())
    }
}
