//! Events of the DOP853 integrator: apoapsis and periapsis located on the dense output against
//! the analytic Kepler times (`common::kepler`), a terminal event stopping a run at the
//! analytic time (samples, steps and dense output ending there), the located state just past
//! each zero, and the crossing filters.

mod common;

use common::kepler::{Kepler, MU_EARTH};
use common::{apoapsis_g, state_of};
use sail_core::propagation::{
    apoapsis, integrate, periapsis, radius_crossing, Crossing, Event, Output, Stop,
};
use std::f64::consts::PI;

#[test]
fn apsis_events_are_located_to_a_microsecond() {
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.3);
    let p = k.period();
    let t_end = 10.25 * p;
    let events = [apoapsis(), periapsis(), Event::new("both", apoapsis_g)];
    // Start 100 s after periapsis (at periapsis itself r·v is ±round-off, which may or may not
    // count as a crossing).
    let sol = integrate(
        &k.dynamics(),
        100.0,
        &k.state(100.0).to_array(),
        t_end,
        &k.options(1e-13),
        &events,
        &Output::default(),
    )
    .unwrap();
    let apo: Vec<_> = sol.events.iter().filter(|h| h.event == 0).collect();
    let peri: Vec<_> = sol.events.iter().filter(|h| h.event == 1).collect();
    let both: Vec<_> = sol.events.iter().filter(|h| h.event == 2).collect();
    assert_eq!(apo.len(), 10);
    // Periapses at k·P, k = 1..10.
    assert_eq!(peri.len(), 10);
    assert_eq!(both.len(), 20);
    // The root finder works to machine precision on the dense output, so the timing error is
    // the integration's along-track drift over the orbits divided by the speed: at rtol 1e-13
    // (1e-12 gives ~1e-9 a ≈ 1e-2 m after 10 orbits, i.e. ~2e-6 s) it is a few 1e-7 s.
    let worst = apo
        .iter()
        .enumerate()
        .map(|(j, h)| (h.t - (j as f64 + 0.5) * p).abs())
        .fold(0.0, f64::max);
    println!("apoapsis times: worst error {worst:.2e} s");
    for (j, h) in apo.iter().enumerate() {
        let exact = (j as f64 + 0.5) * p;
        assert!(
            (h.t - exact).abs() < 1e-6,
            "apoapsis {j}: {:e} s",
            h.t - exact
        );
        assert_eq!(h.crossing, Crossing::Falling);
        let r = state_of(&h.y).r_m.norm();
        assert!((r - k.a * (1.0 + k.e)).abs() < 1e-8 * k.a);
    }
    for (j, h) in peri.iter().enumerate() {
        let exact = (j as f64 + 1.0) * p;
        assert!(
            (h.t - exact).abs() < 1e-6,
            "periapsis {j}: {:e} s",
            h.t - exact
        );
        assert_eq!(h.crossing, Crossing::Rising);
    }
    // In time order.
    assert!(sol.events.windows(2).all(|w| w[0].t <= w[1].t));
    // Each located just past its zero: the function at the hit's own state has the sign it
    // crosses to (a run restarted there does not find the same zero again), and `g` is it.
    for h in &sol.events {
        let g = events[h.event].value(h.t, &h.y).unwrap();
        assert_eq!(g, h.g);
        match h.crossing {
            Crossing::Rising => assert!(g >= 0.0, "{h:?}"),
            Crossing::Falling => assert!(g <= 0.0, "{h:?}"),
            Crossing::Either => {}
        }
    }
}

#[test]
fn an_event_with_a_tolerance_is_located_to_it_past_its_zero() {
    // r = a on the way out, located to 0.5 s instead of machine precision: within 0.5 s of
    // the analytic time (the run itself is good to ~1e-7 s), after it, and r beyond a
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.3);
    let t_exact = (PI / 2.0 - k.e) / k.mean_motion();
    for tol in [0.0, 1e-3, 0.5] {
        let ev = [radius_crossing("r = a", k.a)
            .direction(Crossing::Rising)
            .terminal()
            .tolerance(tol)];
        assert_eq!(ev[0].tolerance_s, tol);
        let sol = integrate(
            &k.dynamics(),
            0.0,
            &k.state(0.0).to_array(),
            k.period(),
            &k.options(1e-12),
            &ev,
            &Output::default(),
        )
        .unwrap();
        let dt = sol.t - t_exact;
        assert!(dt > -1e-6 && dt <= tol + 1e-6, "tol {tol}: {dt:e}");
        assert!(state_of(&sol.y).r_m.norm() >= k.a, "tol {tol}");
        assert!(sol.events[0].g >= 0.0);
    }
    // a negative or NaN tolerance is machine precision
    for bad in [-1.0, f64::NAN] {
        assert_eq!(radius_crossing("r", 1.0).tolerance(bad).tolerance_s, 0.0);
    }
}

#[test]
fn a_terminal_event_stops_the_run_at_the_analytic_time() {
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.3);
    // Radius r_c = a on the way out: E = π/2, t = (E − e sin E)/n.
    let t_exact = (PI / 2.0 - k.e) / k.mean_motion();
    let ev = [radius_crossing("r = a", k.a)
        .direction(Crossing::Rising)
        .terminal()];
    let times: Vec<f64> = (0..=10).map(|j| j as f64 * k.period() / 10.0).collect();
    let sol = integrate(
        &k.dynamics(),
        0.0,
        &k.state(0.0).to_array(),
        5.0 * k.period(),
        &k.options(1e-12),
        &ev,
        &Output {
            sample_times: times,
            keep_steps: true,
            keep_dense: true,
        },
    )
    .unwrap();
    assert_eq!(sol.stop, Stop::Event(0));
    assert_eq!(sol.events.len(), 1);
    assert!((sol.t - t_exact).abs() < 1e-6, "{:e}", sol.t - t_exact);
    assert!((state_of(&sol.y).r_m.norm() - k.a).abs() < 1e-6);
    // Samples stop at the event; the dense output ends there.
    assert!(sol.samples.iter().all(|p| p.t <= sol.t));
    assert_eq!(sol.samples.len(), 3); // t = 0, P/10, 2P/10 (t_exact ≈ 0.2 P)
    assert_eq!(sol.dense.as_ref().unwrap().span().unwrap().1, sol.t);
    assert_eq!(sol.steps.last().unwrap().t, sol.t);
}

#[test]
fn crossing_filters() {
    assert_eq!(Crossing::Rising.detect(-1.0, 1.0), Some(Crossing::Rising));
    assert_eq!(Crossing::Rising.detect(1.0, -1.0), None);
    assert_eq!(Crossing::Falling.detect(1.0, 0.0), Some(Crossing::Falling));
    assert_eq!(Crossing::Either.detect(1.0, -1.0), Some(Crossing::Falling));
    assert_eq!(Crossing::Either.detect(0.0, 1.0), None);
    assert_eq!(Crossing::Either.detect(1.0, 2.0), None);
}
