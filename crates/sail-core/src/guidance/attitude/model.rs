//! The acceleration of a flat plate (paper 001 eqs 4–14, flow along t̂) on one smooth branch
//! of |t̂·N̂|, and any linear functional w·a(N̂) with its gradient and Hessian in R³.
//!
//! On the branch σ = sign(t̂·N̂) (|c| = σc, c = t̂·N̂) and the sun-facing side u = r̂_s⊙·N̂ ≥ 0
//! (eq 11, where eq 12's (r̂_s⊙·N̂)² is smooth), in units of the problem's scale:
//!
//! a_σ(N̂) = −k0 u² N̂ − kq [σ_t σ c t̂ + (ε1 + ε2 σ c) c N̂],  k0 = a0/scale, kq = 2q/scale,
//!
//! and with m = w·N̂, w_t = w·t̂, φ = w·a_σ:
//! - ∇φ = −k0 (2um s + u² w) − kq [σ_t σ w_t t̂ + ε1 (m t̂ + c w) + ε2 σ (2cm t̂ + c² w)]
//! - ∇²φ = −k0 (2m ssᵀ + 2u (swᵀ + wsᵀ)) − kq [ε1 (t̂wᵀ + wt̂ᵀ) + ε2 σ (2m t̂t̂ᵀ + 2c (t̂wᵀ + wt̂ᵀ))]
//!
//! (checked against finite differences in the tests).

use super::problem::AttitudeProblem;
use crate::leo::FlatPlate;
use crate::{Mat3, Vec3};

/// The normalised acceleration model of one problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Model {
    pub k0: f64,
    pub kq: f64,
    pub sigma_t: f64,
    pub e1: f64,
    pub e2: f64,
    pub sun: Vec3,
}

/// A value with its gradient and Hessian in R³.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Jet {
    pub v: f64,
    pub g: Vec3,
    pub h: Mat3,
}

impl Jet {
    /// The linear function x ↦ a·x − b.
    pub fn linear(a: &Vec3, b: f64, n: &Vec3) -> Jet {
        Jet {
            v: Jet::linear_value(a, b, n),
            g: *a,
            h: Mat3::zeros(),
        }
    }

    /// The value alone of [`Jet::linear`].
    pub fn linear_value(a: &Vec3, b: f64, n: &Vec3) -> f64 {
        a.dot(n) - b
    }
}

impl Model {
    pub fn of(p: &AttitudeProblem) -> Model {
        Model::of_parts(&p.plate, &p.conditions.sun_tnh, p.q, p.scale)
    }

    /// The model of a plate with the unit Sun `sun`, q·(A/m) = `q` and the scale `scale`
    /// (as an [`AttitudeProblem`] holds them).
    pub fn of_parts(plate: &FlatPlate, sun: &Vec3, q: f64, scale: f64) -> Model {
        let (k0, kq) = if scale > 0.0 {
            (plate.a0 / scale, 2.0 * q / scale)
        } else {
            (0.0, 0.0)
        };
        Model {
            k0,
            kq,
            sigma_t: plate.gas.sigma_t,
            e1: plate.gas.eps1(),
            e2: plate.gas.eps2(),
            sun: *sun,
        }
    }

    /// a(N̂)/scale with the true |t̂·N̂| and the two-sided SRP of [`crate::leo::srp`].
    pub fn accel(&self, n: &Vec3) -> Vec3 {
        let c = n.x;
        let u = self.sun.dot(n);
        let t = Vec3::x();
        -self.k0 * u * u.abs() * n
            - self.kq * (self.sigma_t * c.abs() * t + (self.e1 + self.e2 * c.abs()) * c * n)
    }

    /// w·a_σ(N̂) − b with gradient and Hessian (module docs).
    pub fn functional(&self, w: &Vec3, b: f64, sigma: f64, n: &Vec3) -> Jet {
        let (v, g) = self.value_and_gradient(w, b, sigma, n);
        let (c, u, m) = (n.x, self.sun.dot(n), w.dot(n));
        Jet {
            v,
            g,
            h: self.hessian(w, sigma, c, u, m),
        }
    }

    /// The value and gradient of [`Model::functional`] alone (the same operations, to the
    /// bit), for callers that need no Hessian.
    pub fn value_and_gradient(&self, w: &Vec3, b: f64, sigma: f64, n: &Vec3) -> (f64, Vec3) {
        let t = Vec3::x();
        let s = &self.sun;
        let (c, u, m, wt) = (n.x, s.dot(n), w.dot(n), w.x);
        let (k0, kq, st, e1, e2) = (self.k0, self.kq, self.sigma_t, self.e1, self.e2);
        let v = self.value_at(b, sigma, c, u, m, wt);
        let g = -k0 * (2.0 * u * m * s + u * u * w)
            - kq * (st * sigma * wt * t
                + e1 * (m * t + c * w)
                + e2 * sigma * (2.0 * c * m * t + c * c * w));
        (v, g)
    }

    /// The value alone of [`Model::functional`] (the same operations: equal to the bit).
    pub fn value(&self, w: &Vec3, b: f64, sigma: f64, n: &Vec3) -> f64 {
        self.value_at(b, sigma, n.x, self.sun.dot(n), w.dot(n), w.x)
    }

    /// [`Model::value`] from c = t̂·N̂, u = r̂_s⊙·N̂, m = w·N̂ and w_t (the one expression of
    /// every route to the value).
    #[inline(always)]
    fn value_at(&self, b: f64, sigma: f64, c: f64, u: f64, m: f64, wt: f64) -> f64 {
        let (k0, kq, st, e1, e2) = (self.k0, self.kq, self.sigma_t, self.e1, self.e2);
        -k0 * u * u * m - kq * (st * sigma * c * wt + e1 * c * m + e2 * sigma * c * c * m) - b
    }

    /// The gradient of [`Model::functional`] alone.
    pub fn gradient(&self, w: &Vec3, sigma: f64, n: &Vec3) -> Vec3 {
        self.value_and_gradient(w, 0.0, sigma, n).1
    }

    /// ∇²φ of [`Model::functional`] (module docs) entry by entry with t̂ = x̂: the terms in t̂
    /// enter only the first row and column. Each entry is the same sequence of operations as
    /// the matrix expression −k0 (2m ssᵀ + 2u (swᵀ + wsᵀ)) − kq [ε1 tw + ε2σ (2m t̂t̂ᵀ + 2c tw)]
    /// (tw = t̂wᵀ + wt̂ᵀ) evaluated with 3 × 3 matrices, less its products with the zeros of t̂,
    /// so the two agree to the bit (a test), at about half the operations.
    fn hessian(&self, w: &Vec3, sigma: f64, c: f64, u: f64, m: f64) -> Mat3 {
        let (s, k0, kq, e1) = (&self.sun, self.k0, self.kq, self.e1);
        let (two_m, two_u, two_c, e2s) = (2.0 * m, 2.0 * u, 2.0 * c, self.e2 * sigma);
        let first =
            |i: usize, j: usize| -k0 * (two_m * s[i] * s[j] + two_u * (s[i] * w[j] + w[i] * s[j]));
        let mut h = Mat3::from_fn(first);
        // the first row and column: tw = w there (2w_x at the corner), t̂t̂ᵀ only at the corner
        let tw0 = w.x + w.x;
        h[(0, 0)] -= kq * (e1 * tw0 + e2s * (two_m + two_c * tw0));
        for k in 1..3 {
            let edge = kq * (e1 * w[k] + e2s * (two_c * w[k]));
            h[(0, k)] -= edge;
            h[(k, 0)] -= edge;
        }
        h
    }
}

/// A value with its gradient and Hessian pulled back to the tangent plane of the sphere at a
/// point, in a basis of that plane ([`pull_back`] of a [`Jet`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct TangentJet {
    pub v: f64,
    pub g: [f64; 2],
    pub h: [[f64; 2]; 2],
}

impl TangentJet {
    /// [`pull_back`] of the jet `j` at `n` in the basis `b`.
    pub fn of(j: &Jet, n: &Vec3, b: &(Vec3, Vec3)) -> Self {
        let (g, h) = pull_back(j, n, b);
        TangentJet { v: j.v, g, h }
    }
}

impl Model {
    /// [`Model::functional`] pulled back to the tangent plane at `n` in the basis `b`
    /// ([`pull_back`]), from the projections of s, w and t̂ on the basis instead of the 3 × 3
    /// Hessian (the module docs' expressions with d₁ᵀ∇²φ d₂ written out): equal to rounding
    /// (a test).
    pub fn tangent_functional(
        &self,
        w: &Vec3,
        b: f64,
        sigma: f64,
        n: &Vec3,
        basis: &(Vec3, Vec3),
    ) -> TangentJet {
        let s = &self.sun;
        let (k0, kq, st, e1, e2) = (self.k0, self.kq, self.sigma_t, self.e1, self.e2);
        let e2s = e2 * sigma;
        let (c, u, m, wt) = (n.x, s.dot(n), w.dot(n), w.x);
        let (u1, u2) = basis;
        let (s1, s2, w1, w2, t1, t2) = (s.dot(u1), s.dot(u2), w.dot(u1), w.dot(u2), u1.x, u2.x);
        let v = self.value_at(b, sigma, c, u, m, wt);
        // the gradient A s + B w + C t̂ and the Hessian P ssᵀ + Q (swᵀ + wsᵀ) + R (t̂wᵀ + wt̂ᵀ)
        // + S t̂t̂ᵀ of the module docs, their coefficients once
        let q = -2.0 * k0 * u;
        let r = -kq * (e1 + 2.0 * e2s * c);
        let (ga, gb) = (q * m, -k0 * u * u - kq * c * (e1 + e2s * c));
        let gc = -kq * st * sigma * wt + r * m;
        let (hp, hs) = (-2.0 * k0 * m, -2.0 * kq * e2s * m);
        let along = |sd: f64, wd: f64, td: f64| ga * sd + gb * wd + gc * td;
        let gn = along(u, m, c);
        let second = |sa: f64, wa: f64, ta: f64, sb: f64, wb: f64, tb: f64| {
            hp * sa * sb + q * (sa * wb + wa * sb) + r * (ta * wb + wa * tb) + hs * ta * tb
        };
        let h01 = second(s1, w1, t1, s2, w2, t2);
        TangentJet {
            v,
            g: [along(s1, w1, t1), along(s2, w2, t2)],
            h: [
                [second(s1, w1, t1, s1, w1, t1) - gn, h01],
                [h01, second(s2, w2, t2, s2, w2, t2) - gn],
            ],
        }
    }
}

/// An orthonormal basis (u1, u2) of the plane ⊥ `n` (unit).
pub(crate) fn tangent_basis(n: &Vec3) -> (Vec3, Vec3) {
    let e = if n.x.abs() <= n.y.abs() && n.x.abs() <= n.z.abs() {
        Vec3::x()
    } else if n.y.abs() <= n.z.abs() {
        Vec3::y()
    } else {
        Vec3::z()
    };
    let u1 = e.cross(n).normalize();
    (u1, n.cross(&u1))
}

/// The retraction (N̂ + p1 u1 + p2 u2)/|·|.
pub(crate) fn retract(n: &Vec3, b: &(Vec3, Vec3), p: &[f64; 2]) -> Vec3 {
    let x = n + p[0] * b.0 + p[1] * b.1;
    x / x.norm()
}

/// Gradient and Hessian of f ∘ retraction at p = 0, in the basis `b`: Uᵀ∇f and
/// Uᵀ∇²f U − (∇f·N̂) I (the retraction is N̂ + Up − ½|p|² N̂ + O(p³)).
pub(crate) fn pull_back(j: &Jet, n: &Vec3, b: &(Vec3, Vec3)) -> ([f64; 2], [[f64; 2]; 2]) {
    let g = [b.0.dot(&j.g), b.1.dot(&j.g)];
    let gn = j.g.dot(n);
    let hu0 = j.h * b.0;
    let hu1 = j.h * b.1;
    let h01 = b.0.dot(&hu1);
    (g, [[b.0.dot(&hu0) - gn, h01], [h01, b.1.dot(&hu1) - gn]])
}

/// A model of random coefficients and Sun direction drawn from `rnd` (values in [−1, 1]), for
/// the tests.
#[cfg(test)]
pub(crate) fn random_model(rnd: &mut impl FnMut() -> f64) -> Model {
    Model {
        k0: rnd().abs(),
        kq: rnd().abs() * 3.0,
        sigma_t: 0.8,
        e1: rnd().abs() * 0.1,
        e2: rnd().abs(),
        sun: Vec3::new(rnd(), rnd(), rnd()).normalize(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> Model {
        Model {
            k0: 0.4,
            kq: 0.7,
            sigma_t: 0.8,
            e1: 0.04,
            e2: 0.4,
            sun: Vec3::new(0.3, -0.5, 0.8).normalize(),
        }
    }

    /// The Hessian as the matrix expression of the module docs.
    fn hessian_as_matrices(m: &Model, w: &Vec3, sigma: f64, n: &Vec3) -> Mat3 {
        let t = Vec3::x();
        let s = &m.sun;
        let (c, u, mm) = (n.x, s.dot(n), w.dot(n));
        let tw = t * w.transpose() + w * t.transpose();
        -m.k0 * (2.0 * mm * s * s.transpose() + 2.0 * u * (s * w.transpose() + w * s.transpose()))
            - m.kq * (m.e1 * tw + m.e2 * sigma * (2.0 * mm * t * t.transpose() + 2.0 * c * tw))
    }

    /// A random model, rate row w, unit normal n and branch sign σ, drawn from `rnd`.
    fn random_case(rnd: &mut impl FnMut() -> f64) -> (Model, Vec3, Vec3, f64) {
        let m = random_model(rnd);
        let w = Vec3::new(rnd(), rnd(), rnd());
        let n = Vec3::new(rnd(), rnd(), rnd()).normalize();
        let sigma = if rnd() < 0.0 { -1.0 } else { 1.0 };
        (m, w, n, sigma)
    }

    #[test]
    fn the_hessian_and_the_gradient_alone_agree_with_their_references_to_the_bit() {
        let mut rng = crate::math::test_rng::Lcg::new(7);
        let mut rnd = || rng.uniform() * 2.0 - 1.0;
        for _ in 0..20_000 {
            let (m, w, n, sigma) = random_case(&mut rnd);
            let j = m.functional(&w, 0.3, sigma, &n);
            let h = j.h;
            // the value and gradient alone are the functional's, to the bit
            let (v, g) = m.value_and_gradient(&w, 0.3, sigma, &n);
            assert_eq!((v.to_bits(), g), (j.v.to_bits(), j.g));
            assert_eq!(m.gradient(&w, sigma, &n), j.g);
            let want = hessian_as_matrices(&m, &w, sigma, &n);
            for (a, b) in h.iter().zip(want.iter()) {
                assert_eq!(a.to_bits(), b.to_bits(), "{h} vs {want}");
            }
        }
    }

    #[test]
    fn functional_matches_the_acceleration_and_finite_differences() {
        let m = model();
        let w = Vec3::new(0.2, -0.7, 0.5);
        for n in [Vec3::new(0.4, 0.3, 0.8), Vec3::new(-0.5, -0.6, 0.4)] {
            let n = n.normalize();
            let sigma = n.x.signum();
            let j = m.functional(&w, 0.0, sigma, &n);
            assert!((j.v - w.dot(&m.accel(&n))).abs() < 1e-15);
            let h = 1e-6;
            for k in 0..3 {
                let mut e = Vec3::zeros();
                e[k] = h;
                let jp = m.functional(&w, 0.0, sigma, &(n + e));
                let jm = m.functional(&w, 0.0, sigma, &(n - e));
                assert!(((jp.v - jm.v) / (2.0 * h) - j.g[k]).abs() < 1e-9);
                let dg = (jp.g - jm.g) / (2.0 * h);
                assert!((dg - j.h.column(k)).norm() < 1e-8);
            }
        }
    }

    #[test]
    fn the_tangent_functional_is_the_pulled_back_functional() {
        let mut rng = crate::math::test_rng::Lcg::new(23);
        let mut rnd = || rng.uniform() * 2.0 - 1.0;
        let mut worst = 0.0f64;
        for _ in 0..20_000 {
            let (m, w, n, sigma) = random_case(&mut rnd);
            let b = tangent_basis(&n);
            let want = TangentJet::of(&m.functional(&w, 0.3, sigma, &n), &n, &b);
            let got = m.tangent_functional(&w, 0.3, sigma, &n, &b);
            assert_eq!(got.v.to_bits(), want.v.to_bits());
            // every term is at most of order k0 + kq (3 + σ_t + ε1 + ε2) |w|
            let scale = (m.k0 + m.kq * 5.0) * w.norm().max(1.0);
            let d = [
                got.v - want.v,
                got.g[0] - want.g[0],
                got.g[1] - want.g[1],
                got.h[0][0] - want.h[0][0],
                got.h[0][1] - want.h[0][1],
                got.h[1][0] - want.h[1][0],
                got.h[1][1] - want.h[1][1],
            ]
            .iter()
            .fold(0.0f64, |a, x| a.max(x.abs()))
                / scale;
            worst = worst.max(d);
        }
        assert!(worst < 1e-14, "{worst:e}");
    }

    #[test]
    fn pull_back_matches_finite_differences_of_the_retraction() {
        let m = model();
        let w = Vec3::new(0.0, 0.3, 1.0);
        let n = Vec3::new(-0.3, 0.5, 0.6).normalize();
        let b = tangent_basis(&n);
        let f = |p: [f64; 2]| m.functional(&w, 0.0, -1.0, &retract(&n, &b, &p)).v;
        let (g, hh) = pull_back(&m.functional(&w, 0.0, -1.0, &n), &n, &b);
        let h = 1e-4;
        let f0 = f([0.0, 0.0]);
        for i in 0..2 {
            let mut e = [0.0; 2];
            e[i] = h;
            let fp = f(e);
            e[i] = -h;
            let fm = f(e);
            assert!(((fp - fm) / (2.0 * h) - g[i]).abs() < 1e-8);
            assert!(((fp - 2.0 * f0 + fm) / (h * h) - hh[i][i]).abs() < 1e-5);
        }
        let fpp = f([h, h]) - f([h, -h]) - f([-h, h]) + f([-h, -h]);
        assert!((fpp / (4.0 * h * h) - hh[0][1]).abs() < 1e-5);
    }
}
