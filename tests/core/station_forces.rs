//! The stations' forces (docs/model.md §4) for every number of road-wheel stations from 2 to
//! 12: the right-hand side computes them in groups of four lanes, so the counts that fill a group,
//! leave lanes over, or fill every array are checked against the formulas station by station,
//! with wheels pushed off the ground so that some contacts are zero.

use crate::support as common;

use mrarm_core::plant::{rhs, Probe};
use mrarm_core::state::{State, MAX_STATES, MAX_WHEELS};
use mrarm_core::Model;

/// The default preset, one-way (so that the hull's accelerations are the chassis' own), with
/// `n` stations spread evenly over the default wheelbase.
fn model_with(n: usize) -> Model {
    let xs: Vec<String> = (0..n)
        .map(|i| format!("{:.4}", -0.44 + 0.88 * i as f64 / (n - 1) as f64))
        .collect();
    let wheels = format!("chassis.wheel_x=[{}]", xs.join(","));
    common::preset_model("default", &[&wheels, "sim.coupling=one-way"])
}

/// A state of the run on the bump, with every third wheel lifted 5 cm and every other wheel
/// moving at its own rate.
fn state_on_the_bump(m: &Model) -> State {
    let mut st = common::stops(m, &[2.7]).remove(0).state;
    let lay = &m.layout;
    for i in 0..lay.wheels {
        if i % 3 == 1 {
            st.y[lay.wheel + i] += 0.05;
        }
        if i % 2 == 0 {
            st.y[lay.wheel_rate + i] += 0.01 * (i as f64 + 1.0);
        }
    }
    st
}

/// `|a - b|` within `1e-12` of the larger magnitude (and of 1 for values near zero).
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0)
}

#[test]
fn every_station_count_gives_each_station_its_own_force() {
    for n in 2..=MAX_WHEELS {
        let m = model_with(n);
        let st = state_on_the_bump(&m);
        let (lay, ch) = (&m.layout, &m.chassis);
        let mut dy = [0.0; MAX_STATES];
        let mut p = Probe::default();
        rhs(&m, st.t, &st.y, st.command, &mut dy, &mut p);

        let (z, theta) = (st.y[lay.hull], st.y[lay.hull + 1]);
        let (dz, dtheta) = (st.y[lay.hull_rate], st.y[lay.hull_rate + 1]);
        let (s, c) = theta.sin_cos();
        let x_hull = ch.speed * st.t;
        let (mut sum_f, mut sum_m, mut lifted) = (0.0, 0.0, 0);
        for i in 0..n {
            let a = ch.stations()[i];
            let (zw, dzw) = (st.y[lay.wheel + i], st.y[lay.wheel_rate + i]);
            let (height, slope) = m.track.at(&m.road, x_hull + a);
            let w = ch.contact_static()[i];
            let contact =
                (w + ch.k_t * (height - zw - ch.gap()[i]) + ch.c_t * (slope * ch.speed - dzw))
                    .max(0.0);
            lifted += usize::from(contact == 0.0);
            let fs = ch.k_s * (zw - z - a * s) + ch.c_s * (dzw - dz - a * dtheta * c);
            let ddzw = (contact - w - fs) / ch.wheel_mass;
            assert_eq!(dy[lay.wheel + i], dzw, "{n} stations: station {i}'s rate");
            assert!(
                close(dy[lay.wheel_rate + i], ddzw),
                "{n} stations: station {i}'s acceleration {} against {ddzw}",
                dy[lay.wheel_rate + i]
            );
            assert!(
                close(p.contact[i], contact),
                "{n} stations: station {i}'s contact {} against {contact}",
                p.contact[i]
            );
            let f = ch.suspension_static()[i] + fs;
            sum_f += f;
            sum_m += f * a * c;
        }
        assert!(lifted >= n / 3, "{n} stations: {lifted} lifted wheels");
        assert!(
            p.contact[n..].iter().all(|&f| f == 0.0),
            "{n} stations: a contact past the last station"
        );
        let (ddz, ddtheta) = ch.hull_accelerations(sum_f, sum_m, (s, c), dtheta);
        assert!(
            close(dy[lay.hull_rate], ddz) && close(dy[lay.hull_rate + 1], ddtheta),
            "{n} stations: hull accelerations {:?} against {:?}",
            (dy[lay.hull_rate], dy[lay.hull_rate + 1]),
            (ddz, ddtheta)
        );
        // the rates that follow the wheels' are the arm's, not what the lanes past n computed
        assert_eq!(dy[lay.arm], st.y[lay.arm + 2], "{n} stations");
    }
}
