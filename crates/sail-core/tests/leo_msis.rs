//! NRLMSISE-00 against the reference distribution's published test output (the C code's
//! `nrlmsise-00_test`, printed to 7 significant digits in g/cm³ and K; its RHO is `gtd7`'s
//! total, without anomalous oxygen), and the SI wrapper's input checks.

use sail_core::leo::msis::{Ap, MsisInput, Nrlmsise00};
use sail_core::SailError;

/// (day, UT s, alt km, lat°, lon°, LST h, F10.7a, F10.7, Ap, history?, RHO g/cm³, T K).
type Case = (u32, f64, f64, f64, f64, f64, f64, f64, f64, bool, f64, f64);

const CASES: [Case; 13] = [
    (
        172,
        29000.0,
        400.0,
        60.0,
        -70.0,
        16.0,
        150.0,
        150.0,
        4.0,
        false,
        4.074714e-15,
        1241.416,
    ),
    (
        81,
        29000.0,
        400.0,
        60.0,
        -70.0,
        16.0,
        150.0,
        150.0,
        4.0,
        false,
        5.001846e-15,
        1161.710,
    ),
    (
        172,
        75000.0,
        1000.0,
        60.0,
        -70.0,
        16.0,
        150.0,
        150.0,
        4.0,
        false,
        2.756772e-18,
        1239.891,
    ),
    (
        172,
        29000.0,
        100.0,
        60.0,
        -70.0,
        16.0,
        150.0,
        150.0,
        4.0,
        false,
        3.584426e-10,
        206.8878,
    ),
    (
        172,
        29000.0,
        400.0,
        0.0,
        -70.0,
        16.0,
        150.0,
        150.0,
        4.0,
        false,
        4.809630e-15,
        1208.135,
    ),
    (
        172,
        29000.0,
        400.0,
        60.0,
        0.0,
        16.0,
        150.0,
        150.0,
        4.0,
        false,
        4.355866e-15,
        1212.712,
    ),
    (
        172,
        29000.0,
        400.0,
        60.0,
        -70.0,
        4.0,
        150.0,
        150.0,
        4.0,
        false,
        2.470651e-15,
        1112.999,
    ),
    (
        172,
        29000.0,
        400.0,
        60.0,
        -70.0,
        16.0,
        70.0,
        150.0,
        4.0,
        false,
        1.571889e-15,
        1024.848,
    ),
    (
        172,
        29000.0,
        400.0,
        60.0,
        -70.0,
        16.0,
        150.0,
        180.0,
        4.0,
        false,
        4.564420e-15,
        1293.374,
    ),
    (
        172,
        29000.0,
        400.0,
        60.0,
        -70.0,
        16.0,
        150.0,
        150.0,
        40.0,
        false,
        4.974543e-15,
        1347.389,
    ),
    (
        172,
        29000.0,
        0.0,
        60.0,
        -70.0,
        16.0,
        150.0,
        150.0,
        4.0,
        false,
        1.261066e-03,
        281.4648,
    ),
    (
        172,
        29000.0,
        400.0,
        60.0,
        -70.0,
        16.0,
        150.0,
        150.0,
        100.0,
        true,
        5.881940e-15,
        1408.608,
    ),
    (
        172,
        29000.0,
        100.0,
        60.0,
        -70.0,
        16.0,
        150.0,
        150.0,
        100.0,
        true,
        2.914304e-10,
        193.4071,
    ),
];

fn input(c: &Case) -> MsisInput {
    MsisInput {
        day_of_year: c.0,
        seconds_ut: c.1,
        altitude_m: c.2 * 1e3,
        latitude_rad: c.3.to_radians(),
        longitude_rad: c.4.to_radians(),
        f107_average: c.6,
        f107_previous_day: c.7,
        ap: if c.9 {
            Ap::History([c.8; 7])
        } else {
            Ap::Daily(c.8)
        },
        local_solar_time_h: Some(c.5),
    }
}

#[test]
fn reference_test_cases_to_the_printed_digits() {
    let m = Nrlmsise00::new();
    for c in &CASES {
        let out = m.evaluate(&input(c)).unwrap();
        // 7 printed digits: relative 5e-7 of the value, plus rounding of the last digit
        let rho_g_cm3 = out.density_without_anomalous_oxygen * 1e-3;
        assert!(
            (rho_g_cm3 / c.10 - 1.0).abs() < 1e-6,
            "{c:?}: {rho_g_cm3:e}"
        );
        assert!(
            (out.temperature / c.11 - 1.0).abs() < 1e-6,
            "{c:?}: {}",
            out.temperature
        );
        // the drag density exceeds it by the anomalous oxygen, and the split matches the
        // crate's own gtd7 total
        assert!(out.density >= out.density_without_anomalous_oxygen);
        let mut raw = nrlmsise00::Input::consistent(
            c.0 as i32,
            c.1,
            c.2,
            c.3,
            c.4,
            c.6,
            c.7,
            if c.9 {
                nrlmsise00::MagneticActivity::History { ap: [c.8; 7] }
            } else {
                nrlmsise00::MagneticActivity::Daily { ap: c.8 }
            },
        );
        raw.local_solar_time_h = c.5;
        let plain = nrlmsise00::Model::new().gtd7::<f64>(&raw).total_mass;
        assert!((out.density_without_anomalous_oxygen / plain - 1.0).abs() < 1e-12);
    }
}

#[test]
fn local_time_from_universal_time_and_longitude() {
    // derived LST: 29000/3600 − 70/15 = 3.39 h; the same as passing it explicitly
    let m = Nrlmsise00::new();
    let mut i = input(&CASES[0]);
    i.local_solar_time_h = None;
    let derived = m.density(&i).unwrap();
    i.local_solar_time_h = Some(29000.0 / 3600.0 - 70.0 / 15.0);
    assert_eq!(derived, m.density(&i).unwrap());
    // a longitude given as 290° east is the same place as −70°
    i.local_solar_time_h = None;
    i.longitude_rad = 290f64.to_radians();
    assert!((m.density(&i).unwrap() / derived - 1.0).abs() < 1e-12);
}

#[test]
fn bad_inputs_are_named() {
    let m = Nrlmsise00::new();
    let good = input(&CASES[0]);
    let cases: Vec<(MsisInput, &str)> = vec![
        (
            MsisInput {
                day_of_year: 0,
                ..good
            },
            "day_of_year",
        ),
        (
            MsisInput {
                seconds_ut: -1.0,
                ..good
            },
            "seconds_ut",
        ),
        (
            MsisInput {
                altitude_m: f64::NAN,
                ..good
            },
            "altitude_m",
        ),
        (
            MsisInput {
                altitude_m: -10.0,
                ..good
            },
            "altitude_m",
        ),
        (
            MsisInput {
                latitude_rad: 2.0,
                ..good
            },
            "latitude_rad",
        ),
        (
            MsisInput {
                f107_average: 0.0,
                ..good
            },
            "f107_average",
        ),
        (
            MsisInput {
                ap: Ap::Daily(-1.0),
                ..good
            },
            "ap",
        ),
        (
            MsisInput {
                ap: Ap::History([4.0, 4.0, f64::NAN, 4.0, 4.0, 4.0, 4.0]),
                ..good
            },
            "ap[2]",
        ),
        // beyond the model's domain (ap above 250, F10.7 outside [60, 350], the daily and
        // 81-day fluxes more than 200 apart)
        (
            MsisInput {
                ap: Ap::Daily(1e4),
                ..good
            },
            "ap",
        ),
        (
            MsisInput {
                ap: Ap::History([4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 251.0]),
                ..good
            },
            "ap[6]",
        ),
        (
            MsisInput {
                f107_previous_day: 1e4,
                ..good
            },
            "f107_previous_day",
        ),
        (
            MsisInput {
                f107_average: 59.0,
                ..good
            },
            "f107_average",
        ),
        (
            MsisInput {
                f107_average: 340.0,
                f107_previous_day: 139.0,
                ..good
            },
            "f107_previous_day, f107_average",
        ),
        (
            MsisInput {
                local_solar_time_h: Some(25.0),
                ..good
            },
            "local_solar_time_h",
        ),
    ];
    for (i, name) in cases {
        match m.evaluate(&i) {
            Err(SailError::InvalidArgument { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: {other:?}"),
        }
    }
}

/// Every input inside the accepted domain gives a finite, positive density and temperature:
/// a deterministic scan of 30 000 points weighted to the corners (the extreme F10.7, spread and ap
/// values, and 105–125 km at high latitude, where the model failed with ap = 400).
#[test]
fn the_accepted_domain_gives_finite_densities() {
    use sail_core::leo::msis::{F107_RANGE, MAX_AP, MAX_F107_SPREAD};
    let m = Nrlmsise00::new();
    let mut x = 0x2545_f491_4f6c_dd1d_u64;
    let mut uniform = move || {
        // xorshift64*: a fixed sequence, so a failure reproduces
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        (x.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    };
    let (flo, fhi) = F107_RANGE;
    let pick = |lo: f64, hi: f64, u: f64| match (u * 8.0) as u32 {
        0 => lo,
        1 => hi,
        _ => lo + (hi - lo) * u,
    };
    for k in 0..30_000 {
        let f107a = pick(flo, fhi, uniform());
        let spread = pick(-MAX_F107_SPREAD, MAX_F107_SPREAD, uniform()) * (1.0 - 1e-12);
        let f107 = (f107a + spread).clamp(flo, fhi);
        let ap = pick(0.0, MAX_AP, uniform());
        let altitude_m = if k % 3 == 0 {
            105e3 + 20e3 * uniform()
        } else {
            pick(0.0, 3e6, uniform())
        };
        let input = MsisInput {
            day_of_year: 1 + (uniform() * 365.999) as u32,
            seconds_ut: 86_400.0 * uniform(),
            altitude_m,
            latitude_rad: (uniform() - 0.5) * std::f64::consts::PI,
            longitude_rad: 20.0 * (uniform() - 0.5),
            f107_average: f107a,
            f107_previous_day: f107,
            ap: if k % 2 == 0 {
                Ap::Daily(ap)
            } else {
                Ap::History([ap, pick(0.0, MAX_AP, uniform()), ap, 0.0, MAX_AP, ap, ap])
            },
            local_solar_time_h: None,
        };
        let out = m
            .evaluate(&input)
            .unwrap_or_else(|e| panic!("{input:?}: {e}"));
        assert!(
            out.density > 0.0 && out.temperature > 0.0,
            "{input:?}: {out:?}"
        );
    }
}
