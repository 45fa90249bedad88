//! One Table 1 cell of paper 001 under the paper's law, timed (a target for a profiler).
//!
//! `cargo run --release -p sail-core --example table1_cell -- [ALTITUDE_KM] [A0_MM_S2] [DAYS] [averaged|full] [RTOL]`
//! (default 700 0.2 30 full, the mode's default rtol).

use sail_core::mission::{paper_law, LeoMission, Propagation, DAY_S};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let num = |k: usize, d: f64| args.get(k).and_then(|a| a.parse().ok()).unwrap_or(d);
    let (h_km, a0, days) = (num(0, 700.0), num(1, 0.2) * 1e-3, num(2, 30.0));
    let mut m = LeoMission::paper(h_km * 1e3, a0, days * DAY_S, paper_law(a0).unwrap()).unwrap();
    if args.get(3).map(String::as_str) == Some("averaged") {
        m.propagation = Propagation::Averaged;
    }
    if let Some(rtol) = args.get(4).and_then(|a| a.parse().ok()) {
        match m.propagation {
            Propagation::Averaged => m.averaged_rtol = rtol,
            Propagation::Full => m.rtol = rtol,
        }
    }
    let start = Instant::now();
    let r = m.run(None).unwrap();
    let s = &r.summary;
    println!(
        "{h_km} km, {} mm/s², {days} days: Δi {:.5} deg, Δa {:.3} km, {} evaluations, {} steps ({} rejected), {} switches, {:.3} s",
        a0 * 1e3,
        s.delta_i_rad.to_degrees(),
        s.delta_a_m / 1e3,
        s.evaluations,
        s.steps,
        s.rejected_steps,
        s.switches,
        start.elapsed().as_secs_f64()
    );
}
