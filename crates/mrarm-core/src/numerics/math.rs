//! Elementary functions that give the same bits on every target (docs/contributing.md §2: the same
//! model, state and inputs give the same bytes out on native and on wasm). The standard
//! library's `f64::sin`, `exp`, `powf`, ... call the platform's C library on native (glibc on
//! Linux) but a port of musl's libm on wasm32, and the two differ in the last bit now and then;
//! that difference grows through an integration into different CSV output. The core calls the
//! [`Libm`] methods instead (`x.lsin()` for `x.sin()`: an `l` for libm), which use the `libm`
//! crate, the same code on every target. Exactly rounded operations (`+ - * /`, `sqrt`, `abs`,
//! `floor`, `mul_add`) and `powi` (compiler-builtins on every target) need nothing.
//! `scripts/wasm-check` compares every preset's output, native against wasm, byte for byte. The
//! sine and cosine of a small angle, which every evaluation of the robot takes three times, come
//! from their Taylor series in plain arithmetic ([`SMALL_ANGLE`]), the same on every target.

/// The core's elementary functions of an `f64`, through the `libm` crate.
pub trait Libm: Sized {
    /// Sine [rad].
    fn lsin(self) -> Self;
    /// Cosine [rad].
    fn lcos(self) -> Self;
    /// Sine and cosine [rad]; of a small angle ([`SMALL_ANGLE`]) by its Taylor series.
    fn lsin_cos(self) -> (Self, Self);
    /// Tangent [rad].
    fn ltan(self) -> Self;
    /// Arc tangent [rad].
    fn latan(self) -> Self;
    /// Four-quadrant arc tangent of `self / x` [rad].
    fn latan2(self, x: Self) -> Self;
    /// Arc sine [rad].
    fn lasin(self) -> Self;
    /// Arc cosine [rad].
    fn lacos(self) -> Self;
    /// e to the power `self`.
    fn lexp(self) -> Self;
    /// Natural logarithm.
    fn lln(self) -> Self;
    /// Base-10 logarithm.
    fn llog10(self) -> Self;
    /// `self` to a real power.
    fn lpowf(self, n: Self) -> Self;
    /// Hyperbolic tangent.
    fn ltanh(self) -> Self;
    /// `sqrt(self^2 + y^2)` without overflow.
    fn lhypot(self, y: Self) -> Self;
}

impl Libm for f64 {
    fn lsin(self) -> f64 {
        libm::sin(self)
    }
    fn lcos(self) -> f64 {
        libm::cos(self)
    }
    fn lsin_cos(self) -> (f64, f64) {
        if self.abs() <= SMALL_ANGLE {
            small_sin_cos(self)
        } else {
            libm::sincos(self)
        }
    }
    fn ltan(self) -> f64 {
        libm::tan(self)
    }
    fn latan(self) -> f64 {
        libm::atan(self)
    }
    fn latan2(self, x: f64) -> f64 {
        libm::atan2(self, x)
    }
    fn lasin(self) -> f64 {
        libm::asin(self)
    }
    fn lacos(self) -> f64 {
        libm::acos(self)
    }
    fn lexp(self) -> f64 {
        libm::exp(self)
    }
    fn lln(self) -> f64 {
        libm::log(self)
    }
    fn llog10(self) -> f64 {
        libm::log10(self)
    }
    fn lpowf(self, n: f64) -> f64 {
        libm::pow(self, n)
    }
    fn ltanh(self) -> f64 {
        libm::tanh(self)
    }
    fn lhypot(self, y: f64) -> f64 {
        libm::hypot(self, y)
    }
}

/// Largest angle [rad] whose sine and cosine [`Libm::lsin_cos`] takes from their Taylor series
/// ([`small_sin_cos`]) rather than from libm: the robot's pitch and joint deviations, which
/// every evaluation of its right-hand side needs, stay below it in the presets' runs (pitch
/// up to 0.11 rad, joints up to 0.05 rad with the chassis, 0.23 rad on the measured motion).
pub const SMALL_ANGLE: f64 = 0.25;

/// Sine and cosine of `|x| <=` [`SMALL_ANGLE`] by their Taylor series to `x^11` and `x^12`:
/// the first omitted terms, `x^13 / 13!` and `x^14 / 14!`, are below 3e-18 and 5e-20 at the
/// largest angle, a small part of the results' last bit, and both come within one unit in the
/// last place of libm's (the same double for 97 % of the angles in the tests). The series in
/// `z = x^2` are summed in pairs of terms (Estrin's scheme), so that the evaluation waits for
/// about half as many operations one after the other as in nested form: the right-hand side
/// waits for these sines and cosines before the arm's pose, the dampers' strokes and the
/// accelerations. It takes fewer operations than libm's kernels, which serve every angle.
#[inline(always)]
fn small_sin_cos(x: f64) -> (f64, f64) {
    let z = x * x;
    let z2 = z * z;
    let z4 = z2 * z2;
    // sin x = x + x z (-1/3! + z/5! - z^2/7! + z^3/9! - z^4/11!)
    let sin_tail = (-1.0 / 6.0 + z * (1.0 / 120.0))
        + z2 * ((-1.0 / 5040.0 + z * (1.0 / 362_880.0)) + z2 * (-1.0 / 39_916_800.0));
    // cos x = 1 + z (-1/2! + z/4! - z^2/6! + z^3/8! - z^4/10! + z^5/12!)
    let cos_tail = (-0.5 + z * (1.0 / 24.0))
        + z2 * (-1.0 / 720.0 + z * (1.0 / 40_320.0))
        + z4 * (-1.0 / 3_628_800.0 + z * (1.0 / 479_001_600.0));
    (x + (x * z) * sin_tail, 1.0 + z * cos_tail)
}

/// The larger of `x` and `floor`, for a `floor` that is not NaN: `x.max(floor)`, a NaN `x` giving
/// `floor`. `f64::max` must ignore a NaN and wasm's own `max` instruction propagates one, so on
/// wasm `f64::max` is a call to `fmax`, which also keeps a loop of them from becoming vector
/// operations: there this is one comparison instead (the calls took about 4 % of the core's time
/// in wasm; with them gone from the contact loads, the step limit and the metrics' peaks, and the
/// stations' lanes vectorised, the core ran 16 % faster there). Natively `f64::max` stays:
/// a comparison there becomes a branch where an operand comes from memory, which measured 1.5 %
/// slower on the default run. The two differ only for two zeros of opposite signs, which no
/// caller meets (the contact loads, the step limit's rates and the metrics' peaks are sums with a
/// positive or +0 term, or magnitudes), so native and wasm keep the same bits.
#[inline(always)]
pub fn at_least(x: f64, floor: f64) -> f64 {
    #[cfg(target_family = "wasm")]
    return if x > floor { x } else { floor };
    #[cfg(not(target_family = "wasm"))]
    x.max(floor)
}

/// `x` rounded to `digits` significant decimal digits, as the nearest double of that decimal (so
/// that it prints short): the designer's figures, a sweep grid's values. Decimal formatting and
/// parsing are exact, the same bits on every target.
pub fn round_sig(x: f64, digits: usize) -> f64 {
    format!("{:.*e}", digits.saturating_sub(1), x)
        .parse()
        .unwrap_or(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Doubles from `a` to `b` of the same sign: their distance in units in the last place.
    fn ulps(a: f64, b: f64) -> u64 {
        assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a} {b}");
        a.to_bits().abs_diff(b.to_bits())
    }

    /// The series agrees with libm's sine and cosine to one unit in the last place over the
    /// angles it serves, both signs and the edge, and libm takes over beyond it.
    #[test]
    fn small_angles_match_libm_to_one_ulp() {
        let n = 20_000;
        let mut worst = [0u64; 2];
        let mut same = 0;
        for k in 0..=n {
            let x = SMALL_ANGLE * (2.0 * k as f64 / n as f64 - 1.0);
            let (s, c) = x.lsin_cos();
            let (ws, wc) = (libm::sin(x), libm::cos(x));
            worst[0] = worst[0].max(ulps(s, ws));
            worst[1] = worst[1].max(ulps(c, wc));
            same += usize::from(s == ws && c == wc);
        }
        assert!(worst[0] <= 1 && worst[1] <= 1, "worst {worst:?} ulp");
        // most results are the very same double
        assert!(same > n * 9 / 10, "{same} of {n} the same bits");
        assert_eq!(0.0f64.lsin_cos(), (0.0, 1.0));
        for x in [0.2501, -0.5, 1.0, 3.0, 1e3] {
            assert_eq!(x.lsin_cos(), libm::sincos(x), "{x}");
        }
        let (s, c) = f64::NAN.lsin_cos();
        assert!(s.is_nan() && c.is_nan());
    }

    /// `at_least` is `f64::max` for a floor that is not NaN, a NaN `x` included (the same on
    /// wasm, where it is a comparison: `wasm-check` runs the core there).
    #[test]
    fn at_least_is_max_with_a_floor() {
        for (x, floor) in [
            (2.0, 1.0),
            (1.0, 2.0),
            (-3.0, 0.0),
            (0.5, 0.5),
            (f64::INFINITY, 0.0),
        ] {
            assert_eq!(at_least(x, floor), x.max(floor), "{x} {floor}");
        }
        assert_eq!(at_least(f64::NAN, 0.0), 0.0);
        assert_eq!(at_least(f64::NEG_INFINITY, -1.0), -1.0);
    }
}
