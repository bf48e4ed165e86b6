//! Damper models (docs/model.md §6), each with the same interface: given the stroke, the rod
//! speed and the commanded coil current, the force and the rates of the damper's own states.
//!
//! Sign convention: the force `R` is positive when it resists extension, so the power absorbed by
//! the damper is `R v` (`v` = rate of extension).

pub mod bingham;
pub mod bouc_wen;
pub mod fluid;
pub mod maxwell;
pub mod mount;
pub mod rotary_shear;
pub mod thermal;

use bingham::{Bingham, Geometry};
use bouc_wen::BoucWen;
use fluid::YieldMemo;
use maxwell::Maxwell;
use rotary_shear::RotaryShear;
use serde::{Deserialize, Serialize};
use thermal::{Thermal, ViscosityMemo};

/// Number of state slots of one damper: temperature [degC], absorbed energy [J], then up to three
/// model states (bingham: effective current [A], elastic pre-yield deflection [m]; maxwell:
/// current [A], series force [N];
/// bouc-wen: filtered voltage u [V], z [m], y [m]).
pub const DAMPER_SLOTS: usize = 5;
/// Slot of the temperature [degC].
pub const SLOT_TEMPERATURE: usize = 0;
/// Slot of the absorbed energy [J].
pub const SLOT_ENERGY: usize = 1;
/// Slot of a Bingham damper's elastic pre-yield deflection [m].
pub const SLOT_ELASTIC: usize = 3;

/// Largest share of its limit `F_y / k_p` that a slider's elastic deflection may have for the
/// damper to count as holding linearly [-] ([`Damper::holds_linearly`]), at a step's start and
/// at its end (a step that ends beyond it is taken again by RK4, which meets the slip).
pub const HOLD_MARGIN: f64 = 0.9;

/// Largest share of its limit that a slider's elastic deflection may have when a linearisation
/// for the exponential step is taken [-]: a slider nearer its limit often slips again within a
/// few steps, before the linearisation has paid for itself.
pub const SETTLED_MARGIN: f64 = 0.5;

/// A plain hydraulic dashpot: the `[damperN]` key of `model = "viscous"`.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Viscous {
    /// Damping coefficient at the reference temperature [N s/m].
    pub damping: f64,
}

impl Default for Viscous {
    fn default() -> Self {
        Viscous { damping: 300.0 }
    }
}

/// The force law of a damper, with its parameters as the scenario table gives them.
#[derive(Clone, Debug, PartialEq)]
pub enum DamperKind {
    /// No damper: zero force.
    None,
    /// Hydraulic dashpot.
    Viscous(Viscous),
    /// MR damper, Bingham plastic in valve mode.
    Bingham(Bingham),
    /// MR damper, Spencer's modified Bouc-Wen.
    BoucWen(BoucWen),
    /// The paper's Maxwell-type model around a Bingham inner damper.
    Maxwell(Maxwell),
    /// Rotary MR damper in shear mode on the joint: its "force" is the joint torque [N m], its
    /// rate the joint rate [rad/s] (see [`Damper::acts_on_joint`]).
    RotaryShear(RotaryShear),
}

/// The name of a damper model in scenario files (`[damperN] model`), without its parameters.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum DamperModel {
    /// MR damper in valve mode, Bingham plastic with the Yang coefficient (paper eq. 17-19).
    #[default]
    Bingham,
    /// Spencer et al. (1997) modified Bouc-Wen model.
    BoucWen,
    /// The paper's Maxwell-type rheological model (Fig. 4, eq. 2-12) around a Bingham inner damper.
    Maxwell,
    /// Plain hydraulic damper with temperature-dependent viscosity.
    Viscous,
    /// No damper.
    None,
    /// Rotary MR damper in shear mode on the joint itself (torque, no mounting lever).
    RotaryShear,
}

impl DamperModel {
    /// Whether dampers of this model have a coil whose current the controller sets (the MR
    /// dampers).
    pub fn is_controllable(self) -> bool {
        matches!(
            self,
            DamperModel::Bingham
                | DamperModel::BoucWen
                | DamperModel::Maxwell
                | DamperModel::RotaryShear
        )
    }

    /// Every model, in the order the docs and the app list them.
    pub const ALL: [DamperModel; 6] = [
        DamperModel::Bingham,
        DamperModel::BoucWen,
        DamperModel::Maxwell,
        DamperModel::Viscous,
        DamperModel::None,
        DamperModel::RotaryShear,
    ];
}

impl DamperKind {
    /// Which model this is.
    pub fn model(&self) -> DamperModel {
        match self {
            DamperKind::None => DamperModel::None,
            DamperKind::Viscous(_) => DamperModel::Viscous,
            DamperKind::Bingham(_) => DamperModel::Bingham,
            DamperKind::BoucWen(_) => DamperModel::BoucWen,
            DamperKind::Maxwell(_) => DamperModel::Maxwell,
            DamperKind::RotaryShear(_) => DamperModel::RotaryShear,
        }
    }

    /// A model with its default parameters.
    pub fn default_of(model: DamperModel) -> DamperKind {
        match model {
            DamperModel::None => DamperKind::None,
            DamperModel::Viscous => DamperKind::Viscous(Viscous::default()),
            DamperModel::Bingham => DamperKind::Bingham(Bingham::default()),
            DamperModel::BoucWen => DamperKind::BoucWen(BoucWen::default()),
            DamperModel::Maxwell => DamperKind::Maxwell(Maxwell::default()),
            DamperModel::RotaryShear => DamperKind::RotaryShear(RotaryShear::default()),
        }
    }

    /// The valve-mode MR damper inside this model (`bingham`, and the inner damper of `maxwell`).
    pub fn bingham(&self) -> Option<&Bingham> {
        match self {
            DamperKind::Bingham(b) => Some(b),
            DamperKind::Maxwell(m) => Some(&m.inner),
            _ => None,
        }
    }

    /// Mutable access to [`DamperKind::bingham`].
    pub fn bingham_mut(&mut self) -> Option<&mut Bingham> {
        match self {
            DamperKind::Bingham(b) => Some(b),
            DamperKind::Maxwell(m) => Some(&mut m.inner),
            _ => None,
        }
    }
}

/// One damper: force law and heating.
#[derive(Clone, Debug, PartialEq)]
pub struct Damper {
    /// The force law.
    pub kind: DamperKind,
    /// Lumped heating and viscosity-temperature law.
    pub thermal: Thermal,
}

impl Default for Damper {
    /// The default MR damper (Bingham, docs/model.md §13).
    fn default() -> Self {
        Damper {
            kind: DamperKind::Bingham(Bingham::default()),
            thermal: Thermal::default(),
        }
    }
}

/// What one evaluation of a damper gives besides the state rates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DamperOutput {
    /// Force `R` [N], > 0 resisting extension.
    pub force: f64,
    /// Effective coil current [A] (after the field lag); 0 for passive dampers.
    pub current: f64,
    /// Power dissipated as heat [W]: the absorbed power `R v` less what the model's springs and
    /// accumulator store (Bouc-Wen, Maxwell); equal to `R v` for the other models.
    pub dissipated: f64,
    /// Local decay rate of the damper's internal states [1/s] that the automatic step follows
    /// (Bouc-Wen); 0 for the others, whose rates the model bounds once at build.
    pub stiffness_rate: f64,
    /// Largest elastic pre-yield deflection [m] (Bingham with `preyield_stiffness > 0`), which
    /// [`Damper::project`] enforces after each step; 0 for the others.
    pub elastic_limit: f64,
    /// What the evaluation computed that the next one may reuse (see [`DamperMemo`]).
    pub memo: DamperMemo,
}

/// The transcendental functions of a damper's last evaluation, which the next evaluation of the
/// same damper reuses when its temperature and field call for the same values: a run's
/// right-hand side hands each damper its previous output's memo. With or without it the results
/// are the same bits; an empty memo (the default) computes everything.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DamperMemo {
    /// The viscosity's exponential at the last temperature anchor.
    pub viscosity: ViscosityMemo,
    /// The yield stress's saturation curve at the last field.
    pub yield_stress: YieldMemo,
}

impl Damper {
    /// A damper of `model` with default parameters and heating.
    pub fn of(model: DamperModel) -> Damper {
        Damper {
            kind: DamperKind::default_of(model),
            thermal: Thermal::default(),
        }
    }

    /// Coil resistance [ohm]; 0 for passive dampers.
    pub fn coil_resistance(&self) -> f64 {
        match &self.kind {
            DamperKind::Bingham(b) => b.coil_resistance,
            DamperKind::Maxwell(m) => m.inner.coil_resistance,
            DamperKind::BoucWen(bw) => bw.coil_resistance,
            DamperKind::RotaryShear(r) => r.coil_resistance,
            DamperKind::None | DamperKind::Viscous(_) => 0.0,
        }
    }

    /// Whether the damper's force depends on a coil current.
    pub fn is_controllable(&self) -> bool {
        self.kind.model().is_controllable()
    }

    /// Whether the damper acts on its joint directly (torque against joint rate) instead of
    /// through the linear mounting.
    pub fn acts_on_joint(&self) -> bool {
        matches!(self.kind, DamperKind::RotaryShear(_))
    }

    /// Initial slots: ambient temperature, no energy, field settled at the commanded current `i` [A].
    pub fn initial_slots(&self, i: f64) -> [f64; DAMPER_SLOTS] {
        let mut s = [0.0; DAMPER_SLOTS];
        s[SLOT_TEMPERATURE] = self.thermal.ambient;
        match &self.kind {
            DamperKind::Bingham(_) | DamperKind::Maxwell(_) | DamperKind::RotaryShear(_) => {
                s[2] = i
            }
            DamperKind::BoucWen(bw) => s[2] = bw.driver_gain * i,
            DamperKind::None | DamperKind::Viscous(_) => {}
        }
        s
    }

    /// Force at rest at the nominal length with the initial internal states [N]: the part of the
    /// static load that the drive's holding torque balances (docs/model.md §4, preloads).
    pub fn rest_force(&self) -> f64 {
        match &self.kind {
            DamperKind::BoucWen(bw) => bw.rest_force(),
            DamperKind::Maxwell(m) => m.preload,
            _ => 0.0,
        }
    }

    /// Evaluates the damper at stroke `x` [m] (from its nominal length), rod speed `v` [m/s] and
    /// commanded current `i_cmd` [A]; writes the slot rates into `ds`.
    pub fn eval(&self, x: f64, v: f64, i_cmd: f64, s: &[f64], ds: &mut [f64]) -> DamperOutput {
        self.eval_memo(x, v, i_cmd, s, ds, DamperMemo::default())
    }

    /// [`Damper::eval`] reusing `memo`, the memo of this damper's previous output (the same
    /// result, fewer calls to libm).
    pub fn eval_memo(
        &self,
        x: f64,
        v: f64,
        i_cmd: f64,
        s: &[f64],
        ds: &mut [f64],
        memo: DamperMemo,
    ) -> DamperOutput {
        self.eval_in(&self.geometry(), x, v, i_cmd, s, ds, memo)
    }

    /// The quotients of a valve-mode damper's geometry ([`bingham::Geometry`]; zero for the
    /// other models, which do not read them).
    pub fn geometry(&self) -> Geometry {
        match &self.kind {
            DamperKind::Bingham(b) => b.geometry(),
            _ => Geometry::default(),
        }
    }

    /// [`Damper::eval_memo`] with the damper's [`Damper::geometry`] computed already (a model
    /// computes it at its build).
    #[allow(clippy::too_many_arguments)]
    pub fn eval_in(
        &self,
        geometry: &Geometry,
        x: f64,
        v: f64,
        i_cmd: f64,
        s: &[f64],
        ds: &mut [f64],
        mut memo: DamperMemo,
    ) -> DamperOutput {
        let temp = s[SLOT_TEMPERATURE];
        let mut out = DamperOutput::default();
        let viscosity = |memo: &mut DamperMemo| {
            self.thermal
                .viscosity_factor_memo(temp, &mut memo.viscosity)
        };
        let mut stored_rate = 0.0;
        ds[2..DAMPER_SLOTS].fill(0.0);
        match &self.kind {
            DamperKind::None => {}
            DamperKind::Viscous(c) => out.force = c.damping * viscosity(&mut memo) * v,
            DamperKind::Bingham(b) => {
                let (i, di) = lagged_current(b.response_time, s[2], i_cmd);
                ds[2] = di;
                let eta = b.fluid.viscosity_40 * viscosity(&mut memo);
                let tau = b
                    .fluid
                    .yield_stress_memo(b.field(i), &mut memo.yield_stress);
                if b.is_elastic_plastic() {
                    let el = b.elastic_force_in(geometry, v, s[SLOT_ELASTIC], tau, eta);
                    ds[SLOT_ELASTIC] = el.rate;
                    stored_rate = el.stored;
                    out.elastic_limit = el.limit;
                    out.force = el.force;
                } else {
                    out.force = b.force_in(geometry, v, tau, eta);
                }
                out.current = i;
            }
            DamperKind::RotaryShear(r) => {
                let (i, di) = lagged_current(r.shear_response_time, s[2], i_cmd);
                ds[2] = di;
                let eta = r.shear_fluid.viscosity_40 * viscosity(&mut memo);
                out.force = r.torque(v, i, eta);
                out.current = i;
            }
            DamperKind::Maxwell(m) => {
                let (i, di) = lagged_current(m.inner.response_time, s[2], i_cmd);
                ds[2] = di;
                let eta = m.inner.fluid.viscosity_40 * viscosity(&mut memo);
                let (f, dfs) = m.rates(x, v, s[3], i, eta);
                ds[3] = dfs;
                // the series spring stores F_s^2 / (2 c_s), the parallel spring and preload their share
                stored_rate = (f - s[3]) * v + s[3] * dfs / m.series_stiffness;
                out.force = f;
                out.current = i;
            }
            DamperKind::BoucWen(bw) => {
                let r = bw.rates(x, v, s[2], s[3], s[4], bw.driver_gain * i_cmd);
                ds[2] = r.du;
                ds[3] = r.dz;
                ds[4] = r.dy;
                stored_rate = r.force * v - r.dissipated;
                out.stiffness_rate = r.stiffness_rate;
                out.force = r.force;
                out.current = if bw.driver_gain > 0.0 {
                    s[2].max(0.0) / bw.driver_gain
                } else {
                    0.0
                };
            }
        }
        let power = out.force * v;
        out.dissipated = power - stored_rate;
        ds[SLOT_ENERGY] = power;
        ds[SLOT_TEMPERATURE] = self.thermal.rate(out.dissipated, temp);
        out.memo = memo;
        out
    }

    /// The plastic corrector of the elastic-plastic pre-yield element, after a step whose last
    /// evaluation gave `out`: the elastic deflection in the damper's `slots` returns to within
    /// its limit `F_y / k_p` (the slider slips by the excess).
    pub fn project(&self, out: &DamperOutput, slots: &mut [f64]) {
        if out.elastic_limit > 0.0 {
            let e = &mut slots[SLOT_ELASTIC];
            *e = e.clamp(-out.elastic_limit, out.elastic_limit);
        }
    }

    /// The elastic-plastic MR damper's parameters ([`Bingham::is_elastic_plastic`]); `None` for
    /// every other model.
    pub fn elastic_plastic(&self) -> Option<&Bingham> {
        match &self.kind {
            DamperKind::Bingham(b) if b.is_elastic_plastic() => Some(b),
            _ => None,
        }
    }

    /// Whether the damper holds its joint and its force is linear in its states near the
    /// evaluation `out` of its `slots`, as the exponential step needs
    /// ([`crate::run::exponential`]): an elastic-plastic MR damper whose slider holds, with its
    /// deflection within `margin` of its limit ([`HOLD_MARGIN`] for a step, [`SETTLED_MARGIN`]
    /// for a new linearisation), so that the joint moves by no more than
    /// the pre-yield spring lets it. No damper and a dashpot leave the joint free to swing
    /// (through the geometry's nonlinear terms); the regularised sign, the Maxwell, Bouc-Wen and
    /// rotary models are not linear near rest.
    pub fn holds_linearly(&self, out: &DamperOutput, slots: &[f64], margin: f64) -> bool {
        self.elastic_plastic().is_some() && slots[SLOT_ELASTIC].abs() <= margin * out.elastic_limit
    }

    /// Energy [J] stored in the pre-yield spring of an elastic-plastic MR damper whose slider
    /// holds, `k_p e^2 / 2` for the deflection `e` in its `slots`; 0 for the other models
    /// (the exponential step's, [`crate::run::exponential`], which takes only held dampers).
    pub fn stored_energy(&self, slots: &[f64]) -> f64 {
        self.elastic_plastic().map_or(0.0, |b| {
            let e = slots[SLOT_ELASTIC];
            0.5 * b.preyield_stiffness * e * e
        })
    }

    /// Electrical power of the coil [W] at effective current `i` [A].
    pub fn coil_power(&self, i: f64) -> f64 {
        if self.is_controllable() {
            i * i * self.coil_resistance()
        } else {
            0.0
        }
    }
}

/// Effective current and its rate for a first-order lag of time constant `tau` [s]; with
/// `tau = 0` the current follows the command at once.
fn lagged_current(tau: f64, i_eff: f64, i_cmd: f64) -> (f64, f64) {
    if tau > 0.0 {
        (i_eff, (i_cmd - i_eff) / tau)
    } else {
        (i_cmd, 0.0)
    }
}

impl Damper {
    /// Steady force [N] at rod speed `v` [m/s] and coil current `i` [A] at temperature `temp`
    /// [degC]: the characteristic a controller inverts (Bouc-Wen: its post-yield asymptote
    /// `c1 / (c0 + c1) (c0(u) v + alpha(u) z_max sign(v))`, see [`BoucWen::asymptote`]).
    pub fn steady_force(&self, v: f64, i: f64, temp: f64) -> f64 {
        let f = self.thermal.viscosity_factor(temp);
        match &self.kind {
            DamperKind::None => 0.0,
            DamperKind::Viscous(c) => c.damping * f * v,
            DamperKind::Bingham(b) => b.force(v, i, b.fluid.viscosity_40 * f),
            DamperKind::Maxwell(m) => m.inner.force_exact(v, i, m.inner.fluid.viscosity_40 * f),
            DamperKind::RotaryShear(r) => r.torque(v, i, r.shear_fluid.viscosity_40 * f),
            DamperKind::BoucWen(bw) => bw.asymptote(v, bw.driver_gain * i),
        }
    }

    /// The current in `[0, i_max]` whose steady force at speed `v` comes closest to `force` [N]
    /// (bisection: the steady force grows with the current). Passive dampers get 0.
    pub fn current_for_force(&self, v: f64, force: f64, i_max: f64, temp: f64) -> f64 {
        if !self.is_controllable() || v == 0.0 || force * v <= 0.0 {
            return 0.0;
        }
        let target = force.abs();
        let at = |i: f64| self.steady_force(v, i, temp).abs();
        if at(i_max) <= target {
            return i_max;
        }
        if at(0.0) >= target {
            return 0.0;
        }
        let (mut lo, mut hi) = (0.0, i_max);
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            if at(mid) < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}
