//! The documented domains of the arguments: sizes bounded before anything is allocated or read,
//! model inputs inside the range where the model means something, and each rejection naming
//! the argument.

mod common;

use common::{ideal_flat_sail, invalid_name};
use sail_core::leo::j2::{j2_acceleration, J2_EARTH};
use sail_core::leo::sun::julian_date;
use sail_core::leo::{ExponentialAtmosphere, MU_EARTH, R_EARTH_M};
use sail_core::mission::{heliocentric_run, HeliocentricConfig, DAY_S};
use sail_core::shapes::parametric::{MAX_NODES, MAX_NODES_PER_AXIS};
use sail_core::shapes::{circular_billowed_quadrature, Quadrature, TriangleMesh};
use sail_core::steering::FixedSunAngle;
use sail_core::{Optics, SailError, Vec3};
use std::sync::Arc;

#[test]
fn quadrature_sizes_are_bounded_before_allocation() {
    let q = |u: usize, v: usize, e: usize| Quadrature {
        nodes_u: u,
        nodes_v: v,
        edge_samples: e,
    };
    for (quad, name) in [
        (q(1 << 62, 1, 2), "nodes_u"),
        (q(1 << 31, 1, 2), "nodes_u"),
        (q(1, usize::MAX, 2), "nodes_v"),
        (q(0, 8, 2), "nodes_u"),
        (
            q(MAX_NODES_PER_AXIS, MAX_NODES_PER_AXIS, 2),
            "nodes_u * nodes_v",
        ),
        (q(8, 8, usize::MAX), "edge_samples"),
    ] {
        assert_eq!(
            invalid_name(circular_billowed_quadrature(1.0, 0.1, quad)),
            name
        );
    }
    // just inside the total bound, and an ordinary size
    let side = (MAX_NODES as f64).sqrt() as usize;
    assert!(circular_billowed_quadrature(1.0, 0.1, q(side / 64, 64, 3)).is_ok());
    assert!(circular_billowed_quadrature(1.0, 0.1, q(16, 32, 3)).is_ok());
}

#[test]
fn mesh_files_must_be_regular_files_of_bounded_size() {
    for path in ["/dev/zero", "/dev/null", "/"] {
        for r in [TriangleMesh::from_stl(path), TriangleMesh::from_obj(path)] {
            match r {
                Err(SailError::MeshFile { reason, .. }) => {
                    assert!(reason.contains("not a regular file"), "{path}: {reason}")
                }
                other => panic!("{path}: {other:?}"),
            }
        }
    }
    // a small valid OBJ still reads (through the bounded buffer)
    let dir = std::env::temp_dir().join(format!("sail-domains-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let obj = dir.join("tri.obj");
    std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let m = TriangleMesh::from_obj(&obj).unwrap();
    assert_eq!(m.triangles().len(), 1);
    assert!((m.tensors().unwrap().area_m2() - 0.5).abs() < 1e-15);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn optics_groups_are_bucketed_in_one_pass() {
    // one group per triangle: as many tensor sets as triangles, each with one facet's area
    let n = 20_000;
    let mut vertices = Vec::with_capacity(3 * n);
    let mut triangles = Vec::with_capacity(n);
    for k in 0..n {
        let x = k as f64;
        let b = vertices.len();
        vertices.extend([
            Vec3::new(x, 0.0, 0.0),
            Vec3::new(x + 1.0, 0.0, 0.0),
            Vec3::new(x, 1.0, 0.0),
        ]);
        triangles.push([b, b + 1, b + 2]);
    }
    let mesh = TriangleMesh::new(vertices, triangles).unwrap();
    let groups: Vec<usize> = (0..n).rev().collect();
    let parts = mesh.tensors_by_group(&groups).unwrap();
    assert_eq!(parts.len(), n);
    // group g holds triangle n − 1 − g, whose centroid is at x = n − 1 − g + 1/3
    for (g, t) in parts.iter().enumerate().step_by(997) {
        assert!((t.area_m2() - 0.5).abs() < 1e-12);
        let cx = t.l[(2, 0)] / t.j1.z;
        assert!(
            (cx - ((n - 1 - g) as f64 + 1.0 / 3.0)).abs() < 1e-9,
            "{g}: {cx}"
        );
    }
    // a group index at or beyond the number of triangles cannot be filled
    let mut bad = groups.clone();
    bad[0] = n;
    assert_eq!(invalid_name(mesh.tensors_by_group(&bad)), "groups");
}

#[test]
fn dates_are_real_calendar_days() {
    assert!(julian_date(2000, 2, 29.5).is_ok()); // a leap year
    assert!(julian_date(2000, 12, 31.99).is_ok());
    for (y, m, d) in [
        (2000, 2, 30.0),
        (2001, 2, 29.0),
        (1900, 2, 29.0),
        (2000, 4, 31.0),
    ] {
        assert_eq!(invalid_name(julian_date(y, m, d)), "day", "{y}-{m}-{d}");
    }
    assert_eq!(invalid_name(julian_date(2000, 13, 1.0)), "month");
    assert_eq!(invalid_name(julian_date(1000, 1, 1.0)), "year");
}

#[test]
fn no_atmosphere_below_the_surface_and_no_j2_inside_the_earth() {
    let atm = ExponentialAtmosphere;
    assert_eq!(invalid_name(atm.density(-1000.0)), "altitude_m");
    assert!(atm.density(0.0).unwrap() > 0.0);
    for r in [
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(1e-100, 0.0, 0.0),
        Vec3::new(0.0, 0.0, R_EARTH_M - 1.0),
    ] {
        assert_eq!(
            invalid_name(j2_acceleration(&r, MU_EARTH, R_EARTH_M, J2_EARTH)),
            "r"
        );
    }
    let a = j2_acceleration(
        &Vec3::new(R_EARTH_M, 0.0, 0.0),
        MU_EARTH,
        R_EARTH_M,
        J2_EARTH,
    );
    assert!(a.unwrap().iter().all(|x| x.is_finite()));
}

#[test]
fn optical_coefficients_are_fractions() {
    for (field, o) in [
        ("b_front", Optics::new(0.9, 1.0, 7.0, 0.5, 0.05, 0.3)),
        ("b_back", Optics::new(0.9, 1.0, 0.8, 1.5, 0.05, 0.3)),
        ("eps_back", Optics::new(0.9, 1.0, 0.8, 0.5, 0.05, 5.0)),
        (
            "eps_front",
            Optics::new(0.9, 1.0, 0.8, 0.5, 1.0 + 1e-12, 0.3),
        ),
    ] {
        assert_eq!(invalid_name(o), field);
    }
    assert!(Optics::new(0.0, 0.0, 1.0, 1.0, 1.0, 1.0).is_ok());
}

#[test]
fn heliocentric_runs_reject_what_would_not_finish() {
    let sail = ideal_flat_sail(1e4);
    let law = || Arc::new(FixedSunAngle { alpha: 0.3 });
    let mut c = HeliocentricConfig::new(80.0, 30.0 * DAY_S);
    c.mu_m3_s2 = 1e300;
    assert_eq!(invalid_name(heliocentric_run(&sail, law(), &c)), "mu_m3_s2");
    let c = HeliocentricConfig::new(1e-300, 30.0 * DAY_S);
    assert_eq!(invalid_name(heliocentric_run(&sail, law(), &c)), "mass_kg");
    // a step budget too small for the run ends it early, marked as stopped
    let mut c = HeliocentricConfig::new(80.0, 365.0 * DAY_S);
    c.max_steps = 3;
    let run = heliocentric_run(&sail, law(), &c).unwrap();
    assert_eq!(run.summary.stop, sail_core::propagation::Stop::StepBudget);
    assert!(run.summary.final_t_s < c.duration_s);
    assert!(run.summary.final_a_au.is_finite());
}

#[test]
fn lengths_areas_distances_speeds_and_densities_have_physical_ranges() {
    use sail_core::leo::{FlatPlate, FreeMolecular};
    use sail_core::shapes::{
        circular_billowed, flat_plate, flat_rectangle, four_quadrant, quadrant,
    };
    use sail_core::{Sail, SolarPressure, AU_M};
    // finite inputs that once overflowed the tensors or the force
    assert_eq!(invalid_name(flat_plate(1e308)), "area_m2");
    assert_eq!(invalid_name(quadrant(3.2e114, 0.3)), "side");
    assert_eq!(
        invalid_name(four_quadrant(1.0, 5e-324).and(four_quadrant(5e-324, 0.1))),
        "side"
    );
    assert_eq!(invalid_name(circular_billowed(1e-300, 0.3)), "radius");
    assert_eq!(
        invalid_name(flat_rectangle(1e200, 1e200, Vec3::zeros())),
        "width_m"
    );
    // the largest accepted sail still gives finite tensors, force and centres
    let t = flat_plate(1e14).unwrap();
    let sail = Sail::new(t.clone(), Optics::ideal()).unwrap();
    let f = sail.force(&Vec3::new(0.0, 0.0, -1.0), AU_M).unwrap();
    assert!(f.iter().all(|x| x.is_finite()) && f.z < 0.0);
    assert!(t.centres_of_pressure().is_ok());
    let big = four_quadrant(1e7, 0.3).unwrap();
    assert!(big
        .k2
        .iter()
        .chain(big.k3.to_flat().iter())
        .all(|x| x.is_finite()));
    // distances from the Sun: above the solar radius, at most 1e14 m
    let p = SolarPressure::default();
    assert_eq!(invalid_name(p.pressure(1e308)), "distance_m");
    assert!(p.pressure(1e14).unwrap() > 0.0);
    // speeds and densities of the free-molecular flow
    let plate = FlatPlate::new(2e-4, 25.79, FreeMolecular::default()).unwrap();
    let n = Vec3::new(1.0, 0.0, 0.0);
    assert_eq!(
        invalid_name(plate.aero_acceleration(&n, 1.0, 1e160)),
        "speed"
    );
    assert_eq!(
        invalid_name(plate.aero_acceleration(&n, 1e160, 7.5e3)),
        "density"
    );
    let a = plate.aero_acceleration(&n, 1e3, 1e6).unwrap();
    assert!(a.iter().all(|x| x.is_finite()));
}
