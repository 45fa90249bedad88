//! A dense rank-3 Cartesian tensor `T_ijk` and the contractions the sail model needs.

use nalgebra::{Matrix3, Vector3};
use std::ops::{Add, AddAssign, Mul, Sub};

/// Dense 3×3×3 tensor, stored as `data[i][j][k]`.
/// Serialized as the nested array `[[[T_000, T_001, T_002], …], …]` (`data` as it is).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(transparent)]
pub struct Tensor3 {
    /// Entries, `data[i][j][k] = T_ijk`.
    pub data: [[[f64; 3]; 3]; 3],
}

impl Tensor3 {
    /// The zero tensor.
    pub fn zeros() -> Self {
        Tensor3::default()
    }

    /// Entry `T_ijk`.
    #[inline]
    pub fn get(&self, i: usize, j: usize, k: usize) -> f64 {
        self.data[i][j][k]
    }

    /// The outer product `a ⊗ b ⊗ c`.
    pub fn outer(a: &Vector3<f64>, b: &Vector3<f64>, c: &Vector3<f64>) -> Self {
        let mut t = Tensor3::zeros();
        for i in 0..3 {
            for j in 0..3 {
                for k in 0..3 {
                    t.data[i][j][k] = a[i] * b[j] * c[k];
                }
            }
        }
        t
    }

    /// Adds `w · a ⊗ b ⊗ c` in place (the accumulation step of every surface integral).
    #[inline]
    pub fn add_outer(&mut self, w: f64, a: &Vector3<f64>, b: &Vector3<f64>, c: &Vector3<f64>) {
        for i in 0..3 {
            let wa = w * a[i];
            for j in 0..3 {
                let wab = wa * b[j];
                for k in 0..3 {
                    self.data[i][j][k] += wab * c[k];
                }
            }
        }
    }

    /// `(T·r)_ij = T_ijk r_k`.
    pub fn dot_last(&self, r: &Vector3<f64>) -> Matrix3<f64> {
        Matrix3::from_fn(|i, j| (0..3).map(|k| self.data[i][j][k] * r[k]).sum())
    }

    /// `(T:rr)_i = T_ijk r_j r_k`.
    pub fn dot_last_two(&self, r: &Vector3<f64>) -> Vector3<f64> {
        self.dot_last(r) * r
    }

    /// The slice over `(i, j)` at fixed last index `k`, as the paper prints `J3_ij1` etc.
    pub fn slice_last(&self, k: usize) -> Matrix3<f64> {
        Matrix3::from_fn(|i, j| self.data[i][j][k])
    }

    /// Builds a tensor from its three last-index slices (`slices[k][(i, j)] = T_ijk`).
    pub fn from_slices_last(slices: [Matrix3<f64>; 3]) -> Self {
        let mut t = Tensor3::zeros();
        for (k, s) in slices.iter().enumerate() {
            for i in 0..3 {
                for j in 0..3 {
                    t.data[i][j][k] = s[(i, j)];
                }
            }
        }
        t
    }

    /// Contraction of the first index with a matrix: `(A·T)_ijk = A_ia T_ajk`.
    pub fn left_mul(&self, a: &Matrix3<f64>) -> Self {
        let mut t = Tensor3::zeros();
        for i in 0..3 {
            for j in 0..3 {
                for k in 0..3 {
                    t.data[i][j][k] = (0..3).map(|m| a[(i, m)] * self.data[m][j][k]).sum();
                }
            }
        }
        t
    }

    /// Rotation of all three indices: `T'_ijk = Q_ia Q_jb Q_kc T_abc`.
    pub fn rotated(&self, q: &Matrix3<f64>) -> Self {
        let mut t = Tensor3::zeros();
        for i in 0..3 {
            for j in 0..3 {
                for k in 0..3 {
                    let mut acc = 0.0;
                    for a in 0..3 {
                        for b in 0..3 {
                            let qab = q[(i, a)] * q[(j, b)];
                            for c in 0..3 {
                                acc += qab * q[(k, c)] * self.data[a][b][c];
                            }
                        }
                    }
                    t.data[i][j][k] = acc;
                }
            }
        }
        t
    }

    /// Frobenius norm.
    pub fn norm(&self) -> f64 {
        self.data
            .iter()
            .flatten()
            .flatten()
            .map(|v| v * v)
            .sum::<f64>()
            .sqrt()
    }

    /// Largest absolute entry.
    pub fn max_abs(&self) -> f64 {
        self.data
            .iter()
            .flatten()
            .flatten()
            .fold(0.0_f64, |m, v| m.max(v.abs()))
    }

    /// All 27 entries in `[i][j][k]` order, flattened row-major.
    pub fn to_flat(&self) -> [f64; 27] {
        let mut out = [0.0; 27];
        for i in 0..3 {
            for j in 0..3 {
                for k in 0..3 {
                    out[9 * i + 3 * j + k] = self.data[i][j][k];
                }
            }
        }
        out
    }

    /// The trace over the last two indices, `T_ijj`.
    pub fn trace_last_two(&self) -> Vector3<f64> {
        Vector3::from_fn(|i, _| (0..3).map(|j| self.data[i][j][j]).sum())
    }
}

impl Add for Tensor3 {
    type Output = Tensor3;
    fn add(mut self, rhs: Tensor3) -> Tensor3 {
        self += rhs;
        self
    }
}

impl AddAssign for Tensor3 {
    fn add_assign(&mut self, rhs: Tensor3) {
        for i in 0..3 {
            for j in 0..3 {
                for k in 0..3 {
                    self.data[i][j][k] += rhs.data[i][j][k];
                }
            }
        }
    }
}

impl Sub for Tensor3 {
    type Output = Tensor3;
    fn sub(self, rhs: Tensor3) -> Tensor3 {
        self + rhs * -1.0
    }
}

impl Mul<f64> for Tensor3 {
    type Output = Tensor3;
    fn mul(mut self, w: f64) -> Tensor3 {
        self.data
            .iter_mut()
            .flatten()
            .flatten()
            .for_each(|v| *v *= w);
        self
    }
}
