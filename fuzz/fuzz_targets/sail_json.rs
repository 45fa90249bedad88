//! The sail JSON documents (`from_json` of `Sail`, `SailTensors`, `Optics`, `SolarPressure`)
//! on arbitrary text: no panic; an Ok value is finite, evaluates to finite forces and moments,
//! and writes back to a document that reads to the same value.
#![no_main]
use libfuzzer_sys::fuzz_target;
use sail_core::{Optics, Sail, SailTensors, SolarPressure, AU_M};
use sail_core_fuzz::{check_evaluations, check_tensors};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(sail) = Sail::from_json(text) {
        for part in sail.parts() {
            check_tensors(&part.tensors);
            assert!(
                part.optics.validate().is_ok(),
                "optics of a read sail refused"
            );
        }
        assert!(sail.pressure().pressure(AU_M).unwrap().is_finite());
        check_evaluations(&sail);
        let again = Sail::from_json(&sail.to_json().unwrap()).unwrap();
        assert_eq!(again, sail, "a sail does not read back to itself");
    }
    if let Ok(t) = SailTensors::from_json(text) {
        check_tensors(&t);
        let again = SailTensors::from_json(&t.to_json().unwrap()).unwrap();
        assert_eq!(again, t, "tensors do not read back to themselves");
    }
    if let Ok(o) = Optics::from_json(text) {
        assert!(o.validate().is_ok(), "read optics refused by validate");
        for a in [o.a1(), o.a2(), o.a3(), o.two_rho_s()] {
            assert!(a.is_finite(), "optics coefficient not finite: {o:?}");
        }
    }
    if let Ok(p) = SolarPressure::from_json(text) {
        assert!(p.p_1au_n_m2().is_finite());
        assert!(p.pressure(AU_M).unwrap().is_finite());
    }
});
