//! Bad input is an error naming the argument, never a panic: `TriangleMesh::new`, the
//! arguments of `Sail::force` and friends (Sun direction, distance), the optics and pressure
//! models, empty sails, reference points and offsets, the rotation given to
//! `SailTensors::rotated`, and the row of a batch. Each error is an `InvalidArgument` whose name
//! and Display text name the argument; the limits of what is accepted are checked too.

mod common;

use common::{assert_close, assert_names, ideal_flat_sail};
use sail_core::shapes::circular::circular_billowed;
use sail_core::{
    shapes, Mat3, Optics, Sail, SolarPressure, TriangleMesh, Validity, Vec3, AU_M, P_1AU_N_M2,
    R_SUN_M,
};

fn tri_vertices() -> Vec<Vec3> {
    vec![
        Vec3::new(0.0, 0.0, 0.0),
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(2.0, 0.0, 0.0),
    ]
}

// ---------------------------------------------------------------------------------------------
// TriangleMesh::new
// ---------------------------------------------------------------------------------------------

#[test]
fn mesh_index_out_of_range_names_the_triangle() {
    assert_names(
        TriangleMesh::new(tri_vertices(), vec![[0, 1, 2], [0, 1, 4]]),
        "triangles[1]",
    );
    assert_names(
        TriangleMesh::new(tri_vertices(), vec![[usize::MAX, 1, 2]]),
        "triangles[0]",
    );
    assert_names(
        TriangleMesh::new(tri_vertices(), vec![[0, 1, 2], [0, 2, 3], [4, 1, 2]]),
        "triangles[2]",
    );
}

#[test]
fn mesh_degenerate_triangle_names_it() {
    // a repeated vertex
    assert_names(
        TriangleMesh::new(tri_vertices(), vec![[0, 1, 2], [1, 1, 2]]),
        "triangles[1]",
    );
    // three collinear vertices (0, 0, 0), (1, 0, 0), (2, 0, 0)
    assert_names(
        TriangleMesh::new(tri_vertices(), vec![[0, 2, 1], [0, 1, 3]]),
        "triangles[1]",
    );
    // two distinct vertices at the same place
    let mut v = tri_vertices();
    v.push(Vec3::new(0.0, 1.0, 0.0));
    assert_names(TriangleMesh::new(v, vec![[0, 2, 4]]), "triangles[0]");
    // nearly collinear: relative height 1e-14 of the edge
    let v = vec![
        Vec3::new(0.0, 0.0, 0.0),
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(0.5, 1e-14, 0.0),
    ];
    assert_names(TriangleMesh::new(v, vec![[0, 1, 2]]), "triangles[0]");
}

#[test]
fn mesh_non_finite_vertex_names_it() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut v = tri_vertices();
        v[2].z = bad;
        assert_names(TriangleMesh::new(v, vec![[0, 1, 3]]), "vertices[2]");
    }
    // an unused vertex is still checked
    let mut v = tri_vertices();
    v.push(Vec3::new(f64::NAN, 0.0, 0.0));
    assert_names(TriangleMesh::new(v, vec![[0, 1, 2]]), "vertices[4]");
}

#[test]
fn mesh_empty_arrays_are_errors() {
    assert_names(TriangleMesh::new(Vec::new(), vec![[0, 1, 2]]), "vertices");
    assert_names(TriangleMesh::new(tri_vertices(), Vec::new()), "triangles");
}

#[test]
fn mesh_groups_are_checked() {
    let m = TriangleMesh::new(tri_vertices(), vec![[0, 1, 2], [2, 1, 3]]).unwrap();
    assert_names(m.tensors_by_group(&[0]), "groups");
    assert_names(m.tensors_by_group(&[0, 2]), "groups"); // group 1 unused
    assert_eq!(m.tensors_by_group(&[1, 0]).unwrap().len(), 2);
}

// ---------------------------------------------------------------------------------------------
// Sail::force arguments, optics, pressure
// ---------------------------------------------------------------------------------------------

#[test]
fn bad_sun_direction_names_r_hat() {
    let sail = ideal_flat_sail(10.0);
    let bad = [
        Vec3::zeros(),
        Vec3::new(f64::NAN, 0.0, -1.0),
        Vec3::new(0.0, f64::NAN, 0.0),
        Vec3::new(0.0, 0.0, f64::NEG_INFINITY),
    ];
    for r in bad {
        assert_names(sail.force(&r, AU_M), "r_hat");
        assert_names(sail.moment(&r, AU_M), "r_hat");
        for v in [Validity::Error, Validity::FacetSum, Validity::Unchecked] {
            assert_names(sail.evaluate(&r, AU_M, v), "r_hat");
        }
        assert_names(sail.parts()[0].tensors.back_lit_count(&r), "r_hat");
    }
    // not unit is fine: it is normalised
    let f = sail.force(&Vec3::new(0.0, 0.0, -7.0), AU_M).unwrap();
    assert_close(
        "non-unit r_hat",
        &f,
        &Vec3::new(0.0, 0.0, -2.0 * P_1AU_N_M2 * 10.0),
        1e-18,
    );
}

#[test]
fn bad_distance_names_distance_m() {
    let sail = ideal_flat_sail(10.0);
    let r = Vec3::new(0.0, 0.0, -1.0);
    for d in [
        R_SUN_M,
        0.5 * R_SUN_M,
        0.0,
        -AU_M,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ] {
        assert_names(sail.force(&r, d), "distance_m");
        assert_names(sail.evaluate(&r, d, Validity::Unchecked), "distance_m");
        let disk = sail
            .clone()
            .with_pressure(SolarPressure::finite_disk(P_1AU_N_M2).unwrap());
        assert_names(disk.force(&r, d), "distance_m");
    }
    // just above the solar surface is accepted, for both pressure models
    assert!(sail.force(&r, R_SUN_M * (1.0 + 1e-12)).unwrap().z < 0.0);
    let disk = sail.with_pressure(SolarPressure::finite_disk(P_1AU_N_M2).unwrap());
    assert!(disk.force(&r, R_SUN_M * (1.0 + 1e-12)).unwrap().z < 0.0);
    assert_names(SolarPressure::point_source(0.0), "p_1au_n_m2");
    assert_names(SolarPressure::finite_disk(f64::NAN), "p_1au_n_m2");
}

#[test]
fn optics_fields_out_of_range_name_the_field() {
    let ok = [0.88, 0.94, 0.79, 0.55, 0.05, 0.55];
    let names = ["rho", "s", "b_front", "b_back", "eps_front", "eps_back"];
    let build = |v: [f64; 6]| Optics::new(v[0], v[1], v[2], v[3], v[4], v[5]);
    assert!(build(ok).is_ok());
    for (i, name) in names.iter().enumerate() {
        let mut bad_values = vec![-1e-9, f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
        if i < 2 {
            bad_values.push(1.0 + 1e-9); // ρ and s are fractions
        }
        for bad in bad_values {
            let mut v = ok;
            v[i] = bad;
            assert_names(build(v), name);
            // the same check guards a sail built from a struct literal
            let o = Optics {
                rho: v[0],
                s: v[1],
                b_front: v[2],
                b_back: v[3],
                eps_front: v[4],
                eps_back: v[5],
            };
            assert_names(Sail::new(shapes::flat_plate(1.0).unwrap(), o), name);
        }
    }
    // the ends of the ranges are accepted; both emissivities zero is not
    assert!(build([0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).is_ok());
    assert!(build([1.0, 0.0, 0.0, 0.0, 1.0, 0.0]).is_ok());
    assert_names(build([0.5, 0.5, 0.5, 0.5, 0.0, 0.0]), "eps_front, eps_back");
}

#[test]
fn empty_sail_and_bad_points_are_errors() {
    assert_names(
        Sail::from_parts(Vec::new(), SolarPressure::default()),
        "parts",
    );
    let t = shapes::flat_plate(10.0).unwrap();
    assert_names(t.about(&Vec3::new(f64::NAN, 0.0, 0.0)), "point");
    assert_names(t.translated(&Vec3::new(0.0, f64::INFINITY, 0.0)), "offset");
    let sail = Sail::new(t, Optics::ideal()).unwrap();
    let r = Vec3::new(0.0, 0.0, -1.0);
    assert_names(
        sail.moment_about(&r, AU_M, &Vec3::new(0.0, 0.0, f64::NAN), Validity::Error),
        "point",
    );
    assert_names(shapes::flat_plate(0.0), "area_m2");
    assert_names(shapes::flat_plate(f64::NAN), "area_m2");
    assert_names(circular_billowed(-1.0, 0.1), "radius");
    assert_names(circular_billowed(10.0, f64::NAN), "alpha_max");
}

// ---------------------------------------------------------------------------------------------
// SailTensors::rotated
// ---------------------------------------------------------------------------------------------

#[test]
fn rotation_must_be_proper() {
    let t = shapes::flat_plate(10.0).unwrap();
    let reflection = Mat3::from_diagonal(&Vec3::new(-1.0, 1.0, 1.0));
    let rot = sail_core::math::rot_z(0.3);
    let bad = [
        reflection,
        -Mat3::identity(),      // inversion, det −1
        rot * reflection,       // improper rotation
        2.0 * Mat3::identity(), // scaling
        Mat3::new(1.0, 1e-6, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0), // shear, det 1
        Mat3::zeros(),
        Mat3::from_element(f64::NAN),
    ];
    for q in bad {
        assert_names(t.rotated(&q), "rotation");
    }
    assert!(t.rotated(&rot).is_ok());
    assert!(t.rotated(&Mat3::identity()).is_ok());
}

// ---------------------------------------------------------------------------------------------
// Sail::evaluate_many
// ---------------------------------------------------------------------------------------------

#[test]
fn batches_name_the_bad_row() {
    let sail = ideal_flat_sail(1.0);
    let rs = [
        Vec3::new(0.0, 0.0, -1.0),
        Vec3::new(0.1, 0.0, -1.0),
        Vec3::zeros(),
    ];
    let e = sail.evaluate_many(&rs, AU_M, Validity::Error).unwrap_err();
    assert!(e.to_string().contains("r_hat[2]"), "{e}");
    let ok = sail.evaluate_many(&rs[..2], AU_M, Validity::Error).unwrap();
    assert_eq!(ok[1], sail.evaluate(&rs[1], AU_M, Validity::Error).unwrap());
}

// ---------------------------------------------------------------------------------------------
// Regressions: inputs once mishandled
// ---------------------------------------------------------------------------------------------

/// Regression: `unit` once normalised with `v.norm()`, which under/overflows: r̂ = (0, 0, −1e-160)
/// came out of length 1.0000056 (the force 1.1e-5 too large), and the finite, non-zero
/// r̂ = (0, 0, −1e200) was refused.
#[test]
fn r_hat_normalisation_is_scale_free() {
    let sail = ideal_flat_sail(10.0);
    let want = sail.force(&Vec3::new(0.0, 0.0, -1.0), AU_M).unwrap();
    for s in [1e-160, 1e200] {
        let got = sail.force(&Vec3::new(0.0, 0.0, -s), AU_M).unwrap();
        assert_close(
            &format!("r_hat scaled by {s:e}"),
            &got,
            &want,
            1e-15 * want.norm(),
        );
    }
}

/// Regression: `TriangleMesh::new` once accepted triangles whose facet normal `tensors()` then
/// rejected (at 1e-80 m the cross product's squared norm is subnormal; at 1e150 m the moment
/// tensors overflow, now refused by the coordinate limit).
#[test]
fn validated_meshes_always_give_tensors() {
    for s in [1e-80, 1e150] {
        let v = vec![
            Vec3::zeros(),
            Vec3::new(s, 0.0, 0.0),
            Vec3::new(0.0, s, 0.0),
        ];
        if let Ok(m) = TriangleMesh::new(v, vec![[0, 1, 2]]) {
            let t = m.tensors();
            assert!(
                t.is_ok(),
                "scale {s:e}: new() accepted the mesh, tensors() = {t:?}"
            );
        }
    }
}
