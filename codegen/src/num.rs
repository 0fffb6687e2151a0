//! How numbers are printed in messages (errors, warnings, notes): [`Num`], the one rule
//! every sentence of graspc that shows a value uses.
//!
//! Rust's `{}` for `f64` never uses an exponent, so `1e300` prints as 301 digits and
//! `1e-300` as 302 characters; `{:?}` switches to an exponent but keeps all 17 digits of
//! a value such as `0.1 + 0.2`. A message names a value for a person to recognise, so:
//!
//! - **ordinary magnitudes**, 1e-5 ≤ |x| < 1e16 (and 0): the shortest decimal that reads
//!   back as the same `f64` (what was typed comes back as typed: `400`, `0.26`, `-0.76`),
//!   at most 17 significant digits plus up to four leading zeros after the point;
//! - **other magnitudes**: an exponent with at most 9 significant digits (`1e300`,
//!   `1.5e-8`, `1.23456789e-200`), trailing zeros dropped: 9 digits tell apart any two
//!   values a message compares (a bound and a value outside it differ far earlier);
//! - `NaN`, `inf`, `-inf` as Rust spells them.
//!
//! The bounds are where the plain form stops being short: below 1e-5 it needs five or
//! more zeros before the first digit, from 1e16 on a whole `f64` has more digits than it
//! resolves (its spacing there is 2 or more), so the trailing digits are noise.

use std::fmt;

/// Smallest magnitude printed without an exponent.
pub const PLAIN_MIN: f64 = 1e-5;
/// Magnitudes from here on are printed with an exponent.
pub const PLAIN_MAX: f64 = 1e16;
/// Significant digits of the exponent form.
pub const EXP_DIGITS: usize = 9;

/// An `f64` formatted by the rule of this module (`format!("{}", Num(x))`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let a = x.abs();
        if !x.is_finite() || a == 0.0 || (PLAIN_MIN..PLAIN_MAX).contains(&a) {
            // shortest round trip (Rust's Display of f64); -0 prints as "-0"
            return write!(f, "{x}");
        }
        // the shortest round-trip digits when they are few, else rounded to EXP_DIGITS
        let short = format!("{x:e}");
        let digits = short
            .split('e')
            .next()
            .map_or(0, |m| m.chars().filter(char::is_ascii_digit).count());
        if digits <= EXP_DIGITS {
            return f.write_str(&short);
        }
        let s = format!("{x:.prec$e}", prec = EXP_DIGITS - 1);
        let (mant, exp) = s.split_once('e').unwrap_or((&s, "0"));
        let mant = if mant.contains('.') {
            mant.trim_end_matches('0').trim_end_matches('.')
        } else {
            mant
        };
        write!(f, "{mant}e{exp}")
    }
}

/// `[a, b, c]` with every entry printed as [`Num`].
#[derive(Debug, Clone, Copy)]
pub struct Nums<'a>(pub &'a [f64]);

impl fmt::Display for Nums<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("[")?;
        for (i, x) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{}", Num(*x))?;
        }
        f.write_str("]")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ordinary_values_print_as_typed_and_extreme_ones_short() {
        let cases: &[(f64, &str)] = &[
            (400.0, "400"),
            (0.26, "0.26"),
            (-0.76, "-0.76"),
            (0.0, "0"),
            (1e-5, "0.00001"),
            (9.99e15, "9990000000000000"),
            (1e16, "1e16"),
            (1e300, "1e300"),
            (-1e300, "-1e300"),
            (1e-300, "1e-300"),
            (1.5e-8, "1.5e-8"),
            (1.234_567_891_234_5e-200, "1.23456789e-200"),
            (f64::MAX, "1.79769313e308"),
            (f64::MIN_POSITIVE / 4.0, "5.56268465e-309"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ];
        for &(x, want) in cases {
            assert_eq!(Num(x).to_string(), want, "{x:e}");
        }
        // no value prints longer than the plain range's worst case (17 digits, sign,
        // point, four zeros) or the exponent form's (9 digits, sign, point, e-308)
        for k in -330..=310 {
            for m in [1.0, 1.234_567_890_123_456_7, 9.999_999_999_999_999] {
                let x = m * 10f64.powi(k);
                assert!(Num(x).to_string().len() <= 24, "{x:e}: {}", Num(x));
                assert!(Num(-x).to_string().len() <= 25, "{x:e}: {}", Num(-x));
            }
        }
        assert_eq!(Nums(&[1e300, 2.5]).to_string(), "[1e300, 2.5]");
    }
}
