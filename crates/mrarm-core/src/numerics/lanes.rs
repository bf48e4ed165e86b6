//! Loops over arrays of doubles in groups of [`LANES`] indices, which the compiler turns into
//! vector operations: RK4's stage sums, the long step's interpolant, the stations' forces. Each
//! index's arithmetic is the same as in a plain loop, so the bits are too (no operation is fused
//! or reordered across indices).

/// Lanes of a vector [-]: four doubles, AVX's width (two such operations on wasm's SIMD).
pub(crate) const LANES: usize = 4;

/// Calls `f` on `0..n` and on the indices past it up to the next multiple of [`LANES`] (or to
/// `len`, the arrays' length, if that comes first), [`LANES`] indices at a time and then one at
/// a time, so that the compiler turns each group into one vector operation.
#[inline(always)]
pub(crate) fn by_lanes(n: usize, len: usize, mut f: impl FnMut(usize)) {
    let m = (n.div_ceil(LANES) * LANES).min(len);
    let whole = m / LANES * LANES;
    for base in (0..whole).step_by(LANES) {
        for lane in 0..LANES {
            f(base + lane);
        }
    }
    for i in whole..m {
        f(i);
    }
}
