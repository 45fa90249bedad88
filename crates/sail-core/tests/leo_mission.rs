//! The LEO missions of paper 001 §V: the study's conventions, input checks, the impact event,
//! the located switches against a tight-tolerance run that steps through them, the
//! orbit-averaged run against the full one, the held attitude against the recomputed one,
//! repeatability and interruption. Durations are short (hours to days) to keep the debug
//! profile quick.

mod common;

use common::assert_names;
use sail_core::guidance::attitude::{Objective, Rate};
use sail_core::leo::atmosphere::VALLADO_TABLE;
use sail_core::leo::{FlatPlate, FreeMolecular, MU_EARTH};
use sail_core::leo::{MU_EARTH_PAPER, R_EARTH_PAPER_M};
use sail_core::mission::{
    averaged_rates, run_averaged, run_full, run_missions, AttitudeMode, AveragedRates,
    FullCoordinates, InitialOrbit, LeoAtmosphere, LeoEnd, LeoMission, Quadrature, Switches,
    PAPER_YEAR_S,
};
use sail_core::orbit::{Equinoctial, Keplerian};
use sail_core::steering::{
    ConstrainedAttitude, FixedNormal, InclinationGoal, InclinationOptimum, PlateSteering,
};
use sail_core::{Vec3, AU_M};
use std::sync::Arc;

const DAY: f64 = 86_400.0;

/// A change to a mission.
type Edit = Box<dyn Fn(&mut LeoMission)>;

fn srp_law() -> Arc<dyn PlateSteering> {
    Arc::new(InclinationOptimum::srp_only(InclinationGoal::Raise))
}

fn paper(altitude_m: f64, days: f64) -> LeoMission {
    LeoMission::paper(altitude_m, 2e-4, days * DAY, srp_law()).unwrap()
}

#[test]
fn the_paper_conventions_set_the_start_the_plate_and_the_sun() {
    let m = paper(700e3, 1.0);
    let s = m.initial_state().unwrap();
    let r0 = R_EARTH_PAPER_M + 700e3;
    assert_eq!(s.r_m, Vec3::new(r0, 0.0, 0.0));
    assert_eq!(s.v_m_s, Vec3::new(0.0, (MU_EARTH_PAPER / r0).sqrt(), 0.0));
    // A/m = a0 / (2 η P) with η = 0.85, P = 4.56e-6 N/m²
    assert!((m.plate.area_to_mass - 2e-4 / (2.0 * 0.85 * 4.56e-6)).abs() < 1e-12);
    assert_eq!(
        (
            m.plate.gas.sigma_n,
            m.plate.gas.sigma_t,
            m.plate.gas.vb_over_v
        ),
        (0.8, 0.8, 0.05)
    );
    // s = (cos L, cos ε sin L, sin ε sin L), L = 2πt / 365.25 d
    let sun = m.sun_ephemeris().unwrap();
    let eps = 23.44_f64.to_radians();
    for (t, l) in [
        (0.0, 0.0),
        (PAPER_YEAR_S / 4.0, std::f64::consts::FRAC_PI_2),
    ] {
        let d = sun.sun_position_m(t).unwrap() / AU_M;
        let want = Vec3::new(l.cos(), eps.cos() * l.sin(), eps.sin() * l.sin());
        assert!((d - want).norm() < 1e-12, "t = {t}: {d:?} vs {want:?}");
    }
    assert!(!m.j2 && m.floor_altitude_m == 0.0 && m.attitude == AttitudeMode::Recomputed);
}

#[test]
fn bad_input_is_refused_by_name_before_anything_runs() {
    let law = srp_law();
    assert_names(
        LeoMission::paper(-1.0, 2e-4, DAY, law.clone()),
        "altitude_m",
    );
    assert_names(LeoMission::paper(700e3, -2e-4, DAY, law.clone()), "a0");
    assert_names(
        LeoMission::paper(700e3, 2e-4, f64::NAN, law.clone()),
        "duration_s",
    );
    assert_names(
        LeoMission::paper(700e3, 2e-4, f64::INFINITY, law.clone()),
        "duration_s",
    );
    let base = paper(700e3, 1.0);
    // a perigee below the surface
    let mut m = base.clone();
    let el = Keplerian::new(R_EARTH_PAPER_M + 300e3, 0.1, 0.1, 0.0, 0.0, 0.0).unwrap();
    m.initial = InitialOrbit::Elements(el);
    assert_names(run_full(&m, None), "initial");
    assert_names(run_averaged(&m, None), "initial");
    // a perigee under the floor
    let mut m = base.clone();
    m.floor_altitude_m = 800e3;
    assert_names(m.run(None), "initial");
    let cases: Vec<(Edit, &str)> = vec![
        (Box::new(|m| m.sample_step_s = 0.0), "sample_step_s"),
        (Box::new(|m| m.sample_step_s = 1e-3), "sample_step_s"),
        (Box::new(|m| m.floor_altitude_m = -1.0), "floor_altitude_m"),
        (Box::new(|m| m.rtol = 0.5), "rtol"),
        (Box::new(|m| m.averaged_rtol = f64::NAN), "averaged_rtol"),
        (Box::new(|m| m.plate.a0 = -1e-4), "a0"),
        (Box::new(|m| m.duration_s = -1.0), "duration_s"),
        (
            Box::new(|m| m.attitude = AttitudeMode::Held { interval_s: 0.0 }),
            "attitude.interval_s",
        ),
        (Box::new(|m| m.max_steps = 0), "max_steps"),
        (
            Box::new(|m| m.averaged_warmup_revolutions = f64::NAN),
            "averaged_warmup_revolutions",
        ),
        (Box::new(|m| m.mu_m3_s2 = 0.0), "mu_m3_s2"),
    ];
    for (set, name) in cases {
        let mut m = base.clone();
        set(&mut m);
        let calls = std::cell::Cell::new(0);
        let mut cb = |_t: f64| {
            calls.set(calls.get() + 1);
            true
        };
        assert_names(run_full(&m, Some(&mut cb)), name);
        assert_eq!(calls.get(), 0, "{name}: the run started");
    }
}

#[test]
fn an_impact_is_located_at_the_floor() {
    // face-on to the flow at 200 km: the plate decays within minutes
    let mut m = LeoMission::paper(
        200e3,
        2e-4,
        DAY,
        Arc::new(FixedNormal::new(Vec3::x()).unwrap()),
    )
    .unwrap();
    m.floor_altitude_m = 120e3;
    m.sample_step_s = 60.0;
    let r = m.run(None).unwrap();
    assert_eq!(r.summary.end, LeoEnd::Impact);
    let t_hit = r.summary.impact_t_s.expect("an impact time");
    assert!(t_hit > 60.0 && t_hit < DAY, "t = {t_hit}");
    let h = r.final_state.r_m.norm() - R_EARTH_PAPER_M;
    assert!((h - 120e3).abs() < 1e-3, "altitude at the event {h} m");
    assert!(r.samples.iter().all(|s| s.t_s <= t_hit));
    assert!(r.summary.delta_a_m < -50e3);
}

#[test]
fn located_switches_agree_with_a_tight_run_stepping_through_them() {
    // at rtol 1e-10, where the integration's own error over half a day lies well below the
    // bounds below (at the default 1e-9 the Δi differs by 2.7e-9 rad)
    let mut located = paper(700e3, 0.5);
    located.rtol = 1e-10;
    let mut tight = located.clone();
    tight.switches = Switches::Ignore;
    tight.rtol = 1e-13;
    // the rows too: the orbit starts on the table's 700 km row and crosses it twice a
    // revolution
    let mut rows = located.clone();
    rows.switches = Switches::LocateWithRows;
    let a = located.run(None).unwrap().summary;
    let b = tight.run(None).unwrap().summary;
    let c = rows.run(None).unwrap().summary;
    // cos θ changes sign twice a revolution (≈ 7.6 revolutions in half a day)
    assert!(a.switches >= 14, "{} switches", a.switches);
    assert!(
        c.switches >= a.switches + 14,
        "{} and {}",
        c.switches,
        a.switches
    );
    assert_eq!(b.switches, 0);
    for x in [&a, &c] {
        assert!(
            (x.delta_i_rad - b.delta_i_rad).abs() < 1e-9,
            "Δi {} vs {}",
            x.delta_i_rad,
            b.delta_i_rad
        );
        assert!(
            (x.delta_a_m - b.delta_a_m).abs() < 0.05,
            "Δa {} vs {}",
            x.delta_a_m,
            b.delta_a_m
        );
    }
    assert!(a.delta_i_rad > 1e-4 && a.delta_a_m.abs() > 100.0);
}

#[test]
fn the_averaged_run_follows_the_full_run() {
    // SRP only (no air), 700 km, 10 days: e grows to ≈ 0.019 and i to ≈ 0.32°.
    let mut full = paper(700e3, 10.0);
    full.atmosphere = LeoAtmosphere::None;
    let mut avg = full.clone();
    avg.propagation = sail_core::mission::Propagation::Averaged;
    let f = full.run(None).unwrap().summary;
    let a = avg.run(None).unwrap().summary;
    assert_eq!((f.end, a.end), (LeoEnd::Completed, LeoEnd::Completed));
    // The osculating elements of the full run oscillate about the mean ones within a
    // revolution: i by ~a0/(v n) ≈ 2.5e-5 rad, a by ~2a²a0/(h n) ≈ 0.2 km; the gains compare an
    // osculating end with a mean end, so they agree to these amplitudes, not better.
    let di = (a.delta_i_rad - f.delta_i_rad).abs();
    assert!(
        di < 5e-5 && di < 0.01 * f.delta_i_rad,
        "Δi {} vs {}",
        a.delta_i_rad,
        f.delta_i_rad
    );
    assert!(
        (a.delta_a_m - f.delta_a_m).abs() < 500.0,
        "Δa {} vs {}",
        a.delta_a_m,
        f.delta_a_m
    );
    assert!((a.final_e - f.final_e).abs() < 1e-4 * 10.0 && f.final_e > 0.01);
    // and the averaged run does a fraction of the work
    assert!(a.evaluations * 20 < f.evaluations);
}

#[test]
fn the_averaged_run_reports_progress_without_restarting_and_can_be_interrupted() {
    let mut m = paper(700e3, 30.0);
    m.atmosphere = LeoAtmosphere::None;
    m.propagation = sail_core::mission::Propagation::Averaged;
    let run = |m: &LeoMission, stop_after: f64| {
        let mut seen = Vec::new();
        let mut cb = |t: f64| {
            seen.push(t);
            t < stop_after
        };
        let r = m.run(Some(&mut cb)).unwrap();
        (r, seen)
    };
    // the callback's cadence does not change the integration: one run, the same steps
    let (a, seen_a) = run(&m, f64::INFINITY);
    m.progress_step_s = 15.0 * DAY;
    let (b, seen_b) = run(&m, f64::INFINITY);
    assert_eq!(a.summary.end, LeoEnd::Completed, "{seen_a:?}");
    assert_eq!(a.final_state, b.final_state);
    assert_eq!(a.summary.evaluations, b.summary.evaluations);
    assert!(
        seen_a.len() > seen_b.len() && seen_b.len() >= 2,
        "{seen_a:?} {seen_b:?}"
    );
    assert!(seen_a.windows(2).all(|w| w[1] > w[0]));
    assert_eq!(seen_a.last().copied(), Some(30.0 * DAY));
    // interrupted after 5 days: it ends at the first step past the call that said stop
    m.progress_step_s = DAY;
    let (c, seen_c) = run(&m, 5.0 * DAY);
    assert_eq!(c.summary.end, LeoEnd::Interrupted, "{seen_a:?} {seen_c:?}");
    let t_end = c.summary.final_t_s;
    assert!((5.0 * DAY..30.0 * DAY).contains(&t_end), "{t_end}");
    assert!(
        matches!(seen_c.as_slice(), [.., before, last] if *before < 5.0 * DAY && *last == t_end)
    );
    assert!(c.samples.last().is_some_and(|s| s.t_s <= t_end));
}

#[test]
fn the_averaging_quadrature_is_converged_and_cut_at_the_switches() {
    // SRP only: between the cuts the integrand is smooth (with air, the drag's |t̂·N̂| has
    // kinks where the normal passes edge-on, which the rule does not cut)
    let mut m = paper(700e3, 1.0);
    m.atmosphere = LeoAtmosphere::None;
    let model = m.force_model(srp_law()).unwrap();
    let el = Keplerian::new(R_EARTH_PAPER_M + 900e3, 0.02, 0.1, 0.7, 1.3, 0.0).unwrap();
    let eq: Equinoctial = el.to_equinoctial().unwrap();
    // the orbit spans 760–1040 km: the table's 800, 900 and 1000 km rows are cut too
    let rows: Vec<f64> = VALLADO_TABLE
        .iter()
        .map(|r| R_EARTH_PAPER_M + r.0 * 1e3)
        .collect();
    let coarse = Quadrature::new(8, 8)
        .unwrap()
        .with_radius_cuts(rows.clone());
    let fine = Quadrature::new(32, 24)
        .unwrap()
        .with_radius_cuts(rows.clone());
    let a = averaged_rates(&model, None, MU_EARTH_PAPER, 5.0 * DAY, &eq, &coarse).unwrap();
    let b = averaged_rates(&model, None, MU_EARTH_PAPER, 5.0 * DAY, &eq, &fine).unwrap();
    assert_eq!((a.cuts, b.cuts), (2, 2));
    for (x, y, scale) in [(a.p, b.p, b.p.abs()), (a.h, b.h, b.h.abs().max(b.k.abs()))] {
        assert!((x - y).abs() < 1e-9 * scale, "{x} vs {y}");
    }
    // one panel: its ends are the same point and see no zero; the nodes do (the switching
    // function changes sign between two of them), and the panel is cut at both zeros
    let unsplit = Quadrature::new(1, 8).unwrap().with_radius_cuts(rows);
    let c = averaged_rates(&model, None, MU_EARTH_PAPER, 5.0 * DAY, &eq, &unsplit).unwrap();
    assert_eq!(c.cuts, 2);
    assert!(
        (c.h - b.h).abs() < 1e-9 * b.h.abs().max(b.k.abs()),
        "{} vs {}",
        c.h,
        b.h
    );
}

/// The averaged rates of `el` at `t_s` under `model` by the default 8 × 8 rule and by a
/// 64 × 24 one, both cut at the exponential table's rows as the averaged run cuts them.
fn coarse_and_fine(
    model: &sail_core::mission::FlatPlateLeo,
    mu: f64,
    t_s: f64,
    el: &Equinoctial,
) -> (AveragedRates, AveragedRates) {
    let rows: Vec<f64> = VALLADO_TABLE
        .iter()
        .skip(1)
        .map(|r| R_EARTH_PAPER_M + r.0 * 1e3)
        .collect();
    let rates = |panels, nodes| {
        let q = Quadrature::new(panels, nodes)
            .unwrap()
            .with_radius_cuts(rows.clone());
        averaged_rates(model, None, mu, t_s, el, &q).unwrap()
    };
    (rates(8, 8), rates(64, 24))
}

/// The largest of the averaged rates of f, g, h and k.
fn largest_element_rate(r: &AveragedRates) -> f64 {
    [r.f, r.g, r.h, r.k]
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()))
}

#[test]
fn a_switch_there_and_back_within_one_panel_is_found_at_the_nodes_and_cut() {
    // the paper's law at 600 km, 0.1 mm/s², on an orbit of e = 0.01, i = 0.1 rad: in the
    // panel [π/2, 3π/4] of the eight the law jumps off the NDS just past the panel's start
    // and comes back to it continuously just before its end, so the seam's switching
    // function has the same sign at both ends and the panel-end samples see no zero; its
    // nodes do, and the sub-interval is cut at the two zeros (4 switch cuts in all, not 2;
    // and a fifth between them, at 1.748 rad, where the law's normal moves from the boundary
    // a_t = 0 into the interior: a kink)
    let a0 = 1e-4;
    let m = LeoMission::paper(600e3, a0, DAY, sail_core::mission::paper_law(a0).unwrap()).unwrap();
    let model = m.force_model(m.law.clone()).unwrap();
    let el0 = Equinoctial::from_state(&m.initial_state().unwrap(), m.mu_m3_s2).unwrap();
    let (d, incl, ecc) = (231.0f64, 0.1f64, 0.01);
    let el = Equinoctial {
        f: ecc * d.cos(),
        g: ecc * d.sin(),
        h: (incl / 2.0).tan() * (0.3 * d).cos(),
        k: (incl / 2.0).tan() * (0.3 * d).sin(),
        ..el0
    };
    let (coarse, fine) = coarse_and_fine(&model, m.mu_m3_s2, d * DAY, &el);
    assert_eq!((coarse.cuts, fine.cuts), (5, 5));
    // the element rates to 2e-3 of the largest (integrated across the two jumps, as before
    // the nodes were read, ⟨dg/dt⟩ was 7.4e-3 of it off, ⟨dh/dt⟩ 2.0e-4)
    let scale = largest_element_rate(&fine);
    for (x, y) in [
        (coarse.f, fine.f),
        (coarse.g, fine.g),
        (coarse.h, fine.h),
        (coarse.k, fine.k),
    ] {
        assert!((x - y).abs() < 2e-3 * scale, "{x} vs {y}");
    }
    assert!(
        (coarse.h - fine.h).abs() < 1e-5 * scale,
        "{} vs {}",
        coarse.h,
        fine.h
    );
}

#[test]
fn the_averaging_quadrature_is_cut_where_the_law_moves_into_the_interior() {
    // the paper's law at 700 km, 0.2 mm/s², after 100 averaged days (e ≈ 0.055): off the
    // seam the law's normal moves from the boundary a_t = 0 into the interior (the regions
    // full → srp_dominated), continuously but with a jump in its derivative; the quadrature
    // finds that kink at its nodes (the law's kink function changes sign) and cuts there:
    // 5 cuts (cos θ twice, the seam twice, the kink once), and the 8 × 8 rule matches a
    // 64 × 24 one to 2.0e-7 of the largest element rate (without the cut, 4 cuts and 1.1e-4)
    let a0 = 2e-4;
    let mut m = LeoMission::paper(
        700e3,
        a0,
        100.0 * DAY,
        sail_core::mission::paper_law(a0).unwrap(),
    )
    .unwrap();
    m.propagation = sail_core::mission::Propagation::Averaged;
    let r = m.run(None).unwrap();
    assert_eq!(r.summary.end, LeoEnd::Completed);
    let el = Equinoctial::from_state(&r.final_state, m.mu_m3_s2).unwrap();
    let model = m.force_model(m.law.clone()).unwrap();
    let (coarse, fine) = coarse_and_fine(&model, m.mu_m3_s2, 100.0 * DAY, &el);
    let worst = [
        coarse.f - fine.f,
        coarse.g - fine.g,
        coarse.h - fine.h,
        coarse.k - fine.k,
    ]
    .iter()
    .fold(0.0f64, |m, x| m.max(x.abs()))
        / largest_element_rate(&fine);
    assert_eq!((coarse.cuts, fine.cuts), (5, 5));
    assert!(worst < 1e-5, "{worst:e}");
    assert!(
        (coarse.p - fine.p).abs() < 1e-5 * fine.p.abs(),
        "{} vs {}",
        coarse.p,
        fine.p
    );
}

#[test]
fn the_held_attitude_differs_from_the_recomputed_one_by_a_little() {
    let recomputed = paper(700e3, 0.5);
    let mut held = recomputed.clone();
    held.attitude = AttitudeMode::Held { interval_s: 60.0 };
    let a = recomputed.run(None).unwrap().summary;
    let b = held.run(None).unwrap().summary;
    let rel = (a.delta_i_rad - b.delta_i_rad).abs() / a.delta_i_rad;
    assert!(
        rel > 0.0 && rel < 0.02,
        "Δi {} vs {}",
        a.delta_i_rad,
        b.delta_i_rad
    );
}

#[test]
fn runs_are_bit_identical() {
    let m = paper(600e3, 0.3);
    assert_eq!(m.run(None).unwrap(), m.run(None).unwrap());
    let mut avg = paper(600e3, 12.0);
    avg.atmosphere = LeoAtmosphere::None;
    avg.propagation = sail_core::mission::Propagation::Averaged;
    assert_eq!(avg.run(None).unwrap(), avg.run(None).unwrap());
}

#[test]
fn missions_run_in_parallel_are_bit_identical_to_each_run_alone() {
    let mut avg = paper(600e3, 3.0);
    avg.propagation = sail_core::mission::Propagation::Averaged;
    let mut bad = paper(700e3, 0.2);
    bad.rtol = -1.0; // refused by its own run; the others still run
    let missions = vec![paper(700e3, 0.2), avg, bad, paper(500e3, 0.1)];
    let finished = std::sync::Mutex::new(Vec::new());
    let stop = std::sync::atomic::AtomicBool::new(false);
    let runs = run_missions(&missions, &stop, &|k| finished.lock().unwrap().push(k));
    assert_eq!(runs.len(), missions.len());
    for (k, (m, run)) in missions.iter().zip(&runs).enumerate() {
        match (m.run(None), run.as_ref().expect("not stopped")) {
            (Ok(alone), Ok(together)) => assert_eq!(&alone, together, "mission {k}"),
            (Err(alone), Err(together)) => assert_eq!(alone.to_string(), together.to_string()),
            _ => panic!("mission {k}: the parallel run and the run alone disagree"),
        }
    }
    let mut done = finished.into_inner().unwrap();
    done.sort_unstable();
    assert_eq!(done, vec![0, 1, 2, 3]);
    // stopped before the start: nothing runs
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    assert!(run_missions(&missions, &stop, &|_| {})
        .iter()
        .all(Option::is_none));
}

#[test]
fn a_run_grinding_through_one_segment_still_reports_and_can_be_stopped() {
    // The SRP-only law from a circular equatorial start at 185 km slides along cos θ = 0 (its
    // own lift moves the node line faster than the orbit moves along it): the run takes tens
    // of thousands of tiny steps per simulated minute without reaching a segment's end (a
    // day). The callback is called from within the segment every PROGRESS_WALL_S of wall
    // time, and stopping there ends the run with what it has.
    let m = paper(185e3, 1.0);
    let mut seen = Vec::new();
    let mut cb = |t: f64| {
        seen.push(t);
        false
    };
    let r = m.run(Some(&mut cb)).unwrap();
    assert_eq!(r.summary.end, LeoEnd::Interrupted);
    assert_eq!(seen.len(), 1);
    assert!(seen[0] < m.progress_step_s && seen[0] > 0.0, "{seen:?}");
    assert_eq!(r.summary.final_t_s, seen[0]);
    assert!(r.summary.steps >= 64, "{}", r.summary.steps);
}

#[test]
fn a_callback_can_interrupt_a_run() {
    let mut m = paper(700e3, 2.0);
    m.progress_step_s = 0.1 * DAY;
    m.sample_step_s = 0.05 * DAY;
    let mut seen = Vec::new();
    let mut cb = |t: f64| {
        seen.push(t);
        t < 0.25 * DAY
    };
    let r = m.run(Some(&mut cb)).unwrap();
    assert_eq!(r.summary.end, LeoEnd::Interrupted);
    assert!(r.summary.final_t_s >= 0.25 * DAY && r.summary.final_t_s < 0.5 * DAY);
    assert!(seen.len() >= 3 && seen.windows(2).all(|w| w[1] > w[0]));
    let last = r.samples.last().unwrap().t_s;
    assert!(last <= r.summary.final_t_s && last >= 0.2 * DAY);
    assert!(r.summary.impact_t_s.is_none());
    // uninterrupted, the callback ends at the duration
    let mut ts = Vec::new();
    let mut cb = |t: f64| {
        ts.push(t);
        true
    };
    let mut short = paper(700e3, 0.3);
    short.progress_step_s = 0.1 * DAY;
    assert_eq!(
        short.run(Some(&mut cb)).unwrap().summary.end,
        LeoEnd::Completed
    );
    assert_eq!(ts.last().copied(), Some(0.3 * DAY));
}

/// Regression: from an exactly equatorial orbit cos θ's switching function stays at zero
/// (z = v_z = 0) until the sail tilts the plane, and each located zero was located again a
/// hair later, for ever. The run now ends, with a bounded number of located switches.
#[test]
fn a_switching_function_that_stays_at_zero_does_not_stall_the_run() {
    let m = paper(400e3, 0.01);
    let run = m.run(None).unwrap();
    assert_eq!(run.summary.end, sail_core::mission::LeoEnd::Completed);
    assert!(
        run.summary.switches < 50,
        "{} switches",
        run.summary.switches
    );
    assert!((run.summary.final_t_s - 0.01 * DAY).abs() < 1e-6);
}

#[test]
fn the_law_steers_by_the_orbit_about_the_missions_mu() {
    // maximize da/dt = 2a²v a_t/μ: the law's rate is that of the orbit about the mission's μ
    // (the paper's 3.9860e14 by default), not about another Earth's
    let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
    let law = Arc::new(
        ConstrainedAttitude::new(plate, Objective::maximize(Rate::SemiMajorAxis), vec![]).unwrap(),
    );
    let mut m = LeoMission::paper(700e3, 2e-4, DAY, law.clone()).unwrap();
    assert_eq!(m.mu_m3_s2, MU_EARTH_PAPER);
    let s = m.initial_state().unwrap();
    let mut rates = Vec::new();
    for mu in [MU_EARTH_PAPER, MU_EARTH] {
        m.mu_m3_s2 = mu;
        let model = m.force_model(m.law.clone()).unwrap();
        let ctx = model.context(0.0, &s).unwrap();
        assert_eq!(ctx.mu_m3_s2, mu);
        let sol = law.solve_at(&ctx).unwrap();
        let el = Keplerian::from_state(&s, mu).unwrap();
        let expected = 2.0 * el.a_m * el.a_m * s.v_m_s.norm() * sol.a_tnh.x / mu;
        assert!(
            (sol.objective - expected).abs() <= 1e-9 * expected.abs(),
            "μ = {mu:e}: {} against {expected}",
            sol.objective
        );
        rates.push(sol.objective);
    }
    // the two Earths' rates differ (by ~5e-5 of the rate), so the check above can tell them
    assert!(
        (rates[0] - rates[1]).abs() > 1e-6 * rates[0].abs(),
        "{rates:?}"
    );
}

#[test]
fn the_equinoctial_full_run_agrees_with_a_tight_cartesian_one() {
    // the paper's law over half a day at 500 km, a0 = 0.3 mm/s²: the elements at rtol 1e-10
    // against the Cartesian state at 1e-12, both locating the switches
    let plate = FlatPlate::new(
        3e-4,
        3e-4 / (2.0 * 0.85 * sail_core::P_1AU_N_M2),
        FreeMolecular::default(),
    )
    .unwrap();
    let law = Arc::new(ConstrainedAttitude::paper(plate).unwrap());
    let mut elements = LeoMission::paper(500e3, 3e-4, 0.5 * DAY, law).unwrap();
    elements.coordinates = FullCoordinates::Equinoctial;
    let mut cartesian = elements.clone();
    cartesian.coordinates = FullCoordinates::Cartesian;
    cartesian.rtol = 1e-12;
    let a = elements.run(None).unwrap();
    let b = cartesian.run(None).unwrap();
    let (sa, sb) = (&a.summary, &b.summary);
    assert_eq!(sa.end, LeoEnd::Completed);
    assert!(sa.switches >= 14, "{} switches", sa.switches);
    assert!(
        (sa.delta_i_rad - sb.delta_i_rad).abs() < 1e-3 * sb.delta_i_rad.abs(),
        "Δi {} vs {}",
        sa.delta_i_rad,
        sb.delta_i_rad
    );
    assert!(
        (sa.delta_a_m - sb.delta_a_m).abs() < 1.0,
        "Δa {} vs {}",
        sa.delta_a_m,
        sb.delta_a_m
    );
    let dr = (a.final_state.r_m - b.final_state.r_m).norm();
    assert!(dr < 100.0, "final positions {dr} m apart");
    // the time series is in the inertial elements whatever the coordinates
    assert_eq!(a.samples.len(), b.samples.len());
    assert!(a
        .samples
        .iter()
        .all(|s| s.attitude.is_some_and(|x| x.region.is_some())));
}

#[test]
fn a_held_segment_continues_the_law_and_the_table_row_smoothly() {
    use sail_core::leo::ExponentialAtmosphere;
    use sail_core::mission::Held;
    use sail_core::orbit::OrbitState;
    use sail_core::steering::Branches;
    let a0 = 2e-4;
    let m = LeoMission::paper(700e3, a0, DAY, sail_core::mission::paper_law(a0).unwrap()).unwrap();
    let model = m.force_model(m.law.clone()).unwrap();
    // an inclined orbit crossing the 700 km row boundary: r = R + 699.9 km and + 700.1 km
    let state = |alt_km: f64, t: f64| {
        let r = R_EARTH_PAPER_M + alt_km * 1e3;
        let v = (MU_EARTH_PAPER / r).sqrt();
        let (c, s, z) = (t.cos(), t.sin(), 0.19f64.sqrt());
        OrbitState::new(
            Vec3::new(r * c, r * s * 0.9, r * s * z),
            Vec3::new(-v * s, v * c * 0.9, v * c * z),
        )
    };
    let below = state(699.9, 0.7);
    let held = model.held_at(0.0, &below).unwrap();
    assert_eq!(held.piece, Some(ExponentialAtmosphere::row_index(699.9e3)));
    assert_eq!(VALLADO_TABLE[held.piece.unwrap()].0, 600.0);
    assert!(held.branches.0[0] != 0, "{held:?}");
    let holding = model.holding(held);
    // where the branches and the row are the ones held, the held model is the model
    let (a, b) = (
        model.evaluate(0.0, &below).unwrap(),
        holding.evaluate(0.0, &below).unwrap(),
    );
    assert_eq!(a.normal_tnh, b.normal_tnh);
    assert_eq!(a.context.density_kg_m3, b.context.density_kg_m3);
    // past the row boundary the held model continues the lower row's exponential
    let above = state(700.1, 0.7);
    let (a, b) = (
        model.evaluate(0.0, &above).unwrap(),
        holding.evaluate(0.0, &above).unwrap(),
    );
    let row = VALLADO_TABLE[held.piece.unwrap()];
    let alt_km = (above.r_m.norm() - R_EARTH_PAPER_M) / 1e3;
    let continued = row.1 * (-(alt_km - row.0) / row.2).exp();
    assert!((b.context.density_kg_m3 / continued - 1.0).abs() < 1e-12);
    // (the table jumps by ~3e-4 at 700 km, and the scale heights differ)
    assert!((a.context.density_kg_m3 / continued - 1.0).abs() > 1e-4);
    // nothing held: the model itself
    let none = model.holding(Held::default());
    assert_eq!(
        none.evaluate(0.0, &above).unwrap().context.density_kg_m3,
        a.context.density_kg_m3
    );
    assert!(!Branches::NONE.any());
}

#[test]
fn the_inclination_optimum_holds_the_side_of_cos_theta() {
    use sail_core::orbit::OrbitState;
    use sail_core::steering::{Branches, InclinationOptimum, OptimumKind};
    let law = InclinationOptimum::new(OptimumKind::NoDrag, InclinationGoal::Raise);
    let m = LeoMission::paper(700e3, 2e-4, DAY, Arc::new(law)).unwrap();
    let model = m.force_model(m.law.clone()).unwrap();
    let r = R_EARTH_PAPER_M + 700e3;
    let v = (MU_EARTH_PAPER / r).sqrt();
    let mut seen = [false; 2];
    for k in 0..24 {
        let u = k as f64 * std::f64::consts::TAU / 24.0 + 0.1;
        // an orbit inclined by 0.3 rad, at argument of latitude u
        let (ci, si) = (0.3f64.cos(), 0.3f64.sin());
        let s = OrbitState::new(
            Vec3::new(r * u.cos(), r * u.sin() * ci, r * u.sin() * si),
            Vec3::new(-v * u.sin(), v * u.cos() * ci, v * u.cos() * si),
        );
        let ctx = model.context(0.0, &s).unwrap();
        let b = law.branches(&ctx).unwrap();
        let sign = if u.cos() > 0.0 { 1 } else { -1 };
        assert_eq!(b, Branches([sign, 0, 0, 0]), "u = {u}");
        seen[usize::from(sign > 0)] = true;
        // on its own side the held law is the law; held on the other, the other extremum
        assert_eq!(
            law.normal_tnh_on(&ctx, &b).unwrap(),
            law.normal_tnh(&ctx).unwrap()
        );
        let other = law
            .normal_tnh_on(&ctx, &Branches([-sign, 0, 0, 0]))
            .unwrap();
        let lower = InclinationOptimum::new(OptimumKind::NoDrag, InclinationGoal::Lower);
        assert_eq!(other, lower.normal_tnh(&ctx).unwrap());
    }
    assert!(seen[0] && seen[1]);
    // exactly equatorial: nothing held
    let s = OrbitState::new(Vec3::new(r, 0.0, 0.0), Vec3::new(0.0, v, 0.0));
    assert_eq!(
        law.branches(&model.context(0.0, &s).unwrap()).unwrap(),
        Branches::NONE
    );
}

/// The study's plate of characteristic acceleration `a0` (A/m = a0/(2ηP)).
fn paper_plate(a0: f64) -> FlatPlate {
    let am = sail_core::leo::srp::area_to_mass_from_a0(
        a0,
        sail_core::leo::ETA_PAPER,
        sail_core::P_1AU_N_M2,
    )
    .unwrap();
    FlatPlate::new(a0, am, FreeMolecular::default()).unwrap()
}

/// A law that delegates to the paper's law but keeps the trait's defaults for the track: on a
/// held segment off the seam every evaluation searches globally.
struct Untracked(ConstrainedAttitude);

impl PlateSteering for Untracked {
    fn normal_tnh(&self, ctx: &sail_core::steering::LeoContext) -> sail_core::Result<Vec3> {
        self.0.normal_tnh(ctx)
    }
    fn name(&self) -> &str {
        "untracked"
    }
    fn switching_count(&self) -> usize {
        self.0.switching_count()
    }
    fn switching_value(
        &self,
        index: usize,
        ctx: &sail_core::steering::LeoContext,
    ) -> sail_core::Result<f64> {
        self.0.switching_value(index, ctx)
    }
    fn region(
        &self,
        ctx: &sail_core::steering::LeoContext,
    ) -> sail_core::Result<Option<&'static str>> {
        self.0.region(ctx)
    }
    fn branches(
        &self,
        ctx: &sail_core::steering::LeoContext,
    ) -> sail_core::Result<sail_core::steering::Branches> {
        self.0.branches(ctx)
    }
    fn normal_tnh_on(
        &self,
        ctx: &sail_core::steering::LeoContext,
        branches: &sail_core::steering::Branches,
    ) -> sail_core::Result<Vec3> {
        self.0.normal_tnh_on(ctx, branches)
    }
    fn restart_step_factor(
        &self,
        before: &sail_core::steering::Branches,
        after: &sail_core::steering::Branches,
    ) -> f64 {
        self.0.restart_step_factor(before, after)
    }
}

#[test]
fn the_paper_law_restarts_short_only_where_it_leaves_the_seam() {
    use sail_core::steering::{Branches, NEWBORN_STEP_FACTOR};
    let a0 = 2e-4;
    let plate = paper_plate(a0);
    let law = ConstrainedAttitude::paper(plate).unwrap();
    let f = |a: [i8; 4], b: [i8; 4]| law.restart_step_factor(&Branches(a), &Branches(b));
    const { assert!(NEWBORN_STEP_FACTOR > 0.0 && NEWBORN_STEP_FACTOR < 1.0) };
    assert_eq!(f([1, -1, 0, 0], [1, 0, 0, 0]), NEWBORN_STEP_FACTOR);
    assert_eq!(f([-1, -1, 0, 0], [-1, 0, 0, 0]), NEWBORN_STEP_FACTOR);
    // onto the seam, across cos θ = 0, between points off the seam, nothing held: unchanged
    assert_eq!(f([1, 0, 0, 0], [1, -1, 0, 0]), 1.0);
    assert_eq!(f([1, -1, 0, 0], [-1, -1, 0, 0]), 1.0);
    assert_eq!(f([1, 0, 0, 0], [1, 0, 0, 0]), 1.0);
    assert_eq!(f([1, -1, 0, 0], [0, 0, 0, 0]), 1.0);
    // a law other than the paper's keeps the trait's default
    assert_eq!(
        srp_law().restart_step_factor(&Branches([1, -1, 0, 0]), &Branches([1, 0, 0, 0])),
        1.0
    );
}

#[test]
fn following_the_optimum_off_the_seam_changes_nothing_but_the_work() {
    // The paper's law follows its best point off the seam over a held segment (a few Newton
    // iterations a call) instead of searching for it at every call; the same run with the
    // search at every call must agree with it to the integrator's noise. At 700 km, 0.2
    // mm/s², half of the first day is off the seam (srp_dominated).
    let a0 = 2e-4;
    let plate = paper_plate(a0);
    let law = sail_core::mission::paper_law(a0).unwrap();
    let mut tracked = LeoMission::paper(700e3, a0, 1.5 * DAY, law).unwrap();
    tracked.sample_step_s = 60.0;
    let mut untracked = tracked.clone();
    untracked.law = Arc::new(Untracked(ConstrainedAttitude::paper(plate).unwrap()));
    let (a, b) = (
        tracked.run(None).unwrap().summary,
        untracked.run(None).unwrap().summary,
    );
    assert!(
        a.region_shares
            .iter()
            .any(|&(r, s)| r == "srp_dominated" && s > 0.2),
        "{:?}",
        a.region_shares
    );
    assert_eq!(a.region_shares, b.region_shares);
    assert_eq!(a.switches, b.switches);
    assert!(
        (a.delta_i_rad - b.delta_i_rad).abs() < 1e-11,
        "Δi {} vs {}",
        a.delta_i_rad,
        b.delta_i_rad
    );
    assert!(
        (a.delta_a_m - b.delta_a_m).abs() < 1e-3,
        "Δa {} vs {}",
        a.delta_a_m,
        b.delta_a_m
    );
    assert!(a.delta_i_rad > 3e-4, "Δi {}", a.delta_i_rad);
}
