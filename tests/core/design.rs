//! The damper designer (issue 12): designed dampers meet their targets on the damper rig, a
//! published damper's specification is met in its envelope, the rotary shear-mode damper against
//! a hand calculation and on the robot's joint, infeasible targets name the binding constraint,
//! bad inputs are refused, and the preset and the command line give what the core gives.

use crate::support as common;

use mrarm_core::analysis::design::magnetic::{BhCurve, Circuit, MU0};
use mrarm_core::analysis::design::{design, Constraint, Design, DesignInputs, DesignMode};
use mrarm_core::analysis::stroke::{stroke_test, StrokeTest};
use mrarm_core::damper::rotary_shear::{RotaryGeometry, RotaryShear};
use mrarm_core::damper::thermal::Thermal;
use mrarm_core::damper::{
    Damper, DamperKind, DamperModel, DAMPER_SLOTS, SLOT_ENERGY, SLOT_TEMPERATURE,
};
use mrarm_core::plant::{rhs, Probe};
use mrarm_core::state::MAX_STATES;
use mrarm_core::{Model, Scenario, SimError};

fn designed(inputs: &DesignInputs) -> Design {
    match design(inputs).expect("valid inputs").outcome {
        Ok(d) => d,
        Err(inf) => panic!("{inputs:?}: {}", inf.message()),
    }
}

/// The `[damperN]` table of a design read back as a scenario (so it validates) and built.
fn damper_from_table(d: &Design, n: u8) -> Damper {
    let s = Scenario::from_toml_str(&d.table, "designed table").expect("the table is a scenario");
    let cfg = if n == 1 { s.damper1 } else { s.damper2 };
    assert_eq!(cfg, d.config, "the TOML holds the design's table");
    cfg.damper
}

/// Force on the rig at the peak speed `v` of a sinusoidal stroke of amplitude `a`, at current `i`:
/// the last point of three cycles is at x = 0, speed = a * omega.
fn rig_force(damper: &Damper, v: f64, a: f64, i: f64) -> f64 {
    let test = StrokeTest {
        amplitude: a,
        frequency: v / (std::f64::consts::TAU * a),
        cycles: 3,
        current: i,
        points_per_cycle: 400,
    };
    let p = stroke_test(damper, &test);
    let last = p.last().unwrap();
    assert!((last.v - v).abs() < 1e-9 * v.max(1.0));
    last.f
}

#[test]
fn designed_valve_dampers_meet_their_targets_on_the_rig_within_2_percent() {
    // (design speed m/s, on-force N, off-force N, outer diameter m, length m)
    let cases = [
        (0.1, 150.0, 20.0, 0.04, 0.2),
        (0.05, 80.0, 15.0, 0.04, 0.2),
        (0.2, 300.0, 40.0, 0.05, 0.25),
        (0.1, 500.0, 40.0, 0.06, 0.3),
        (0.3, 120.0, 30.0, 0.04, 0.2),
        (0.1, 1000.0, 120.0, 0.08, 0.3),
    ];
    for (v, on, off, od, len) in cases {
        let inputs = DesignInputs {
            design_speed: v,
            on_force: on,
            off_force: off,
            outer_diameter: od,
            length: len,
            ..DesignInputs::default()
        };
        let d = designed(&inputs);
        let damper = damper_from_table(&d, 1);
        let f_on = rig_force(&damper, v, 0.01, inputs.i_max);
        let f_off = rig_force(&damper, v, 0.01, 0.0);
        assert!(
            (f_on / on - 1.0).abs() <= 0.02,
            "{v} m/s, {on} N: the rig gives {f_on} N at full current"
        );
        assert!(
            f_off <= 1.02 * off,
            "{v} m/s, {off} N: the rig gives {f_off} N at 0 A"
        );
        // and the design's own prediction is what the rig measures
        assert!(
            (d.on_force / f_on - 1.0).abs() < 0.01,
            "{} vs {f_on}",
            d.on_force
        );
        assert!(d.candidate.outer_diameter <= od && d.candidate.body_length <= len);
        assert!(d.candidate.time_constant() <= inputs.response_max);
        assert!(d.candidate.field <= inputs.field_limit);
    }
}

#[test]
fn designed_rotary_dampers_meet_their_targets_on_the_rig_within_2_percent() {
    // (joint rate rad/s, on-torque N m, off-torque N m)
    for (w, on, off) in [
        (0.4, 8.0, 1.0),
        (1.0, 5.0, 0.8),
        (0.2, 3.0, 0.3),
        (2.0, 6.0, 2.0),
    ] {
        let inputs = DesignInputs {
            design_speed: w,
            on_force: on,
            off_force: off,
            damper: 2,
            ..DesignInputs::for_mode(DesignMode::RotaryShear)
        };
        let d = designed(&inputs);
        assert_eq!(d.config.damper.kind.model(), DamperModel::RotaryShear);
        let damper = damper_from_table(&d, 2);
        // a joint swing of 0.05 rad
        let t_on = rig_force(&damper, w, 0.05, inputs.i_max);
        let t_off = rig_force(&damper, w, 0.05, 0.0);
        assert!(
            (t_on / on - 1.0).abs() <= 0.02,
            "{w} rad/s, {on} N m: the rig gives {t_on} N m"
        );
        assert!(t_off <= 1.02 * off, "{w} rad/s: {t_off} N m at 0 A");
    }
}

/// LORD RD-8040-1 (LORD Corporation product bulletin "RD-8040-1 and RD-8041-1 Dampers"):
/// body 42.1 mm in diameter, 55 mm stroke, MRF-132DG, 1 A continuous, 12 V; peak-to-peak force
/// above 2447 N at 5 cm/s and 1 A, below 667 N at 20 cm/s and 0 A; coil 5 ohm; response < 15 ms.
/// Its internals are not published, so what is checked is that the method finds a damper that
/// meets those forces in that body, and the differences are stated in docs/design.md.
#[test]
fn the_published_rd_8040_specification_is_met_in_its_envelope() {
    let inputs = DesignInputs {
        design_speed: 0.05,
        on_force: 2447.0 / 2.0,
        off_force: 667.0 / 2.0,
        off_speed: Some(0.20),
        i_max: 1.0,
        supply_voltage: 12.0,
        outer_diameter: 0.0421,
        length: 0.15,
        stroke: 0.055,
        seal_friction: 20.0,
        ..DesignInputs::default()
    };
    let d = designed(&inputs);
    let damper = damper_from_table(&d, 1);
    let on = rig_force(&damper, 0.05, 0.01, 1.0);
    let off = rig_force(&damper, 0.20, 0.01, 0.0);
    assert!(2.0 * on >= 0.98 * 2447.0, "peak to peak {} N", 2.0 * on);
    assert!(2.0 * off <= 667.0, "peak to peak {} N at 0 A", 2.0 * off);
    assert!(d.candidate.outer_diameter <= 0.0421);
    // what docs/design.md states: the coil's resistance and time constant against the data sheet
    let c = &d.candidate;
    assert!(
        c.resistance > 0.5 && c.resistance < 5.0,
        "R = {} ohm (data sheet: 5 ohm)",
        c.resistance
    );
    assert!(c.time_constant() <= 0.040);
    // the data sheet's 15 ms response (with LORD's current driver) is not an L/R of 15 ms: a
    // single coil with that time constant does not fit the body (docs/design.md)
    let fast = design(&DesignInputs {
        response_max: 0.015,
        ..inputs.clone()
    })
    .unwrap();
    let inf = fast.outcome.expect_err("L/R = 15 ms does not fit 42.1 mm");
    assert!(inf
        .exceeded
        .iter()
        .any(|(c, _)| *c == Constraint::TimeConstant));
}

#[test]
fn rotary_shear_torque_matches_hand_calculation() {
    // Drum R = 35 mm, L = 20 mm, h = 1 mm, 150 turns, MRF-132DG at 40 degC (0.112 Pa s).
    // I = 1 A: H = 150 / (2 * 0.001) = 75 kA/m; tau_y = 47861.65 tanh(0.47475) = 21156.25 Pa
    // T_y = 2 pi R^2 L tau_y = 3.256752 N m; b = 2 pi R^3 L eta / h = 6.034371e-4 N m s/rad
    // omega = 2 rad/s: T = b omega + (T_y + 0.1 N m friction) tanh(400) = 3.357958 N m
    let r = RotaryShear::default();
    assert!((r.field(1.0) - 75e3).abs() < 1e-6);
    assert!((r.yield_torque(1.0) - 3.256752).abs() < 1e-5);
    assert!((r.viscous_coefficient(0.112) - 6.034371e-4).abs() < 1e-9);
    let t = r.torque(2.0, 1.0, 0.112);
    assert!((t - 3.357958).abs() < 1e-5, "T = {t} N m");
    assert!(
        (r.torque(-2.0, 1.0, 0.112) + t).abs() < 1e-12,
        "odd in omega"
    );
    // disc sheared on both faces between 15 and 35 mm:
    // T_y = 2 (2 pi / 3)(r_o^3 - r_i^3) tau_y = 3.500454; b = 2 (pi / 2)(r_o^4 - r_i^4) eta / h = 5.101946e-4
    let disc = RotaryShear {
        shear_geometry: RotaryGeometry::Disc,
        shear_faces: 2.0,
        ..r.clone()
    };
    assert!((disc.torque(2.0, 1.0, 0.112) - 3.601474).abs() < 1e-5);

    // the damper heats by the power it absorbs, T omega
    let d = Damper {
        kind: DamperKind::RotaryShear(RotaryShear::default()),
        thermal: Thermal {
            ambient: 40.0,
            reference: 40.0,
            ..Thermal::default()
        },
    };
    let s = d.initial_slots(1.0);
    let mut ds = [0.0; DAMPER_SLOTS];
    let out = d.eval(0.0, 2.0, 1.0, &s, &mut ds);
    assert!((out.force - 3.357958).abs() < 1e-5);
    assert!((ds[SLOT_ENERGY] - out.force * 2.0).abs() < 1e-12);
    assert!((ds[SLOT_TEMPERATURE] - out.force * 2.0 / d.thermal.heat_capacity).abs() < 1e-12);
}

#[test]
fn the_rotary_damper_acts_on_the_joint_without_the_mount_lever() {
    // one-way: the hull's accelerations do not depend on the arm, so the difference is the torque's
    let base =
        "[sim]\ncoupling = \"one-way\"\n[damper1]\nmodel = \"none\"\n[damper2]\nmodel = \"none\"\n";
    let with = "[sim]\ncoupling = \"one-way\"\n[damper1]\nmodel = \"rotary-shear\"\n[damper2]\nmodel = \"none\"\n";
    let (m0, m1) = (common::model_from(base), common::model_from(with));
    let eval = |m: &Model| {
        let mut y = m.initial_state().y;
        y[m.layout.arm + 2] = 2.0; // q1' = 2 rad/s
        let (mut dy, mut p) = ([0.0; MAX_STATES], Probe::default());
        rhs(m, 0.0, &y, [1.0, 0.0], &mut dy, &mut p);
        (dy, p)
    };
    let (dy0, _) = eval(&m0);
    let (dy1, p1) = eval(&m1);
    // the damper sees the joint rate itself and gives the hand-calculated torque (at 20 degC)
    assert_eq!(p1.damper_rate[0], 2.0);
    let eta = 0.112 * (0.025f64 * 20.0).exp();
    let r = RotaryShear::default();
    let torque = r.torque(2.0, 1.0, eta);
    assert!((p1.damper[0].force - torque).abs() < 1e-9);
    // M (ddq_with - ddq_without) = (-T, 0): the torque enters joint A directly
    let lay = m1.layout;
    let dd = [
        dy1[lay.arm + 2] - dy0[lay.arm + 2],
        dy1[lay.arm + 3] - dy0[lay.arm + 3],
    ];
    let mm = m1.arm.mass_matrix(0.0);
    let g = [mm[0] * dd[0] + mm[1] * dd[1], mm[1] * dd[0] + mm[2] * dd[1]];
    assert!((g[0] + torque).abs() < 1e-6 * torque, "{g:?} vs -{torque}");
    assert!(g[1].abs() < 1e-6 * torque, "{g:?}");
}

#[test]
fn infeasible_targets_name_the_binding_constraint_and_by_how_much() {
    // a coil time constant no coil can reach
    let r = design(&DesignInputs {
        response_max: 0.002,
        ..DesignInputs::default()
    })
    .unwrap();
    let inf = r.outcome.expect_err("infeasible");
    assert_eq!(inf.binding, Constraint::TimeConstant, "{}", inf.message());
    assert!(inf.excess > 0.0);
    assert!((inf.needed / inf.allowed - 1.0 - inf.excess).abs() < 1e-9);
    assert!(inf.message().contains("coil time constant binds"));

    // far too much force for a thin, short body: a space constraint binds
    let r = design(&DesignInputs {
        on_force: 3000.0,
        outer_diameter: 0.02,
        length: 0.1,
        response_max: 0.04,
        ..DesignInputs::default()
    })
    .unwrap();
    let inf = r.outcome.expect_err("infeasible");
    assert!(inf.excess > 0.1, "{}", inf.message());
    assert!(inf.exceeded.iter().any(|(c, _)| *c == inf.binding));

    // an off-state force below what the largest gap allows: the dynamic range binds
    let r = design(&DesignInputs {
        off_force: 5.5,
        gap_max: 0.6e-3,
        ..DesignInputs::default()
    })
    .unwrap();
    let inf = r.outcome.expect_err("infeasible");
    assert!(
        inf.exceeded.iter().any(|(c, _)| *c == Constraint::OffForce),
        "{}",
        inf.message()
    );
}

#[test]
fn bad_design_inputs_are_refused_with_the_key() {
    let cases: Vec<(DesignInputs, &str)> = vec![
        (
            DesignInputs {
                on_force: -3.0,
                ..Default::default()
            },
            "design.on_force",
        ),
        (
            DesignInputs {
                on_force: 10.0,
                off_force: 20.0,
                ..Default::default()
            },
            "design.on_force",
        ),
        (
            DesignInputs {
                fluid: "ketchup".into(),
                ..Default::default()
            },
            "design.fluid",
        ),
        (
            DesignInputs {
                gap_max: 0.4e-3,
                ..Default::default()
            },
            "design.gap_max",
        ),
        (
            DesignInputs {
                design_speed: f64::NAN,
                ..Default::default()
            },
            "design.design_speed",
        ),
        (
            DesignInputs {
                response_max: 0.05,
                ..Default::default()
            },
            "design.response_max",
        ),
        (
            DesignInputs {
                seal_friction: 25.0,
                ..Default::default()
            },
            "design.seal_friction",
        ),
    ];
    for (inp, key) in cases {
        match design(&inp) {
            Err(SimError::Invalid { key: k, .. }) => assert_eq!(k, key),
            other => panic!("{key}: {other:?}"),
        }
    }
}

#[test]
fn magnetic_circuit_reduces_to_the_gap_for_ideal_steel() {
    // the curves invert
    for bh in [BhCurve::steel(), BhCurve::fluid(0.32)] {
        for h in [10.0, 1e3, 2e4, 2e5] {
            let b = bh.flux_density(h);
            assert!((bh.field(b) / h - 1.0).abs() < 1e-9);
        }
    }
    // low-carbon steel near its published B-H points; MRF-132DG about 0.66 T at 200 kA/m
    let st = BhCurve::steel();
    assert!((st.flux_density(2e3) - 1.48).abs() < 0.05);
    assert!((BhCurve::fluid(0.32).flux_density(200e3) - 0.66).abs() < 0.02);
    // with a (nearly) ideal steel all the ampere-turns go into the two gap crossings and the
    // flux is mu0 mu_f H times the pole area
    let ideal = BhCurve {
        saturation: 1e12,
        susceptibility: 1e9,
    };
    let lin = BhCurve {
        saturation: 1e12,
        susceptibility: 4.0,
    };
    let c = Circuit {
        gap_radius: 0.0105,
        gap: 0.001,
        pole: 0.005,
        core_radius: 0.006,
        groove_radius: 0.010,
        coil_width: 0.01,
        return_area: 3e-4,
    };
    let s = c.at(1e5, &lin, &ideal);
    assert!(s.mmf_steel / s.mmf_gap < 1e-5);
    let area = 2.0 * std::f64::consts::PI * 0.0105 * 0.005;
    assert!((s.flux / (MU0 * 5.0 * 1e5 * area) - 1.0).abs() < 1e-6);
}

#[test]
fn the_designed_dampers_preset_is_what_the_designer_gives() {
    let s = common::preset_scenario("designed-dampers", &[]);
    let d1 = designed(&DesignInputs::default());
    let d2 = designed(&DesignInputs {
        damper: 2,
        ..DesignInputs::for_mode(DesignMode::RotaryShear)
    });
    assert_eq!(s.damper1, d1.config, "regenerate with `mrarm design`");
    assert_eq!(
        s.damper2, d2.config,
        "regenerate with `mrarm design --mode rotary-shear --damper 2`"
    );
    // and it runs: the rotary damper on joint B works as a joint damper in the robot
    let model = common::preset_model("designed-dampers", &[]);
    let r = mrarm_core::run(model, false, &mut |_| {}).expect("runs");
    assert!(
        r.summary.rms_d_c > 1e-4 && r.summary.rms_d_c < 0.1,
        "{}",
        r.summary.rms_d_c
    );
    let none = common::preset_model(
        "designed-dampers",
        &["damper1.model=none", "damper2.model=none"],
    );
    let r0 = mrarm_core::run(none, false, &mut |_| {}).unwrap();
    // two-way coupling on the card's joints: the dampers take about 18 % off rms |dC|
    assert!(
        r.summary.rms_d_c < 0.85 * r0.summary.rms_d_c,
        "designed dampers {} m against none {} m",
        r.summary.rms_d_c,
        r0.summary.rms_d_c
    );
}

#[test]
fn the_command_line_gives_the_cores_design() {
    let dir = std::env::temp_dir().join(format!("mrarm-design-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("damper1.toml");
    let run = common::mrarm()
        .args(["design", "--on-force", "200", "--off-force", "25", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let text = String::from_utf8(run.stdout).unwrap();
    assert!(text.contains("piston radius r1") && text.contains("checks") && text.contains("pass"));
    let core = designed(&DesignInputs {
        on_force: 200.0,
        off_force: 25.0,
        ..DesignInputs::default()
    });
    assert_eq!(std::fs::read_to_string(&out).unwrap(), core.table);
    // the table on the rig of `mrarm damper`: the peak of the loop at full current, at the
    // design speed (A = 0.01 m, f = 0.1 / (2 pi 0.01) Hz), is the target within 2 %
    let rig = common::mrarm()
        .args(["damper", "--scenario"])
        .arg(&out)
        .args(["--current", "2", "--amplitude", "0.01", "--frequency"])
        .arg(format!("{}", 0.1 / (std::f64::consts::TAU * 0.01)))
        .output()
        .unwrap();
    assert!(
        rig.status.success(),
        "{}",
        String::from_utf8_lossy(&rig.stderr)
    );
    let rig = String::from_utf8(rig.stdout).unwrap();
    let line = rig.lines().find(|l| l.contains("force range")).unwrap();
    let peak: f64 = line
        .split("..")
        .nth(1)
        .unwrap()
        .split_whitespace()
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((peak / 200.0 - 1.0).abs() <= 0.02, "{line}");
    // infeasible targets: status 3 and the binding constraint on stderr
    let bad = common::mrarm()
        .args(["design", "--response-max", "0.002"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(3));
    assert!(String::from_utf8(bad.stderr)
        .unwrap()
        .contains("coil time constant binds"));
    // bad input: the flag is named
    let bad = common::mrarm()
        .args(["design", "--on-force", "-3"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8(bad.stderr)
        .unwrap()
        .contains("`--on-force`"));
}

#[test]
fn bad_rotary_tables_are_refused_with_the_key() {
    for (text, key) in [
        (
            "[damper1]\nmodel = \"rotary-shear\"\nshear_gap = 0.0\n",
            "damper1.shear_gap",
        ),
        (
            "[damper2]\nmodel = \"rotary-shear\"\nshear_geometry = \"disc\"\nshear_inner_radius = 0.05\n",
            "damper2.shear_inner_radius",
        ),
        (
            "[damper1]\nmodel = \"rotary-shear\"\nshear_turns = 0.5\n",
            "damper1.shear_turns",
        ),
        (
            "model = \"quarter-car\"\n[quarter_car.damper]\nmodel = \"rotary-shear\"\n",
            "quarter_car.damper.model",
        ),
    ] {
        match Scenario::from_toml_str(text, "test") {
            Err(SimError::Invalid { key: k, .. }) => assert_eq!(k, key),
            other => panic!("{key}: {other:?}"),
        }
    }
    // unknown keys in the rotary table are parse errors that name them
    let e = Scenario::from_toml_str(
        "[damper1]\nmodel = \"rotary-shear\"\nradius_mm = 3\n",
        "test",
    )
    .unwrap_err();
    assert!(e.to_string().contains("radius_mm"), "{e}");
}

#[test]
fn a_target_out_of_reach_is_said_in_words_not_infinities() {
    let inputs = mrarm_core::analysis::design::DesignInputs {
        on_force: 5000.0,
        ..mrarm_core::analysis::design::DesignInputs::default()
    };
    let r = mrarm_core::analysis::design::design(&inputs).unwrap();
    let msg = r.outcome.unwrap_err().message();
    assert!(msg.contains("binds"), "{msg}");
    assert!(!msg.contains("inf"), "{msg}");
}
