//! Proptest generators of the property suite (`properties.rs`): triangle soups, optics,
//! Sun directions and rotations.

use std::f64::consts::TAU;

use nalgebra::{Quaternion, UnitQuaternion};
use proptest::prelude::*;
use sail_core::{Mat3, Optics, Vec3};

/// A triangle, three vertices.
pub type Tri = [Vec3; 3];

/// Half-size of the box the vertices are drawn in, m.
pub const BOX: f64 = 50.0;
/// cos 60°: the most a normal may tilt from +z.
pub const MAX_TILT_COS: f64 = 0.5;
/// Minimum 2·area / (longest edge)², i.e. no sliver triangles.
pub const MIN_SHAPE: f64 = 1e-2;
/// Minimum longest edge, m.
pub const MIN_EDGE: f64 = 0.5;

/// Orients `t` so its normal has n_z > 0, or rejects it if it is a sliver, tiny, or tilted
/// more than 60° from ±z.
pub fn accept(t: Tri) -> Option<Tri> {
    let [a, b, c] = t;
    let e2 = (b - a)
        .norm_squared()
        .max((c - a).norm_squared())
        .max((c - b).norm_squared());
    let cr = (b - a).cross(&(c - a));
    if e2 < MIN_EDGE * MIN_EDGE
        || cr.norm() < MIN_SHAPE * e2
        || cr.z.abs() < MAX_TILT_COS * cr.norm()
    {
        return None;
    }
    Some(if cr.z > 0.0 { [a, b, c] } else { [a, c, b] })
}

pub fn point(half: f64) -> impl Strategy<Value = Vec3> {
    (-half..=half, -half..=half, -half..=half).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

/// Either a large triangle (vertices anywhere in the box) or a small one (0.5–10 m) anywhere.
pub fn triangle() -> impl Strategy<Value = Tri> {
    let large = [point(BOX), point(BOX), point(BOX)];
    let small = (
        point(BOX - 10.0),
        0.5..10.0_f64,
        [point(1.0), point(1.0), point(1.0)],
    )
        .prop_map(|(c, s, [u, v, w])| [c + s * u, c + s * v, c + s * w]);
    prop_oneof![large, small]
        .prop_filter_map("sliver, tiny or tilted more than 60° from +z", accept)
}

pub fn soup() -> impl Strategy<Value = Vec<Tri>> {
    prop::collection::vec(triangle(), 1..=40)
}

/// A soup in the plane z = const, every normal +z.
pub fn flat_soup() -> impl Strategy<Value = Vec<Tri>> {
    (-BOX..=BOX).prop_flat_map(|z| {
        let tri = [
            (-BOX..=BOX, -BOX..=BOX),
            (-BOX..=BOX, -BOX..=BOX),
            (-BOX..=BOX, -BOX..=BOX),
        ]
        .prop_filter_map("degenerate", move |p| {
            accept(p.map(|(x, y)| Vec3::new(x, y, z)))
        });
        prop::collection::vec(tri, 1..=40)
    })
}

/// Valid optics: ρ, s, B_f, B_b in [0, 1], ε_f, ε_b in [0.01, 1].
pub fn optics() -> impl Strategy<Value = Optics> {
    (
        0.0..=1.0_f64,
        0.0..=1.0_f64,
        0.0..=1.0_f64,
        0.0..=1.0_f64,
        0.01..=1.0_f64,
        0.01..=1.0_f64,
    )
        .prop_map(|(rho, s, bf, bb, ef, eb)| Optics::new(rho, s, bf, bb, ef, eb).expect("in range"))
}

/// A unit Sun-to-sail direction within `max_angle` of `axis` (one of ±x, ±z).
pub fn direction_near(axis: Vec3, max_angle: f64) -> impl Strategy<Value = Vec3> {
    (0.0..=max_angle, 0.0..TAU).prop_map(move |(th, ph)| {
        // an orthonormal pair perpendicular to the axis
        let e1 = if axis.x.abs() > 0.5 {
            Vec3::y()
        } else {
            Vec3::x()
        };
        let e2 = axis.cross(&e1);
        th.cos() * axis + th.sin() * (ph.cos() * e1 + ph.sin() * e2)
    })
}

/// Lit directions: within 25° of −z, so n̂·r̂ ≤ −cos 85° for every facet of a soup.
pub fn lit_direction() -> impl Strategy<Value = Vec3> {
    direction_near(-Vec3::z(), 25_f64.to_radians())
}

/// Any unit direction.
pub fn any_direction() -> impl Strategy<Value = Vec3> {
    (-1.0..=1.0_f64, 0.0..TAU).prop_map(|(z, ph)| {
        let s = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(s * ph.cos(), s * ph.sin(), z)
    })
}

/// A proper rotation from a random unit quaternion.
pub fn rotation() -> impl Strategy<Value = Mat3> {
    [
        -1.0..=1.0_f64,
        -1.0..=1.0_f64,
        -1.0..=1.0_f64,
        -1.0..=1.0_f64,
    ]
    .prop_filter("quaternion too short to normalise", |q| {
        q.iter().map(|v| v * v).sum::<f64>() > 1e-2
    })
    .prop_map(|[w, x, y, z]| {
        UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z))
            .to_rotation_matrix()
            .into_inner()
    })
}
