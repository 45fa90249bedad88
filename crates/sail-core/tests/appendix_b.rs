//! Appendix B of paper 000: the tensors of a flat sail (about its centre and its corner), the
//! billowed circular sail (closed forms against quadrature, with the printed errors), and the
//! four-quadrant sail and its single quadrant to the printed five digits.

use sail_core::shapes::circular::circular_billowed;
use sail_core::shapes::parametric::Quadrature;
use sail_core::shapes::{circular_billowed_quadrature, flat_rectangle, four_quadrant, quadrant};
use sail_core::{Mat3, SailTensors, Tensor3, Vec3};
use std::f64::consts::PI;

/// All 27 + 9 + 9 + 27 + 9 + 3 entries of a set of tensors, in a fixed order.
fn entries(t: &SailTensors) -> Vec<f64> {
    let mut v: Vec<f64> = t.j1.iter().copied().collect();
    v.extend(t.j2.iter());
    v.extend(t.j3.to_flat());
    v.extend(t.k2.iter());
    v.extend(t.k3.to_flat());
    v.extend(t.l.iter());
    v
}

/// Largest entry difference relative to the largest entry of `b`.
fn rel_diff(a: &SailTensors, b: &SailTensors) -> f64 {
    let (ea, eb) = (entries(a), entries(b));
    let scale = eb.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    ea.iter()
        .zip(&eb)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
        / scale
}

/// `value` agrees with a number printed to five significant digits, `printed`, to within half a
/// unit of its last digit.
fn agrees_5(value: f64, printed: f64) -> bool {
    let e = printed.abs().log10().floor();
    (value - printed).abs() <= 0.5 * 10f64.powf(e - 4.0) * (1.0 + 1e-9)
}

#[test]
fn flat_sail_about_centre_eqs_117_120() {
    let a = 7.5 * 4.0;
    let t = flat_rectangle(7.5, 4.0, Vec3::zeros()).unwrap();
    assert_eq!(t.j1, Vec3::new(0.0, 0.0, a));
    assert_eq!(t.j2, Mat3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, a));
    let mut j3 = Tensor3::zeros();
    j3.data[2][2][2] = a;
    assert_eq!(t.j3, j3);
    // "The moment tensors, taken at the geometric center, are identically equal to zero."
    assert_eq!(t.k2, Mat3::zeros());
    assert_eq!(t.k3, Tensor3::zeros());
    assert_eq!(t.l, Mat3::zeros());
}

#[test]
fn flat_square_about_corner_eqs_121_123_and_corrected_122() {
    let l = 20.0;
    let t = flat_rectangle(l, l, Vec3::new(l / 2.0, l / 2.0, 0.0)).unwrap();
    let half_l3 = l.powi(3) / 2.0;
    // eq 121 and eq 123 as printed: K2 = K3_ij3 = (l³/2)[[0,0,1],[0,0,-1],[0,0,0]].
    let printed = half_l3 * Mat3::new(0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0);
    assert!((t.k2 - printed).abs().max() < 1e-9);
    assert!((t.k3.slice_last(2) - printed).abs().max() < 1e-9);
    assert_eq!(t.k3.slice_last(0), Mat3::zeros());
    assert_eq!(t.k3.slice_last(1), Mat3::zeros());
    // eq 122 prints L = 0; about the corner L_31 = L_32 = l³/2 (L_ij = ∫ n_i ϱ_j).
    let l_expected = half_l3 * Mat3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0);
    assert!((t.l - l_expected).abs().max() < 1e-9);
    assert!(t.l.abs().max() > 1.0, "the printed L = 0 would pass here");
    // The same by moving the centred plate's reference point to the corner (eqs 27-29).
    let moved = flat_rectangle(l, l, Vec3::zeros())
        .unwrap()
        .about(&Vec3::new(-l / 2.0, -l / 2.0, 0.0))
        .unwrap();
    assert!(rel_diff(&moved, &t) < 1e-15);
}

/// Quadrature reference for the circular sail: (r, θ) Gauss–Legendre, fine enough that the
/// trigonometric θ integrands are exact and the smooth r integrands converge to ~1e-15.
fn circular_reference(r0: f64, a: f64) -> SailTensors {
    circular_billowed_quadrature(
        r0,
        a,
        Quadrature {
            nodes_u: 40,
            nodes_v: 16,
            edge_samples: 2,
        },
    )
    .unwrap()
}

#[test]
fn circular_closed_forms_equal_quadrature() {
    // Both signs of the rim slope, small (series branch) and large (closed-form branch) |α|.
    for &(r0, a) in &[
        (10.0, -0.1),
        (10.0, -0.5),
        (10.0, 0.3),
        (3.0, -0.02),
        (25.0, 1e-4),
        (5.0, -2.0),
        (5.0, 0.3162),
    ] {
        let closed = circular_billowed(r0, a).unwrap();
        let quad = circular_reference(r0, a);
        let d = rel_diff(&closed, &quad);
        assert!(d < 1e-12, "R0={r0} α={a}: max relative difference {d:e}");
    }
    // α = 0 is the flat disk.
    let flat = circular_billowed(2.0, 0.0).unwrap();
    assert!((flat.j2[(2, 2)] - PI * 4.0).abs() < 1e-12 && flat.j2[(0, 0)].abs() < 1e-15);
    assert!(flat.k2.abs().max() == 0.0 && flat.l.abs().max() == 0.0);
}

#[test]
fn circular_printed_eq_126_is_wrong_and_corrected_form_is_right() {
    let (r0, a) = (10.0_f64, -0.1_f64);
    let quad = circular_reference(r0, a);
    let s = (1.0 + a * a).sqrt();
    let printed = PI * r0 * r0 / (a * a) * (2.0 + (-2.0 + a) * s) / 3.0;
    let corrected = PI * r0 * r0 / (a * a) * (2.0 + (-2.0 + a * a) * s) / 3.0;
    assert!((corrected - quad.j2[(0, 0)]).abs() < 1e-10 * quad.j2[(0, 0)]);
    assert!(
        (printed - quad.j2[(0, 0)]).abs() > 100.0 * quad.j2[(0, 0)],
        "printed (−2+α) gives {printed}"
    );
}

#[test]
fn circular_printed_eqs_132_134_are_wrong() {
    let (r0, a) = (10.0_f64, -0.1_f64);
    let quad = circular_reference(r0, a);
    let x = a * a;
    let c = -PI * r0.powi(3) / (8.0 * a) * (x * (-2.0 + x) - 2.0 * (-1.0 + x) * x.ln_1p());
    // The printed slices: K3_ij1 has (3,2) = −c; K3_ij2 has (3,1) = c; K3_ij3 = c[[0,−1,0],[1,0,0],[0,0,0]].
    let mut printed = Tensor3::zeros();
    printed.data[2][1][0] = -c;
    printed.data[2][0][1] = c;
    printed.data[0][1][2] = -c;
    printed.data[1][0][2] = c;
    // Printed K3 is not symmetric in its last two indices, which every K3 must be.
    assert!((printed.get(2, 1, 0) - printed.get(2, 0, 1)).abs() > 0.1);
    assert!((printed - quad.k3).max_abs() > 10.0);
    // The quadrature K3 is symmetric and has the corrected 1/α³ prefactor.
    let k123 =
        PI * r0.powi(3) * (-x * x + 2.0 * x + 2.0 * (x - 1.0) * x.ln_1p()) / (8.0 * a.powi(3));
    assert!((quad.k3.get(0, 1, 2) - k123).abs() < 1e-10 * k123.abs());
    assert!((quad.k3.get(0, 2, 1) - k123).abs() < 1e-10 * k123.abs());
    assert!((quad.k3.get(1, 0, 2) + k123).abs() < 1e-10 * k123.abs());
    assert!(quad.k3.get(2, 1, 0).abs() < 1e-12);
}

#[test]
fn circular_printed_forms_that_are_right() {
    let (r0, a) = (10.0_f64, -0.1_f64);
    let q = circular_reference(r0, a);
    let x = a * a;
    let s = (1.0 + x).sqrt();
    let tol = |v: f64| 1e-10 * v.abs().max(1e-300);
    assert!((q.j1.z - PI * r0 * r0).abs() < tol(q.j1.z)); // eq 125
    assert!((q.j2[(2, 2)] - PI * r0 * r0 / x * 2.0 * (s - 1.0)).abs() < tol(q.j2[(2, 2)])); // eq 126, J2_33
    let j3_113 = PI * r0 * r0 / (2.0 * x) * (x - x.ln_1p()); // eqs 127-129
    assert!((q.j3.get(0, 2, 0) - j3_113).abs() < tol(j3_113));
    assert!((q.j3.get(2, 2, 2) - PI * r0 * r0 / x * x.ln_1p()).abs() < tol(q.j3.get(2, 2, 2)));
    let lam = 0.25 * PI * r0.powi(3) * a; // eq 130
    assert!((q.l - lam * Mat3::identity()).abs().max() < tol(lam));
    let k2 = PI * r0.powi(3) * (6.0 - 5.0 * x - s * (6.0 - 8.0 * x + x * x)) / (15.0 * a.powi(3)); // eq 131
    assert!((q.k2[(0, 1)] - k2).abs() < tol(k2) && (q.k2[(1, 0)] + k2).abs() < tol(k2));
}

// Eqs 135-144, the single quadrant on −x (side 100 m, billow 4 %), as printed.
const J1Q: [f64; 3] = [-2.6701e2, 1.5632e-13, 2.5000e3];
const J2Q: [[f64; 3]; 3] = [
    [2.9579e1, -6.3949e-14, -2.6394e2],
    [-6.3949e-14, 2.1050e1, 2.4158e-13],
    [-2.6394e2, 2.4158e-13, 2.4749e3],
];
const J3Q: [[[f64; 3]; 3]; 3] = [
    [
        [-3.4320e0, 9.5479e-15, 2.9196e1],
        [9.5479e-15, -2.6571e0, -7.1054e-14],
        [2.9196e1, -7.1054e-14, -2.6092e2],
    ],
    [
        [9.5479e-15, -2.6571e0, -7.1054e-14],
        [-2.6571e0, 7.3275e-15, 2.0719e1],
        [-7.1054e-14, 2.0719e1, 5.9686e-13],
    ],
    [
        [2.9196e1, -7.1054e-14, -2.6092e2],
        [-7.1054e-14, 2.0719e1, 5.9686e-13],
        [-2.6092e2, 5.9686e-13, 2.4501e3],
    ],
];
const K2Q: [[f64; 3]; 3] = [
    [1.1156e-11, -4.3574e3, -7.2198e-11],
    [-8.8400e3, 1.1433e-11, 8.2920e4],
    [2.9261e-12, -1.2636e3, -1.6097e-11],
];
const K3Q: [[[f64; 3]; 3]; 3] = [
    [
        [-1.7564e-12, 5.5001e2, 1.0612e-11],
        [9.7746e2, -1.9098e-12, -8.7389e3],
        [-5.4279e-13, 1.6134e2, 2.5815e-12],
    ],
    [
        [5.5001e2, -1.4786e-12, -4.2888e3],
        [-1.8259e-12, 6.9317e2, 8.8951e-12],
        [1.6134e2, -5.5911e-13, -1.2432e3],
    ],
    [
        [1.0713e-11, -4.2888e3, -4.9958e-11],
        [-8.7389e3, 8.6153e-12, 8.2090e4],
        [2.4487e-12, -1.2432e3, -1.6893e-11],
    ],
];
const LQ: [[f64; 3]; 3] = [
    [8.9003e3, 9.5577e-12, 4.2745e2],
    [-7.6721e-12, -4.4501e3, 2.3528e-14],
    [-8.3333e4, -7.0465e-11, -4.4501e3],
];
// Eqs 145-154, the full sail.
const J1F: [f64; 3] = [5.6843e-14, 0.0, 1.0000e4];
const J2F: [[f64; 3]; 3] = [
    [1.0126e2, -1.7764e-15, 5.6843e-14],
    [-1.7764e-15, 1.0126e2, -5.6843e-14],
    [5.6843e-14, -5.6843e-14, 9.8995e3],
];
const J3F: [[[f64; 3]; 3]; 3] = [
    [
        [0.0, 0.0, 9.9829e1],
        [0.0, 1.1102e-15, -1.7764e-15],
        [9.9829e1, -1.7764e-15, 5.6843e-14],
    ],
    [
        [-2.2204e-16, 1.2212e-15, -1.7764e-15],
        [9.9920e-16, -8.8818e-16, 9.9829e1],
        [-1.7764e-15, 9.9829e1, 0.0],
    ],
    [
        [9.9829e1, -1.7764e-15, 5.6843e-14],
        [-1.7764e-15, 9.9829e1, 0.0],
        [5.6843e-14, 0.0, 9.8003e3],
    ],
];
const K2F: [[f64; 3]; 3] = [
    [4.1837e-11, 8.9651e3, 0.0],
    [-8.9651e3, 4.5475e-11, -1.4552e-11],
    [0.0, 3.4106e-13, -6.4389e-11],
];
const K3F: [[[f64; 3]; 3]; 3] = [
    [
        [-4.5475e-13, -1.9895e-13, 3.9108e-11],
        [-2.8422e-13, -2.8422e-14, -8.9003e3],
        [-2.1600e-12, -2.8422e-14, 1.1369e-13],
    ],
    [
        [-1.9895e-13, -1.1369e-13, 8.9003e3],
        [-2.8422e-14, -4.5475e-13, 4.0927e-11],
        [-2.8422e-14, -2.2169e-12, 2.2737e-13],
    ],
    [
        [3.9108e-11, 8.9003e3, 0.0],
        [-8.9003e3, 4.0927e-11, -2.1828e-11],
        [0.0, 2.2737e-13, -6.7573e-11],
    ],
];
const LF: [[f64; 3]; 3] = [
    [8.9003e3, 3.0923e-11, -1.1369e-13],
    [-3.4561e-11, 8.9003e3, 1.1369e-13],
    [2.1828e-11, -2.1828e-11, -1.7801e4],
];

/// Printed entries below this are numerical noise in the paper ("values less than 1e-14 can be
/// ignored"; its K and L noise reaches 1e-10): ours must be noise too, |x| < 1e-9.
const NOISE: f64 = 1e-9;

fn check_entry(what: &str, value: f64, printed: f64, failures: &mut Vec<String>) {
    let ok = if printed.abs() < NOISE {
        value.abs() < NOISE
    } else {
        agrees_5(value, printed)
    };
    if !ok {
        failures.push(format!("{what}: ours {value:.6e}, printed {printed:.4e}"));
    }
}

/// Checks all tensors against printed tables; slices are printed as `X_ij1..3`, i.e. the
/// printed `[k][i][j]` is our `[i][j][k]`.
#[allow(clippy::too_many_arguments)]
fn check_printed(
    t: &SailTensors,
    j1: &[f64; 3],
    j2: &[[f64; 3]; 3],
    j3: &[[[f64; 3]; 3]; 3],
    k2: &[[f64; 3]; 3],
    k3: &[[[f64; 3]; 3]; 3],
    l: &[[f64; 3]; 3],
) -> Vec<String> {
    let mut f = Vec::new();
    for i in 0..3 {
        check_entry(&format!("J1_{i}"), t.j1[i], j1[i], &mut f);
        for j in 0..3 {
            check_entry(&format!("J2_{i}{j}"), t.j2[(i, j)], j2[i][j], &mut f);
            check_entry(&format!("K2_{i}{j}"), t.k2[(i, j)], k2[i][j], &mut f);
            check_entry(&format!("L_{i}{j}"), t.l[(i, j)], l[i][j], &mut f);
            for k in 0..3 {
                check_entry(
                    &format!("J3_{i}{j}{k}"),
                    t.j3.get(i, j, k),
                    j3[k][i][j],
                    &mut f,
                );
                check_entry(
                    &format!("K3_{i}{j}{k}"),
                    t.k3.get(i, j, k),
                    k3[k][i][j],
                    &mut f,
                );
            }
        }
    }
    f
}

#[test]
fn quadrant_reproduces_eqs_135_144() {
    let q = quadrant(100.0, 0.04).unwrap();
    let f = check_printed(&q, &J1Q, &J2Q, &J3Q, &K2Q, &K3Q, &LQ);
    assert!(f.is_empty(), "{} mismatches:\n{}", f.len(), f.join("\n"));
}

#[test]
fn four_quadrant_reproduces_eqs_145_154() {
    let t = four_quadrant(100.0, 0.04).unwrap();
    let f = check_printed(&t, &J1F, &J2F, &J3F, &K2F, &K3F, &LF);
    assert!(f.is_empty(), "{} mismatches:\n{}", f.len(), f.join("\n"));
}

#[test]
fn quadrant_converges_in_quadrature_nodes() {
    // The default rule against a much finer one: the 5-digit agreement above is not luck.
    let fine = sail_core::shapes::parametric::integrate(
        &sail_core::shapes::Quadrant {
            side_m: 100.0,
            billow: 0.04,
        },
        Quadrature {
            nodes_u: 256,
            nodes_v: 6,
            edge_samples: 2,
        },
    )
    .unwrap();
    assert!(rel_diff(&quadrant(100.0, 0.04).unwrap(), &fine) < 1e-13);
}

#[test]
fn flat_four_quadrant_is_a_flat_square() {
    let t = four_quadrant(10.0, 0.0).unwrap();
    let flat = flat_rectangle(10.0, 10.0, Vec3::zeros()).unwrap();
    assert!(rel_diff(&t, &flat) < 1e-13);
}

#[test]
fn meshed_four_quadrant_converges_to_the_quadrature_tensors() {
    // Flat facets approximate the curved cone to O(h²): halving the cell size cuts the error
    // by about four; the finest mesh is within 2e-4 of the quadrature tensors.
    let exact = four_quadrant(100.0, 0.04).unwrap();
    let err = |n: usize| {
        let m = sail_core::shapes::four_quadrant_mesh(100.0, 0.04, n, 4).unwrap();
        rel_diff(&m.tensors().unwrap(), &exact)
    };
    let (e1, e2) = (err(40), err(80));
    assert!(e2 < 2e-4, "{e1:e} {e2:e}");
    assert!(e1 / e2 > 3.0 && e1 / e2 < 5.0, "ratio {}", e1 / e2);
}
