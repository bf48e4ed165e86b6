//! Magnetisation curves and the simple magnetic circuit of an MR damper (reluctance model).
//!
//! Both the steel and the MR fluid follow a Frohlich-Kennelly anhysteretic curve
//! `M = chi M_s H / (M_s + chi H)`, `B = mu0 (H + M)` (the form Jolly, Carlson and Munoz (1996)
//! use for the particles of MR fluids). Low-carbon steel (AISI 1018 class): `mu0 M_s = 2.1 T`,
//! initial susceptibility 2000, which gives about 1.1 T at 1 kA/m, 1.5 T at 2 kA/m and 1.8 T at
//! 5 kA/m. MR fluid: the saturation magnetisation of its iron share `phi M_s,iron` (iron: 1.71e6
//! A/m) and an initial susceptibility `12.5 phi` (about 5 relative permeability for MRF-132DG, as
//! LORD's published B-H curve shows at low field); MRF-132DG then carries about 0.66 T at 200 kA/m.

use std::f64::consts::PI;

/// Permeability of free space [H/m].
pub const MU0: f64 = 4.0e-7 * PI;
/// Saturation magnetisation of iron [A/m].
const IRON_MS: f64 = 1.71e6;

/// A Frohlich-Kennelly magnetisation curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BhCurve {
    /// Saturation magnetisation `M_s` [A/m].
    pub saturation: f64,
    /// Initial susceptibility `chi` [-].
    pub susceptibility: f64,
}

impl BhCurve {
    /// Low-carbon steel (AISI 1018 class).
    pub fn steel() -> BhCurve {
        BhCurve {
            saturation: 2.1 / MU0,
            susceptibility: 2000.0,
        }
    }

    /// An MR fluid of iron volume fraction `phi` [-].
    pub fn fluid(phi: f64) -> BhCurve {
        BhCurve {
            saturation: phi * IRON_MS,
            susceptibility: 12.5 * phi,
        }
    }

    /// Flux density [T] at field `h` [A/m] (h >= 0).
    pub fn flux_density(&self, h: f64) -> f64 {
        let (ms, chi) = (self.saturation, self.susceptibility);
        MU0 * (h + chi * ms * h / (ms + chi * h))
    }

    /// Field [A/m] at flux density `b` [T] (b >= 0): the positive root of
    /// `chi H^2 + (M_s (1 + chi) - chi b') H - b' M_s = 0`, `b' = b / mu0`.
    pub fn field(&self, b: f64) -> f64 {
        let (ms, chi) = (self.saturation, self.susceptibility);
        let bp = b / MU0;
        let p = ms * (1.0 + chi) - chi * bp;
        (-p + (p * p + 4.0 * chi * bp * ms).sqrt()) / (2.0 * chi)
    }
}

/// Dimensions of a single-coil magnetic circuit: a core of radius `core_radius` carrying the coil
/// in a groove, two poles of length `pole` each facing the gap, and a return path (cylinder wall
/// or housing) of cross-section `return_area`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circuit {
    /// Radius at the middle of the gap `r_m` [m].
    pub gap_radius: f64,
    /// Gap `h` [m].
    pub gap: f64,
    /// Length of one pole `L_g / 2` [m].
    pub pole: f64,
    /// Core radius `r_c` [m].
    pub core_radius: f64,
    /// Outer radius of the coil groove (the piston or rotor radius) [m].
    pub groove_radius: f64,
    /// Axial width of the coil `w_c` [m].
    pub coil_width: f64,
    /// Cross-section of the return path [m^2].
    pub return_area: f64,
}

/// Flux and flux densities of the circuit at one gap field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CircuitState {
    /// Flux through each pole [Wb].
    pub flux: f64,
    /// Flux density in the fluid [T].
    pub gap_flux_density: f64,
    /// Flux density in the core [T].
    pub core: f64,
    /// Flux density in the pole ring where it meets the core [T].
    pub pole: f64,
    /// Flux density in the return path [T].
    pub wall: f64,
    /// Magnetomotive force across the two gap crossings [A].
    pub mmf_gap: f64,
    /// Magnetomotive force taken by the steel [A].
    pub mmf_steel: f64,
}

impl CircuitState {
    /// The highest flux density in the steel [T].
    pub fn steel_max(&self) -> f64 {
        self.core.max(self.pole).max(self.wall)
    }
}

impl Circuit {
    /// The state with gap field `h_gap` [A/m] in fluid `fluid`, steel `steel`: the flux crosses
    /// the gap at pole 1, runs along the return path, crosses back at pole 2 and closes through
    /// the core (Ampere: `N I = 2 H h + sum H_steel l`).
    pub fn at(&self, h_gap: f64, fluid: &BhCurve, steel: &BhCurve) -> CircuitState {
        let b_gap = fluid.flux_density(h_gap);
        let flux = b_gap * 2.0 * PI * self.gap_radius * self.pole;
        let core = flux / (PI * self.core_radius.powi(2));
        let pole = flux / (2.0 * PI * self.core_radius * self.pole);
        let wall = flux / self.return_area;
        // path lengths: between the pole centres in the core and in the wall; radially through
        // each pole ring, at its mean radius
        let axial = self.coil_width + self.pole;
        let depth = self.groove_radius - self.core_radius;
        let mean = 0.5 * (self.groove_radius + self.core_radius);
        let pole_mean = flux / (2.0 * PI * mean * self.pole);
        let mmf_steel = steel.field(core) * axial
            + steel.field(wall) * axial
            + 2.0 * steel.field(pole_mean) * depth;
        CircuitState {
            flux,
            gap_flux_density: b_gap,
            core,
            pole,
            wall,
            mmf_gap: 2.0 * h_gap * self.gap,
            mmf_steel,
        }
    }
}
