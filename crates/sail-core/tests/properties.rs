//! Property tests of the tensor model on random triangle soups.
//!
//! A soup is 1–40 independent triangles with vertices in a ±50 m box, each wound so that its
//! normal is within 60° of +z (the Sun side) and none of them a sliver (see `accept` in
//! `common::gen`, where the generators are).
//!
//! # Tolerances
//! Every property compares two floating-point evaluations of one exact quantity. When both are
//! sums of the same per-facet terms (in another order, or with the factors of a term multiplied
//! in another order), the difference is bounded by about (n + c)·ε·Σ|term|, with ε = 1.1e-16,
//! n ≤ 80 facets (two soups, or a soup and its mirror image) and c a few flops per term:
//! below 1.5e-14·Σ|term|. So these are compared with [`REL`] = 1e-12 times the *scale* Σ|term|
//! of the quantity, about 70 times the worst case and still far below the effect of any wrong
//! or missing term (the smallest accepted triangle, 1.25e-3 m², is 2.5e-9 of the largest
//! possible total area, 2500 times REL). The scales, computed from the soup itself:
//! - force tensors J1, J2, J3: the total area A = Σ a_f (|n_i n_j …| ≤ 1);
//! - moment tensors K2, K3, L: the lever area Σ a_f |c_f| (c_f the centroid), plus |R|·A when
//!   a reference point R enters;
//! - force and moment: the same times 4 ≥ a1 + |a2| + a3, times the pressure where it enters.
//!
//! Where a result is compared relative to its own size (facet sum against tensors), the
//! criterion is `REL·|want| + FLOOR·scale`, the floor ([`FLOOR`] = 1e-14 of the scale, just
//! above the worst-case rounding of a 40-facet sum) only matters when the result nearly
//! cancels. Properties that rebuild a mesh from transformed vertices use [`REBUILD`] (see there).

mod common;

use common::gen::{
    any_direction, direction_near, flat_soup, lit_direction, optics, point, rotation, soup, Tri,
};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use sail_core::evaluation::{facet_sum, tensor_force_moment};
use sail_core::{
    ForceMoment, Optics, Sail, SailError, SailPart, SailTensors, SolarPressure, TriangleMesh,
    Validity, Vec3, AU_M, P_1AU_N_M2,
};

type PResult = Result<(), TestCaseError>;

/// Relative tolerance for sums of the same terms, relative to the scale Σ|term| (module docs).
const REL: f64 = 1e-12;
/// Absolute floor, as a fraction of the scale Σ|term|, for comparisons relative to the result.
const FLOOR: f64 = 1e-14;
/// Relative tolerance (to the scale) when a mesh is rebuilt from rotated or shifted vertices:
/// the vertices are then rounded, which moves an edge e by ε·|v| (|v| ≤ 150·√3 ≈ 260 m after a
/// shift of up to 100 m per axis) and the unit normal by up to ε·|v|·|e|/(2 a) ≤
/// ε·260/(MIN_SHAPE·MIN_EDGE) ≈ 6e-12 (the generators' limits, `common::gen`), and the
/// centroid by ε·|v|. 1e-9 leaves a wide margin and still catches any formula error (those
/// are O(1)).
const REBUILD: f64 = 1e-9;
/// 4 ≥ a1 + |a2| + a3 for every valid optics (a1 ≤ 2, |a2| ≤ 1, a3 ≤ 1): the force and moment
/// per unit of tensor scale.
const COEF: f64 = 4.0;

/// Cases per property.
const CASES: u32 = 64;

/// The crate's lit tolerance (geometry::LIT_TOLERANCE), restated: back-lit iff n̂·r̂ > 1e-12.
const LIT_TOL: f64 = 1e-12;

// ---------------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------------

fn cross_of(t: &Tri) -> Vec3 {
    (t[1] - t[0]).cross(&(t[2] - t[0]))
}

fn normal_of(t: &Tri) -> Vec3 {
    let c = cross_of(t);
    c / c.norm()
}

fn area_of(t: &Tri) -> f64 {
    0.5 * cross_of(t).norm()
}

fn centroid_of(t: &Tri) -> Vec3 {
    (t[0] + t[1] + t[2]) / 3.0
}

/// The scales of the module docs, from the soup itself (not from the crate).
#[derive(Debug, Clone, Copy)]
struct Scale {
    /// Σ a_f, m².
    area: f64,
    /// Σ a_f |c_f|, m³.
    lever: f64,
}

fn scale_of(soup: &[Tri]) -> Scale {
    Scale {
        area: soup.iter().map(area_of).sum(),
        lever: soup
            .iter()
            .map(|t| area_of(t) * centroid_of(t).norm())
            .sum(),
    }
}

fn fail(what: &str, e: SailError) -> TestCaseError {
    TestCaseError::fail(format!("{what}: unexpected error {e}"))
}

fn mesh_of(soup: &[Tri]) -> Result<TriangleMesh, TestCaseError> {
    let vertices = soup.iter().flatten().copied().collect();
    let triangles = (0..soup.len())
        .map(|j| [3 * j, 3 * j + 1, 3 * j + 2])
        .collect();
    TriangleMesh::new(vertices, triangles).map_err(|e| fail("TriangleMesh::new", e))
}

fn tensors_of(soup: &[Tri]) -> Result<SailTensors, TestCaseError> {
    mesh_of(soup)?.tensors().map_err(|e| fail("tensors", e))
}

fn transformed(soup: &[Tri], f: impl Fn(&Vec3) -> Vec3) -> Vec<Tri> {
    soup.iter()
        .map(|t| [f(&t[0]), f(&t[1]), f(&t[2])])
        .collect()
}

/// Mirror image about the plane normal to `axis`, winding reversed so that n_z stays > 0.
fn mirrored(soup: &[Tri], axis: usize) -> Vec<Tri> {
    let s = |v: &Vec3| {
        let mut w = *v;
        w[axis] = -w[axis];
        w
    };
    soup.iter()
        .map(|t| [s(&t[0]), s(&t[2]), s(&t[1])])
        .collect()
}

fn close(what: &str, got: f64, want: f64, tol: f64) -> PResult {
    prop_assert!(
        (got - want).abs() <= tol,
        "{what}: got {got:e}, want {want:e}, |diff| = {:e} > tol = {tol:e}",
        (got - want).abs()
    );
    Ok(())
}

fn close_slices(what: &str, got: &[f64], want: &[f64], tol: f64) -> PResult {
    prop_assert_eq!(got.len(), want.len());
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        close(&format!("{what} (flat entry {i})"), *g, *w, tol)?;
    }
    Ok(())
}

fn close_vec(what: &str, got: &Vec3, want: &Vec3, tol: f64) -> PResult {
    let d = (got - want).norm();
    prop_assert!(
        d <= tol,
        "{what}: got {got:?}, want {want:?}, |diff| = {d:e} > tol = {tol:e}"
    );
    Ok(())
}

/// Entry-wise comparison: force tensors to `tol_j`, moment tensors to `tol_k`.
fn close_tensors(
    what: &str,
    got: &SailTensors,
    want: &SailTensors,
    tol_j: f64,
    tol_k: f64,
) -> PResult {
    close_slices(
        &format!("{what}: J1"),
        got.j1.as_slice(),
        want.j1.as_slice(),
        tol_j,
    )?;
    close_slices(
        &format!("{what}: J2"),
        got.j2.as_slice(),
        want.j2.as_slice(),
        tol_j,
    )?;
    close_slices(
        &format!("{what}: J3"),
        &got.j3.to_flat(),
        &want.j3.to_flat(),
        tol_j,
    )?;
    close_slices(
        &format!("{what}: K2"),
        got.k2.as_slice(),
        want.k2.as_slice(),
        tol_k,
    )?;
    close_slices(
        &format!("{what}: K3"),
        &got.k3.to_flat(),
        &want.k3.to_flat(),
        tol_k,
    )?;
    close_slices(
        &format!("{what}: L"),
        got.l.as_slice(),
        want.l.as_slice(),
        tol_k,
    )?;
    close_vec(
        &format!("{what}: reference point"),
        &got.reference_point,
        &want.reference_point,
        REL * (1.0 + want.reference_point.norm()),
    )
}

/// `|got − want| ≤ rel·(|want| + scale)`: for quantities whose rounding is bounded by the scale.
fn close_fm(
    what: &str,
    got: &ForceMoment,
    want: &ForceMoment,
    rel: f64,
    f_scale: f64,
    m_scale: f64,
) -> PResult {
    close_vec(
        &format!("{what}: force"),
        &got.force,
        &want.force,
        rel * (want.force.norm() + f_scale),
    )?;
    close_vec(
        &format!("{what}: moment"),
        &got.moment,
        &want.moment,
        rel * (want.moment.norm() + m_scale),
    )
}

/// `|got − want| ≤ REL·|want| + FLOOR·scale`: relative to the result, with a tiny floor.
fn close_fm_relative(
    what: &str,
    got: &ForceMoment,
    want: &ForceMoment,
    f_scale: f64,
    m_scale: f64,
) -> PResult {
    close_vec(
        &format!("{what}: force"),
        &got.force,
        &want.force,
        REL * want.force.norm() + FLOOR * f_scale,
    )?;
    close_vec(
        &format!("{what}: moment"),
        &got.moment,
        &want.moment,
        REL * want.moment.norm() + FLOOR * m_scale,
    )
}

fn scaled(fm: ForceMoment, p: f64) -> ForceMoment {
    ForceMoment {
        force: p * fm.force,
        moment: p * fm.moment,
    }
}

/// The facet sum written out here from the physics, independently of the crate's a1/a2/a3
/// decomposition: force on a flat facet of area a lit on the side with normal n (towards the
/// Sun), cos α = −n·r̂ > 0, for unit pressure is incident momentum minus the specularly
/// reflected momentum minus the recoil of diffuse reflection and thermal emission:
/// a cos α [(1 − ρs) r̂ − 2ρs cos α n − (ρ(1−s) B_lit + (1−ρ)(ε_lit B_lit − ε_dark B_dark)/(ε_lit + ε_dark)) n].
/// A facet with n̂·r̂ > 1e-12 is lit on its back: n → −n and front/back swap.
fn reference_sum(soup: &[Tri], o: &Optics, r: &Vec3) -> ForceMoment {
    let mut out = ForceMoment {
        force: Vec3::zeros(),
        moment: Vec3::zeros(),
    };
    for t in soup {
        let n0 = normal_of(t);
        let (n, b_lit, b_dark, e_lit, e_dark) = if n0.dot(r) > LIT_TOL {
            (-n0, o.b_back, o.b_front, o.eps_back, o.eps_front)
        } else {
            (n0, o.b_front, o.b_back, o.eps_front, o.eps_back)
        };
        let cos_a = -n.dot(r);
        if cos_a <= 0.0 {
            continue;
        }
        let recoil = o.rho * (1.0 - o.s) * b_lit
            + (1.0 - o.rho) * (e_lit * b_lit - e_dark * b_dark) / (e_lit + e_dark);
        let df = area_of(t)
            * cos_a
            * ((1.0 - o.rho * o.s) * r - 2.0 * o.rho * o.s * cos_a * n - recoil * n);
        out.force += df;
        out.moment += centroid_of(t).cross(&df);
    }
    out
}

fn sail_of(t: &SailTensors, o: &Optics) -> Result<Sail, TestCaseError> {
    Sail::new(t.clone(), *o).map_err(|e| fail("Sail::new", e))
}

fn eval(sail: &Sail, r: &Vec3, v: Validity) -> Result<ForceMoment, TestCaseError> {
    sail.evaluate(r, AU_M, v)
        .map_err(|e| fail(&format!("evaluate({v:?})"), e))
}

/// Checks that the entries of `t` that the mirror symmetry about the plane normal to `axis`
/// forces to zero are zero: J1_axis; J2, J3, L entries with an odd number of `axis` indices;
/// K2, K3 entries (moment index first: an axial vector, one more sign under a reflection) with
/// an even number of them.
fn check_mirror(t: &SailTensors, axis: usize, tol_j: f64, tol_k: f64) -> PResult {
    let odd = |idx: &[usize]| idx.iter().filter(|&&i| i == axis).count() % 2 == 1;
    close("J1 along the mirror normal", t.j1[axis], 0.0, tol_j)?;
    for i in 0..3 {
        for j in 0..3 {
            if odd(&[i, j]) {
                close(&format!("J2[{i}][{j}]"), t.j2[(i, j)], 0.0, tol_j)?;
                close(&format!("L[{i}][{j}]"), t.l[(i, j)], 0.0, tol_k)?;
            } else {
                close(&format!("K2[{i}][{j}]"), t.k2[(i, j)], 0.0, tol_k)?;
            }
            for k in 0..3 {
                if odd(&[i, j, k]) {
                    close(&format!("J3[{i}][{j}][{k}]"), t.j3.get(i, j, k), 0.0, tol_j)?;
                } else {
                    close(&format!("K3[{i}][{j}][{k}]"), t.k3.get(i, j, k), 0.0, tol_k)?;
                }
            }
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Properties
// ---------------------------------------------------------------------------------------------

proptest! {
    // 64 cases keep the suite to about a second; the triangle filter rejects about half of the
    // candidates, so the run-wide local-reject budget is raised; no regression files are
    // written into the source tree.
    #![proptest_config(ProptestConfig {
        max_local_rejects: 1 << 24,
        failure_persistence: None,
        ..ProptestConfig::with_cases(CASES)
    })]

    /// J2, J3 fully symmetric, K3 symmetric in its last two indices, tr J2 = area,
    /// J3_ijj = J1_i, tr K2 = 0, K3_ijj = −ε_ijk L_jk. Every identity holds term by term
    /// (|n| = 1 to rounding; (ϱ × n)·n = 0), so REL times the scale applies.
    #[test]
    fn tensor_identities(soup in soup()) {
        let t = tensors_of(&soup)?;
        let s = scale_of(&soup);
        let (tj, tk) = (REL * s.area, REL * s.lever);
        for i in 0..3 {
            for j in 0..3 {
                close(&format!("J2[{i}][{j}] = J2[{j}][{i}]"), t.j2[(i, j)], t.j2[(j, i)], tj)?;
                for k in 0..3 {
                    let v = t.j3.get(i, j, k);
                    close(&format!("J3[{i}][{j}][{k}] = J3[{j}][{i}][{k}]"), v, t.j3.get(j, i, k), tj)?;
                    close(&format!("J3[{i}][{j}][{k}] = J3[{i}][{k}][{j}]"), v, t.j3.get(i, k, j), tj)?;
                    close(&format!("J3[{i}][{j}][{k}] = J3[{k}][{j}][{i}]"), v, t.j3.get(k, j, i), tj)?;
                    close(&format!("K3[{i}][{j}][{k}] = K3[{i}][{k}][{j}]"), t.k3.get(i, j, k), t.k3.get(i, k, j), tk)?;
                }
            }
        }
        close("tr J2 = area", t.j2.trace(), s.area, tj)?;
        close("area_m2()", t.area_m2(), s.area, tj)?;
        close("tr K2 = 0", t.k2.trace(), 0.0, tk)?;
        let eps_l = Vec3::new(
            t.l[(1, 2)] - t.l[(2, 1)],
            t.l[(2, 0)] - t.l[(0, 2)],
            t.l[(0, 1)] - t.l[(1, 0)],
        ); // ε_ijk L_jk
        for i in 0..3 {
            let j3_ijj: f64 = (0..3).map(|j| t.j3.get(i, j, j)).sum();
            close(&format!("J3[{i}][j][j] = J1[{i}]"), j3_ijj, t.j1[i], tj)?;
            let k3_ijj: f64 = (0..3).map(|j| t.k3.get(i, j, j)).sum();
            close(&format!("K3[{i}][j][j] = -eps_ijk L_jk"), k3_ijj, -eps_l[i], tk)?;
        }
        close_vec("trace_last_two(J3) = J1", &t.j3.trace_last_two(), &t.j1, tj)?;
        // The contractions of Tensor3 against a written-out sum, for a fixed unit r.
        let r = Vec3::new(0.48, -0.6, 0.64);
        let k3rr = Vec3::from_fn(|i, _| {
            (0..3).map(|j| (0..3).map(|k| t.k3.get(i, j, k) * r[j] * r[k]).sum::<f64>()).sum()
        });
        close_vec("K3:rr", &t.k3.dot_last_two(&r), &k3rr, tk)?;
        // J1 itself against the soup (Σ a n̂ = ½ Σ (v1 − v0) × (v2 − v0)).
        let j1: Vec3 = soup.iter().map(|t| 0.5 * cross_of(t)).sum();
        close_vec("J1 = Σ a n", &t.j1, &j1, tj)?;
        prop_assert_eq!(t.reference_point, Vec3::zeros());
    }

    /// The soup plus its mirror image about the y–z plane (x → −x, winding reversed): J1_x = 0,
    /// J2/J3/L entries with an odd count of index 0 vanish, K2/K3 entries with an even count
    /// vanish. The two halves are equal and opposite term by term, so REL times the scale.
    #[test]
    fn mirror_about_yz_plane(soup in soup()) {
        let mut both = soup.clone();
        both.extend(mirrored(&soup, 0));
        let t = tensors_of(&both)?;
        let s = scale_of(&both);
        check_mirror(&t, 0, REL * s.area, REL * s.lever)?;
    }

    /// As above, about the x–z plane (y → −y), index 1.
    #[test]
    fn mirror_about_xz_plane(soup in soup()) {
        let mut both = soup.clone();
        both.extend(mirrored(&soup, 1));
        let t = tensors_of(&both)?;
        let s = scale_of(&both);
        check_mirror(&t, 1, REL * s.area, REL * s.lever)?;
    }

    /// A flat mesh (all z equal, normals +z): only J1_3, J2_33, J3_333 are non-zero, each the
    /// area (computed here by the shoelace formula). The normals are exactly (0, 0, 1) in
    /// floating point, so the zeros are exact; REL times the area bounds the area sums.
    #[test]
    fn flat_mesh_has_only_zz_entries(soup in flat_soup()) {
        let t = tensors_of(&soup)?;
        let area: f64 = soup
            .iter()
            .map(|t| {
                let (u, v) = (t[1] - t[0], t[2] - t[0]);
                0.5 * (u.x * v.y - u.y * v.x)
            })
            .sum();
        let tol = REL * area;
        close_vec("J1", &t.j1, &Vec3::new(0.0, 0.0, area), tol)?;
        for i in 0..3 {
            for j in 0..3 {
                let want = if i == 2 && j == 2 { area } else { 0.0 };
                close(&format!("J2[{i}][{j}]"), t.j2[(i, j)], want, tol)?;
                for k in 0..3 {
                    let want = if i == 2 && j == 2 && k == 2 { area } else { 0.0 };
                    close(&format!("J3[{i}][{j}][{k}]"), t.j3.get(i, j, k), want, tol)?;
                }
            }
        }
    }

    /// With every facet lit, the tensor model (eqs 10, 17) equals the facet sum (eqs 1–2, 13),
    /// and the crate's facet sum equals the one written out here from the physics.
    /// Criterion REL·|want| + FLOOR·scale (module docs): for lit facets |F| ≥ ~1e-3 of its
    /// scale (F·r̂ > 0 term by term), so the floor is ~1e-11 of |F| and the test is a true
    /// 1e-12 relative one; the moment may cancel (symmetric soups), where the floor applies.
    #[test]
    fn tensor_model_equals_facet_sum_when_lit(soup in soup(), o in optics(), r in lit_direction()) {
        let mesh = mesh_of(&soup)?;
        let t = mesh.tensors().map_err(|e| fail("tensors", e))?;
        let s = scale_of(&soup);
        let (fs, ms) = (COEF * s.area, COEF * s.lever);
        let facets = mesh.facets();
        let fm_sum = facet_sum(&facets, &o, &r, &Vec3::zeros());
        let fm_t = tensor_force_moment(&t, &o, &r);
        close_fm_relative("tensor model vs facet_sum", &fm_t, &fm_sum, fs, ms)?;
        close_fm_relative("facet_sum vs the physics", &fm_sum, &reference_sum(&soup, &o, &r), fs, ms)?;
        prop_assert_eq!(t.back_lit_count(&r).map_err(|e| fail("back_lit_count", e))?, 0);
    }

    /// Rotating the tensors by a proper rotation q rotates F and M: F(t.rotated(q), q r̂) =
    /// q F(t, r̂), same for M, for any r̂ (the formula is algebraic). Rotating a rank-3 tensor
    /// sums 27 products per entry (≤ 27·5ε·scale), so REL·(|want| + scale) is used. The rotated
    /// tensors also equal the tensors of the rotated mesh, to REBUILD (the vertices are rounded).
    #[test]
    fn rotation_rotates_force_and_moment(
        soup in soup(), o in optics(), q in rotation(), r in any_direction(), rl in lit_direction(),
        big_r in point(100.0),
    ) {
        let t = tensors_of(&soup)?;
        let s = scale_of(&soup);
        let tr = t.rotated(&q).map_err(|e| fail("rotated", e))?;
        let fm = tensor_force_moment(&t, &o, &r);
        let want = ForceMoment { force: q * fm.force, moment: q * fm.moment };
        let got = tensor_force_moment(&tr, &o, &(q * r));
        close_fm("rotated tensors", &got, &want, REL, COEF * s.area, COEF * s.lever)?;

        let rebuilt = tensors_of(&transformed(&soup, |v| q * v))?;
        close_tensors("rotated tensors vs rotated mesh", &tr, &rebuilt, REBUILD * s.area, REBUILD * s.lever)?;

        // About a reference point R ≠ 0, the reference point rotates with the body: the
        // rotated tensors are those of the rotated mesh about q R. (The moment scale grows by
        // |R|·A from the move.)
        let k_scale = s.lever + big_r.norm() * s.area;
        let tr_r = t.about(&big_r).and_then(|t| t.rotated(&q)).map_err(|e| fail("about/rotated", e))?;
        let rebuilt_r = rebuilt.about(&(q * big_r)).map_err(|e| fail("about", e))?;
        close_tensors("rotated tensors about R vs rotated mesh about qR", &tr_r, &rebuilt_r, REBUILD * s.area, REBUILD * k_scale)?;
        let fm_r = tensor_force_moment(&t.about(&big_r).map_err(|e| fail("about", e))?, &o, &r);
        let want = ForceMoment { force: q * fm_r.force, moment: q * fm_r.moment };
        close_fm("rotated tensors about R", &tensor_force_moment(&tr_r, &o, &(q * r)), &want, REL, COEF * s.area, COEF * k_scale)?;

        // The regions rotate too: the same facets are back-lit for q r̂ as before for r̂.
        let count = |t: &SailTensors, r: &Vec3| t.back_lit_count(r).map_err(|e| fail("back_lit_count", e));
        prop_assert_eq!(count(&tr, &(q * rl))?, 0);
        let rx = Vec3::new(1.0, 0.2, 0.1).normalize();
        prop_assert_eq!(count(&tr, &(q * rx))?, count(&t, &rx)?);
    }

    /// Moving the reference point to R (t2 = t.about(R)): F unchanged (bit for bit: the force
    /// tensors are copied), M2 = M − R × F (eq 24). The new moment tensors add R̃·J2 and
    /// friends, terms of size |R|·A, so the moment scale is COEF·(lever + |R|·A).
    #[test]
    fn moving_the_reference_point(soup in soup(), o in optics(), big_r in point(100.0), r in any_direction()) {
        let t = tensors_of(&soup)?;
        let s = scale_of(&soup);
        let t2 = t.about(&big_r).map_err(|e| fail("about", e))?;
        prop_assert_eq!(t2.reference_point, big_r);
        let fm = tensor_force_moment(&t, &o, &r);
        let fm2 = tensor_force_moment(&t2, &o, &r);
        prop_assert_eq!(fm2.force, fm.force);
        let m_scale = COEF * (s.lever + big_r.norm() * s.area);
        let want = fm.moment - big_r.cross(&fm.force);
        close_vec("M about R", &fm2.moment, &want, REL * (want.norm() + m_scale))?;

        // The same through Sail::moment_about (eq 24 in the crate), and back again.
        let p = P_1AU_N_M2;
        let via_sail = sail_of(&t, &o)?
            .moment_about(&r, AU_M, &big_r, Validity::Unchecked)
            .map_err(|e| fail("moment_about", e))?;
        close_vec("Sail::moment_about", &via_sail, &(p * fm2.moment), p * REL * (want.norm() + m_scale))?;
        let back = t2.about(&Vec3::zeros()).map_err(|e| fail("about", e))?;
        close_tensors("about(R).about(0)", &back, &t, REL * s.area, REL * (s.lever + big_r.norm() * s.area))?;
    }

    /// Translating the surface by d equals the tensors of the mesh with every vertex shifted
    /// by d (REBUILD: the shifted vertices are rounded), and the kept facets move with it (the
    /// facet-sum fallback for a back-lit direction agrees with the shifted mesh's).
    #[test]
    fn translating_the_surface(soup in soup(), o in optics(), d in point(100.0), rb in direction_near(Vec3::x(), 0.5)) {
        let t = tensors_of(&soup)?;
        let shifted_soup = transformed(&soup, |v| v + d);
        let shifted = tensors_of(&shifted_soup)?;
        let moved = t.translated(&d).map_err(|e| fail("translated", e))?;
        let s = scale_of(&shifted_soup);
        let s0 = scale_of(&soup);
        let k_scale = s.lever.max(s0.lever);
        close_tensors("translated vs shifted mesh", &moved, &shifted, REBUILD * s.area, REBUILD * k_scale)?;
        prop_assert_eq!(moved.reference_point, t.reference_point);

        let got = eval(&sail_of(&moved, &o)?, &rb, Validity::FacetSum)?;
        let want = eval(&sail_of(&shifted, &o)?, &rb, Validity::FacetSum)?;
        let p = P_1AU_N_M2;
        close_fm("FacetSum of translated vs shifted mesh", &got, &want, REBUILD, p * COEF * s.area, p * COEF * k_scale)?;
    }

    /// Parts add: a.combined(b) equals the tensors of the concatenated mesh (with a's
    /// reference point R, so b is moved there first; the move adds terms of size |R|·A), and
    /// the force and moment of `Sail::from_parts` equal the sums over the parts (each part's
    /// moment taken about R), with one optics per part.
    #[test]
    fn parts_add(
        a in soup(), b in soup(), big_r in point(100.0), oa in optics(), ob in optics(), r in any_direction()
    ) {
        let ta = tensors_of(&a)?.about(&big_r).map_err(|e| fail("about", e))?;
        let tb = tensors_of(&b)?;
        let mut ab = a.clone();
        ab.extend(b.iter().copied());
        let s = scale_of(&ab);
        let k_scale = s.lever + big_r.norm() * s.area;
        let concat = tensors_of(&ab)?.about(&big_r).map_err(|e| fail("about", e))?;
        let combined = ta.combined(&tb).map_err(|e| fail("combined", e))?;
        close_tensors("a.combined(b) vs concatenated mesh", &combined, &concat, REL * s.area, REL * k_scale)?;
        prop_assert_eq!(combined.regions().len(), 2);

        let p = P_1AU_N_M2;
        let (fs, ms) = (p * COEF * s.area, p * COEF * k_scale);
        let parts = vec![SailPart { tensors: ta.clone(), optics: oa }, SailPart { tensors: tb.clone(), optics: ob }];
        let sail = Sail::from_parts(parts, SolarPressure::default()).map_err(|e| fail("from_parts", e))?;
        prop_assert_eq!(sail.reference_point(), big_r);
        let got = eval(&sail, &r, Validity::Unchecked)?;
        let fa = eval(&sail_of(&ta, &oa)?, &r, Validity::Unchecked)?;
        let sb = sail_of(&tb, &ob)?;
        let fb = eval(&sb, &r, Validity::Unchecked)?;
        let mb = sb.moment_about(&r, AU_M, &big_r, Validity::Unchecked).map_err(|e| fail("moment_about", e))?;
        let want = ForceMoment { force: fa.force + fb.force, moment: fa.moment + mb };
        close_fm("from_parts vs sum of parts", &got, &want, REL, fs, ms)?;

        // With one optics for both, the two-part sail is the sail of the combined tensors.
        let parts = vec![SailPart { tensors: ta, optics: oa }, SailPart { tensors: tb, optics: oa }];
        let two = eval(&Sail::from_parts(parts, SolarPressure::default()).map_err(|e| fail("from_parts", e))?, &r, Validity::Unchecked)?;
        let one = eval(&sail_of(&combined, &oa)?, &r, Validity::Unchecked)?;
        close_fm("two parts, one optics vs combined tensors", &two, &one, REL, fs, ms)?;
    }

    /// All facets lit: every validity policy gives the tensor model, which is the facet sum.
    #[test]
    fn facet_sum_policy_when_lit(soup in soup(), o in optics(), r in lit_direction()) {
        let mesh = mesh_of(&soup)?;
        let t = mesh.tensors().map_err(|e| fail("tensors", e))?;
        let sail = sail_of(&t, &o)?;
        let s = scale_of(&soup);
        let p = P_1AU_N_M2;
        let (fs, ms) = (p * COEF * s.area, p * COEF * s.lever);
        let model = scaled(tensor_force_moment(&t, &o, &r), p);
        for v in [Validity::FacetSum, Validity::Error, Validity::Unchecked] {
            close_fm_relative(&format!("{v:?} vs tensor model"), &eval(&sail, &r, v)?, &model, fs, ms)?;
        }
        let sum = scaled(facet_sum(&mesh.facets(), &o, &r, &Vec3::zeros()), p);
        close_fm_relative("FacetSum vs facet_sum", &eval(&sail, &r, Validity::FacetSum)?, &sum, fs, ms)?;
        prop_assert!(t.is_lit(&r).map_err(|e| fail("is_lit", e))?);
    }

    /// Some facets back-lit (r̂ within 30° of +x, and a sentinel triangle whose normal is 45°
    /// from +z towards +x, so at least one facet has n̂·r̂ ≥ cos 75°): `Validity::Error` gives
    /// `NotLit` with the number of facets with n̂·r̂ > 1e-12 counted here, and
    /// `Validity::FacetSum` gives the facet sum (checked against `facet_sum` and against the
    /// physics written out here), relative criterion as for the lit case.
    #[test]
    fn facet_sum_policy_when_back_lit(
        soup in soup(), o in optics(), r in direction_near(Vec3::x(), 30_f64.to_radians()),
        big_r in point(100.0), q in rotation(),
    ) {
        let mut soup = soup;
        let c = Vec3::new(10.0, -5.0, 3.0);
        soup.push([c, c + Vec3::new(5.0, 0.0, -5.0), c + Vec3::new(0.0, 5.0, 0.0)]);
        let mesh = mesh_of(&soup)?;
        let t = mesh.tensors().map_err(|e| fail("tensors", e))?;
        let sail = sail_of(&t, &o)?;
        let s = scale_of(&soup);
        let p = P_1AU_N_M2;
        let (fs, ms) = (p * COEF * s.area, p * COEF * s.lever);

        let back = soup.iter().filter(|t| normal_of(t).dot(&r) > LIT_TOL).count();
        prop_assert!(back >= 1);
        prop_assert_eq!(t.back_lit_count(&r).map_err(|e| fail("back_lit_count", e))?, back);
        prop_assert!(!t.is_lit(&r).map_err(|e| fail("is_lit", e))?);
        match sail.evaluate(&r, AU_M, Validity::Error) {
            Err(SailError::NotLit { r_hat, back_lit }) => {
                prop_assert_eq!(back_lit, back);
                close_vec("NotLit.r_hat", &Vec3::from(r_hat), &r, 1e-15)?;
            }
            other => prop_assert!(false, "Validity::Error: expected NotLit, got {:?}", other),
        }
        let default_policy = sail.force(&r, AU_M);
        prop_assert!(matches!(default_policy, Err(SailError::NotLit { .. })), "Sail::force: {:?}", default_policy);

        let got = eval(&sail, &r, Validity::FacetSum)?;
        let sum = scaled(facet_sum(&mesh.facets(), &o, &r, &Vec3::zeros()), p);
        close_fm_relative("FacetSum vs facet_sum", &got, &sum, fs, ms)?;
        let physics = scaled(reference_sum(&soup, &o, &r), p);
        close_fm_relative("FacetSum vs the physics", &got, &physics, fs, ms)?;

        // About a reference point R the fallback's moment is taken about R: M − R × F. The
        // moment scale grows by |R|·A.
        let ms_r = p * COEF * (s.lever + big_r.norm() * s.area);
        let sail_r = sail_of(&t.about(&big_r).map_err(|e| fail("about", e))?, &o)?;
        let got_r = eval(&sail_r, &r, Validity::FacetSum)?;
        let want_r = scaled(facet_sum(&mesh.facets(), &o, &r, &big_r), p);
        close_fm_relative("FacetSum about R vs facet_sum about R", &got_r, &want_r, fs, ms_r)?;
        let moved = ForceMoment { force: physics.force, moment: physics.moment - big_r.cross(&physics.force) };
        close_fm("FacetSum about R vs the physics moved to R", &got_r, &moved, REL, fs, ms_r)?;

        // Rotated tensors keep rotated facets (normals and centroids): the fallback for q r̂
        // is q times the fallback for r̂. Rotating the facets rounds each normal and centroid
        // (3-term dot products), so REL·(|want| + scale).
        let sail_q = sail_of(&t.rotated(&q).map_err(|e| fail("rotated", e))?, &o)?;
        let got_q = eval(&sail_q, &(q * r), Validity::FacetSum)?;
        let want_q = ForceMoment { force: q * got.force, moment: q * got.moment };
        close_fm("FacetSum of rotated tensors", &got_q, &want_q, REL, fs, ms)?;
    }
}
