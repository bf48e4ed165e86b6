//! `identify` recovers the frequency and damping ratio of synthetic decays, with noise.

use mrarm_core::analysis::identify::identify;
use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64;

fn decay(f: f64, zeta: f64, noise: f64, seed: u64) -> (Vec<f64>, Vec<f64>) {
    let mut rng = Pcg64::seed_from_u64(seed);
    let wn = std::f64::consts::TAU * f;
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let dt = 1.0 / 1000.0;
    let n = (8.0 / (zeta * wn)).min(20.0) as usize * 1000;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let x = t
        .iter()
        .map(|&t| {
            let u = ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64) - 0.5;
            0.02 * (-zeta * wn * t).exp() * (wd * t).cos() + noise * 0.02 * u
        })
        .collect();
    (t, x)
}

#[test]
fn recovers_frequency_and_damping_within_two_percent() {
    for (k, &(f, zeta)) in [(3.0, 0.02), (4.7, 0.05), (7.0, 0.01), (1.5, 0.1)]
        .iter()
        .enumerate()
    {
        for noise in [0.0, 0.01] {
            let (t, x) = decay(f, zeta, noise, k as u64 + 1);
            let id = identify(&t, &x).unwrap();
            assert!(
                (id.natural_frequency_hz / f - 1.0).abs() < 0.02,
                "f {f}: {id:?}"
            );
            assert!(
                (id.fft_frequency_hz / f - 1.0).abs() < 0.02,
                "f {f}: fft {}",
                id.fft_frequency_hz
            );
            assert!(
                (id.zeta_envelope / zeta - 1.0).abs() < 0.02,
                "zeta {zeta} noise {noise}: {}",
                id.zeta_envelope
            );
            assert!(
                (id.zeta_log_decrement / zeta - 1.0).abs() < 0.05,
                "zeta {zeta}: ld {}",
                id.zeta_log_decrement
            );
            // the stated (statistical) uncertainty is small against the 2 % tolerance, and nonzero with noise
            assert!(id.zeta_envelope_sd < 0.02 * zeta, "{id:?}");
            if noise > 0.0 {
                assert!(id.zeta_envelope_sd > 0.0 && id.damped_frequency_sd_hz > 0.0);
            }
        }
    }
}

#[test]
fn refuses_what_is_not_a_decay() {
    let t: Vec<f64> = (0..100).map(|i| i as f64 * 0.01).collect();
    let flat = vec![1.0; 100];
    assert!(identify(&t, &flat).is_err());
    assert!(identify(&t[..5], &flat[..5]).is_err());
    let mut uneven = t.clone();
    uneven[50] += 0.003;
    assert!(identify(&uneven, &flat)
        .unwrap_err()
        .to_string()
        .contains("uniformly"));
}
