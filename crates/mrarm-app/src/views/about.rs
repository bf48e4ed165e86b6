//! The "about the model" window: the equations the simulator solves, section by section, as the
//! model reference (docs/model.md) states them, with the paper's equation numbers. A lesson's "about"
//! button opens it at its section.

use eframe::egui;

/// One section: title, and its lines (prose, or an equation when it starts with `=`).
pub type Section = (&'static str, &'static [&'static str]);

/// The sections, in the order of the model card.
pub const SECTIONS: &[Section] = &[
    (
        "The system",
        &[
            "A tracked chassis drives at constant speed v over a road with a rectangular \
             protrusion. A two-link arm is hinged to the hull at A: link AB (l1) carries m_B at \
             the elbow B, link BC (l2) carries m_C at the gripper C. The rotary assemblies at A \
             and B are compliant (stiffness c1, c2; resistance b1, b2) and hold a controlled \
             damper each, with forces R1, R2 along their axes. x forward, z up, angles \
             counter-clockwise from +x; pitch θ > 0 is nose-up. SI units throughout.",
        ],
    ),
    (
        "Road",
        &[
            "A road wheel of radius r follows the envelope of the profile, averaged over the \
             track pad of length l_p:",
            "= z_e(x) = max_{|u| ≤ r} [ z_g(x + u) + √(r² − u²) ] − r",
        ],
    ),
    (
        "Chassis",
        &[
            "Hull heave z, pitch θ and one wheel displacement z_wi per station i at offset a_i \
             from the centre of gravity; suspension k_s, c_s; a track contact k_t, c_t that can \
             only push:",
            "= M z'' = Σ F_si,   J θ'' = Σ a_i cos θ F_si  (+ the arm's reaction at A)",
            "= F_si = k_s (z_wi − z − a_i sin θ) + c_s (z_wi' − z' − a_i θ' cos θ)",
            "= m_w z_wi'' = F_zi − W_i − F_si,   F_zi = max(0, W_i + k_t (z_e − z_wi) + c_t (z_e' − z_wi'))",
        ],
    ),
    (
        "Manipulator",
        &[
            "Lagrange's equations with Rayleigh dissipation (paper eq. 13) in the deviations q1, \
             q2 of the links from their nominal angles; p1 = θ + α1 + q1, p2 = p1 + α2 + q2:",
            "= T = m_B |B'|² / 2 + m_C |C'|² / 2",
            "= Π = g (m_B z_B + m_C z_C) + c1 q1² / 2 + c2 q2² / 2 − τ10 q1 − τ20 q2",
            "= Φ = b1 q1'² / 2 + b2 q2'² / 2",
            "= d/dt ∂T/∂q' − ∂T/∂q + ∂Π/∂q + ∂Φ/∂q' = Q_R",
            "= M11 = (m_B + m_C) l1² + m_C l2² + 2 m_C l1 l2 cos s,  M12 = m_C l2 (l2 + l1 cos s),  M22 = m_C l2²,  s = α2 + q2",
            "dB and dC are the displacements of B and C from their nominal places in the hull \
             frame: the positioning accuracy.",
        ],
    ),
    (
        "MR damper (valve mode)",
        &[
            "Flow through the annular gap h = r2 − r1 of pole length L (paper eq. 17-19), \
             Q = A_p v, w = π (r1 + r2):",
            "= ΔP = 12 η Q L / (w h³) + c τ_y(H) L / h",
            "= c = 2.07 + 12 Q η / (12 Q η + 0.8 w h² τ_y)",
            "= R = A_p ΔP sign(v) + F_friction,   H = N I / (2 h)",
            "The joint torque of damper i is −R_i d_i sin φ_i (its lever arm d_i, its angle φ_i \
             to the lever).",
        ],
    ),
    (
        "MR fluid",
        &[
            "The yield stress grows with the field and saturates (paper Fig. 8; set-point \
             200 kA/m). MRF-132DG, φ = 0.32, Carlson's fit:",
            "= τ_y(H) = 271.7 kPa · φ^1.5239 · tanh(6.33e-6 H)",
            "η = 0.112 Pa s at 40 °C; the field follows the current with a first-order lag.",
        ],
    ),
    (
        "Rheological (Maxwell) model",
        &[
            "The paper's Fig. 4: a series spring c_s and a nonlinear damper F_s in series, in \
             parallel with a spring c_p and a preload F0; Φ is the damper's inverse characteristic:",
            "= F = F0 + c_p x + F_s,   F_s' = c_s (x' − Φ(F_s))",
        ],
    ),
    (
        "Heating",
        &[
            "Each damper's lumped temperature; the oil's viscosity falls exponentially with it, \
             the MR yield stress hardly changes:",
            "= C_th T' = R v − hA (T − T_amb),   η(T) = η_40 exp(−k (T − 40 °C))",
        ],
    ),
    (
        "Control",
        &[
            "A controller at its own sample rate reads the sensors and commands each damper's \
             current in [0, I_max]; a damper can only dissipate. Karnopp's skyhook damps when \
             the absolute velocity and the damper's relative velocity agree in sign:",
            "= I = I_max if ω_abs · ω_rel > 0, else 0   (on-off)",
        ],
    ),
    (
        "Two-mass oscillator",
        &[
            "The paper's Fig. 3: a sprung mass m_s on a suspension (k, c) over an unsprung mass \
             m_u on a track spring k_t; for the linear case:",
            "= Z_s/Z_r = k_t (c s + k) / (m_s m_u s⁴ + (m_s + m_u) c s³ + (m_s (k + k_t) + m_u k) s² + c k_t s + k k_t)",
        ],
    ),
    (
        "Metrics",
        &[
            "The track load fluctuation (paper eq. 1) over the n output samples, F_z,ref the \
             static load; rms and peak of |dB|, |dC|; settling of C; damper energy; coil power:",
            "= F_zef = √( (1/n) Σ (F_z,i − F_z,ref)² )",
        ],
    ),
];

/// Draws the window (when `open`), scrolled to `section` once if one is asked for.
pub fn window(ctx: &egui::Context, open: &mut bool, section: &mut Option<&'static str>) {
    let target = *section;
    egui::Window::new("about the model")
        .open(open)
        .default_width(560.0)
        .default_height(520.0)
        .default_pos(egui::pos2(360.0, 80.0))
        .vscroll(true)
        .show(ctx, |ui| {
            ui.label(
                "What the simulator computes (docs/model.md and the model card give every \
                 detail and default). Equation numbers refer to the paper.",
            );
            for (title, lines) in SECTIONS {
                ui.separator();
                let heading = ui.heading(*title);
                if target == Some(*title) {
                    heading.scroll_to_me(Some(egui::Align::TOP));
                }
                for line in *lines {
                    match line.strip_prefix("= ") {
                        Some(eq) => ui.label(egui::RichText::new(eq).monospace()),
                        None => ui.label(*line),
                    };
                }
            }
        });
    if target.is_some() {
        *section = None;
    }
}
