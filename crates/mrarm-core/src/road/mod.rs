//! The road (docs/model.md §2): the ground profile `z_g(x)` and the envelope that a road wheel
//! of radius `r` rolls on, `z_e(x) = max_{|u|<=r} [z_g(x+u) + sqrt(r^2-u^2)] - r`.
//!
//! Rectangular protrusions use the closed form of the envelope (exact at the edges); other
//! profiles are tabulated on a grid of `dx <= 1 mm` and interpolated linearly, value and slope.

pub mod track_pad;

use crate::numerics::iso8608;
use crate::numerics::math::Libm;

use crate::budget;
use crate::error::SimResult;
use crate::numerics::table_csv::parse_numeric_csv;
use crate::scenario::{ProfileKind, Terrain};

/// One rectangular protrusion from `x0` to `x1` of height `h` [m].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    /// Leading edge [m].
    pub x0: f64,
    /// Trailing edge [m].
    pub x1: f64,
    /// Height [m].
    pub h: f64,
}

/// A tabulated profile on a uniform grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// x of the first node [m].
    pub x_lo: f64,
    /// Node spacing [m].
    pub dx: f64,
    /// Ground height at the nodes [m].
    pub ground: Vec<f64>,
    /// Envelope height at the nodes [m].
    pub envelope: Vec<f64>,
    /// Envelope slope at the nodes [-].
    pub slope: Vec<f64>,
}

/// The road under the tracks.
#[derive(Clone, Debug, PartialEq)]
pub enum Road {
    /// Rectangular protrusions on a flat road (none: flat).
    Rects(Vec<Rect>),
    /// Any other profile, tabulated.
    Grid(Grid),
}

impl Road {
    /// Builds the road for wheels of radius `r` [m] covering world x in `[x_lo, x_hi]`.
    /// `read` gives the text of a profile file named in the scenario. A tabulated road larger
    /// than [`budget::MAX_ROAD_NODES`] (or costlier than [`budget::MAX_ROAD_WORK`]) is refused,
    /// naming `radius_key`.
    pub fn build(
        t: &Terrain,
        (r, radius_key): (f64, &str),
        x_lo: f64,
        x_hi: f64,
        read: &dyn Fn(&str) -> SimResult<String>,
    ) -> SimResult<Road> {
        let rects = match t.profile {
            ProfileKind::Flat => Some(vec![]),
            ProfileKind::Step => Some(vec![Rect {
                x0: t.start,
                x1: t.start + t.length,
                h: t.height,
            }]),
            ProfileKind::Steps => Some(
                (0..t.count)
                    .map(|k| {
                        let x0 = t.start + k as f64 * t.spacing;
                        Rect {
                            x0,
                            x1: x0 + t.length,
                            h: t.height,
                        }
                    })
                    .collect(),
            ),
            _ => None,
        };
        if let Some(rects) = rects {
            return Ok(Road::Rects(rects));
        }
        let dx = (r / 20.0).min(1e-3);
        let lo = x_lo - 2.0 * r;
        let nodes = ((x_hi + 2.0 * r - lo) / dx).ceil() + 1.0;
        // the envelope searches 2 r / dx nodes around each; the random road sums its cosines
        let per_node = 2.0 * (r / dx).floor()
            + 1.0
            + if t.profile == ProfileKind::Iso8608 {
                iso8608::COMPONENTS as f64
            } else {
                0.0
            };
        let change = format!(
            "the road is {:.0} m long at dx = {dx:.1e} m: raise {radius_key} or shorten the run",
            x_hi - x_lo
        );
        budget::within(
            radius_key,
            r,
            "road nodes",
            nodes,
            budget::MAX_ROAD_NODES,
            &change,
        )?;
        budget::within(
            radius_key,
            r,
            "operations to tabulate the road",
            nodes * per_node,
            budget::MAX_ROAD_WORK,
            &change,
        )?;
        let count = nodes as usize;
        let ground: Vec<f64> = match t.profile {
            ProfileKind::Sine => (0..count)
                .map(|i| {
                    let x = lo + i as f64 * dx;
                    if x < t.start {
                        0.0
                    } else {
                        t.amplitude * (std::f64::consts::TAU * (x - t.start) / t.wavelength).lsin()
                    }
                })
                .collect(),
            ProfileKind::Iso8608 => {
                let gd0 = iso8608::class_roughness(&t.class)
                    .unwrap_or(iso8608::class_roughness("C").unwrap_or(0.0));
                iso8608::synthesize(gd0, t.seed, t.start, lo, dx, count)
            }
            _ => {
                let text = read(&t.path)?;
                let table = parse_numeric_csv(&text, &t.path)?;
                let xs = table.increasing(&t.path, "x")?;
                let zs = table.column(&t.path, "z")?;
                if xs.len() < 2 {
                    return Err(crate::error::SimError::Data {
                        file: t.path.clone(),
                        line: None,
                        message: "a road profile needs at least 2 rows of x,z".into(),
                    });
                }
                (0..count)
                    .map(|i| interp_linear(xs, zs, lo + i as f64 * dx))
                    .collect()
            }
        };
        Ok(Road::Grid(Grid::new(lo, dx, ground, r)))
    }

    /// Ground height `z_g(x)` [m].
    pub fn ground(&self, x: f64) -> f64 {
        match self {
            Road::Rects(rs) => rs
                .iter()
                .filter(|q| x >= q.x0 && x <= q.x1)
                .map(|q| q.h)
                .fold(0.0, f64::max),
            Road::Grid(g) => g.lookup(&g.ground, x),
        }
    }

    /// Envelope height [m] and slope `dz_e/dx` [-] for a wheel of radius `r` [m] centred above `x`.
    pub fn envelope(&self, x: f64, r: f64) -> (f64, f64) {
        match self {
            Road::Rects(rs) => {
                let mut best = (0.0, 0.0);
                // protrusions are in order: skip those that end before the wheel's reach
                let first = rs.partition_point(|q| q.x1 + r < x);
                for q in rs[first..].iter().take_while(|q| q.x0 - r <= x) {
                    // closest point of the plateau to the wheel centre
                    let u = if x < q.x0 {
                        q.x0 - x
                    } else if x > q.x1 {
                        q.x1 - x
                    } else {
                        0.0
                    };
                    if u.abs() >= r {
                        continue;
                    }
                    let root = (r * r - u * u).sqrt();
                    let z = q.h + root - r;
                    if z > best.0 {
                        best = (z, u / root);
                    }
                }
                best
            }
            Road::Grid(g) => (g.lookup(&g.envelope, x), g.lookup(&g.slope, x)),
        }
    }

    /// Whether the envelope of a wheel of radius `r` [m] is exactly flat at zero for every
    /// centre in `[x0, x1]` [m]: no protrusion within the wheel's reach, or every node of the
    /// tabulated envelope and slope that the interpolation reads there at zero.
    pub fn flat_between(&self, x0: f64, x1: f64, r: f64) -> bool {
        if x0.is_nan() || x1.is_nan() || x0 > x1 {
            return false;
        }
        match self {
            Road::Rects(rs) => rs.iter().all(|q| q.x1 + r < x0 || q.x0 - r > x1),
            Road::Grid(g) => {
                let last = g.envelope.len() - 1;
                let node = |x: f64| (((x - g.x_lo) / g.dx).max(0.0).floor() as usize).min(last);
                let nodes = node(x0)..=(node(x1) + 1).min(last);
                g.envelope[nodes.clone()].iter().all(|&z| z == 0.0)
                    && g.slope[nodes].iter().all(|&m| m == 0.0)
            }
        }
    }
}

impl Grid {
    /// Tabulates the envelope of `ground` for radius `r` by a direct search over the nodes.
    fn new(x_lo: f64, dx: f64, ground: Vec<f64>, r: f64) -> Grid {
        let n = ground.len();
        let m = (r / dx).floor() as isize;
        let arc: Vec<f64> = (-m..=m)
            .map(|j| (r * r - (j as f64 * dx).powi(2)).max(0.0).sqrt() - r)
            .collect();
        let envelope: Vec<f64> = (0..n as isize)
            .map(|i| {
                let mut best = f64::NEG_INFINITY;
                for (k, j) in (-m..=m).enumerate() {
                    let idx = (i + j).clamp(0, n as isize - 1) as usize;
                    best = best.max(ground[idx] + arc[k]);
                }
                best
            })
            .collect();
        let slope: Vec<f64> = (0..n)
            .map(|i| {
                let a = envelope[i.saturating_sub(1)];
                let b = envelope[(i + 1).min(n - 1)];
                let span = ((i + 1).min(n - 1) - i.saturating_sub(1)) as f64 * dx;
                if span > 0.0 {
                    (b - a) / span
                } else {
                    0.0
                }
            })
            .collect();
        Grid {
            x_lo,
            dx,
            ground,
            envelope,
            slope,
        }
    }

    /// Linear interpolation in a node array, constant beyond the ends.
    fn lookup(&self, values: &[f64], x: f64) -> f64 {
        let s = (x - self.x_lo) / self.dx;
        if s <= 0.0 {
            return values[0];
        }
        let i = s.floor() as usize;
        if i + 1 >= values.len() {
            return values[values.len() - 1];
        }
        let f = s - i as f64;
        values[i] * (1.0 - f) + values[i + 1] * f
    }
}

/// Linear interpolation of `(xs, zs)` at `x`, constant beyond the ends (`xs` increasing).
pub fn interp_linear(xs: &[f64], zs: &[f64], x: f64) -> f64 {
    if x <= xs[0] {
        return zs[0];
    }
    let last = xs.len() - 1;
    if x >= xs[last] {
        return zs[last];
    }
    let i = xs.partition_point(|&v| v <= x) - 1;
    let f = (x - xs[i]) / (xs[i + 1] - xs[i]);
    zs[i] + f * (zs[i + 1] - zs[i])
}
