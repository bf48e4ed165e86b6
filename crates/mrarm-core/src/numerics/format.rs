//! Numbers as people read them: the one formatter of the command line's tables, the designer's
//! figures, the generated docs and the app's labels (CSV and JSON keep Rust's own shortest
//! round-trip text and do not come here).
//!
//! Both forms write a number in plain decimals from 1e-3 up to 1e5 and with an exponent outside
//! (`1.5e-6`, `2.5e5`: Rust's `e` form, no `+`, no padding), zero as `0` (and [`exact`] negative
//! zero as `-0`), and NaN and the infinities as Rust spells them (`NaN`, `inf`, `-inf`).

/// The decimal exponents written in plain decimals: 1e-3 <= |v| < 1e5.
const PLAIN: std::ops::Range<i32> = -3..5;

/// `v` in `digits` significant digits (at least 1), trailing zeros trimmed: `12.35`, `0.0125`,
/// `1.5e-6`. Below 1e5 the integer digits are all kept (`12346` in four digits), so a number
/// never reads as a rounder one than it is. Whether the exponent is used is decided after
/// rounding: 99999.7 in five digits is `1e5`.
pub fn significant(v: f64, digits: usize) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if !v.is_finite() {
        return format!("{v}");
    }
    let digits = digits.max(1);
    let e = format!("{v:.*e}", digits - 1);
    let (mantissa, exponent) = split(&e);
    if !PLAIN.contains(&exponent) {
        return format!("{}e{exponent}", trim(mantissa));
    }
    let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
    trim(&format!("{v:.decimals$}")).to_string()
}

/// `v` as the shortest text that reads back as the same number (Rust's `{}` and `{:e}`), for
/// values that people type back: the defaults and ranges of docs/scenario.md. `0.002`, `4000`,
/// `2.5e5`, `1e-6`.
pub fn exact(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let e = format!("{v:e}");
    if PLAIN.contains(&split(&e).1) {
        format!("{v}")
    } else {
        e
    }
}

/// The mantissa and the exponent of a finite number in Rust's `e` form.
fn split(e: &str) -> (&str, i32) {
    let (mantissa, exponent) = e.split_once('e').expect("Rust's e form has an exponent");
    (mantissa, exponent.parse().expect("an integer exponent"))
}

/// `s` without the trailing zeros of its decimals (and without a bare decimal point).
fn trim(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits_in_plain_decimals() {
        assert_eq!(significant(12.345678, 4), "12.35");
        assert_eq!(significant(0.0125, 4), "0.0125");
        assert_eq!(significant(1.5, 4), "1.5");
        assert_eq!(significant(7.2, 4), "7.2");
        assert_eq!(significant(2000.0, 4), "2000");
        assert_eq!(significant(12345.6, 4), "12346");
        assert_eq!(significant(-0.333333, 3), "-0.333");
        assert_eq!(significant(0.001, 6), "0.001");
        assert_eq!(significant(2088.81645, 6), "2088.82");
        assert_eq!(significant(12.73827, 6), "12.7383");
        assert_eq!(significant(0.30000000000000004, 9), "0.3");
        assert_eq!(significant(123.456789, 9), "123.456789");
        assert_eq!(significant(9.99, 1), "10");
        assert_eq!(significant(3.7, 0), "4");
    }

    #[test]
    fn significant_digits_with_an_exponent_outside_the_plain_range() {
        assert_eq!(significant(1.5e-6, 4), "1.5e-6");
        assert_eq!(significant(0.000123456, 3), "1.23e-4");
        assert_eq!(significant(123456.7, 6), "1.23457e5");
        assert_eq!(significant(1e5, 4), "1e5");
        assert_eq!(significant(-2.5e8, 4), "-2.5e8");
        // the rounded value decides: 99999.7 rounds up to 1e5, 0.00099996 to 0.001
        assert_eq!(significant(99999.7, 5), "1e5");
        assert_eq!(significant(99999.7, 6), "99999.7");
        assert_eq!(significant(0.00099996, 4), "0.001");
        assert_eq!(significant(0.00099996, 5), "9.9996e-4");
    }

    #[test]
    fn significant_zero_and_non_finite_values() {
        assert_eq!(significant(0.0, 4), "0");
        assert_eq!(significant(-0.0, 4), "0");
        assert_eq!(significant(f64::NAN, 4), "NaN");
        assert_eq!(significant(f64::INFINITY, 4), "inf");
        assert_eq!(significant(f64::NEG_INFINITY, 4), "-inf");
    }

    #[test]
    fn exact_text_reads_back_as_the_same_number() {
        assert_eq!(exact(0.002), "0.002");
        assert_eq!(exact(4000.0), "4000");
        assert_eq!(exact(20000.0), "20000");
        assert_eq!(exact(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(exact(2.5e5), "2.5e5");
        assert_eq!(exact(1e5), "1e5");
        assert_eq!(exact(1e8), "1e8");
        assert_eq!(exact(1e-6), "1e-6");
        assert_eq!(exact(-4.5e-4), "-4.5e-4");
        assert_eq!(exact(0.001), "0.001");
        assert_eq!(exact(0.0), "0");
        assert_eq!(exact(-0.0), "-0");
        assert_eq!(exact(f64::NAN), "NaN");
        assert_eq!(exact(f64::INFINITY), "inf");
        assert_eq!(exact(f64::NEG_INFINITY), "-inf");
        for v in [0.1 + 0.2, 1.0 / 3.0, 2.5e-7, 123456.789, -9.81] {
            assert_eq!(exact(v).parse::<f64>().unwrap(), v);
        }
    }
}
