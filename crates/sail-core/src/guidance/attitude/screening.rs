//! The lattice screening of the flat plate's solver: the value of one rate row at every point
//! of the [`LATTICE_POINTS`] lattice at once, from the lattice held as columns, in a loop
//! without branches (vectorizable).
//!
//! The model's acceleration is even in the normal: a(−N̂) = a(N̂) (the SRP term
//! −k0 u|u| N̂ and the drag terms |c| t̂ and c N̂ are each even), so a point and its sun-facing
//! side have the same values: the screening needs no flip.

use super::model::Model;
use super::solve::{lattice, LATTICE_POINTS};
use crate::Vec3;
use std::sync::OnceLock;

/// The lattice as columns x, y, z.
pub(crate) struct Columns {
    pub x: [f64; LATTICE_POINTS],
    pub y: [f64; LATTICE_POINTS],
    pub z: [f64; LATTICE_POINTS],
}

/// The lattice of [`lattice`] as columns, computed once.
pub(crate) fn columns() -> &'static Columns {
    static COLUMNS: OnceLock<Columns> = OnceLock::new();
    COLUMNS.get_or_init(|| {
        let mut c = Columns {
            x: [0.0; LATTICE_POINTS],
            y: [0.0; LATTICE_POINTS],
            z: [0.0; LATTICE_POINTS],
        };
        for (i, n) in lattice(LATTICE_POINTS).enumerate() {
            (c.x[i], c.y[i], c.z[i]) = (n.x, n.y, n.z);
        }
        c
    })
}

/// The model's acceleration at every lattice point N̂ᵢ in the form a(N̂ᵢ)/scale = αᵢ N̂ᵢ + βᵢ t̂
/// (αᵢ = −k0 u|u| − kq(ε1 + ε2|c|)c, βᵢ = −kq σ_t |c|, with u = r̂_s⊙·N̂ᵢ and c = t̂·N̂ᵢ),
/// computed once for all the rate rows of a problem.
pub(crate) struct LatticeAcceleration {
    alpha: [f64; LATTICE_POINTS],
    beta: [f64; LATTICE_POINTS],
    /// t̂·N̂ᵢ of the point's sun-facing side (−N̂ᵢ where u < 0): the side of the seam it
    /// screens for.
    pub side_c: [f64; LATTICE_POINTS],
}

impl LatticeAcceleration {
    /// The coefficients of `model` at the lattice points.
    pub(crate) fn of(model: &Model) -> Self {
        let mut acc = LatticeAcceleration {
            alpha: [0.0; LATTICE_POINTS],
            beta: [0.0; LATTICE_POINTS],
            side_c: [0.0; LATTICE_POINTS],
        };
        acc.fill(model);
        acc
    }

    /// [`LatticeAcceleration::of`] in place.
    pub(crate) fn fill(&mut self, model: &Model) {
        let l = columns();
        let points = l.x.iter().zip(&l.y).zip(&l.z);
        let out = self
            .alpha
            .iter_mut()
            .zip(&mut self.beta)
            .zip(&mut self.side_c);
        for (((a, b), c), ((&x, &y), &z)) in out.zip(points) {
            (*a, *b, *c) = coefficients(model, x, y, z);
        }
    }

    /// r·a(N̂ᵢ)/scale for every lattice point N̂ᵢ, into `out`.
    pub(crate) fn row(&self, r: &Vec3, out: &mut [f64; LATTICE_POINTS]) {
        let l = columns();
        let points = l.x.iter().zip(&l.y).zip(&l.z);
        for (((o, &a), &b), ((&x, &y), &z)) in
            out.iter_mut().zip(&self.alpha).zip(&self.beta).zip(points)
        {
            *o = a * (r.x * x + r.y * y + r.z * z) + b * r.x;
        }
    }
}

/// αᵢ, βᵢ and the sun-facing side's t̂·N̂ of [`LatticeAcceleration`] at the lattice point
/// (x, y, z).
#[inline(always)]
fn coefficients(model: &Model, x: f64, y: f64, z: f64) -> (f64, f64, f64) {
    let s = &model.sun;
    let u = s.x * x + s.y * y + s.z * z;
    let ac = x.abs();
    let a = -model.k0 * u * u.abs() - model.kq * (model.e1 + model.e2 * ac) * x;
    let b = -model.kq * model.sigma_t * ac;
    (a, b, if u < 0.0 { -x } else { x })
}

/// The buffers of one screening of the lattice, reused between solves (a warm solve
/// screens once per call: zeroing them afresh cost ~8 % of its instructions).
pub(crate) struct Screen {
    /// The objective's values at the lattice points.
    pub objective: [f64; LATTICE_POINTS],
    /// The penalty values objective − 10·(largest violation of the inequalities).
    pub penalty: [f64; LATTICE_POINTS],
    /// t̂·N̂ᵢ of each point's sun-facing side (as [`LatticeAcceleration::side_c`]).
    pub side_c: [f64; LATTICE_POINTS],
}

impl Default for Screen {
    fn default() -> Self {
        Screen {
            objective: [0.0; LATTICE_POINTS],
            penalty: [0.0; LATTICE_POINTS],
            side_c: [0.0; LATTICE_POINTS],
        }
    }
}

impl Screen {
    /// The objective row `objective`, the penalty for the `inequalities` (rows rᵢ with
    /// bounds bᵢ: rᵢ·a ≥ bᵢ) and the side of every lattice point under `model`, in one pass
    /// over the lattice: the values of [`LatticeAcceleration::row`] to the bit (the same
    /// operations in the same order), without storing the coefficients between rows.
    pub(crate) fn fill(&mut self, model: &Model, objective: &Vec3, inequalities: &[(Vec3, f64)]) {
        // a fixed number of rows keeps the loop free of an inner loop (vectorizable); the
        // problems of the solver have at most two rate constraints but any number is allowed
        match inequalities {
            [] => self.pass(model, objective, &[]),
            [a] => self.pass(model, objective, &[*a]),
            [a, b] => self.pass(model, objective, &[*a, *b]),
            [a, b, c] => self.pass(model, objective, &[*a, *b, *c]),
            more => {
                let acc = LatticeAcceleration::of(model);
                acc.row(objective, &mut self.objective);
                self.side_c = acc.side_c;
                let mut violation = [0.0_f64; LATTICE_POINTS];
                let mut row = [0.0; LATTICE_POINTS];
                for (r, b) in more {
                    acc.row(r, &mut row);
                    for (v, x) in violation.iter_mut().zip(row.iter()) {
                        *v = v.max(b - x);
                    }
                }
                for ((p, o), v) in self.penalty.iter_mut().zip(&self.objective).zip(&violation) {
                    *p = o - 10.0 * v;
                }
            }
        }
    }

    fn pass<const K: usize>(&mut self, model: &Model, w: &Vec3, rows: &[(Vec3, f64); K]) {
        let l = columns();
        // indexed over arrays of one fixed length: no bounds checks, and the loop vectorizes
        for i in 0..LATTICE_POINTS {
            let (x, y, z) = (l.x[i], l.y[i], l.z[i]);
            let (a, b, side) = coefficients(model, x, y, z);
            self.side_c[i] = side;
            let value = |r: &Vec3| a * (r.x * x + r.y * y + r.z * z) + b * r.x;
            let mut v = 0.0_f64;
            for (r, bound) in rows {
                v = v.max(bound - value(r));
            }
            let o = value(w);
            self.objective[i] = o;
            self.penalty[i] = o - 10.0 * v;
        }
    }
}

impl std::fmt::Debug for Screen {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Screen").finish_non_exhaustive()
    }
}

/// r·a(N̂ᵢ)/scale for every lattice point N̂ᵢ, into `out` (one row of
/// [`LatticeAcceleration`]).
pub(crate) fn row_values(model: &Model, r: &Vec3, out: &mut [f64; LATTICE_POINTS]) {
    LatticeAcceleration::of(model).row(r, out);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn row_values_are_the_rows_of_the_acceleration_and_even_in_the_normal() {
        let m = Model {
            k0: 0.6,
            kq: 0.3,
            sigma_t: 0.8,
            e1: 0.04,
            e2: 0.4,
            sun: Vec3::new(0.3, -0.5, 0.8).normalize(),
        };
        let r = Vec3::new(0.2, -0.7, 0.5);
        let mut out = [0.0; LATTICE_POINTS];
        row_values(&m, &r, &mut out);
        for (i, n) in lattice(LATTICE_POINTS).enumerate() {
            let direct = r.dot(&m.accel(&n));
            assert!((out[i] - direct).abs() <= 2e-15, "point {i}");
            assert!((r.dot(&m.accel(&-n)) - direct).abs() <= 1e-15, "point {i}");
        }
    }

    #[test]
    fn one_pass_screening_gives_the_rows_values_to_the_bit_for_any_number_of_rows() {
        let mut rng = crate::math::test_rng::Lcg::new(5);
        let mut rnd = || rng.uniform() * 2.0 - 1.0;
        let mut screen = Screen::default();
        for k in 0..40 {
            let m = super::super::model::random_model(&mut rnd);
            let w = Vec3::new(rnd(), rnd(), rnd());
            let rows: Vec<(Vec3, f64)> = (0..k % 6)
                .map(|_| (Vec3::new(rnd(), rnd(), rnd()), 0.1 * rnd()))
                .collect();
            screen.fill(&m, &w, &rows);
            let acc = LatticeAcceleration::of(&m);
            let mut objective = [0.0; LATTICE_POINTS];
            acc.row(&w, &mut objective);
            let mut violation = [0.0_f64; LATTICE_POINTS];
            let mut row = [0.0; LATTICE_POINTS];
            for (r, b) in &rows {
                acc.row(r, &mut row);
                for (v, x) in violation.iter_mut().zip(&row) {
                    *v = v.max(b - x);
                }
            }
            for i in 0..LATTICE_POINTS {
                let penalty = objective[i] - 10.0 * violation[i];
                assert_eq!(
                    screen.objective[i].to_bits(),
                    objective[i].to_bits(),
                    "{k} {i}"
                );
                assert_eq!(screen.penalty[i].to_bits(), penalty.to_bits(), "{k} {i}");
                assert_eq!(
                    screen.side_c[i].to_bits(),
                    acc.side_c[i].to_bits(),
                    "{k} {i}"
                );
            }
        }
    }
}
