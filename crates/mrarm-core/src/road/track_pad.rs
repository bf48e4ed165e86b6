//! The road as a track station feels it (docs/model.md §3, "Track contact"; docs/model.md,
//! "Track contact").
//!
//! A road wheel of radius `r` rests on the track's belt, and the belt's pad under it rests on the
//! ground. The pad, of length `l_p`, is flat and carries the station's load on a uniform bed of
//! contact springs and dampers (the continuous radial spring of tracked-vehicle ride models, in its
//! simplest, linear form). Its vertical position follows the wheel, and where the pad meets a step
//! the belt is rounded by the wheel, so each element of the bed sees the wheel's envelope `z_e`.
//! The station's contact deflection is then the envelope averaged over the pad,
//!
//! `z_p(x) = (1 / l_p) * integral_{x - l_p/2}^{x + l_p/2} z_e(u) du`,
//! `z_p'(x) = (z_e(x + l_p/2) - z_e(x - l_p/2)) / l_p`,
//!
//! which is continuous with a continuous slope: the contact force has no jump when a station meets
//! a step, and its slope is bounded by `height / l_p`. `l_p = 0` is the rigid wheel on the
//! envelope. The pad stays level (it does not tilt on the step) and its load is the sum over the
//! bed, clamped at zero as a whole; the belt's tension is left out.

use crate::budget;
use crate::error::SimResult;
use crate::road::Road;

/// Above this contact slope [-] the horizontal contact force (about `F_z` times the slope) would
/// exceed the vertical one, which the constant-speed model with vertical contact leaves out.
pub const MAX_CONTACT_SLOPE: f64 = 1.0;

/// Node spacing of the pad's table at most [m].
const DX_MAX: f64 = 1e-3;

/// The road under a track station: the wheel's envelope averaged over the pad.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackPad {
    /// Wheel radius `r` [m].
    pub radius: f64,
    /// Pad length `l_p` [m]; 0 is the rigid wheel.
    pub length: f64,
    /// Largest contact slope along the road [-], sampled on the table's nodes.
    pub max_slope: f64,
    x_lo: f64,
    /// Index of the first tabulated node (the nodes before it, on flat road, are exactly zero).
    first: usize,
    dx: f64,
    /// `1 / dx` [1/m]: evaluations multiply rather than divide.
    inv_dx: f64,
    /// The cubic Hermite interpolant of each panel between two nodes, by its coefficients in the
    /// panel's fraction `f`: `z = c0 + f (c1 + f (c2 + f c3))` [m] (`c1` is the slope at the left
    /// node times `dx`). One evaluation reads one panel's four, from one cache line, and takes
    /// Horner's six operations where the Hermite basis takes about twenty.
    panels: Vec<[f64; 4]>,
    /// Height [m] and slope times `dx` [m] of the first and the last node, held beyond the table.
    ends: [[f64; 2]; 2],
}

impl TrackPad {
    /// Tabulates the pad's profile over world x in `[x_lo, x_hi]` for wheels of radius `r` and a
    /// pad of length `pad` [m] (0: the rigid wheel, which is evaluated exactly and sampled only
    /// for its largest slope). A table larger than [`budget::MAX_ROAD_NODES`] is refused, naming
    /// `pad_key`.
    pub fn build(
        road: &Road,
        r: f64,
        (pad, pad_key): (f64, &str),
        x_lo: f64,
        x_hi: f64,
    ) -> SimResult<TrackPad> {
        // half a pad is a whole number of nodes
        let half = if pad > 0.0 {
            (pad / (2.0 * DX_MAX.min(r / 20.0))).ceil().max(1.0)
        } else {
            0.0
        };
        let dx = if pad > 0.0 {
            pad / (2.0 * half)
        } else {
            DX_MAX.min(r / 20.0)
        };
        let lo = x_lo - pad;
        let nodes = ((x_hi + pad - lo) / dx).ceil() + 1.0;
        budget::within(
            pad_key,
            pad,
            "track-pad table nodes",
            nodes,
            budget::MAX_ROAD_NODES,
            &format!(
                "the road is {:.0} m long at dx = {dx:.1e} m: lengthen {pad_key} or shorten the run",
                x_hi - x_lo
            ),
        )?;
        let n = nodes as usize;
        let at = |i: usize| road.envelope(lo + i as f64 * dx, r);
        let steepest =
            |slopes: &mut dyn Iterator<Item = f64>| slopes.fold(0.0, |m: f64, s| m.max(s.abs()));
        if pad <= 0.0 {
            // the rigid wheel is evaluated exactly: only its steepest slope is sampled
            return Ok(TrackPad {
                radius: r,
                length: pad,
                max_slope: steepest(&mut (0..n).map(|i| at(i).1)),
                x_lo: lo,
                first: 0,
                dx,
                inv_dx: 1.0 / dx,
                panels: Vec::new(),
                ends: [[0.0; 2]; 2],
            });
        }
        // on rectangular protrusions, only the stretch within the pads' reach of one is
        // tabulated, at the same nodes: the rest is exactly zero, the value held beyond the table
        let (first, n) = tabulated(road, r, lo, dx, n, half as usize);
        let at = |i: usize| road.envelope(lo + (first + i) as f64 * dx, r);
        let envelope: Vec<(f64, f64)> = (0..n).map(at).collect();
        // each panel's integral by Simpson's rule, with the envelope at its midpoint
        let mid: Vec<f64> = (0..n.saturating_sub(1))
            .map(|i| road.envelope(lo + ((first + i) as f64 + 0.5) * dx, r).0)
            .collect();
        let (height, slope) = average(&envelope, &mid, half as usize, dx);
        let nodes: Vec<[f64; 2]> = height
            .iter()
            .zip(&slope)
            .map(|(&z, &m)| [z, m * dx])
            .collect();
        Ok(TrackPad {
            radius: r,
            length: pad,
            max_slope: steepest(&mut slope.iter().copied()),
            x_lo: lo,
            first,
            dx,
            inv_dx: 1.0 / dx,
            panels: nodes.windows(2).map(|w| hermite(w[0], w[1])).collect(),
            ends: [nodes[0], nodes[n - 1]],
        })
    }

    /// Contact height [m] and slope `dz/dx` [-] of a station centred above world `x` [m]: the
    /// table's cubic Hermite interpolant and its derivative.
    #[inline(always)]
    pub fn at(&self, road: &Road, x: f64) -> (f64, f64) {
        if self.length <= 0.0 {
            return self.rigid(road, x);
        }
        let s = (x - self.x_lo) * self.inv_dx;
        if s > 0.0 {
            // s > 0: truncation is the floor (and needs no call to libm's floor); the signed
            // conversion is the processor's own, the unsigned one needs a range fix-up
            let i = s as i64 as usize;
            if let Some(&[c0, c1, c2, c3]) = self.panels.get(i.wrapping_sub(self.first)) {
                let f = s - i as f64;
                let z = c0 + f * (c1 + f * (c2 + f * c3));
                let dz = c1 + f * (2.0 * c2 + f * (3.0 * c3));
                return (z, dz * self.inv_dx);
            }
        }
        // beyond the table (or NaN) the nearest end holds
        let [z, m] = self.ends[usize::from(s > self.first as f64)];
        (z, m * self.inv_dx)
    }

    /// Whether a station centred anywhere in `[x0, x1]` [m] feels the road exactly level: the
    /// same height with zero slope from every panel it crosses (or the held end beyond the
    /// table), or, for the rigid wheel, no protrusion within its reach. A tilted or curved
    /// stretch, however slight, is not level.
    pub fn level_between(&self, road: &Road, x0: f64, x1: f64) -> bool {
        if self.length <= 0.0 {
            return road.flat_between(x0, x1, self.radius);
        }
        let (s0, s1) = (
            (x0 - self.x_lo) * self.inv_dx,
            (x1 - self.x_lo) * self.inv_dx,
        );
        if s0.is_nan() || s1.is_nan() || s0 > s1 || self.panels.is_empty() {
            return false;
        }
        let last = self.panels.len() - 1;
        let index = |s: f64| {
            (s.max(0.0) as i64 as usize)
                .saturating_sub(self.first)
                .min(last)
        };
        // the panels that [s0, s1] reaches, then the ends it reaches beyond them
        let height = self.panels[index(s0)][0];
        let flat =
            |&[c0, c1, c2, c3]: &[f64; 4]| c0 == height && c1 == 0.0 && c2 == 0.0 && c3 == 0.0;
        let held = |[z, m]: [f64; 2]| z == height && m == 0.0;
        self.panels[index(s0)..=index(s1)].iter().all(flat)
            && (s0 > self.first as f64 || held(self.ends[0]))
            && (s1 < (self.first + last + 1) as f64 || held(self.ends[1]))
    }

    /// The rigid wheel's envelope, out of line: the table's evaluation is inlined into the
    /// right-hand side's loop over the stations.
    #[inline(never)]
    fn rigid(&self, road: &Road, x: f64) -> (f64, f64) {
        road.envelope(x, self.radius)
    }
}

/// The first of the table's `n` nodes (from `lo`, `dx` apart) worth tabulating and how many:
/// on rectangular protrusions, those within reach of one (the wheel's radius, then twice the
/// pad's half of `half` nodes, for the moving average and its held ends, and two more), since
/// the envelope, its integral's increments and so every average beyond are exactly zero; on a
/// tabulated road, all of them.
fn tabulated(road: &Road, r: f64, lo: f64, dx: f64, n: usize, half: usize) -> (usize, usize) {
    let Road::Rects(rects) = road else {
        return (0, n);
    };
    if rects.is_empty() {
        return (0, n.min(2));
    }
    let reach_lo = rects.iter().map(|q| q.x0).fold(f64::INFINITY, f64::min) - r;
    let reach_hi = rects.iter().map(|q| q.x1).fold(f64::NEG_INFINITY, f64::max) + r;
    let node = |x: f64| ((x - lo) / dx).floor().clamp(0.0, (n - 1) as f64) as usize;
    let margin = 2 * half + 2;
    let first = node(reach_lo)
        .saturating_sub(margin)
        .min(n.saturating_sub(2));
    let last = (node(reach_hi) + 1 + margin).min(n - 1);
    (
        first,
        (last + 1).saturating_sub(first).max(2).min(n - first),
    )
}

/// The coefficients in the fraction `f` of the cubic Hermite interpolant between nodes `a` and `b`,
/// each a height [m] and a slope times the spacing [m].
fn hermite([z0, m0]: [f64; 2], [z1, m1]: [f64; 2]) -> [f64; 4] {
    [
        z0,
        m0,
        3.0 * (z1 - z0) - 2.0 * m0 - m1,
        2.0 * (z0 - z1) + m0 + m1,
    ]
}

/// The moving average of the envelope over `2 half` nodes (prefix integral of Simpson panels,
/// `mid` holding the envelope at the panels' midpoints) and its exact slope; the ends, where the
/// pad would reach beyond the table, hold the nearest value.
fn average(envelope: &[(f64, f64)], mid: &[f64], half: usize, dx: f64) -> (Vec<f64>, Vec<f64>) {
    let n = envelope.len();
    let mut integral = vec![0.0; n];
    for i in 1..n {
        integral[i] =
            integral[i - 1] + dx / 6.0 * (envelope[i - 1].0 + 4.0 * mid[i - 1] + envelope[i].0);
    }
    let span = 2.0 * half as f64 * dx;
    let at = |i: usize| {
        let i = i.clamp(half, n.saturating_sub(half + 1).max(half));
        if i + half >= n {
            return (envelope[n - 1].0, 0.0);
        }
        (
            (integral[i + half] - integral[i - half]) / span,
            (envelope[i + half].0 - envelope[i - half].0) / span,
        )
    };
    (0..n).map(at).unzip()
}
