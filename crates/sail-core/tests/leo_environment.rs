//! Environment: exponential atmosphere (with the paper's 700 km check value), the Sun (paper
//! model and low-precision ephemeris), Earth shadow, J2.

use sail_core::leo::atmosphere::{ExponentialAtmosphere, VALLADO_TABLE};
use sail_core::leo::shadow::{conical, cylindrical, visible_fraction};
use sail_core::leo::srp::area_to_mass_from_a0;
use sail_core::leo::sun::{
    julian_date, low_precision_sun, paper_sun_default, paper_sun_direction, OBLIQUITY_PAPER_RAD,
    TROPICAL_YEAR_S,
};
use sail_core::leo::{ETA_PAPER, MU_EARTH_PAPER, R_EARTH_M, R_EARTH_PAPER_M};
use sail_core::{SailError, Vec3, AU_M, P_1AU_N_M2, R_SUN_M};

#[test]
fn the_paper_700_km_dynamic_pressure() {
    let rho = ExponentialAtmosphere.density(700e3).unwrap();
    assert_eq!(rho, 3.614e-14);
    let v = (MU_EARTH_PAPER / (R_EARTH_PAPER_M + 700e3)).sqrt();
    let am = area_to_mass_from_a0(2e-4, ETA_PAPER, P_1AU_N_M2).unwrap();
    let q = 0.5 * rho * v * v * am;
    // the model's value: 2.6254e-2 mm/s² with A/m = 25.7998 (half a unit of the last digit)
    assert!((q * 1e3 - 2.6254e-2).abs() < 0.5e-6, "{}", q * 1e3);
    // the paper's 2.63e-2 mm/s² is this value rounded to three digits; with its truncated
    // A/m = 25.79 the value would be 2.6244e-2, which rounds to 2.62e-2 instead
    assert!((q * 1e3 - 2.63e-2).abs() < 0.5e-4);
    let qp = 0.5 * rho * v * v * 25.79;
    assert!((qp * 1e3 - 2.6244e-2).abs() < 0.5e-6, "{}", qp * 1e3);
}

#[test]
fn exponential_rows_and_range() {
    let atm = ExponentialAtmosphere::new();
    for w in VALLADO_TABLE.windows(2) {
        let (h0, rho0, big_h) = w[0];
        assert!((atm.density(h0 * 1e3).unwrap() - rho0).abs() <= 1e-15 * rho0);
        // within a row: ρ0 exp(−(h − h0)/H), and the next row takes over at its base
        let mid = 0.5 * (h0 + w[1].0);
        let expect = rho0 * (-(mid - h0) / big_h).exp();
        assert!((atm.density(mid * 1e3).unwrap() - expect).abs() <= 1e-14 * expect);
        let just_below = atm.density(w[1].0 * 1e3 - 1e-6).unwrap();
        let from_row = rho0 * (-(w[1].0 - 1e-9 - h0) / big_h).exp();
        assert!((just_below - from_row).abs() <= 1e-9 * from_row);
        assert_eq!(atm.scale_height(h0 * 1e3).unwrap(), big_h * 1e3);
    }
    // above 1000 km: the last row; below the surface: nothing (the spacecraft has landed)
    let top = 3.019e-15 * (-(1500.0 - 1000.0) / 268.0f64).exp();
    assert!((atm.density(1500e3).unwrap() - top).abs() < 1e-15 * top);
    assert_eq!(atm.density(0.0).unwrap(), 1.225);
    for bad in [f64::NAN, f64::INFINITY, -2e5, -1e3, -1e-9] {
        assert!(matches!(
            atm.density(bad),
            Err(SailError::InvalidArgument { ref name, .. }) if name == "altitude_m"
        ));
    }
}

#[test]
fn the_exponential_table_is_continuous_across_its_rows_and_kinked() {
    // each row's exponential reaches the next row's base density to the table's 4 digits
    // (1.4e-3 at 25 km, ≤ 1e-4 above): the full run steps through the rows as kinks; the
    // scale height, the density's slope, changes there by up to ~50 %
    let atm = ExponentialAtmosphere::new();
    let mut largest_slope_change: f64 = 0.0;
    for w in VALLADO_TABLE.windows(2) {
        let h = w[1].0 * 1e3;
        let (below, above) = (atm.density(h - 1e-3).unwrap(), atm.density(h).unwrap());
        let jump = (above / below - 1.0).abs();
        let bound = if w[1].0 <= 25.0 { 1.4e-3 } else { 1.1e-4 };
        assert!(jump < bound, "{} km: {jump:e}", w[1].0);
        largest_slope_change = largest_slope_change.max((w[1].2 / w[0].2 - 1.0).abs());
    }
    assert!(largest_slope_change > 0.4, "{largest_slope_change}");
}

#[test]
fn julian_dates_of_meeus_chapter_7() {
    assert_eq!(julian_date(2000, 1, 1.5).unwrap(), 2451545.0);
    assert!((julian_date(1957, 10, 4.81).unwrap() - 2436116.31).abs() < 1e-6);
    assert!((julian_date(1987, 6, 19.5).unwrap() - 2446966.0).abs() < 1e-9);
    assert!(julian_date(2000, 13, 1.0).is_err());
}

#[test]
fn low_precision_sun_matches_meeus_example_25a() {
    // Meeus, Astronomical Algorithms (2nd ed.), example 25.a, 1992 October 13.0 TD:
    // apparent α = 13h13m31.4s = 198.38083°, δ = −7°47'06" = −7.78507°, R = 0.99766 AU.
    let (u, r) = low_precision_sun(2448908.5).unwrap();
    let ra = u.y.atan2(u.x).to_degrees().rem_euclid(360.0);
    let dec = u.z.asin().to_degrees();
    // the formula's stated precision is 0.01°
    assert!((ra - 198.38083).abs() < 0.01, "{ra}");
    assert!((dec + 7.78507).abs() < 0.01, "{dec}");
    assert!((r / AU_M - 0.99766).abs() < 1e-4, "{}", r / AU_M);
    // March equinox 2000: 20 March 07:35 UT, declination crosses 0 (0.4°/day there)
    let (u, _) = low_precision_sun(julian_date(2000, 3, 20.0 + 7.583 / 24.0).unwrap()).unwrap();
    assert!(u.z.asin().to_degrees().abs() < 0.01);
    assert!(low_precision_sun(f64::NAN).is_err());
}

#[test]
fn paper_sun_circular_on_the_ecliptic() {
    // starts at the vernal equinox (β⊙ = 0 for an equatorial orbit), declination = obliquity
    // at the June solstice, 23.44° (printed 23.48° and 23.5° in the paper)
    let s0 = paper_sun_default(0.0).unwrap();
    assert!((s0 - Vec3::x()).norm() < 1e-15);
    let s1 = paper_sun_default(TROPICAL_YEAR_S / 4.0).unwrap();
    assert!((s1.z.asin().to_degrees() - 23.44).abs() < 1e-12);
    assert!((OBLIQUITY_PAPER_RAD.to_degrees() - 23.48).abs() > 0.03);
    let s2 = paper_sun_default(TROPICAL_YEAR_S).unwrap();
    assert!((s2 - s0).norm() < 1e-12);
    let s = paper_sun_direction(1e5, 1.0, 3e7, 0.4).unwrap();
    assert!((s.norm() - 1.0).abs() < 1e-15);
    assert!(paper_sun_direction(0.0, 0.0, -1.0, 0.4).is_err());
}

/// The visible fraction by counting points of the solar disk not covered by the Earth's disk.
fn fraction_by_counting(a: f64, b: f64, c: f64) -> f64 {
    let n = 800;
    let (mut inside, mut visible) = (0usize, 0usize);
    for i in 0..n {
        for j in 0..n {
            let x = a * (2.0 * (i as f64 + 0.5) / n as f64 - 1.0);
            let y = a * (2.0 * (j as f64 + 0.5) / n as f64 - 1.0);
            if x * x + y * y <= a * a {
                inside += 1;
                if (x - c).powi(2) + y * y > b * b {
                    visible += 1;
                }
            }
        }
    }
    visible as f64 / inside as f64
}

#[test]
fn penumbra_fraction_is_the_disk_overlap() {
    for (a, b, c) in [
        (0.3, 1.0, 1.1),
        (0.3, 1.0, 0.8),
        (0.3, 1.0, 1.25),
        (1.0, 0.4, 0.2),
        (1.0, 0.4, 0.9),
        (0.5, 0.5, 0.5),
    ] {
        let f = visible_fraction(a, b, c);
        let g = fraction_by_counting(a, b, c);
        assert!((f - g).abs() < 3e-3, "{a} {b} {c}: {f} vs {g}");
    }
    assert_eq!(visible_fraction(0.3, 1.0, 0.5), 0.0);
    assert_eq!(visible_fraction(0.3, 1.0, 1.4), 1.0);
}

#[test]
fn earth_shadow_conical_and_cylindrical() {
    let sun = Vec3::new(AU_M, 0.0, 0.0);
    let r0 = R_EARTH_M + 700e3;
    let mut last = 0.0;
    let mut seen_partial = false;
    // walk from the anti-Sun point out of the shadow
    for k in 0..=12000 {
        let ang = std::f64::consts::PI - k as f64 * 1e-4;
        let r = Vec3::new(r0 * ang.cos(), r0 * ang.sin(), 0.0);
        let nu = conical(&r, &sun, R_EARTH_M, R_SUN_M).unwrap();
        assert!((0.0..=1.0).contains(&nu));
        assert!(nu >= last - 1e-12, "monotonic out of the shadow");
        seen_partial |= nu > 0.0 && nu < 1.0;
        last = nu;
        let cyl = cylindrical(&r, &sun, R_EARTH_M).unwrap();
        // the cone and the cylinder agree except in a thin band near the shadow boundary
        if (r.y.abs() - R_EARTH_M).abs() > 60e3 {
            assert_eq!(cyl, nu.round(), "at y = {}", r.y);
        }
    }
    assert!(seen_partial && last == 1.0, "{seen_partial} {last}");
    assert_eq!(
        conical(&Vec3::new(-r0, 0.0, 0.0), &sun, R_EARTH_M, R_SUN_M).unwrap(),
        0.0
    );
    assert_eq!(
        conical(&Vec3::new(r0, 0.0, 0.0), &sun, R_EARTH_M, R_SUN_M).unwrap(),
        1.0
    );
    assert!(conical(&Vec3::new(1.0, 0.0, 0.0), &sun, R_EARTH_M, R_SUN_M).is_err());
    assert!(cylindrical(&Vec3::zeros(), &Vec3::zeros(), R_EARTH_M).is_err());
}
