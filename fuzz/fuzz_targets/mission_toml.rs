//! The mission TOML document (`sail_core::mission::file`) on arbitrary text: no panic; Ok
//! arguments write back to a document that reads to the same arguments; an Ok mission passes
//! its own validation and a short stretch of it (at most a quarter of an hour of mission time)
//! runs to finite samples or to a typed error. The "paper_perigee" law is built but not run:
//! its general constrained solve at every evaluation takes seconds for a few minutes of a
//! near-circular orbit, longer than libFuzzer's time per input.
#![no_main]
use libfuzzer_sys::fuzz_target;
use sail_core::mission::file::MissionArguments;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(args) = MissionArguments::from_toml(text) else {
        return;
    };
    let again = MissionArguments::from_toml(&args.to_toml()).expect("written document refused");
    assert_eq!(
        again.to_toml(),
        args.to_toml(),
        "arguments do not read back to themselves"
    );
    let Ok(mut m) = args.build_by_key() else {
        return;
    };
    m.validate().expect("a built mission fails its own validation");
    if args.law == "paper_perigee" {
        return;
    }
    m.duration_s = m.duration_s.min(900.0);
    m.sample_step_s = m.sample_step_s.max(60.0);
    if let Ok(run) = m.run(None) {
        for s in &run.samples {
            let v = [s.t_s, s.a_m, s.e, s.i_rad, s.raan_rad, s.argp_rad];
            assert!(v.iter().all(|x| x.is_finite()), "non-finite sample {s:?}");
        }
    }
});
