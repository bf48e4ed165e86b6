//! Random in-range scenarios: slider keys drawn from their registry ranges, across every damper
//! model, control law and coupling. Each run ends with finite metrics, a clear refusal before
//! running, a tip-over of a robot whose arm outweighs its suspension, or an arm that swings past
//! the model's range where a step half as long ends it at the same instant (the physics, not the
//! integrator); none may diverge numerically or panic.

use crate::support as common;
use mrarm_core::damper::DamperModel;
use mrarm_core::presets;
use mrarm_core::scenario::registry;
use mrarm_core::scenario::{model_name, Coupling, Law};
use mrarm_core::{Model, Scenario, SimError};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]
    #[test]
    fn in_range_scenarios_finish_or_are_refused(
        fractions in proptest::collection::vec(0.0f64..1.0, 64),
        models in (0usize..5, 0usize..5),
        law in 0usize..6,
        two_way in any::<bool>(),
    ) {
        let mut s: Scenario = common::preset_scenario("default", &[]);
        s.sim.duration = 1.0;
        s.sim.coupling = Some(if two_way { Coupling::TwoWay } else { Coupling::OneWay });
        s.control.law = Law::ALL[law];
        let pick = |k: usize| DamperModel::ALL[k];
        s.damper1.damper.kind = s.damper1.damper.kind.switched_to(pick(models.0));
        s.damper2.damper.kind = s.damper2.damper.kind.switched_to(pick(models.1));
        let sliders: Vec<_> = registry::all().iter().filter(|p| p.info.ui.is_some()).collect();
        for (p, f) in sliders.iter().zip(&fractions) {
            let ui = p.info.ui.unwrap();
            p.set(&mut s, ui.lo + f * (ui.hi - ui.lo));
        }
        let described = format!(
            "{} / {}, {:?}, {:?}",
            model_name(s.damper1.model()),
            model_name(s.damper2.model()),
            s.control.law,
            s.sim.coupling
        );
        let checked = mrarm_core::scenario::validate::validate(&s)
            .and_then(|_| Model::build(&s, &presets::read_data));
        let model = match checked {
            Ok(m) => m,
            // refused up front with a message that names a key: fine
            Err(SimError::Invalid { key, .. }) => { prop_assert!(!key.is_empty()); return Ok(()); }
            Err(e) => { prop_assert!(false, "{described}: refused without naming a key: {e}"); unreachable!() }
        };
        let dt = model.dt;
        match mrarm_core::run(model, false, &mut |_| {}) {
            Ok(r) => {
                let m = &r.summary;
                prop_assert!(m.rms_d_c.is_finite() && m.peak_d_c.is_finite() && m.peak_d_c < 1.0,
                    "{described}: rms {} peak {}", m.rms_d_c, m.peak_d_c);
            }
            // a robot that falls over is a physical end of the run, said as such
            Err(SimError::TippedOver { .. }) => {}
            // an arm that swings past the model's range (a soft, heavily loaded joint without
            // damping): the physics when half the step ends the run the same way at the same time
            Err(SimError::ArmOutOfRange { t, joint, .. }) => {
                let mut finer = s.clone();
                finer.sim.dt = Some(dt / 2.0);
                let again = mrarm_core::run(common::model_of(&finer), false, &mut |_| {});
                let same = matches!(&again, Err(SimError::ArmOutOfRange { t: t2, joint: j2, .. })
                    if *j2 == joint && (t2 - t).abs() <= 1e-3 * t.max(1.0));
                prop_assert!(same, "{described}: joint q{joint} out of range at t = {t} s, at half the step: {again:?}");
            }
            Err(e) => prop_assert!(false, "{described}: {e}"),
        }
    }
}
