//! Locally optimal attitudes (paper 000 §IV): eqs 105, 107, 109 and 110 reproduced, and every
//! optimizer checked against a brute-force grid.

use sail_core::guidance::{
    energy_law_cubic, gnomonic_direction, max_dot_attitude, max_energy_alpha_planar,
    max_force_attitude, max_force_attitude_planar, max_force_stationary_planar, PlanarRange,
    StationaryKind,
};
use sail_core::partials::sun_direction;
use sail_core::shapes::{flat_plate, four_quadrant, quadrant};
use sail_core::steering::{Attitudes, LawContext, MaxEnergy, SteeringLaw};
use sail_core::{Optics, Sail, Validity, Vec3, AU_M};

fn study_optics() -> Optics {
    Optics::new(0.9, 1.0, 0.8, 0.5, 0.05, 0.3).unwrap()
}

/// Roots of a polynomial Σ c_k u^k (k = 0..4) on a fine grid of angles, by sign changes.
fn real_roots_deg(c: &[f64]) -> Vec<f64> {
    let p = |u: f64| c.iter().rev().fold(0.0, |a, k| a * u + k);
    let mut out = Vec::new();
    let n = 200_000;
    for i in 0..n {
        let (a0, a1) = (
            -89.9 + 179.8 * i as f64 / n as f64,
            -89.9 + 179.8 * (i + 1) as f64 / n as f64,
        );
        let (u0, u1) = (a0.to_radians().tan(), a1.to_radians().tan());
        if (p(u0) > 0.0) != (p(u1) > 0.0) {
            let (mut lo, mut hi) = (u0, u1);
            for _ in 0..200 {
                let m = 0.5 * (lo + hi);
                if (p(m) > 0.0) == (p(lo) > 0.0) {
                    lo = m
                } else {
                    hi = m
                }
            }
            out.push(lo.atan().to_degrees());
        }
    }
    out
}

#[test]
fn printed_quartic_eq_110_roots() {
    // The print says "−6.096° and 83.913°"; the printed quartic's real roots are −6.0856° and
    // 83.9172°: "−6.096" is a misprint of the first.
    let roots = real_roots_deg(&[-83.806, -759.262, 248.428, -27.134, 1.0]);
    assert_eq!(roots.len(), 2);
    assert!(
        (roots[0] + 6.0856).abs() < 5e-4 && (roots[1] - 83.9172).abs() < 5e-4,
        "{roots:?}"
    );
}

/// The ideal-optics planar quartic of eq 110, Σ c_k tanᵏα, normalized to a unit leading
/// coefficient, from J3 given as a function of its indices.
fn force_quartic(j: impl Fn(usize, usize, usize) -> f64) -> [f64; 5] {
    // J3:ww = Σ J3_ijk w_j w_k, each component a quadratic in u: coefficients [u⁰, u¹, u²]
    let comp: Vec<[f64; 3]> = (0..3)
        .map(|i| [j(i, 2, 2), 2.0 * j(i, 0, 2), j(i, 0, 0)])
        .collect();
    let mut pp = [0.0; 5]; // |J3:ww|² coefficients
    for c in &comp {
        for a in 0..3 {
            for b in 0..3 {
                pp[a + b] += c[a] * c[b];
            }
        }
    }
    let dp = [pp[1], 2.0 * pp[2], 3.0 * pp[3], 4.0 * pp[4]];
    let mut quartic = [0.0; 6];
    for k in 0..4 {
        quartic[k] += dp[k];
        quartic[k + 2] += dp[k];
    }
    for k in 0..5 {
        quartic[k + 1] -= 4.0 * pp[k];
    }
    assert!(
        quartic[5].abs() < 1e-9 * quartic[4].abs(),
        "u⁵ terms cancel"
    );
    let lead = quartic[4];
    [
        quartic[0] / lead,
        quartic[1] / lead,
        quartic[2] / lead,
        quartic[3] / lead,
        1.0,
    ]
}

#[test]
fn single_quadrant_maximum_force_is_eq_110() {
    // Eq 110 comes out with ideal optics: |F|² = 4P² cos⁴α |J3:ww|², w = (tan α, 0, 1), whose
    // stationary condition P'(u)(1+u²) − 4uP(u) = 0 is a quartic in u = tan α.
    let q = quadrant(100.0, 0.04).unwrap();
    let ours = force_quartic(|a, b, c| q.j3.get(a, b, c));
    let printed = [-83.806, -759.262, 248.428, -27.134, 1.0];
    // Our coefficients agree with the print to 1.4e-4 relative (the 5-digit tensors of eqs
    // 137–139 give ours again, so the small difference is in the paper's own computation);
    // both quartics put the maximum at −6.0856°.
    for k in 0..4 {
        assert!(
            (ours[k] - printed[k]).abs() < 2e-4 * printed[k].abs(),
            "ours u^{k}: {} vs {}",
            ours[k],
            printed[k]
        );
    }
    let our_roots = real_roots_deg(&ours);
    assert_eq!(our_roots.len(), 2);
    assert!((our_roots[0] + 6.0856).abs() < 5e-4, "{our_roots:?}");
    // The printed sign convention: α = −6.0856° at δ = 0 is α = +6.0856° at δ = π.
    let sail = Sail::new(q, Optics::ideal()).unwrap();
    let (alpha, delta) = max_force_attitude_planar(&sail).unwrap();
    assert!(
        (alpha.to_degrees() - 6.0856).abs() < 5e-4 && (delta - std::f64::consts::PI).abs() < 1e-12,
        "{alpha} {delta}"
    );
    let pts = max_force_stationary_planar(&sail).unwrap();
    let max = pts
        .iter()
        .find(|p| p.kind == StationaryKind::Maximum)
        .unwrap();
    assert!((max.alpha.to_degrees() - 6.0856).abs() < 5e-4);
    // brute force over the planar range
    let best = (0..=180_000)
        .map(|i| -80.0 + 160.0 * i as f64 / 180_000.0)
        .map(|a: f64| {
            (
                a,
                sail.evaluate(
                    &sun_direction(a.to_radians(), 0.0),
                    AU_M,
                    Validity::Unchecked,
                )
                .unwrap()
                .force
                .norm(),
            )
        })
        .fold((0.0, 0.0), |b, x| if x.1 > b.1 { x } else { b });
    assert!((best.0 + 6.0856).abs() < 2e-3, "grid {best:?}");
}

#[test]
fn four_quadrant_maximum_force_is_eq_109() {
    // Symmetric sail: stationary only at α = 0 in the valid range (eq 109); with ideal optics
    // d|F|²/dα ∝ sin α cos α [2(B² − A²) + (8B² − 2(A − B)²) cos 2α] with A = J3_333,
    // B = J3_113, whose ratio of coefficients is the printed 3.3735/3.3040.
    let t = four_quadrant(100.0, 0.04).unwrap();
    let (a, b) = (t.j3.get(2, 2, 2), t.j3.get(0, 0, 2));
    let ratio = (2.0 * (b * b - a * a)) / (8.0 * b * b - 2.0 * (a - b).powi(2));
    assert!((ratio - 3.3735 / 3.3040).abs() < 5e-4, "ratio {ratio}");
    for o in [Optics::ideal(), study_optics()] {
        let sail = Sail::new(t.clone(), o).unwrap();
        let pts = max_force_stationary_planar(&sail).unwrap();
        assert_eq!(pts.len(), 1, "{pts:?}");
        assert!(pts[0].alpha < 1e-9 && pts[0].kind == StationaryKind::Maximum);
        let (alpha, _) = max_force_attitude(&sail).unwrap();
        assert!(alpha < 1e-6);
    }
}

#[test]
fn max_force_matches_a_grid_over_the_valid_range_for_an_asymmetric_sail() {
    let q = quadrant(100.0, 0.04)
        .unwrap()
        .rotated(&sail_core::math::rot_z(0.4))
        .unwrap();
    let sail = Sail::new(q, study_optics()).unwrap();
    // |F| where the tensor model is valid, None elsewhere
    let f = |a: f64, d: f64| {
        sail.evaluate(&sun_direction(a, d), AU_M, Validity::Error)
            .ok()
            .map(|fm| fm.force.norm())
    };
    // planar: every 0.01° of the valid planar range, both ends included
    let range = PlanarRange::of(&sail).unwrap();
    let (lo, hi) = (-range.x_neg.atan(), range.x_pos.atan());
    let n = ((hi - lo).to_degrees() * 100.0).ceil() as usize;
    let planar_grid = (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .map(|a| f(a.abs(), if a < 0.0 { std::f64::consts::PI } else { 0.0 }).unwrap())
        .fold(0.0, f64::max);
    let (alpha, delta) = max_force_attitude_planar(&sail).unwrap();
    let planar = f(alpha, delta).expect("a valid attitude");
    assert!(
        planar >= planar_grid * (1.0 - 1e-12),
        "planar {planar} < grid {planar_grid}"
    );
    // 3-D: every valid attitude of a 0.1° × 1° grid over the hemisphere
    let (alpha, delta) = max_force_attitude(&sail).unwrap();
    let best = f(alpha, delta).expect("a valid attitude");
    let mut grid_best: f64 = 0.0;
    for i in 0..900 {
        for j in 0..360 {
            let (a, d) = ((i as f64 * 0.1).to_radians(), (j as f64).to_radians());
            grid_best = grid_best.max(f(a, d).unwrap_or(0.0));
        }
    }
    assert!(
        best >= grid_best * (1.0 - 1e-12),
        "{best} < grid {grid_best}"
    );
    assert!(
        best >= planar * (1.0 - 1e-12),
        "3-D {best} < planar {planar}"
    );
}

#[test]
fn eq_105_coefficients_and_eq_107() {
    let t = four_quadrant(100.0, 0.04).unwrap();
    let (p, q) = energy_law_cubic(&t).unwrap();
    // 0 = 1.9201(1 + e cos f) − 5.7604 e sin f tanα − 3.7804(1 + e cos f)tan²α − 0.0599 e sin f tan³α
    let g_printed = [1.9201, 0.0, -3.7804, 0.0];
    let e_printed = [0.0, -5.7604, 0.0, -0.0599];
    for k in 0..4 {
        assert!(
            (q[k] - g_printed[k]).abs() < 6e-5,
            "G u^{k}: {} vs {}",
            q[k],
            g_printed[k]
        );
        assert!(
            (p[k] - e_printed[k]).abs() < 6e-5,
            "E u^{k}: {} vs {}",
            p[k],
            e_printed[k]
        );
    }
    let (p, q) = energy_law_cubic(&flat_plate(1e4).unwrap()).unwrap();
    assert_eq!(
        (q, p),
        ([2.0, 0.0, -4.0, 0.0], [0.0, -6.0, 0.0, 0.0]),
        "eq 107"
    );
}

#[test]
fn max_energy_angle_matches_brute_force_for_the_study_optics() {
    let sail = Sail::new(four_quadrant(100.0, 0.04).unwrap(), study_optics()).unwrap();
    for &(e, f) in &[(0.0, 0.0), (0.1, 1.0), (0.3, 2.5), (0.6, -0.7)] {
        let (es, g) = (e * f64::sin(f), 1.0 + e * f64::cos(f));
        let alpha = max_energy_alpha_planar(&sail, es, g).unwrap();
        let obj = |a: f64| {
            let r = Vec3::new(-a.sin(), 0.0, -a.cos());
            let fb = sail.evaluate(&r, AU_M, Validity::Unchecked).unwrap().force;
            es * fb.dot(&r) + g * (a.cos() * fb.x - a.sin() * fb.z)
        };
        let grid = (0..=160_000)
            .map(|i| (-80.0 + 160.0 * i as f64 / 160_000.0_f64).to_radians())
            .fold(f64::MIN, |m, a| m.max(obj(a)));
        assert!(
            obj(alpha) >= grid - 1e-12 * grid.abs(),
            "e={e} f={f}: {} < {grid}",
            obj(alpha)
        );
    }
    // circular orbit, flat ideal sail: tan²α = 1/2 (eq 107 with e = 0)
    let flat = Sail::new(flat_plate(100.0).unwrap(), Optics::ideal()).unwrap();
    let a = max_energy_alpha_planar(&flat, 0.0, 1.0).unwrap();
    assert!(
        (a.tan() - 0.5_f64.sqrt()).abs() < 1e-9,
        "{}",
        a.to_degrees()
    );
}

#[test]
fn max_dot_attitude_beats_a_grid_over_all_attitudes() {
    let q = quadrant(100.0, 0.04).unwrap();
    let sail = Sail::new(q, study_optics()).unwrap();
    let s = Vec3::new(1.0, 0.2, -0.1).normalize();
    let d = Vec3::new(0.3, 1.0, 0.5).normalize();
    let best = max_dot_attitude(&sail, &d, &s, AU_M).unwrap();
    // the returned rotation does what it says
    let rb = best.body_to_frame.transpose() * s;
    assert!((rb - best.r_hat_body).norm() < 1e-12);
    let f = best.body_to_frame * sail.evaluate(&rb, AU_M, Validity::Error).unwrap().force;
    assert!((f.dot(&d) - best.value_n).abs() < 1e-12 * best.value_n.abs());
    // grid over body Sun directions × roll about the Sun line
    let mut grid: f64 = f64::MIN;
    for i in 0..60 {
        for j in 0..72 {
            let r = gnomonic_direction(
                (i as f64 * 1.3).to_radians().tan() * (j as f64 * 5.0).to_radians().cos(),
                (i as f64 * 1.3).to_radians().tan() * (j as f64 * 5.0).to_radians().sin(),
            );
            let Ok(fm) = sail.evaluate(&r, AU_M, Validity::Error) else {
                continue;
            };
            let fr = fm.force.dot(&r);
            let fp = (fm.force - fr * r).norm();
            for k in 0..72 {
                let phi = (k as f64 * 5.0).to_radians();
                // F·d over rolls: fr (d·s) + fp |d⊥| cos(phi)
                let dperp = (d - d.dot(&s) * s).norm();
                grid = grid.max(fr * d.dot(&s) + fp * dperp * phi.cos());
            }
        }
    }
    assert!(
        best.value_n >= grid * (1.0 - 1e-9),
        "{} < {grid}",
        best.value_n
    );
}

#[test]
fn max_energy_law_points_the_sail_as_planned() {
    let sail = Sail::new(four_quadrant(100.0, 0.04).unwrap(), study_optics()).unwrap();
    let law = MaxEnergy::new(sail.clone(), Attitudes::Planar).unwrap();
    let mu = 1.32712440018e20;
    let r = Vec3::new(AU_M, 0.0, 0.0);
    let v = Vec3::new(0.0, (mu / AU_M).sqrt(), 0.0);
    let ctx = LawContext {
        t_s: 0.0,
        r_m: r,
        v_m_s: v,
        sun_to_sail: r.normalize(),
        sun_distance_m: AU_M,
        mu_m3_s2: mu,
    };
    let rot = law.body_to_inertial(&ctx).unwrap();
    let rb = rot.transpose() * ctx.sun_to_sail;
    let alpha = (-rb.x).atan2(-rb.z);
    assert!(rb.y.abs() < 1e-12);
    let expected = max_energy_alpha_planar(&sail, 0.0, 1.0).unwrap();
    assert!((alpha - expected).abs() < 1e-12);
    // the inertial force has a positive along-track component
    let f = rot * sail.evaluate(&rb, AU_M, Validity::Error).unwrap().force;
    assert!(f.y > 0.0);
    let law3 = MaxEnergy::new(sail.clone(), Attitudes::All).unwrap();
    let rot3 = law3.body_to_inertial(&ctx).unwrap();
    let f3 = rot3
        * sail
            .evaluate(&(rot3.transpose() * ctx.sun_to_sail), AU_M, Validity::Error)
            .unwrap()
            .force;
    assert!(
        f3.y >= f.y * (1.0 - 1e-9),
        "3-D law is at least as good: {} vs {}",
        f3.y,
        f.y
    );
}

#[test]
fn stationary_points_over_the_sphere() {
    use sail_core::guidance::max_force_stationary_points;
    // single quadrant, ideal optics: the planar maximum of eq 110 is a stationary point of the
    // 3-D problem too (the quadrant is mirror-symmetric in y), and the best one is the maximum
    let sail = Sail::new(quadrant(100.0, 0.04).unwrap(), Optics::ideal()).unwrap();
    let pts = max_force_stationary_points(&sail).unwrap();
    assert!(!pts.is_empty());
    let planar = pts
        .iter()
        .find(|p| {
            (p.alpha.to_degrees() - 6.0856).abs() < 5e-4
                && (p.delta - std::f64::consts::PI).abs() < 1e-6
        })
        .unwrap_or_else(|| panic!("{pts:?}"));
    assert_eq!(planar.kind, StationaryKind::Maximum);
    let (a3, d3) = max_force_attitude(&sail).unwrap();
    let f = |a: f64, d: f64| {
        sail.evaluate(&sun_direction(a, d), AU_M, Validity::Unchecked)
            .unwrap()
            .force
            .norm()
    };
    let best = pts
        .iter()
        .filter(|p| p.kind == StationaryKind::Maximum)
        .map(|p| p.value)
        .fold(0.0, f64::max);
    assert!(
        (best - f(a3, d3)).abs() < 1e-9 * best,
        "{best} vs {}",
        f(a3, d3)
    );
    // every reported point has a vanishing gradient (central differences in α and δ)
    for p in &pts {
        let h = 1e-5;
        let ga = (f(p.alpha + h, p.delta) - f(p.alpha - h, p.delta)) / (2.0 * h);
        let gd = (f(p.alpha, p.delta + h) - f(p.alpha, p.delta - h)) / (2.0 * h);
        assert!(
            ga.abs() < 1e-6 * p.value && gd.abs() < 1e-6 * p.value,
            "{p:?}: {ga} {gd}"
        );
    }
    // the symmetric sail: one maximum, facing the Sun
    let four = Sail::new(four_quadrant(100.0, 0.04).unwrap(), study_optics()).unwrap();
    let pts = max_force_stationary_points(&four).unwrap();
    let maxima: Vec<_> = pts
        .iter()
        .filter(|p| p.kind == StationaryKind::Maximum)
        .collect();
    assert_eq!(maxima.len(), 1, "{pts:?}");
    assert!(maxima[0].alpha < 1e-6);
}

#[test]
fn max_dot_attitude_ends_when_d_is_along_the_sun_line() {
    // once walked on for ever: with d along the Sun line only the force's radial part counts,
    // which is flat near the optimum, and rounding noise kept "improving" it
    let sail = Sail::new(flat_plate(0.001).unwrap(), Optics::ideal()).unwrap();
    let d = Vec3::new(0.0, 0.0, -0.182_714_545_856_543_34);
    let s = Vec3::new(0.0, 0.0, 0.789_607_697_781_765_4);
    let a = max_dot_attitude(&sail, &d, &s, 1.495_978_707e10).unwrap();
    assert!(a.value_n.is_finite() && a.r_hat_body.iter().all(|x| x.is_finite()));
    // pushing against the Sun line is impossible: the best is no push (the sail edge-on)
    assert!(a.value_n <= 1e-18, "{}", a.value_n);
}
