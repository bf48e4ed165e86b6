//! Lumped heating of a damper: `C_th T' = P - hA (T - T_amb)` (MODEL.md section 6, "Heating").

/// Thermal parameters of one damper.
#[derive(Clone, Debug, PartialEq)]
pub struct Thermal {
    /// Heat capacity `C_th` [J/K].
    pub heat_capacity: f64,
    /// Heat transfer to ambient `hA` [W/K].
    pub heat_transfer: f64,
    /// Ambient (and initial) temperature [degC].
    pub ambient: f64,
    /// Temperature at which the viscosities are given [degC].
    pub reference: f64,
    /// Exponential viscosity coefficient `k` in `eta(T) = eta_ref exp(-k (T - T_ref))` [1/K].
    pub viscosity_coefficient: f64,
}

impl Thermal {
    /// Temperature rate [K/s] for absorbed mechanical power `power` [W] at temperature `t` [degC].
    pub fn rate(&self, power: f64, t: f64) -> f64 {
        (power - self.heat_transfer * (t - self.ambient)) / self.heat_capacity
    }

    /// Viscosity factor `exp(-k (T - T_ref))` [-] at temperature `t` [degC].
    pub fn viscosity_factor(&self, t: f64) -> f64 {
        (-self.viscosity_coefficient * (t - self.reference)).exp()
    }
}
