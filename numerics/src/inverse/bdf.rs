//! Backward differentiation formulas with constant step (Gear 1971; Hairer
//! and Wanner, "Solving Ordinary Differential Equations II", sec. III.1):
//! `sum_{j=0}^{k} alpha_j x_{n-j} = h x'_n`, order `k`.

/// Highest order offered (BDF is zero-stable up to order 6).
pub const MAX_ORDER: usize = 6;

/// `[alpha_0, ..., alpha_k]` of the BDF of order `k` (1 to 6).
///
/// # Panics
/// For an order outside `1..=6`.
pub fn coefficients(k: usize) -> &'static [f64] {
    match k {
        1 => &[1.0, -1.0],
        2 => &[1.5, -2.0, 0.5],
        3 => &[11.0 / 6.0, -3.0, 1.5, -1.0 / 3.0],
        4 => &[25.0 / 12.0, -4.0, 3.0, -4.0 / 3.0, 0.25],
        5 => &[137.0 / 60.0, -5.0, 5.0, -10.0 / 3.0, 1.25, -0.2],
        6 => &[147.0 / 60.0, -6.0, 7.5, -20.0 / 3.0, 3.75, -1.2, 1.0 / 6.0],
        _ => panic!("BDF order must be 1 to {MAX_ORDER}, got {k}"),
    }
}

/// Highest degree of the predictor's extrapolation.
pub const MAX_EXTRAPOLATION: usize = MAX_ORDER - 1;

/// Weights `gamma_j` of the polynomial extrapolation of degree `p` through
/// the last `p + 1` equally spaced values: `x_n ~ sum_{j=1}^{p+1} gamma_j x_{n-j}`
/// (Newton's predictor), `gamma_j = (-1)^(j+1) binom(p + 1, j)`.
///
/// # Panics
/// For a degree above [`MAX_EXTRAPOLATION`].
pub fn extrapolation(p: usize) -> &'static [f64] {
    match p {
        0 => &[1.0],
        1 => &[2.0, -1.0],
        2 => &[3.0, -3.0, 1.0],
        3 => &[4.0, -6.0, 4.0, -1.0],
        4 => &[5.0, -10.0, 10.0, -5.0, 1.0],
        5 => &[6.0, -15.0, 20.0, -15.0, 6.0, -1.0],
        _ => panic!("extrapolation degree must be 0 to {MAX_EXTRAPOLATION}, got {p}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formulas_are_exact_for_polynomials_of_their_order() {
        for k in 1..=MAX_ORDER {
            let a = coefficients(k);
            // x(t) = t^p, p <= k, at t_n = 0, step 1: sum alpha_j (-j)^p = p * 0^(p-1).
            for p in 0..=k {
                let lhs: f64 = a
                    .iter()
                    .enumerate()
                    .map(|(j, &aj)| aj * (-(j as f64)).powi(p as i32))
                    .sum();
                let rhs = if p == 1 { 1.0 } else { 0.0 };
                assert!((lhs - rhs).abs() < 1e-12, "order {k}, degree {p}: {lhs}");
            }
        }
    }

    #[test]
    fn extrapolation_is_exact_for_its_degree() {
        for p in 0..=MAX_EXTRAPOLATION {
            let g = extrapolation(p);
            for d in 0..=p {
                let pred: f64 = g
                    .iter()
                    .enumerate()
                    .map(|(i, &gj)| gj * (-((i + 1) as f64)).powi(d as i32))
                    .sum();
                let exact = if d == 0 { 1.0 } else { 0.0 };
                assert!((pred - exact).abs() < 1e-12, "degree {p}, monomial {d}");
            }
        }
    }
}
