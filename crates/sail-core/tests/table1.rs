//! Table 1 of paper 001: the printed cells and the nine missions that reproduce them (the
//! runs themselves are checked from Python, in release, over the whole year).

use sail_core::leo::{MU_EARTH_PAPER, R_EARTH_PAPER_M};
use sail_core::mission::{table1_missions, InitialOrbit, PRINTED_TABLE1, TABLE1_DURATION_S};

#[test]
fn nine_cells_by_altitude_then_a0() {
    let keys: Vec<(f64, f64)> = PRINTED_TABLE1
        .iter()
        .map(|c| (c.altitude_km, c.a0_mm_s2))
        .collect();
    let want: Vec<(f64, f64)> = [500.0, 600.0, 700.0]
        .iter()
        .flat_map(|h| [0.1, 0.2, 0.3].map(|a| (*h, a)))
        .collect();
    assert_eq!(keys, want);
    let impacts: Vec<bool> = PRINTED_TABLE1.iter().map(|c| c.impact).collect();
    assert_eq!(impacts.iter().filter(|x| **x).count(), 1);
    assert!(impacts[2]);
    assert!((TABLE1_DURATION_S - 365.25 * 86400.0).abs() < 1e-6);
}

#[test]
fn missions_follow_the_study() {
    let missions = table1_missions(TABLE1_DURATION_S).unwrap();
    assert_eq!(missions.len(), 9);
    for (m, c) in missions.iter().zip(PRINTED_TABLE1.iter()) {
        assert_eq!(m.mu_m3_s2, MU_EARTH_PAPER);
        assert_eq!(m.earth_radius_m, R_EARTH_PAPER_M);
        assert!((m.plate.a0 - c.a0_mm_s2 * 1e-3).abs() < 1e-18);
        assert_eq!(m.duration_s, TABLE1_DURATION_S);
        let InitialOrbit::State(s) = m.initial else {
            panic!("the study starts from a state")
        };
        assert!((s.r_m.x - R_EARTH_PAPER_M - c.altitude_km * 1e3).abs() < 1e-6);
        assert_eq!(m.law.name(), "constrained_attitude");
    }
}

#[test]
fn bad_duration_is_named() {
    for d in [f64::NAN, -1.0, 0.0, f64::INFINITY] {
        let e = table1_missions(d).unwrap_err().to_string();
        assert!(e.contains("duration_s"), "{e}");
    }
}
