//! Keplerian elements (`sail_core::orbit::Keplerian`) against the analytic orbit
//! (`common::kepler`): state ⇄ elements round trips around an inclined ellipse, the conventions
//! of the circular equatorial case, and a hyperbola (a < 0, and the true anomaly beyond its
//! asymptote refused).

mod common;

use common::invalid_name;
use common::kepler::{Kepler, MU_EARTH};
use sail_core::orbit::{Keplerian, OrbitState};

#[test]
fn elements_round_trip_and_match_the_analytic_orbit() {
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.3);
    for j in 0..12 {
        let t = k.period() * j as f64 / 12.0 + 1.0;
        let s = k.state(t);
        let el = Keplerian::from_state(&s, MU_EARTH).unwrap();
        assert!((el.a_m - k.a).abs() < 1e-6);
        assert!((el.e - k.e).abs() < 1e-12);
        assert!((el.i_rad - 0.5).abs() < 1e-12);
        assert!((el.raan_rad - 1.0).abs() < 1e-12);
        assert!((el.argp_rad - 2.0).abs() < 1e-10);
        let back = el.to_state(MU_EARTH).unwrap();
        assert!((back.r_m - s.r_m).norm() < 1e-6);
        assert!((back.v_m_s - s.v_m_s).norm() < 1e-9);
    }
    // Degenerate conventions: circular equatorial → Ω = ω = 0, f measured from +x.
    let c = OrbitState::circular(MU_EARTH, 7e6).unwrap();
    let el = Keplerian::from_state(&c, MU_EARTH).unwrap();
    assert_eq!((el.raan_rad, el.argp_rad), (0.0, 0.0));
    assert!(el.true_anomaly_rad.abs() < 1e-15 && el.e < 1e-15 && el.i_rad == 0.0);
    // Hyperbola: a < 0.
    let hyp_a = 1e7 / (1.0 - 1.5 * 1.5);
    let h = Keplerian::new(hyp_a, 1.5, 0.1, 0.2, 0.3, 0.4).unwrap();
    assert!(h.a_m < 0.0);
    let back = Keplerian::from_state(&h.to_state(MU_EARTH).unwrap(), MU_EARTH).unwrap();
    assert!((back.e - 1.5).abs() < 1e-12 && (back.true_anomaly_rad - 0.4).abs() < 1e-12);
    assert_eq!(
        invalid_name(Keplerian::new(hyp_a, 1.5, 0.0, 0.0, 0.0, 3.0)),
        "true_anomaly_rad"
    );
}
