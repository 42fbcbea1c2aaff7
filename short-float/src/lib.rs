//! Numbers in messages in short form, as C's `%g` writes them: six
//! significant digits, trailing zeros dropped, an exponent outside
//! `[1e-4, 1e6)`. Rust's `{}` writes `1e300` with 301 digits; every
//! message of the project that shows a number goes through [`Short`].
//!
//! ```
//! use short_float::{short, Short};
//! assert_eq!(short(0.01), "0.01");
//! assert_eq!(short(1e300), "1e+300");
//! assert_eq!(format!("got {}", Short(-1.0)), "got -1");
//! ```

use std::fmt;

/// A number that displays in short form (`%g`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Short(pub f64);

/// `x` in short form (`%g`).
pub fn short(x: f64) -> String {
    Short(x).to_string()
}

/// `s` without trailing zeros after a decimal point (and without the point).
fn trim(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x.is_nan() {
            return f.write_str("NaN");
        }
        if x.is_infinite() {
            return f.write_str(if x > 0.0 { "inf" } else { "-inf" });
        }
        if x == 0.0 {
            return f.write_str("0");
        }
        // The exponent after rounding to six significant digits.
        let sci = format!("{x:.5e}");
        let (mantissa, exp) = sci.split_once('e').expect("{:e} writes an exponent");
        let exp: i32 = exp.parse().expect("{:e} writes an integer exponent");
        if (-4..6).contains(&exp) {
            let decimals = (5 - exp) as usize;
            f.write_str(trim(&format!("{x:.decimals$}")))
        } else {
            let sign = if exp < 0 { '-' } else { '+' };
            write!(f, "{}e{sign}{:02}", trim(mantissa), exp.abs())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::short;

    #[test]
    fn writes_as_c_printf_g() {
        // Each pair as C's printf("%g") writes it.
        let cases = [
            (0.0, "0"),
            (1.0, "1"),
            (-1.0, "-1"),
            (0.01, "0.01"),
            (18.9, "18.9"),
            (9.81, "9.81"),
            (1e-4, "0.0001"),
            (1e-5, "1e-05"),
            (123456.0, "123456"),
            (999999.5, "1e+06"),
            (1234567.0, "1.23457e+06"),
            (0.1 + 0.2, "0.3"),
            (1e300, "1e+300"),
            (-1e-300, "-1e-300"),
            (f64::MAX, "1.79769e+308"),
            (5e-324, "4.94066e-324"),
            (2147483647.0, "2.14748e+09"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ];
        for (x, want) in cases {
            assert_eq!(short(x), want, "{x:e}");
        }
    }
}
