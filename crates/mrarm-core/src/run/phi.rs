//! The matrix exponential `e^A` and the first phi-function `phi1(A) = sum_k A^k / (k + 1)!` of a
//! small dense matrix, for the exponential step ([`crate::run::exponential`]): `y' = J y + c`
//! advances exactly by `y(t + h) = y + h phi1(h J) y'(t)`.
//!
//! Method (Higham, "Functions of Matrices", 2008, sections 10.3 and 10.7.4): the matrix is
//! balanced by a diagonal similarity of powers of two (exact in floating point; Parlett and
//! Reinsch 1969), scaled by `2^-s` until its 1-norm is at most [`TAYLOR_NORM`], summed by its
//! Taylor series to degree [`TAYLOR_DEGREE`] (Paterson and Stockmeyer's grouping, 1973: seven
//! products instead of thirteen), and squared back: `e^(2B) = (e^B)^2`,
//! `phi1(2B) = (e^B + I) phi1(B) / 2`. With `||B|| <= 1/2` the first term left out is below
//! `0.5^14 / 15! = 5e-17` of the sum's leading term.
//!
//! The products are plain loops in a fixed order (no BLAS, no fused multiply-add), so that the
//! step gives the same bits on every machine and in wasm.

/// Largest 1-norm of the scaled matrix that the Taylor series sums [-].
pub const TAYLOR_NORM: f64 = 0.5;

/// Degree of the Taylor polynomial of `phi1` [-]: `phi1(B) = sum_{k=0}^{13} B^k / (k + 1)!`.
pub const TAYLOR_DEGREE: usize = 13;

/// Most doublings of the scaling: a matrix whose balanced norm needs more is not a model's
/// (`2^60 / 2` is far beyond any step's `h |lambda|`).
const MAX_SQUARINGS: i32 = 60;

/// The row lengths a [`Square`] may have: multiples of four up to the longest state vector.
pub const STRIDES: [usize; 5] = [8, 16, 24, 32, MAX_STRIDE];

/// [`crate::state::MAX_STATES`] rounded up to a multiple of four.
pub const MAX_STRIDE: usize = crate::state::MAX_STATES.div_ceil(4) * 4;

/// A square matrix of at most [`MAX_STRIDE`] rows, row-major, each row padded with zeros to the
/// first of [`STRIDES`] that holds it: a product then sums rows of a fixed length, which the
/// compiler keeps in vector registers.
#[derive(Clone, Debug, PartialEq)]
pub struct Square {
    /// Rows and columns.
    pub n: usize,
    /// Length of a stored row (`n` and its padding).
    pub stride: usize,
    /// Entry `(i, j)` at `i * stride + j`; the padding is zero.
    pub a: Vec<f64>,
}

impl Square {
    /// The `n x n` zero matrix (`n` at most [`MAX_STRIDE`]).
    pub fn zeros(n: usize) -> Square {
        let stride = STRIDES
            .into_iter()
            .find(|&s| s >= n)
            .expect("a matrix of at most MAX_STRIDE rows");
        Square {
            n,
            stride,
            a: vec![0.0; n * stride],
        }
    }

    /// The `n x n` identity times `x`.
    pub fn identity(n: usize, x: f64) -> Square {
        let mut m = Square::zeros(n);
        for i in 0..n {
            m.set(i, i, x);
        }
        m
    }

    /// The matrix of `rows`, `n` entries each, one after the other.
    pub fn from_rows(n: usize, rows: &[f64]) -> Square {
        let mut m = Square::zeros(n);
        for (k, v) in rows.iter().enumerate() {
            m.set(k / n, k % n, *v);
        }
        m
    }

    /// Entry `(i, j)`.
    pub fn at(&self, i: usize, j: usize) -> f64 {
        self.a[i * self.stride + j]
    }

    /// Sets entry `(i, j)`.
    pub fn set(&mut self, i: usize, j: usize, v: f64) {
        self.a[i * self.stride + j] = v;
    }

    /// `self * other`: each row of the product a sum of `other`'s rows, term by term in the
    /// order of the columns (the same bits everywhere).
    pub fn mul(&self, other: &Square) -> Square {
        let mut out = Square::zeros(self.n);
        match self.stride {
            8 => mul_rows::<8>(self, other, &mut out),
            16 => mul_rows::<16>(self, other, &mut out),
            24 => mul_rows::<24>(self, other, &mut out),
            32 => mul_rows::<32>(self, other, &mut out),
            _ => mul_rows::<MAX_STRIDE>(self, other, &mut out),
        }
        out
    }

    /// `self * x + other * y`.
    fn combine(&self, x: f64, other: &Square, y: f64) -> Square {
        Square {
            a: self
                .a
                .iter()
                .zip(&other.a)
                .map(|(a, b)| a * x + b * y)
                .collect(),
            ..*self
        }
    }

    /// `self + x I`.
    fn plus_identity(&self, x: f64) -> Square {
        let mut m = self.clone();
        for i in 0..self.n {
            m.set(i, i, m.at(i, i) + x);
        }
        m
    }

    /// Largest column sum of absolute values.
    fn one_norm(&self) -> f64 {
        let n = self.n;
        (0..n)
            .map(|j| (0..n).map(|i| self.at(i, j).abs()).sum::<f64>())
            .fold(0.0, f64::max)
    }
}

/// `out = l * r` for rows of `P` entries (`P` the stride of all three).
#[inline(always)]
fn mul_rows<const P: usize>(l: &Square, r: &Square, out: &mut Square) {
    for (row, lhs) in out.a.chunks_exact_mut(P).zip(l.a.chunks_exact(P)) {
        let mut acc = [0.0; P];
        for (&x, rhs) in lhs[..l.n].iter().zip(r.a.chunks_exact(P)) {
            for (a, b) in acc.iter_mut().zip(rhs) {
                *a += x * b;
            }
        }
        row.copy_from_slice(&acc);
    }
}

/// `(e^A, phi1(A))` of `a`; `None` when `a` or the result has a non-finite entry.
pub fn exp_phi1(a: &Square) -> Option<(Square, Square)> {
    let (e, p) = scaled_and_squared(a, true)?;
    Some((e?, p))
}

/// `phi1(A)` of `a`, as [`exp_phi1`] gives it, without the last squaring of `e^A`, which only
/// `e^A` needs (one of the 11 products on the default robot); `None` when `a` or the result has
/// a non-finite entry.
pub fn phi1(a: &Square) -> Option<Square> {
    scaled_and_squared(a, false).map(|(_, p)| p)
}

/// `phi1(A)`, and `e^A` with `exponential` (else `None`), by balancing, scaling, the Taylor
/// series and squaring: `phi1(2X) = (e^X + I) phi1(X) / 2`, `e^(2X) = (e^X)^2`.
fn scaled_and_squared(a: &Square, exponential: bool) -> Option<(Option<Square>, Square)> {
    let n = a.n;
    if a.a.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let d = balance(a);
    let mut b = Square::zeros(n);
    for i in 0..n {
        for j in 0..n {
            b.set(i, j, a.at(i, j) * d[j] / d[i]);
        }
    }
    let norm = b.one_norm();
    let mut s = 0;
    while norm / 2f64.powi(s) > TAYLOR_NORM && s < MAX_SQUARINGS {
        s += 1;
    }
    let scale = 2f64.powi(-s);
    b.a.iter_mut().for_each(|v| *v *= scale);
    let mut p = taylor_phi1(&b);
    let mut e = b.mul(&p).plus_identity(1.0);
    for k in 0..s {
        p = e.plus_identity(1.0).mul(&p).combine(0.5, &p, 0.0);
        if exponential || k + 1 < s {
            e = e.mul(&e);
        }
    }
    // undo the balancing: f(A) = D f(B) D^-1
    let undo = |x: &mut Square| {
        for i in 0..n {
            for j in 0..n {
                x.set(i, j, x.at(i, j) * d[i] / d[j]);
            }
        }
    };
    undo(&mut p);
    // entries near the largest float can overflow in the sums and the squarings
    let finite = |x: &Square| x.a.iter().all(|v| v.is_finite());
    let e = exponential.then(|| {
        undo(&mut e);
        e
    });
    (finite(&p) && e.as_ref().is_none_or(finite)).then_some((e, p))
}

/// `sum_{k=0}^{13} B^k / (k + 1)!` grouped in powers of `B^4` (Paterson-Stockmeyer):
/// `c(0..4) + B^4 (c(4..8) + B^4 (c(8..12) + B^4 c(12..14)))`, each `c(i..j)` a polynomial in
/// `B, B^2, B^3`.
fn taylor_phi1(b: &Square) -> Square {
    let n = b.n;
    let coef = |k: usize| 1.0 / factorial(k + 1);
    let b2 = b.mul(b);
    let b3 = b2.mul(b);
    let b4 = b3.mul(b);
    let powers = [b, &b2, &b3];
    // c(i..j) = sum_{k=i}^{j-1} coef(k) B^(k-i)
    let block = |i: usize, j: usize| {
        let mut m = Square::identity(n, coef(i));
        for k in i + 1..j {
            m = m.combine(1.0, powers[k - i - 1], coef(k));
        }
        m
    };
    let mut p = block(12, TAYLOR_DEGREE + 1);
    for i in [8, 4, 0] {
        p = b4.mul(&p).combine(1.0, &block(i, i + 4), 1.0);
    }
    p
}

/// `k!` as a float.
fn factorial(k: usize) -> f64 {
    (1..=k).map(|i| i as f64).product()
}

/// The diagonal `d` (powers of two) that balances `a`: `D^-1 A D` has rows and columns of like
/// 1-norms off the diagonal. A row or column that is zero off the diagonal keeps its scale.
fn balance(a: &Square) -> Vec<f64> {
    let n = a.n;
    let mut d = vec![1.0; n];
    let mut b = a.clone();
    for _sweep in 0..32 {
        let mut done = true;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in 0..n {
                if j != i {
                    c += b.at(j, i).abs();
                    r += b.at(i, j).abs();
                }
            }
            if c == 0.0 || r == 0.0 || !(c + r).is_finite() {
                continue;
            }
            let (sum, mut f) = (c + r, 1.0);
            while c < r / 2.0 {
                c *= 2.0;
                r /= 2.0;
                f *= 2.0;
            }
            while c >= r * 2.0 {
                c /= 2.0;
                r *= 2.0;
                f /= 2.0;
            }
            if c + r < 0.95 * sum {
                done = false;
                d[i] *= f;
                for j in 0..n {
                    b.set(j, i, b.at(j, i) * f);
                    b.set(i, j, b.at(i, j) / f);
                }
            }
        }
        if done {
            break;
        }
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::math::Libm;

    fn square(n: usize, rows: &[f64]) -> Square {
        Square::from_rows(n, rows)
    }

    /// The entries of `m`, row by row, without the padding.
    fn entries(m: &Square) -> Vec<f64> {
        (0..m.n * m.n).map(|k| m.at(k / m.n, k % m.n)).collect()
    }

    /// A lightly damped oscillator `x'' = -w^2 x - 2 z w x'` (the default elbow damper's
    /// pre-yield spring over a 2 ms step), whose exponential is known in closed form, with its
    /// entries as badly scaled as a stiff spring's are in the model.
    #[test]
    fn a_damped_oscillator_matches_its_closed_form() {
        let (w, z, h) = (385.0f64, 0.003, 2e-3);
        let a = square(2, &[0.0, h, -w * w * h, -2.0 * z * w * h]);
        let (e, p) = exp_phi1(&a).unwrap();
        // phi1 alone is the same, to the bit
        assert_eq!(phi1(&a).unwrap(), p);
        // with s = z w, wd = w sqrt(1 - z^2):
        // e^(At) = e^(-s t) [[cos + s/wd sin, sin/wd], [-w^2/wd sin, cos - s/wd sin]]
        let (s, wd) = (z * w, w * (1.0 - z * z).sqrt());
        let ((sn, c), g) = ((wd * h).lsin_cos(), (-s * h).lexp());
        let want = [
            g * (c + s / wd * sn),
            g * sn / wd,
            -g * w * w / wd * sn,
            g * (c - s / wd * sn),
        ];
        for (k, want) in want.into_iter().enumerate() {
            let got = entries(&e)[k];
            assert!(
                (got - want).abs() <= 1e-13 * want.abs().max(1.0),
                "{k}: {got} {want}"
            );
        }
        // phi1(A) A = e^A - I (A is invertible here)
        let lhs = p.mul(&a);
        let rhs = e.plus_identity(-1.0);
        let (lhs, rhs) = (entries(&lhs), entries(&rhs));
        for k in 0..4 {
            assert!((lhs[k] - rhs[k]).abs() <= 1e-13 * rhs[k].abs().max(1e-3));
        }
    }

    /// A state nothing depends on (a zero column, as a damper's absorbed energy) and a nilpotent
    /// part: `phi1` of `[[0, 1], [0, 0]]` is `[[1, 1/2], [0, 1]]`; a fast decay
    /// `phi1(x) = (e^x - 1) / x`.
    #[test]
    fn singular_and_fast_matrices_have_their_phi1() {
        let (e, p) = exp_phi1(&square(2, &[0.0, 1.0, 0.0, 0.0])).unwrap();
        assert_eq!(entries(&e), vec![1.0, 1.0, 0.0, 1.0]);
        let want = [1.0, 0.5, 0.0, 1.0];
        for k in 0..4 {
            assert!((entries(&p)[k] - want[k]).abs() < 1e-15, "{:?}", p.a);
        }
        let x = -40.0f64;
        let (e, p) = exp_phi1(&square(1, &[x])).unwrap();
        assert!((e.at(0, 0) - x.lexp()).abs() < 1e-15);
        assert!((p.at(0, 0) - (x.lexp() - 1.0) / x).abs() < 1e-15);
        assert!(exp_phi1(&square(1, &[f64::NAN])).is_none());
    }

    /// The padded product is the plain one, for every stride.
    #[test]
    fn the_product_is_the_plain_product() {
        for n in [1, 3, 8, 9, 22, 33, MAX_STRIDE] {
            let value = |i: usize, j: usize| ((i * 7 + j * 3) % 11) as f64 - 5.0;
            let mut a = Square::zeros(n);
            let mut b = Square::zeros(n);
            for i in 0..n {
                for j in 0..n {
                    a.set(i, j, value(i, j));
                    b.set(i, j, value(j, i + 1));
                }
            }
            let c = a.mul(&b);
            for i in 0..n {
                for j in 0..n {
                    let want: f64 = (0..n).map(|k| a.at(i, k) * b.at(k, j)).sum();
                    assert_eq!(c.at(i, j), want, "{n}: ({i}, {j})");
                }
            }
            assert!(c.a.len() == n * c.stride && c.stride >= n);
        }
    }

    /// The Taylor grouping sums the same series as term by term.
    #[test]
    fn the_grouped_series_is_the_series() {
        let b = square(3, &[0.1, -0.2, 0.05, 0.3, -0.1, 0.2, -0.15, 0.1, 0.2]);
        let grouped = taylor_phi1(&b);
        let mut sum = Square::zeros(3);
        let mut power = Square::identity(3, 1.0);
        for k in 0..=TAYLOR_DEGREE {
            sum = sum.combine(1.0, &power, 1.0 / factorial(k + 1));
            power = power.mul(&b);
        }
        for k in 0..9 {
            assert!(
                (entries(&grouped)[k] - entries(&sum)[k]).abs() < 1e-15,
                "{k}"
            );
        }
    }
}
