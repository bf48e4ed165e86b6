//! The lessons (issue 9, item 6): there are at least five; every figure a lesson's text quotes is
//! what the core computes for the lesson's setups (within 1 %, the texts give three digits); the
//! effects they teach hold (resonance at 2.2 Hz, fade with heat, skyhook's comfort); and in the
//! app a lesson's start button pins its reference and runs its setup, and its "about" button
//! opens the equations at its section.

use egui_kittest::kittest::Queryable;
use mrarm_app::lessons::{scenario, Lesson, LESSONS};
use mrarm_core::run::metrics::Summary;
use mrarm_core::{run, Model};

use crate::harness;
use crate::support;

fn lesson(number: usize) -> &'static Lesson {
    &LESSONS[number - 1]
}

fn summary(l: &Lesson, keys: &[&str]) -> Summary {
    let s = scenario(l, keys).unwrap_or_else(|e| panic!("{}: {e}", l.title));
    run(support::model_of(&s), false, &mut |_| {})
        .unwrap()
        .summary
}

fn with(l: &Lesson, extra: &[&str]) -> Summary {
    let keys: Vec<&str> = l.setup.iter().chain(extra).copied().collect();
    summary(l, &keys)
}

/// `value` is the figure `stated` (three significant digits) to within 1 %.
fn quoted(value: f64, stated: f64, what: &str) {
    assert!(
        (value - stated).abs() <= 0.01 * stated.abs(),
        "{what}: the lesson says {stated}, the core gives {value}"
    );
}

#[test]
fn there_are_at_least_five_lessons_and_every_setup_builds() {
    assert!(LESSONS.len() >= 5);
    for l in LESSONS {
        for keys in [l.reference, l.setup] {
            let s = scenario(l, keys).unwrap_or_else(|e| panic!("{}: {e}", l.title));
            Model::build(&s, &mrarm_core::presets::read_data)
                .unwrap_or_else(|e| panic!("{}: {e}", l.title));
        }
        assert!(
            mrarm_app::views::about::SECTIONS
                .iter()
                .any(|(t, _)| *t == l.about),
            "{}",
            l.about
        );
        assert!(!l.watch.is_empty() && !l.change.is_empty() && !l.equation.is_empty());
    }
}

#[test]
fn damping_on_and_off_and_current_against_deviation_quote_the_core() {
    let l = lesson(1);
    quoted(
        summary(l, l.reference).rms_d_c * 1e3,
        15.7,
        "rms |dC| at 0 A",
    );
    quoted(summary(l, l.setup).rms_d_c * 1e3, 12.7, "rms |dC| at 1 A");
    let l = lesson(3);
    quoted(
        summary(l, l.reference).rms_d_c * 1e3,
        15.7,
        "rms |dC| at 0 A",
    );
    let full = summary(l, l.setup);
    quoted(full.rms_d_c * 1e3, 11.1, "rms |dC| at 2 A");
    quoted(full.coil_power, 40.0, "coil power at 2 A");
    // each extra ampere buys less (saturation)
    let half = with(l, &["control.current1=0.5", "control.current2=0.5"]).rms_d_c;
    let one = with(l, &["control.current1=1", "control.current2=1"]).rms_d_c;
    let off = summary(l, l.reference).rms_d_c;
    assert!(off > half && half > one && one > full.rms_d_c);
    assert!(
        off - one > one - full.rms_d_c,
        "the second ampere gains less than the first"
    );
}

#[test]
fn the_arm_resonates_where_the_road_meets_its_first_mode() {
    let l = lesson(2);
    let at = |v: &str| with(l, &[&format!("chassis.speed={v}")]).rms_d_c;
    let resonant = summary(l, l.setup).rms_d_c;
    quoted(resonant * 1e3, 38.8, "rms |dC| at 0.6 m/s");
    let slow = summary(l, l.reference).rms_d_c;
    assert!(
        (slow * 1e3 - 4.25).abs() < 0.1,
        "rms |dC| at 0.4 m/s: {}",
        slow * 1e3
    );
    // a peak at 0.6 m/s: the neighbours the lesson suggests give less
    assert!(resonant > at("0.5") && resonant > at("0.7") && resonant > at("0.9"));
    // 0.6 m/s over 0.27 m is 2.2 Hz, the arm's first natural frequency (mrarm modes default)
    let s = scenario(l, l.setup).unwrap();
    let f_road = s.chassis.speed / s.terrain.wavelength;
    assert!((f_road - 2.22).abs() < 0.01);
    use mrarm_core::analysis::linear::{linear_model, linearize, modes};
    let m = linear_model(&s, 0.02, false, &mrarm_core::presets::read_data).unwrap();
    let ms = modes(&linearize(&m).unwrap()).unwrap();
    let f1 = ms.iter().map(|x| x.frequency_hz).fold(f64::MAX, f64::min);
    assert!(
        (f1 - f_road).abs() < 0.05 * f_road,
        "first mode {f1} Hz, road {f_road} Hz"
    );
}

#[test]
fn skyhook_and_constant_current_quote_the_core() {
    let l = lesson(4);
    let constant = summary(l, l.reference);
    let sky = summary(l, l.setup);
    quoted(constant.rms_d_c * 1e3, 11.1, "rms |dC| at 2 A");
    quoted(constant.coil_power, 40.0, "coil power at 2 A");
    quoted(sky.rms_d_c * 1e3, 11.9, "rms |dC| with skyhook");
    quoted(sky.coil_power, 17.8, "coil power with skyhook");
}

#[test]
fn a_hydraulic_damper_fades_as_it_warms() {
    let l = lesson(5);
    let cool = summary(l, l.reference);
    let hot = summary(l, l.setup);
    quoted(hot.peak_d_c * 1e3, 55.2, "peak |dC| of the hot dampers");
    quoted(cool.peak_d_c * 1e3, 52.7, "peak |dC| of the cool dampers");
    let ambient = 20.0;
    assert!(
        hot.temperature_end[0] - ambient > 19.0,
        "{:?}",
        hot.temperature_end
    );
    assert!(
        cool.temperature_end[0] - ambient < 1.0,
        "{:?}",
        cool.temperature_end
    );
    // MR dampers in the same hot run: the yield stress holds, the peak hardly changes
    let mr = |hc: &str| {
        with(
            l,
            &[
                "damper1.model=bingham",
                "damper2.model=bingham",
                &format!("damper1.heat_capacity={hc}"),
                &format!("damper2.heat_capacity={hc}"),
            ],
        )
        .peak_d_c
    };
    let fade_oil = hot.peak_d_c / cool.peak_d_c - 1.0;
    let fade_mr = mr("3") / mr("150") - 1.0;
    assert!(fade_oil > 0.04, "oil fades by {fade_oil}");
    assert!(
        fade_mr.abs() < fade_oil / 2.0,
        "MR fades by {fade_mr}, oil by {fade_oil}"
    );
}

#[test]
fn skyhook_gives_the_two_mass_oscillator_more_comfort_than_full_damping() {
    let l = lesson(6);
    let acc = |s: &Summary| s.rms_body_acc.unwrap();
    quoted(acc(&summary(l, l.reference)), 6.91, "rms body acc. at 2 A");
    quoted(
        acc(&summary(l, l.setup)),
        3.05,
        "rms body acc. with skyhook",
    );
    quoted(
        acc(&with(l, &["control.law=constant", "control.current1=0"])),
        5.56,
        "rms body acc. at 0 A",
    );
}

#[test]
fn a_lesson_starts_from_its_button_and_links_its_equation() {
    let mut h = harness::large(&[]);
    h.run_steps(2);
    h.get_by_label("lessons").click();
    h.run_steps(2);
    h.get_all_by_label("start").next().unwrap().click();
    h.run_steps(2);
    let app = h.state();
    assert_eq!(app.lessons.current, Some(0));
    assert_eq!(app.compare.references.len(), 1);
    assert_eq!(
        app.compare.references[0].name,
        "control.current1 = 0.0, control.current2 = 0.0"
    );
    assert_eq!(app.live.scenario.control.current1, 1.0);
    h.get_by_label_contains("Watch the dashed |dC| of ref 1");
    h.get_all_by_label("about").next().unwrap().click();
    h.run_steps(3);
    assert!(h.state().lessons.about_open);
    h.get_by_label("ΔP = 12 η Q L / (w h³) + c τ_y(H) L / h");
}
