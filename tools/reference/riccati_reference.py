#!/usr/bin/env python3
"""Reference data for the Riccati solvers of mbs-numerics.

Run from the repository root:

    python3 tools/reference/riccati_reference.py

Writes plain-text files under numerics/testdata/riccati/ in a simple
whitespace format read by the Rust tests:

    case <name>
    scalar <name> <value>
    matrix <name> <rows> <cols>
    <rows*cols numbers, row-major>
    end

Contents:

* carex.txt   -- examples of the CAREX collection (Benner, Laub, Mehrmann,
  "A collection of benchmark examples for the numerical solution of
  algebraic Riccati equations I: continuous-time case", TU Chemnitz-Zwickau,
  SPC 95_22/23, 1995; SLICOT routine BB01AD), generated from their defining
  formulas, together with SciPy's solution X (`scipy.linalg.solve_continuous_are`).
  Numbering follows BB01AD: section 1 (fixed examples from the literature),
  2 (parameter dependent, n = 2..4), 3 (scalable), 4 (scalable, parameter
  dependent). Example 1.6 and 4.4 need data files that are not reproduced
  here. Analytic solutions, where they exist, are checked in the Rust tests
  from their formulas and are not stored here.
* random_care.txt -- seeded random stabilisable/detectable problems, some
  with cross term S, with SciPy's X.
* lyapunov.txt -- seeded random stable A with SciPy's
  `solve_continuous_lyapunov` solution of A^T X + X A + Q = 0.
* dre.txt -- a time-varying differential Riccati equation integrated
  backwards with `scipy.integrate.solve_ivp` (tight tolerances).
"""

import os
import sys

import numpy as np
import scipy
import scipy.integrate
import scipy.linalg

OUT_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                       "numerics", "testdata", "riccati")


class Writer:
    def __init__(self, path, header):
        self.f = open(path, "w")
        for line in header.strip().splitlines():
            self.f.write("# " + line + "\n")
        self.f.write("# generated with numpy %s, scipy %s\n" % (np.__version__, scipy.__version__))

    def case(self, name):
        self.f.write("case %s\n" % name)

    def scalar(self, name, v):
        self.f.write("scalar %s %s\n" % (name, repr(float(v))))

    def matrix(self, name, m):
        m = np.atleast_2d(np.asarray(m, dtype=float))
        r, c = m.shape
        self.f.write("matrix %s %d %d\n" % (name, r, c))
        for i in range(r):
            self.f.write(" ".join(repr(float(x)) for x in m[i]) + "\n")

    def end(self):
        self.f.write("end\n")

    def close(self):
        self.f.close()


def rel_residual(a, b, q, r, x, s=None):
    if s is None:
        s = np.zeros_like(b)
    pbs = x @ b + s
    res = a.T @ x + x @ a - pbs @ np.linalg.solve(r, pbs.T) + q
    scale = (np.linalg.norm(a.T @ x, "fro") * 2 + np.linalg.norm(pbs @ np.linalg.solve(r, pbs.T), "fro")
             + np.linalg.norm(q, "fro"))
    return np.linalg.norm(res, "fro") / max(scale, 1e-300)


# ---------------------------------------------------------------- CAREX
def carex():
    """(name, A, B, R, Q) for the examples generated from formulas."""
    ex = []
    # 1.1 Arnold & Laub 1984 / Laub 1979 Ex. 1
    ex.append(("1.1", np.array([[0., 1], [0, 0]]), np.array([[0.], [1]]), np.eye(1),
               np.array([[1., 0], [0, 2]])))
    # 1.2 Laub 1979 Ex. 2
    ex.append(("1.2", np.array([[4., 3], [-4.5, -3.5]]), np.array([[1.], [-1]]), np.eye(1),
               np.array([[9., 6], [6, 4]])))
    # 1.3 Beale & Shafai 1989
    a = np.array([[0, 1, 0, 0], [0, -1.89, 0.39, -5.53], [0, -0.034, -2.98, 2.43],
                  [0.034, -0.0011, -0.99, -0.21]])
    b = np.array([[0, 0], [0.36, -1.6], [-0.95, -0.032], [0.03, 0]])
    q = np.array([[2.313, 2.727, 0.688, 0.023], [2.727, 4.271, 1.148, 0.323],
                  [0.688, 1.148, 0.313, 0.102], [0.023, 0.323, 0.102, 0.083]])
    ex.append(("1.3", a, b, np.eye(2), q))
    # 1.4 Bhattacharyya et al. 1983 (binary distillation column)
    a = np.zeros((8, 8))
    diag = [-0.991, -1.051, -1.118, -1.548, -1.640, -1.721, -1.823, -1.943]
    sup = [0.529, 0.596, 0.596, 0.718, 0.799, 0.901, 1.021]
    sub = [0.522, 0.522, 0.522, 0.922, 0.922, 0.922, 0.922]
    for i in range(8):
        a[i, i] = diag[i]
    for i in range(7):
        a[i, i + 1] = sup[i]
        a[i + 1, i] = sub[i]
    b = 0.001 * np.array([[3.84, 4.00, 37.60, 3.08, 2.36, 2.88, 3.08, 3.00],
                          [-2.88, -3.04, -2.80, -2.32, -3.32, -3.82, -4.12, -3.96]]).T
    q12 = np.array([[0.5, 0, 0, 0.1], [0.1, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, 0, 0]])
    q = np.block([[np.eye(4), q12], [q12.T, 0.1 * np.eye(4)]])
    ex.append(("1.4", a, b, np.eye(2), q))
    # 1.5 Patnaik et al. 1980 (tubular ammonia reactor)
    a = np.array([
        [-4.019, 5.12, 0, 0, -2.082, 0, 0, 0, 0.87],
        [-0.346, 0.986, 0, 0, -2.34, 0, 0, 0, 0.97],
        [-7.909, 15.407, -4.069, 0, -6.45, 0, 0, 0, 2.68],
        [-21.816, 35.606, -0.339, -3.87, -17.8, 0, 0, 0, 7.39],
        [-60.196, 98.188, -7.907, 0.34, -53.008, 0, 0, 0, 20.4],
        [0, 0, 0, 0, 94.0, -147.2, 0, 53.2, 0],
        [0, 0, 0, 0, 0, 94.0, -147.2, 0, 0],
        [0, 0, 0, 0, 0, 12.8, 0, -31.6, 0],
        [0, 0, 0, 0, 12.8, 0, 0, 18.8, -31.6]])
    b = np.array([[0.010, 0.003, 0.009, 0.024, 0.068, 0, 0, 0, 0],
                  [-0.011, -0.021, -0.059, -0.162, -0.445, 0, 0, 0, 0],
                  [-0.151, 0, 0, 0, 0, 0, 0, 0, 0]]).T
    ex.append(("1.5", a, b, np.eye(3), np.eye(9)))
    # 2.1 Laub 1979 Ex. 4, eps = 1e-6
    d = 1e-6
    ex.append(("2.1", np.array([[1., 0], [0, -2]]), np.array([[d], [0]]), np.eye(1), np.ones((2, 2))))
    # 2.2 Arnold & Laub 1984 Ex. 3, eps = 1e-8 (nearly singular R)
    d = 1e-8
    ex.append(("2.2", np.array([[-0.1, 0], [0, -0.02]]), np.array([[0.1, 0], [0.001, 0.01]]),
               np.array([[1 + d, 1], [1, 1]]), np.array([[100., 1000], [1000, 10000]])))
    # 2.3 Kenney, Laub, Wette 1989 Ex. 2, eps = 1e6
    d = 1e6
    ex.append(("2.3", np.array([[0., d], [0, 0]]), np.array([[0.], [1]]), np.eye(1), np.eye(2)))
    # 2.4 Bai & Qian 1994, eps = 1e-7
    d = 1e-7
    ex.append(("2.4", np.array([[d + 1, 1], [1, d + 1]]), np.eye(2), np.eye(2), d ** 2 * np.eye(2)))
    # 2.5 Laub 1992 (indefinite Q; X = [2 1; 1 1] for every eps, closed-loop
    # eigenvalues -eps +- i, so eps = 0 (the collection's default) has no
    # stabilising solution; see the Rust test), here eps = 0.1
    d = 0.1
    ex.append(("2.5", np.array([[3 - d, 1], [4, 2 - d]]), np.ones((2, 1)), np.eye(1),
               np.array([[4 * d - 11, 2 * d - 5], [2 * d - 5, 2 * d - 2]])))
    # 2.6 Benner et al. scaled example (X known analytically), eps = 1e3
    # (the collection's default 1e6 gives entries of X near 1e12, see the Rust test)
    d = 1e3
    c = np.eye(3) - (2.0 / 3.0) * np.ones((3, 3))
    a = d * (c @ np.diag([1., 2, 3]) @ c)
    q = c @ np.diag([1 / d, 1, d]) @ c
    q = (q + q.T) / 2
    ex.append(("2.6", a, np.eye(3), d * np.eye(3), q))
    # 2.7 Petkov et al. 1989 Ex. (stiff), eps = 1e-6
    d = 1e-6
    a = np.array([[0, 0.4, 0, 0], [0, 0, 0.345, 0], [0, -0.524 / d, -0.465 / d, 0.262 / d],
                  [0, 0, 0, -1 / d]])
    b = np.array([[0.], [0], [0], [1 / d]])
    ex.append(("2.7", a, b, np.eye(1), np.diag([1., 0, 1, 0])))
    # 2.8 eigenvalues of A close to the imaginary axis, eps = 1e-6
    d = 1e-6
    a = np.array([[-d, 1, 0, 0], [-1, -d, 0, 0], [0, 0, d, 1], [0, 0, -1, d]])
    ex.append(("2.8", a, np.ones((4, 1)), np.eye(1), np.ones((4, 4))))
    # 3.1 Laub 1979 Ex. 4: string of high speed vehicles, l = 20 (n = 39)
    l = 20
    n = 2 * l - 1
    a = np.zeros((n, n))
    b = np.zeros((n, l))
    c = np.zeros((l - 1, n))
    for i in range(1, l):
        j = 2 * i
        k = j - 1
        a[k - 1, k - 1] = -1
        a[j - 1, k - 1] = 1
        a[j - 1, j] = -1
        b[k - 1, i - 1] = 1
        c[i - 1, j - 1] = 1
    a[n - 1, n - 1] = -1
    b[n - 1, l - 1] = 1
    ex.append(("3.1", a, b, np.eye(l), 10 * c.T @ c))
    # 3.2 Laub 1979 Ex. 5: circulant, n = 12 (exact solution known)
    n = 12
    a = np.diag(np.ones(n - 1), -1) + np.diag(-2 * np.ones(n)) + np.diag(np.ones(n - 1), 1)
    a[n - 1, 0] = 1
    a[0, n - 1] = 1
    ex.append(("3.2", a, np.eye(n), np.eye(n), np.eye(n)))
    # 4.1 Laub 1979 Ex. 6: chain of integrators, n = 12, Q0 = R = 1
    n = 12
    a = np.diag(np.ones(n - 1), 1)
    b = np.zeros((n, 1))
    b[n - 1, 0] = 1
    c = np.zeros((1, n))
    c[0, 0] = 1
    ex.append(("4.1", a, b, np.eye(1), c.T @ c))
    # 4.2 Rosen & Wang 1995: 1-D heat flow, n = 20
    n = 20
    alpha, beta, gamma = 0.01, 1.0, 1.0
    b_int, c_int = (0.2, 0.3), (0.2, 0.3)
    e = np.ones(n - 1)
    mm = (np.diag(e, -1) + np.diag(4 * np.ones(n)) + np.diag(e, 1)) / (6 * (n + 1))
    a = np.linalg.solve(mm, alpha * (n + 1) * (np.diag(e, -1) - np.diag(2 * np.ones(n)) + np.diag(e, 1)))

    def hat_integral(i, lo_hi, scale):
        lo = max((i - 1) / (n + 1), lo_hi[0])
        hi = min((i + 1) / (n + 1), lo_hi[1])
        if lo >= hi:
            return 0.0
        v = hi - lo
        t = min(hi, i / (n + 1))
        if lo < t:
            v += (n + 1) * (t ** 2 - lo ** 2) / 2 + i * (lo - t)
        t = max(lo, i / (n + 1))
        if t < hi:
            v -= (n + 1) * (hi ** 2 - t ** 2) / 2 + i * (t - hi)
        return scale * v

    bv = np.array([hat_integral(i, b_int, beta) for i in range(1, n + 1)])
    cv = np.array([hat_integral(i, c_int, gamma) for i in range(1, n + 1)])
    b = np.linalg.solve(mm, bv).reshape(n, 1)
    ex.append(("4.2", a, b, np.eye(1), np.outer(cv, cv)))
    # 4.3 Hench et al. 1995: coupled springs, dashpots and masses, l = 10 (n = 20)
    l = 10
    mu, kappa, delta = 4.0, 1.0, 4.0
    t = np.concatenate(([1.0], 2 * np.ones(l - 2), [1.0]))
    kk = np.diag(t) - np.diag(np.ones(l - 1), 1) - np.diag(np.ones(l - 1), -1)
    a = np.block([[np.zeros((l, l)), np.eye(l)], [-kappa * kk / mu, -delta / mu * np.eye(l)]])
    b = np.zeros((2 * l, 2))
    b[l, 0] = 1 / mu
    b[2 * l - 1, 1] = -1 / mu
    ex.append(("4.3", a, b, np.eye(2), np.eye(2 * l)))
    return ex


def write_carex():
    w = Writer(os.path.join(OUT_DIR, "carex.txt"),
               "CAREX examples (BB01AD numbering): A, B, R, Q and SciPy's X.")
    for name, a, b, r, q in carex():
        x = scipy.linalg.solve_continuous_are(a, b, q, r)
        w.case(name)
        w.matrix("A", a)
        w.matrix("B", b)
        w.matrix("R", r)
        w.matrix("Q", q)
        w.matrix("X_scipy", x)
        w.scalar("scipy_rel_residual", rel_residual(a, b, q, r, x))
        w.end()
        print("carex %-4s n=%2d  scipy rel residual %.2e" % (name, a.shape[0], rel_residual(a, b, q, r, x)))
    w.close()


# ------------------------------------------------------------ random CARE
def random_stabilisable(rng, n, m):
    a = rng.standard_normal((n, n))
    b = rng.standard_normal((n, m))
    return a, b


def write_random_care():
    rng = np.random.default_rng(20240611)
    w = Writer(os.path.join(OUT_DIR, "random_care.txt"),
               "Seeded random CARE problems (A, B generic, hence controllable), SciPy's X.")
    sizes = [(2, 1), (3, 1), (4, 2), (5, 2), (6, 3), (8, 3), (10, 4), (12, 3)]
    idx = 0
    for n, m in sizes:
        for with_s in (False, True):
            a, b = random_stabilisable(rng, n, m)
            c = rng.standard_normal((n, n))
            q = c.T @ c + 0.1 * np.eye(n)
            d = rng.standard_normal((m, m))
            r = d.T @ d + 0.5 * np.eye(m)
            if with_s:
                # keep Q - S R^{-1} S^T positive definite: S = C^T L D with small L
                s = 0.3 * c.T @ rng.standard_normal((n, m)) @ np.linalg.cholesky(r).T / np.sqrt(n)
                qs = q - s @ np.linalg.solve(r, s.T)
                if np.min(np.linalg.eigvalsh(qs)) <= 1e-3:
                    s = 0.1 * s
                x = scipy.linalg.solve_continuous_are(a, b, q, r, s=s)
            else:
                s = np.zeros((n, m))
                x = scipy.linalg.solve_continuous_are(a, b, q, r)
            res = rel_residual(a, b, q, r, x, s)
            k = np.linalg.solve(r, b.T @ x + s.T)
            eig = np.linalg.eigvals(a - b @ k)
            assert np.max(eig.real) < 0
            name = "rand%02d_n%d_m%d%s" % (idx, n, m, "_s" if with_s else "")
            w.case(name)
            w.matrix("A", a)
            w.matrix("B", b)
            w.matrix("R", r)
            w.matrix("Q", q)
            if with_s:
                w.matrix("S", s)
            w.matrix("X_scipy", x)
            w.scalar("scipy_rel_residual", res)
            w.end()
            print("%s scipy rel residual %.2e" % (name, res))
            idx += 1
    w.close()


# ------------------------------------------------------------- Lyapunov
def write_lyapunov():
    rng = np.random.default_rng(7)
    w = Writer(os.path.join(OUT_DIR, "lyapunov.txt"),
               "Seeded random stable A and symmetric Q with X solving A^T X + X A + Q = 0 (SciPy).")
    for idx, n in enumerate([1, 2, 3, 5, 8, 12, 16]):
        a = rng.standard_normal((n, n))
        shift = np.max(np.linalg.eigvals(a).real) + 0.5
        a = a - shift * np.eye(n)
        c = rng.standard_normal((n, n))
        q = c + c.T
        # solve_continuous_lyapunov solves A X + X A^H = Q
        x = scipy.linalg.solve_continuous_lyapunov(a.T, -q)
        w.case("lyap%02d_n%d" % (idx, n))
        w.matrix("A", a)
        w.matrix("Q", q)
        w.matrix("X_scipy", x)
        w.end()
    w.close()


# ------------------------------------------------------------------ DRE
def dre_coeffs(t):
    """Time-varying test system (also coded in the Rust test)."""
    a = np.array([[0.0, 1.0, 0.0],
                  [-2.0 - np.sin(t), -0.3, 0.5],
                  [0.2 * np.cos(2 * t), 0.0, -1.0]])
    b = np.array([[0.0], [1.0 + 0.5 * np.cos(t)], [0.3]])
    return a, b


def write_dre():
    q = np.diag([2.0, 1.0, 0.5])
    r = np.array([[0.7]])
    pf = np.diag([1.0, 0.5, 0.2])
    t0, tf = 0.0, 4.0
    n = 3

    def rhs(t, p):
        pm = p.reshape(n, n)
        a, b = dre_coeffs(t)
        dp = -(a.T @ pm + pm @ a - pm @ b @ np.linalg.solve(r, b.T) @ pm + q)
        return dp.reshape(-1)

    ts = np.linspace(tf, t0, 9)
    sol = scipy.integrate.solve_ivp(rhs, (tf, t0), pf.reshape(-1), method="DOP853",
                                    t_eval=ts, rtol=1e-13, atol=1e-14)
    assert sol.success
    w = Writer(os.path.join(OUT_DIR, "dre.txt"),
               "Backward DRE -P' = A^T P + P A - P B R^-1 B^T P + Q, P(tf) = Pf, for the\n"
               "time-varying A(t), B(t) of dre_coeffs() in the script, solved with solve_ivp\n"
               "(DOP853, rtol 1e-13). One case per output time t.")
    w.case("setup")
    w.matrix("Q", q)
    w.matrix("R", r)
    w.matrix("Pf", pf)
    w.scalar("t0", t0)
    w.scalar("tf", tf)
    w.end()
    for i, t in enumerate(sol.t):
        w.case("p_at_%d" % i)
        w.scalar("t", t)
        w.matrix("P", sol.y[:, i].reshape(n, n))
        w.end()
    w.close()


def main():
    os.makedirs(OUT_DIR, exist_ok=True)
    write_carex()
    write_random_care()
    write_lyapunov()
    write_dre()
    return 0


if __name__ == "__main__":
    sys.exit(main())
