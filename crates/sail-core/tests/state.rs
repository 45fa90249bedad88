//! The serialized form: JSON documents read back bit for bit, and a state that no constructor
//! would accept is an `InvalidArgument` naming the field.

use sail_core::math::rot_z;
use sail_core::state::SCHEMA_VERSION;
use sail_core::{shapes, Optics, Sail, SailError, SailPart, SailTensors, SolarPressure, Vec3};
use serde_json::{json, Value};

fn film() -> Optics {
    Optics::new(0.9, 0.8, 0.8, 0.5, 0.05, 0.3).unwrap()
}

fn tensors_examples() -> Vec<(&'static str, SailTensors)> {
    let q = shapes::quadrant(20.0, 0.05).unwrap();
    let rot = nalgebra::Rotation3::from_euler_angles(0.3, -0.2, 1.1).into_inner();
    vec![
        ("flat plate", shapes::flat_plate(3.0).unwrap()),
        ("four quadrant", shapes::four_quadrant(100.0, 0.04).unwrap()),
        ("circular", shapes::circular_billowed(10.0, -0.1).unwrap()),
        (
            "circular quadrature",
            shapes::circular_billowed_quadrature(
                5.0,
                0.2,
                shapes::Quadrature {
                    nodes_u: 6,
                    nodes_v: 12,
                    edge_samples: 9,
                },
            )
            .unwrap(),
        ),
        (
            "moved",
            q.rotated(&rot)
                .unwrap()
                .translated(&Vec3::new(0.1, -2.0, 0.3))
                .unwrap()
                .combined(&q.rotated(&rot_z(0.7)).unwrap())
                .unwrap()
                .about(&Vec3::new(1.0 / 3.0, 0.0, -0.1))
                .unwrap(),
        ),
        ("no regions", {
            // tensors from elsewhere: a billowed quadrant's, rebuilt from its arrays
            let q = shapes::quadrant(1.0 / 3.0, 0.07)
                .unwrap()
                .about(&Vec3::new(0.5, 0.25, 0.0))
                .unwrap();
            SailTensors::from_arrays(q.j1, q.j2, q.j3, q.k2, q.k3, q.l, q.reference_point).unwrap()
        }),
    ]
}

fn bits(t: &SailTensors) -> Vec<u64> {
    t.j1.iter()
        .chain(t.j2.iter())
        .chain(t.k2.iter())
        .chain(t.l.iter())
        .chain(t.reference_point.iter())
        .chain(t.j3.to_flat().iter())
        .chain(t.k3.to_flat().iter())
        .map(|v| v.to_bits())
        .collect()
}

#[test]
fn documents_read_back_bit_for_bit() {
    for (what, t) in tensors_examples() {
        let json = t.to_json().unwrap();
        let back = SailTensors::from_json(&json).unwrap();
        assert_eq!(back, t, "{what}");
        assert_eq!(bits(&back), bits(&t), "{what}");
        assert_eq!(
            back.to_json().unwrap(),
            json,
            "{what}: written again the same"
        );
        for (a, b) in back.regions().iter().zip(t.regions()) {
            if let (Some(fa), Some(fb)) = (&a.facets, &b.facets) {
                let ab: Vec<u64> = fa.areas.iter().map(|v| v.to_bits()).collect();
                let bb: Vec<u64> = fb.areas.iter().map(|v| v.to_bits()).collect();
                assert_eq!(ab, bb, "{what}");
            }
        }
        let v: Value = serde_json::from_str(&json).unwrap();
        assert_eq!(v["schema_version"], json!(SCHEMA_VERSION));
        assert_eq!(v["type"], json!("sail_tensors"));
    }
    let parts: Vec<SailPart> = tensors_examples()
        .into_iter()
        .map(|(_, t)| SailPart {
            tensors: t,
            optics: film(),
        })
        .collect();
    let sail = Sail::from_parts(parts, SolarPressure::finite_disk(4.4e-6).unwrap()).unwrap();
    let json = sail.to_json().unwrap();
    let back = Sail::from_json(&json).unwrap();
    assert_eq!(back, sail);
    assert_eq!(back.to_json().unwrap(), json);
    for (a, b) in back.parts().iter().zip(sail.parts()) {
        assert_eq!(bits(&a.tensors), bits(&b.tensors));
    }
    for o in [film(), Optics::ideal()] {
        assert_eq!(Optics::from_json(&o.to_json().unwrap()).unwrap(), o);
    }
    for p in [
        SolarPressure::default(),
        SolarPressure::finite_disk(1.0 / 3.0).unwrap(),
    ] {
        assert_eq!(SolarPressure::from_json(&p.to_json().unwrap()).unwrap(), p);
    }
    // serde with any format goes through the same checks
    let t = shapes::flat_plate(2.0).unwrap();
    let data = serde_json::to_string(&t).unwrap();
    assert_eq!(serde_json::from_str::<SailTensors>(&data).unwrap(), t);
}

#[test]
fn a_finite_set_without_its_bound_gets_the_constructors_bound() {
    let t = shapes::four_quadrant(10.0, 0.05).unwrap();
    let mut v: Value = serde_json::from_str(&t.to_json().unwrap()).unwrap();
    for r in v["data"]["regions"].as_array_mut().unwrap() {
        let n = r["normals"].as_object_mut().unwrap();
        n.remove("bound_axis");
        n.remove("bound_half_angle");
    }
    let back = SailTensors::from_json(&v.to_string()).unwrap();
    for (a, b) in back.regions().iter().zip(t.regions()) {
        let sail_core::NormalSet::Finite { normals, .. } = &b.normals else {
            panic!("finite")
        };
        assert_eq!(
            a.normals,
            sail_core::NormalSet::finite(normals.as_ref().clone())
        );
    }
}

/// The document of `t` with `edit` applied to its JSON value, read back.
fn crafted(t: &SailTensors, edit: impl FnOnce(&mut Value)) -> sail_core::Result<SailTensors> {
    let mut v: Value = serde_json::from_str(&t.to_json().unwrap()).unwrap();
    edit(&mut v);
    SailTensors::from_json(&v.to_string())
}

fn facets(v: &mut Value) -> &mut Value {
    &mut v["data"]["regions"][0]["facets"]
}

fn names(res: sail_core::Result<impl std::fmt::Debug>, name: &str) {
    match res {
        Err(SailError::InvalidArgument { name: n, .. }) if n == name => {}
        other => panic!("expected InvalidArgument naming `{name}`, got {other:?}"),
    }
}

#[test]
fn crafted_tensor_states_name_the_field() {
    let plate = shapes::flat_plate(2.0).unwrap();
    let circ = shapes::circular_billowed(10.0, -0.1).unwrap();
    for bad in [json!(-1.0), json!(0.0), Value::Null, json!("NaN")] {
        names(
            crafted(&plate, |v| {
                facets(v)["areas"][0] = bad.clone();
            }),
            "regions[0].facets.areas[0]",
        );
    }
    // a NaN token as Python's json writes it
    let text = plate.to_json().unwrap();
    let i = text.find("\"areas\":[").unwrap() + "\"areas\":[".len();
    let j = i + text[i..].find(']').unwrap();
    let nan = format!("{}NaN{}", &text[..i], &text[j..]);
    names(SailTensors::from_json(&nan), "regions[0].facets.areas[0]");
    let big = format!("{}1e999{}", &text[..i], &text[j..]);
    names(SailTensors::from_json(&big), "regions[0].facets.areas[0]");
    // mismatched facet arrays
    names(
        crafted(&plate, |v| {
            facets(v)["areas"] = json!([1.0, 1.0]);
        }),
        "regions[0].facets",
    );
    names(
        crafted(&plate, |v| {
            facets(v)["centroids"] = json!([]);
        }),
        "regions[0].facets",
    );
    // a non-unit facet normal, a wrong-length vector
    names(
        crafted(&plate, |v| {
            facets(v)["normals"][0] = json!([0.0, 0.0, 2.0]);
        }),
        "regions[0].facets.normals[0]",
    );
    names(
        crafted(&plate, |v| {
            facets(v)["centroids"][0] = json!([0.0, 0.0]);
        }),
        "regions[0].facets.centroids[0]",
    );
    // the cone's half-angle: NaN, out of range; its axis
    let text = circ.to_json().unwrap();
    let i = text.find("\"half_angle\":").unwrap() + "\"half_angle\":".len();
    let j = i + text[i..].find([',', '}']).unwrap();
    names(
        SailTensors::from_json(&format!("{}NaN{}", &text[..i], &text[j..])),
        "regions[0].normals.half_angle",
    );
    for bad in [
        Value::Null,
        json!(1.6),
        json!(-0.1),
        json!(std::f64::consts::FRAC_PI_2),
    ] {
        names(
            crafted(&circ, |v| {
                v["data"]["regions"][0]["normals"]["half_angle"] = bad.clone();
            }),
            "regions[0].normals.half_angle",
        );
    }
    names(
        crafted(&circ, |v| {
            v["data"]["regions"][0]["normals"]["axis"] = json!([0.0, 0.5, 0.5]);
        }),
        "regions[0].normals.axis",
    );
    names(
        crafted(&circ, |v| {
            v["data"]["regions"][0]["normals"]["kind"] = json!("sphere");
        }),
        "regions[0].normals.kind",
    );
    // a finite set whose bound does not contain its normals, or is half given
    names(
        crafted(&plate, |v| {
            v["data"]["regions"][0]["normals"]["bound_axis"] = json!([1.0, 0.0, 0.0]);
        }),
        "regions[0].normals.normals[0]",
    );
    names(
        crafted(&plate, |v| {
            v["data"]["regions"][0]["normals"]
                .as_object_mut()
                .unwrap()
                .remove("bound_axis");
        }),
        "regions[0].normals.bound_axis",
    );
    names(
        crafted(&plate, |v| {
            v["data"]["regions"][0]["normals"]["half_angle"] = json!(0.1);
        }),
        "regions[0].normals.half_angle",
    );
    // tensors
    names(
        crafted(&plate, |v| v["data"]["j2"][4] = json!("x")),
        "j2[4]",
    );
    names(
        crafted(&plate, |v| v["data"]["j3"][0][1] = json!([1.0])),
        "j3[0][1]",
    );
    names(
        crafted(&plate, |v| {
            v["data"].as_object_mut().unwrap().remove("k2");
        }),
        "data",
    );
    names(crafted(&plate, |v| v["data"]["extra"] = json!(1)), "extra");
}

#[test]
fn crafted_documents_name_the_envelope() {
    let plate = shapes::flat_plate(2.0).unwrap();
    names(
        crafted(&plate, |v| v["schema_version"] = json!(SCHEMA_VERSION + 1)),
        "schema_version",
    );
    names(
        crafted(&plate, |v| v["schema_version"] = json!("1")),
        "schema_version",
    );
    names(crafted(&plate, |v| v["type"] = json!("sail")), "type");
    for garbage in [
        "",
        "garbage",
        "[]",
        "{}",
        "{\"schema_version\": 1}",
        "null",
        "\u{0}",
    ] {
        names(SailTensors::from_json(garbage), "state");
    }
    let text = plate.to_json().unwrap();
    names(SailTensors::from_json(&format!("{text} trailing")), "state");
    names(SailTensors::from_json(&text[..text.len() - 1]), "state");
    assert!(matches!(
        SailTensors::from_json(&text[..text.len() / 2]),
        Err(SailError::InvalidArgument { .. })
    ));
    // a sail document is not tensors, and the other way round
    let sail = Sail::new(plate.clone(), film()).unwrap();
    names(SailTensors::from_json(&sail.to_json().unwrap()), "type");
    names(Sail::from_json(&text), "type");
}

#[test]
fn crafted_sail_optics_and_pressure_states_name_the_field() {
    let sail = Sail::new(shapes::flat_plate(2.0).unwrap(), film()).unwrap();
    let edit = |f: &dyn Fn(&mut Value)| {
        let mut v: Value = serde_json::from_str(&sail.to_json().unwrap()).unwrap();
        f(&mut v);
        Sail::from_json(&v.to_string())
    };
    names(
        edit(&|v| v["data"]["parts"][0]["optics"]["rho"] = json!(1.5)),
        "parts[0].optics.rho",
    );
    names(
        edit(&|v| {
            v["data"]["parts"][0]["optics"]["eps_front"] = json!(0.0);
            v["data"]["parts"][0]["optics"]["eps_back"] = json!(0.0);
        }),
        "parts[0].optics.eps_front, eps_back",
    );
    names(
        edit(&|v| {
            v["data"]["parts"][0]["tensors"]["regions"][0]["facets"]["areas"][0] = json!(-2.0)
        }),
        "parts[0].tensors.regions[0].facets.areas[0]",
    );
    names(edit(&|v| v["data"]["parts"] = json!([])), "parts");
    names(
        edit(&|v| v["data"]["pressure"]["p_1au_n_m2"] = json!(-1.0)),
        "pressure.p_1au_n_m2",
    );
    names(
        edit(&|v| v["data"]["pressure"]["kind"] = json!("lamp")),
        "pressure.kind",
    );
    let o = film().to_json().unwrap();
    names(Optics::from_json(&o.replace("0.9", "-0.9")), "rho");
    let p = SolarPressure::default().to_json().unwrap();
    names(
        SolarPressure::from_json(&p.replace("4.56e-6", "0.0")),
        "p_1au_n_m2",
    );
    // generic serde: the same checks, the field in the message
    let err = serde_json::from_str::<Optics>(
        r#"{"rho": 2.0, "s": 1.0, "b_front": 0.8, "b_back": 0.5, "eps_front": 0.05, "eps_back": 0.3}"#,
    )
    .unwrap_err();
    assert!(err.to_string().contains("`rho`"), "{err}");
}

// ---------------------------------------------------------------------------------------------
// plates, atmospheres, centres of pressure, heliocentric runs
// ---------------------------------------------------------------------------------------------

use sail_core::leo::msis::{Ap, MsisInput, Nrlmsise00};
use sail_core::leo::{FlatPlate, FreeMolecular};
use sail_core::mission::{self as mission, HeliocentricRecord};
use sail_core::CentresOfPressure;

fn plate() -> FlatPlate {
    FlatPlate::new(
        2e-4,
        25.79,
        FreeMolecular::new(0.7, 0.9, 1.0 / 30.0).unwrap(),
    )
    .unwrap()
}

fn centres() -> CentresOfPressure {
    shapes::four_quadrant(100.0, 0.04)
        .unwrap()
        .centres_of_pressure()
        .unwrap()
}

fn record() -> HeliocentricRecord {
    let sail = Sail::new(shapes::four_quadrant(100.0, 0.04).unwrap(), film()).unwrap();
    let days = 1.0 / 3.0;
    let mut cfg = mission::HeliocentricConfig::new(80.0, days * mission::DAY_S);
    cfg.sample_step_s = 0.1 * mission::DAY_S;
    let law = std::sync::Arc::new(sail_core::steering::FlatSailMaxEnergy);
    HeliocentricRecord {
        run: mission::heliocentric_run(&sail, law, &cfg).unwrap(),
        mass_kg: 80.0,
        days,
    }
}

/// The document of `json` with `edit` applied to its JSON value.
fn edited(json: &str, edit: impl FnOnce(&mut Value)) -> String {
    let mut v: Value = serde_json::from_str(json).unwrap();
    edit(&mut v);
    v.to_string()
}

#[test]
fn plates_atmospheres_centres_and_runs_read_back_bit_for_bit() {
    let p = plate();
    let json = p.to_json().unwrap();
    let back = FlatPlate::from_json(&json).unwrap();
    assert_eq!(back, p);
    let b = |x: &FlatPlate| {
        [
            x.a0,
            x.area_to_mass,
            x.gas.sigma_n,
            x.gas.sigma_t,
            x.gas.vb_over_v,
        ]
        .map(f64::to_bits)
    };
    assert_eq!(b(&back), b(&p));
    assert_eq!(back.to_json().unwrap(), json);

    let m = Nrlmsise00::new();
    let json = m.to_json().unwrap();
    let v: Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["type"], json!("nrlmsise00"));
    assert_eq!(v["data"], json!({}));
    let back = Nrlmsise00::from_json(&json).unwrap();
    let input = MsisInput {
        day_of_year: 172,
        seconds_ut: 29_000.0,
        altitude_m: 400e3,
        latitude_rad: 1.0,
        longitude_rad: -1.2,
        f107_average: 150.0,
        f107_previous_day: 150.0,
        ap: Ap::Daily(4.0),
        local_solar_time_h: None,
    };
    let (a, b) = (m.evaluate(&input).unwrap(), back.evaluate(&input).unwrap());
    assert_eq!(a.density.to_bits(), b.density.to_bits());

    let c = centres();
    let json = c.to_json().unwrap();
    let back = CentresOfPressure::from_json(&json).unwrap();
    assert_eq!(back, c);
    let cb = |x: &CentresOfPressure| {
        x.r_l
            .iter()
            .chain(x.r_l_iso.iter())
            .chain(x.r_k2.iter())
            .chain(x.r_k3.iter())
            .chain([
                &x.residual_l,
                &x.lambda_l,
                &x.residual_l_iso,
                &x.residual_k2,
                &x.residual_k3,
            ])
            .map(|v| v.to_bits())
            .collect::<Vec<_>>()
    };
    assert_eq!(cb(&back), cb(&c));
    assert_eq!(back.to_json().unwrap(), json);

    let r = record();
    assert!(r.run.samples.len() > 2);
    let json = r.to_json().unwrap();
    let back = HeliocentricRecord::from_json(&json).unwrap();
    assert_eq!(back, r);
    let sb = |x: &HeliocentricRecord| {
        x.run
            .samples
            .iter()
            .flat_map(|s| {
                [s.t_s, s.a_m, s.e, s.energy_j_kg]
                    .into_iter()
                    .chain(s.r_m.iter().copied())
                    .chain(s.v_m_s.iter().copied())
            })
            .chain([x.mass_kg, x.days, x.run.summary.final_a_au])
            .map(f64::to_bits)
            .collect::<Vec<_>>()
    };
    assert_eq!(sb(&back), sb(&r));
    assert_eq!(back.to_json().unwrap(), json);
}

#[test]
fn crafted_plate_atmosphere_and_centre_states_name_the_field() {
    let p = plate().to_json().unwrap();
    for (key, bad, name) in [
        ("a0", json!(-1.0), "a0"),
        ("area_to_mass", json!(0.0), "area_to_mass"),
        ("sigma_n", json!(1.5), "sigma_n"),
        ("vb_over_v", json!("x"), "vb_over_v"),
    ] {
        names(
            FlatPlate::from_json(&edited(&p, |v| v["data"][key] = bad)),
            name,
        );
    }
    names(
        FlatPlate::from_json(&p.replace("2e-4", "NaN").replace("0.0002", "NaN")),
        "a0",
    );
    names(
        Nrlmsise00::from_json(&edited(&Nrlmsise00::new().to_json().unwrap(), |v| {
            v["data"]["switches"] = json!([1, 1]);
        })),
        "switches",
    );
    let c = centres().to_json().unwrap();
    for (key, bad, name) in [
        ("residual_l", json!(-1e-3), "residual_l"),
        ("rank_k2", json!(4), "rank_k2"),
        ("rank_k3", json!(-1), "rank_k3"),
        ("r_k2", json!([0.0, 1.0]), "r_k2"),
        ("lambda_l", Value::Null, "lambda_l"),
    ] {
        names(
            CentresOfPressure::from_json(&edited(&c, |v| v["data"][key] = bad)),
            name,
        );
    }
    names(
        CentresOfPressure::from_json(
            &edited(&c, |v| v["data"]["r_l"][1] = json!(12345.678)).replace("12345.678", "1e999"),
        ),
        "r_l[1]",
    );
}

#[test]
fn crafted_run_states_name_the_field() {
    let r = record().to_json().unwrap();
    let check = |edit: &dyn Fn(&mut Value), name: &str| {
        names(HeliocentricRecord::from_json(&edited(&r, edit)), name);
    };
    check(
        &|v| v["data"]["a_m"].as_array_mut().unwrap().truncate(1),
        "a_m",
    );
    check(
        &|v| {
            v["data"]["r_m"]
                .as_array_mut()
                .unwrap()
                .push(json!([1.0, 0.0, 0.0]))
        },
        "r_m",
    );
    check(
        &|v| v["data"]["t_s"][2] = v["data"]["t_s"][1].clone(),
        "t_s[2]",
    );
    check(&|v| v["data"]["t_s"][0] = json!(-1.0), "t_s[0]");
    check(&|v| v["data"]["e"][1] = json!(-0.5), "e[1]");
    check(&|v| v["data"]["mass_kg"] = json!(0.0), "mass_kg");
    check(&|v| v["data"]["days"] = json!(-1.0), "days");
    check(&|v| v["data"]["summary"]["law"] = json!(""), "summary.law");
    check(
        &|v| v["data"]["summary"]["final_e"] = json!(-1.0),
        "summary.final_e",
    );
    check(
        &|v| v["data"]["summary"]["stats"]["accepted"] = json!(1.5),
        "summary.stats.accepted",
    );
    check(
        &|v| {
            for k in ["t_s", "r_m", "v_m_s", "a_m", "e", "energy_j_kg"] {
                v["data"][k] = json!([]);
            }
        },
        "t_s",
    );
    // a NaN token in a column, as Python's json writes it
    let nan = edited(&r, |v| v["data"]["energy_j_kg"][1] = json!(12345.678));
    names(
        HeliocentricRecord::from_json(&nan.replace("12345.678", "NaN")),
        "energy_j_kg[1]",
    );
    // another type's document
    names(
        HeliocentricRecord::from_json(&plate().to_json().unwrap()),
        "type",
    );
}
