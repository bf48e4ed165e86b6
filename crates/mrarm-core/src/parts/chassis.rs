//! The tracked chassis in the pitch plane (docs/model.md §3): hull heave `z` and pitch `theta`
//! at the hull's centre of gravity O, one unsprung mass per road-wheel station, suspension springs
//! and dampers, and unilateral track/ground contact.
//!
//! All coordinates are deviations from the static equilibrium, which is solved at model build.
//! In one-way coupling the arm's masses sit rigidly at their nominal places, so the hull is a
//! rigid body with mass `M`, CG offset `c` from O and inertia `J_O` about O:
//! `M z'' + M (Rc)_x theta'' = sum F_i - M g + M theta'^2 (Rc)_z`,
//! `M (Rc)_x z'' + J_O theta'' = sum a_i cos(theta) F_i - M g (Rc)_x`,
//! where `F_i = S_i + F_si` is the total suspension force of station i (static part `S_i`).

use crate::error::{SimError, SimResult};
use crate::parts::arm::{ArmModel, G};
use crate::scenario::Chassis;
use crate::state::MAX_WHEELS;

/// Largest share of the pitch inertia about O that the arm's masses may have before a one-way run
/// with a simulated chassis warns [-]. Measured on the default robot with the whole chassis scaled
/// (`mrarm report coupling`, docs/model.md "Coupling"): one-way overstates rms |dC| by 9 % at a
/// share of 0.7 %, 25 % at 2.4 % and about 6 times at the default's 43 %.
pub const ONE_WAY_SHARE_LIMIT: f64 = 0.01;

/// Static loads with unilateral contact (an active set). Rigid hull, small angles; with the hull
/// sunk by `s` and pitched by `p` from the pose where every suspension spring and contact is at
/// its free length, station i is pushed down by `d_i = s + a_i p`. A station touches when
/// `k_s d_i + m_w g > 0`; then its wheel sits at `w_i = (k_s d_i + m_w g) / (k_s + k_t)` and its
/// suspension carries `S_i = k_eq d_i - m_w g k_s / (k_s + k_t)` (`k_eq` the series stiffness);
/// a lifted station's wheel hangs on its spring (`S_i = -m_w g`) with clearance
/// `-(d_i + m_w g / k_s)`. The hull's balance `sum S_i = M g`, `sum a_i S_i = g sum m_k x_k` is
/// solved for `s`, `p` on the set of touching stations, which is updated until it is consistent.
/// With every station touching this is the familiar `S_i = alpha + beta a_i`.
/// Returns `(S_i, clearance_i)`; refuses a robot whose centre of gravity lies outside the support.
fn static_loads(c: &Chassis, total_mass: f64, mx: f64) -> SimResult<(Vec<f64>, Vec<f64>)> {
    let a = &c.wheel_x;
    let x_cg = mx / total_mass;
    let lo = a.iter().cloned().fold(f64::MAX, f64::min);
    let hi = a.iter().cloned().fold(f64::MIN, f64::max);
    let tol = 1e-9 * (hi - lo).max(1e-3);
    let refuse = || {
        SimError::Physics {
        message: format!(
            "no static equilibrium, the robot would tip over: the combined centre of gravity of hull and arm lies at x = {x_cg:.3} m \
             (hull frame, from the hull's CG), outside its support between the rearmost station at {lo} m and the \
             foremost at {hi} m (chassis.wheel_x); move the arm's masses (arm.*, chassis.hinge) or the stations"
        ),
    }
    };
    if x_cg < lo - tol || x_cg > hi + tol {
        return Err(refuse());
    }
    let (ks, kt, mw) = (c.suspension_stiffness, c.track_stiffness, c.wheel_mass * G);
    let keq = ks * kt / (ks + kt);
    let off = mw * ks / (ks + kt);
    let (f, m) = (total_mass * G, G * mx);
    let mut touching = vec![true; a.len()];
    for _ in 0..=2 * a.len() {
        // sum over touching of keq (s + a_i p) - off, plus -mw per lifted station
        let (mut n, mut sa, mut saa, mut r1, mut r2) = (0.0, 0.0, 0.0, f, m);
        for (i, &ai) in a.iter().enumerate() {
            if touching[i] {
                n += keq;
                sa += keq * ai;
                saa += keq * ai * ai;
                r1 += off;
                r2 += off * ai;
            } else {
                r1 += mw;
                r2 += mw * ai;
            }
        }
        let det = n * saa - sa * sa;
        if det.abs() <= 1e-12 * n * saa.max(1e-300) {
            // one station (or stations at one place) left: the CG sits over it
            return Err(refuse());
        }
        let sink = (saa * r1 - sa * r2) / det;
        let pitch = (n * r2 - sa * r1) / det;
        let d: Vec<f64> = a.iter().map(|ai| sink + ai * pitch).collect();
        let now: Vec<bool> = d.iter().map(|di| ks * di + mw > 0.0).collect();
        if now == touching {
            let loads = d
                .iter()
                .zip(&touching)
                .map(|(di, t)| if *t { keq * di - off } else { -mw })
                .collect();
            let gap = d
                .iter()
                .zip(&touching)
                .map(|(di, t)| if *t { 0.0 } else { -(di + mw / ks) })
                .collect();
            return Ok((loads, gap));
        }
        touching = now;
    }
    Err(refuse())
}

/// Constant parameters of the chassis and its static equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub struct ChassisModel {
    /// Number of road-wheel stations.
    count: usize,
    /// Road-wheel radius [m].
    pub wheel_radius: f64,
    /// Unsprung mass per station [kg].
    pub wheel_mass: f64,
    /// Its reciprocal [1/kg]: the right-hand side multiplies rather than divides.
    pub inv_wheel_mass: f64,
    /// Suspension stiffness [N/m].
    pub k_s: f64,
    /// Suspension damping [N s/m].
    pub c_s: f64,
    /// Contact stiffness [N/m].
    pub k_t: f64,
    /// Contact damping [N s/m].
    pub c_t: f64,
    /// Hull mass without the arm [kg].
    pub hull_mass: f64,
    /// Hull pitch inertia about O without the arm [kg m^2].
    pub hull_inertia: f64,
    /// Mass of hull and arm together [kg].
    pub total_mass: f64,
    /// CG of hull and (nominal) arm in the hull frame, from O [m].
    pub cg_offset: [f64; 2],
    /// Pitch inertia of hull and nominal arm about O [kg m^2].
    pub inertia_o: f64,
    /// Hinge A in the hull frame [m].
    pub hinge: [f64; 2],
    /// Forward speed [m/s].
    pub speed: f64,
    /// The per-station values in arrays padded with zeros: the right-hand side reads them whole,
    /// everything else through [`ChassisModel::stations`] and its siblings.
    pub lanes: StationLanes,
}

/// [`ChassisModel`]'s per-station values in fixed arrays, zero past the last station (their one
/// store): the right-hand side works on whole groups of [`crate::numerics::lanes::LANES`] stations,
/// which the compiler turns into vector operations.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StationLanes {
    /// Station offsets `a_i` [m].
    pub a: [f64; MAX_WHEELS],
    /// Static suspension forces `S_i` [N].
    pub suspension_static: [f64; MAX_WHEELS],
    /// Static contact loads `W_i = S_i + m_w g` [N]; 0 for a station that lifts off.
    pub contact_static: [f64; MAX_WHEELS],
    /// Static clearances between a lifted station's wheel and the ground [m] (0 where it
    /// touches): the wheel must move down this far before the contact pushes.
    pub gap: [f64; MAX_WHEELS],
}

impl StationLanes {
    fn of(
        stations: &[f64],
        suspension_static: &[f64],
        contact_static: &[f64],
        gap: &[f64],
    ) -> Self {
        let pad = |v: &[f64]| {
            let mut a = [0.0; MAX_WHEELS];
            a[..v.len()].copy_from_slice(v);
            a
        };
        StationLanes {
            a: pad(stations),
            suspension_static: pad(suspension_static),
            contact_static: pad(contact_static),
            gap: pad(gap),
        }
    }
}

impl ChassisModel {
    /// Builds the chassis and solves its static equilibrium with the arm at its nominal pose.
    pub fn from_config(c: &Chassis, arm: &ArmModel) -> SimResult<ChassisModel> {
        let a = c.hinge;
        let nominal = arm.pose(a, 0.0, [0.0, 0.0]);
        let masses = [
            (c.mass, [0.0, 0.0]),
            (arm.m_b, nominal.b),
            (arm.m_c, nominal.c),
        ];
        let total_mass: f64 = masses.iter().map(|m| m.0).sum();
        let mx: f64 = masses.iter().map(|m| m.0 * m.1[0]).sum();
        let mz: f64 = masses.iter().map(|m| m.0 * m.1[1]).sum();
        let inertia_o = c.pitch_inertia
            + masses
                .iter()
                .map(|m| m.0 * (m.1[0].powi(2) + m.1[1].powi(2)))
                .sum::<f64>();

        let (suspension_static, gap) = static_loads(c, total_mass, mx)?;
        let contact_static: Vec<f64> = suspension_static
            .iter()
            .map(|s| (s + c.wheel_mass * G).max(0.0))
            .collect();
        let lanes = StationLanes::of(&c.wheel_x, &suspension_static, &contact_static, &gap);
        Ok(ChassisModel {
            count: c.wheel_x.len(),
            wheel_radius: c.wheel_radius,
            wheel_mass: c.wheel_mass,
            inv_wheel_mass: 1.0 / c.wheel_mass,
            k_s: c.suspension_stiffness,
            c_s: c.suspension_damping,
            k_t: c.track_stiffness,
            c_t: c.track_damping,
            hull_mass: c.mass,
            hull_inertia: c.pitch_inertia,
            total_mass,
            cg_offset: [mx / total_mass, mz / total_mass],
            inertia_o,
            hinge: a,
            speed: c.speed,
            lanes,
        })
    }

    /// Station offsets `a_i` from O along the hull [m], one per station.
    pub fn stations(&self) -> &[f64] {
        &self.lanes.a[..self.count]
    }

    /// Static suspension force per station `S_i` [N].
    pub fn suspension_static(&self) -> &[f64] {
        &self.lanes.suspension_static[..self.count]
    }

    /// Static contact load per station `W_i = S_i + m_w g` [N]; 0 for a station that lifts off.
    pub fn contact_static(&self) -> &[f64] {
        &self.lanes.contact_static[..self.count]
    }

    /// Static clearance per station between a lifted wheel and the ground [m] (0 where it
    /// touches).
    pub fn gap(&self) -> &[f64] {
        &self.lanes.gap[..self.count]
    }

    /// The arm's share of the pitch inertia about O, `(J_O - J_hull) / J_O` [-], with its masses at
    /// their nominal places: the measure of how valid one-way coupling is (0: exact).
    pub fn arm_inertia_share(&self) -> f64 {
        (self.inertia_o - self.hull_inertia) / self.inertia_o
    }

    /// Total static track load `F_z,ref` [N].
    pub fn static_load(&self) -> f64 {
        self.contact_static().iter().sum()
    }

    /// One-way hull accelerations `(z'', theta'')` from the total suspension force `sum_f` [N],
    /// its moment about O `sum_m` [N m], `(sin, cos)` of the pitch and the pitch rate `dtheta`.
    pub fn hull_accelerations(
        &self,
        sum_f: f64,
        sum_m: f64,
        (s, c): (f64, f64),
        dtheta: f64,
    ) -> (f64, f64) {
        let rcx = self.cg_offset[0] * c - self.cg_offset[1] * s;
        let rcz = self.cg_offset[0] * s + self.cg_offset[1] * c;
        let m = self.total_mass;
        let r1 = sum_f - m * G + m * dtheta * dtheta * rcz;
        let r2 = sum_m - m * G * rcx;
        let (a11, a12, a22) = (m, m * rcx, self.inertia_o);
        let det = a11 * a22 - a12 * a12;
        ((a22 * r1 - a12 * r2) / det, (a11 * r2 - a12 * r1) / det)
    }
}
