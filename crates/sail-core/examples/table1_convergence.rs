//! One Table 1 cell of paper 001 under the paper's law in every propagation setting, timed,
//! against a tight reference: the convergence study of the full run (Cartesian and
//! equinoctial coordinates over the integrator's tolerance), the held attitude and the
//! orbit-averaged mode.
//!
//! `cargo run --release -p sail-core --example table1_convergence -- [ALTITUDE_KM] [A0_MM_S2] [DAYS]`
//! (default 700 0.2 365.25).

use sail_core::mission::{
    paper_law, AttitudeMode, FullCoordinates, LeoMission, LeoRun, Propagation, Switches, DAY_S,
};
use std::time::Instant;

fn run(m: &LeoMission) -> (LeoRun, f64) {
    let start = Instant::now();
    let r = m.run(None).expect("the run");
    (r, start.elapsed().as_secs_f64())
}

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("a number"))
        .collect();
    let h_km = args.first().copied().unwrap_or(700.0);
    let a0 = args.get(1).copied().unwrap_or(0.2) * 1e-3;
    let days = args.get(2).copied().unwrap_or(365.25);
    let base = LeoMission::paper(h_km * 1e3, a0, days * DAY_S, paper_law(a0).unwrap()).unwrap();
    let with = |f: &dyn Fn(&mut LeoMission)| {
        let mut m = base.clone();
        f(&mut m);
        m
    };
    let reference = with(&|m| {
        m.coordinates = FullCoordinates::Equinoctial;
        m.rtol = 1e-12;
        m.switches = Switches::LocateWithRows;
    });
    let (r0, w0) = run(&reference);
    let (di0, da0) = (
        r0.summary.delta_i_rad.to_degrees(),
        r0.summary.delta_a_m / 1e3,
    );
    println!(
        "{h_km} km, {} mm/s², {days} days; reference: equinoctial, rtol 1e-12, rows located: \
         Δi {di0:.5} deg, Δa {da0:.3} km, {:.2} s, {} evaluations",
        a0 * 1e3,
        w0,
        r0.summary.evaluations
    );
    println!("| setting | wall s | evaluations | Δi deg | vs reference | Δa km | vs reference |");
    println!("|---|---:|---:|---:|---:|---:|---:|");
    let mut settings: Vec<(String, LeoMission)> = Vec::new();
    for rtol in [1e-8, 1e-9, 1e-10, 1e-11] {
        settings.push((
            format!("Cartesian, rtol {rtol:e}"),
            with(&|m| m.rtol = rtol),
        ));
    }
    for rtol in [1e-7, 1e-8, 1e-9, 1e-10] {
        settings.push((
            format!("equinoctial, rtol {rtol:e}"),
            with(&|m| {
                m.coordinates = FullCoordinates::Equinoctial;
                m.rtol = rtol;
            }),
        ));
    }
    settings.push((
        "Cartesian, rtol 1e-10, the table's rows located".to_string(),
        with(&|m| m.switches = Switches::LocateWithRows),
    ));
    settings.push((
        "equinoctial, rtol 1e-12, the table's rows stepped through".to_string(),
        with(&|m| {
            m.coordinates = FullCoordinates::Equinoctial;
            m.rtol = 1e-12;
        }),
    ));
    for hold in [10.0, 60.0] {
        settings.push((
            format!("Cartesian, held {hold} s"),
            with(&|m| m.attitude = AttitudeMode::Held { interval_s: hold }),
        ));
    }
    settings.push((
        "orbit-averaged".to_string(),
        with(&|m| m.propagation = Propagation::Averaged),
    ));
    for (name, m) in settings {
        let (r, w) = run(&m);
        let (di, da) = (
            r.summary.delta_i_rad.to_degrees(),
            r.summary.delta_a_m / 1e3,
        );
        println!(
            "| {name} | {w:.3} | {} | {di:.5} | {:+.5} | {da:.3} | {:+.3} |",
            r.summary.evaluations,
            di - di0,
            da - da0
        );
    }
}
