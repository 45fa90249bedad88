//! Tensors of a smooth parametric surface by tensor-product Gauss–Legendre quadrature.

use crate::error::{Result, SailError};
use crate::surface::{FacetSet, NormalSet, Region};
use crate::tensors::SailTensors;
use crate::Vec3;
use gauss_quad::legendre::GaussLegendre;
use std::num::NonZeroUsize;
use std::sync::Arc;

/// A surface x(u, v) over the rectangle `u_range × v_range`. The sun-facing normal is
/// `∂x/∂u × ∂x/∂v` normalised; the area element is its length.
pub trait ParametricSurface {
    /// The parameter ranges `((u0, u1), (v0, v1))`.
    fn domain(&self) -> ((f64, f64), (f64, f64));
    /// The point x(u, v), body frame, m.
    fn point(&self, u: f64, v: f64) -> Vec3;
    /// The tangents (∂x/∂u, ∂x/∂v).
    fn tangents(&self, u: f64, v: f64) -> (Vec3, Vec3);
}

/// Quadrature resolution: Gauss–Legendre nodes along u and v, and the number of normals
/// sampled along each edge of the domain for the validity test.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Quadrature {
    /// Nodes along u.
    pub nodes_u: usize,
    /// Nodes along v.
    pub nodes_v: usize,
    /// Normal samples along each of the four domain edges (edges and corners carry the
    /// extreme normals, which quadrature nodes never reach).
    pub edge_samples: usize,
}

impl Default for Quadrature {
    fn default() -> Self {
        Quadrature {
            nodes_u: 48,
            nodes_v: 48,
            edge_samples: 65,
        }
    }
}

/// The surface's domain, or an error naming `domain` if it is empty or not finite.
fn checked_domain(surface: &impl ParametricSurface) -> Result<((f64, f64), (f64, f64))> {
    let ((u0, u1), (v0, v1)) = surface.domain();
    if u0.is_finite() && u1.is_finite() && v0.is_finite() && v1.is_finite() && u1 > u0 && v1 > v0 {
        Ok(((u0, u1), (v0, v1)))
    } else {
        Err(SailError::invalid(
            "domain",
            "finite ranges with u1 > u0 and v1 > v0",
            ((u0, u1), (v0, v1)),
        ))
    }
}

/// Most Gauss–Legendre nodes along one parameter.
pub const MAX_NODES_PER_AXIS: usize = 4096;
/// Most quadrature nodes in all (each keeps a normal, an area and a centroid: ≈ 56 bytes).
pub const MAX_NODES: usize = 1 << 22;
/// Most cells of a [`mesh`] of a parametric surface (two triangles each).
pub const MAX_MESH_CELLS: usize = 1 << 22;
/// Most normal samples along each domain edge.
pub const MAX_EDGE_SAMPLES: usize = 100_000;

/// Checks a quadrature's sizes against the bounds above, naming the field.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `nodes_u`, `nodes_v` (0 or above
/// [`MAX_NODES_PER_AXIS`], or a product above [`MAX_NODES`]) or `edge_samples` (above
/// [`MAX_EDGE_SAMPLES`]).
pub fn check_quadrature(q: &Quadrature) -> Result<()> {
    for (name, n) in [("nodes_u", q.nodes_u), ("nodes_v", q.nodes_v)] {
        if n == 0 || n > MAX_NODES_PER_AXIS {
            return Err(SailError::invalid(
                name,
                format!("1 to {MAX_NODES_PER_AXIS} nodes"),
                n,
            ));
        }
    }
    if q.nodes_u * q.nodes_v > MAX_NODES {
        return Err(SailError::invalid(
            "nodes_u * nodes_v",
            format!("at most {MAX_NODES} nodes in all"),
            q.nodes_u * q.nodes_v,
        ));
    }
    if q.edge_samples > MAX_EDGE_SAMPLES {
        return Err(SailError::invalid(
            "edge_samples",
            format!("at most {MAX_EDGE_SAMPLES} samples per edge"),
            q.edge_samples,
        ));
    }
    Ok(())
}

fn rule(n: usize, name: &str) -> Result<GaussLegendre> {
    let n = NonZeroUsize::new(n).ok_or_else(|| SailError::invalid(name, "at least 1 node", n))?;
    Ok(GaussLegendre::new(n))
}

fn unit_normal(s: &impl ParametricSurface, u: f64, v: f64) -> Option<(Vec3, f64)> {
    let (xu, xv) = s.tangents(u, v);
    let c = xu.cross(&xv);
    let j = c.norm();
    (j.is_finite() && j > 0.0).then(|| (c / j, j))
}

/// Integrates the tensors of `surface` about the origin. The result keeps the quadrature nodes
/// as (inexact) facets for the facet-sum fallback, and their normals plus edge samples for the
/// validity test.
///
/// # Errors
/// [`SailError::InvalidArgument`] if a node count is zero, the domain is empty or not finite,
/// or the surface is degenerate (zero or non-finite area element) at a node.
pub fn integrate(surface: &impl ParametricSurface, q: Quadrature) -> Result<SailTensors> {
    let ((u0, u1), (v0, v1)) = checked_domain(surface)?;
    check_quadrature(&q)?;
    let (gu, gv) = (rule(q.nodes_u, "nodes_u")?, rule(q.nodes_v, "nodes_v")?);
    let (hu, hv) = (0.5 * (u1 - u0), 0.5 * (v1 - v0));
    let mut facets = FacetSet {
        exact: false,
        ..FacetSet::default()
    };
    for &(xu, wu) in gu.as_node_weight_pairs() {
        let u = u0 + hu * (xu + 1.0);
        for &(xv, wv) in gv.as_node_weight_pairs() {
            let v = v0 + hv * (xv + 1.0);
            let (n, jac) = unit_normal(surface, u, v).ok_or_else(|| {
                SailError::invalid(
                    "surface",
                    "a regular surface (non-zero area element)",
                    (u, v),
                )
            })?;
            let p = surface.point(u, v);
            if !p.iter().all(|c| c.is_finite()) {
                return Err(SailError::invalid("surface", "finite points", (u, v)));
            }
            facets.normals.push(n);
            facets.areas.push(wu * wv * hu * hv * jac);
            facets.centroids.push(p);
        }
    }
    let mut t = SailTensors::accumulate(
        facets
            .normals
            .iter()
            .zip(&facets.areas)
            .zip(&facets.centroids)
            .map(|((n, a), c)| (*n, *a, *c)),
    );
    let mut normals = facets.normals.clone();
    let m = q.edge_samples.max(2);
    for i in 0..m {
        let f = i as f64 / (m - 1) as f64;
        let (u, v) = (u0 + f * (u1 - u0), v0 + f * (v1 - v0));
        for (a, b) in [(u, v0), (u, v1), (u0, v), (u1, v)] {
            if let Some((n, _)) = unit_normal(surface, a, b) {
                normals.push(n);
            }
        }
    }
    let region = Region {
        normals: NormalSet::finite(normals),
        facets: Some(Arc::new(facets)),
    };
    t = t.with_regions(vec![region]);
    Ok(t)
}

/// A triangle mesh of `surface` on a uniform `cells_u × cells_v` grid of its domain (two
/// triangles a cell, wound so their normals follow ∂x/∂u × ∂x/∂v). Triangles that collapse
/// (e.g. at a cone apex) are dropped.
///
/// # Errors
/// [`SailError::InvalidArgument`] if a cell count is zero or the domain is not finite; the
/// errors of [`crate::TriangleMesh::new`] for a surface with non-finite points.
pub fn mesh(
    surface: &impl ParametricSurface,
    cells_u: usize,
    cells_v: usize,
) -> Result<crate::TriangleMesh> {
    if cells_u == 0 || cells_v == 0 || cells_u.saturating_mul(cells_v) > MAX_MESH_CELLS {
        return Err(SailError::invalid(
            "cells",
            format!("at least one cell along u and v, at most {MAX_MESH_CELLS} in all"),
            (cells_u, cells_v),
        ));
    }
    let ((u0, u1), (v0, v1)) = checked_domain(surface)?;
    let idx = |i: usize, j: usize| i * (cells_v + 1) + j;
    let mut vertices = Vec::with_capacity((cells_u + 1) * (cells_v + 1));
    for i in 0..=cells_u {
        for j in 0..=cells_v {
            let u = u0 + (u1 - u0) * i as f64 / cells_u as f64;
            let v = v0 + (v1 - v0) * j as f64 / cells_v as f64;
            vertices.push(surface.point(u, v));
        }
    }
    let mut triangles = Vec::with_capacity(2 * cells_u * cells_v);
    for i in 0..cells_u {
        for j in 0..cells_v {
            for t in [
                [idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)],
                [idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)],
            ] {
                let (a, b, c) = (vertices[t[0]], vertices[t[1]], vertices[t[2]]);
                let scale = (b - a)
                    .norm_squared()
                    .max((c - a).norm_squared())
                    .max((c - b).norm_squared());
                if (b - a).cross(&(c - a)).norm() > 1e-10 * scale {
                    triangles.push(t);
                }
            }
        }
    }
    crate::TriangleMesh::new(vertices, triangles)
}
