//! Triangle meshes: validation, facets, optics groups, and OBJ / STL files.

use crate::error::{Result, SailError};
use crate::surface::FacetSet;
use crate::tensors::SailTensors;
use crate::Vec3;
use std::path::Path;

/// Vertex coordinates are limited to this magnitude so that the moment tensors (position ×
/// area, ~coordinate³) stay finite.
pub const MAX_COORDINATE_M: f64 = crate::check::LENGTH_RANGE_M.1;

/// A triangle mesh of the sail surface. The facet normal is `(v1 − v0) × (v2 − v0)` normalised:
/// counter-clockwise winding seen from the Sun gives the sun-facing normal.
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleMesh {
    vertices: Vec<Vec3>,
    triangles: Vec<[usize; 3]>,
}

impl TriangleMesh {
    /// Builds and validates a mesh.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `vertices[i]` (outside [`crate::check::coordinates`]),
    /// `triangles[j]` (an index out of range, or a degenerate triangle with zero area),
    /// `triangles` (a total area outside [`crate::check::AREA_RANGE_M2`]) or an empty array.
    pub fn new(vertices: Vec<Vec3>, triangles: Vec<[usize; 3]>) -> Result<Self> {
        if vertices.is_empty() {
            return Err(SailError::invalid("vertices", "at least 3 vertices", 0));
        }
        if triangles.is_empty() {
            return Err(SailError::invalid("triangles", "at least one triangle", 0));
        }
        for (i, v) in vertices.iter().enumerate() {
            crate::check::coordinates(&format!("vertices[{i}]"), v)?;
        }
        let nv = vertices.len();
        let mut area = 0.0;
        for (j, t) in triangles.iter().enumerate() {
            if let Some(bad) = t.iter().find(|&&k| k >= nv) {
                return Err(SailError::invalid(
                    format!("triangles[{j}]"),
                    format!("vertex indices in [0, {nv})"),
                    bad,
                ));
            }
            let (a, b, c) = (vertices[t[0]], vertices[t[1]], vertices[t[2]]);
            let cross = (b - a).cross(&(c - a));
            let scale = (b - a)
                .norm_squared()
                .max((c - a).norm_squared())
                .max((c - b).norm_squared());
            let cn = crate::math::norm_scaled(&cross);
            if cn.is_nan() || scale == 0.0 || cn <= 1e-12 * scale {
                return Err(SailError::invalid(
                    format!("triangles[{j}]"),
                    "a non-degenerate triangle (three distinct, non-collinear vertices)",
                    t,
                ));
            }
            area += 0.5 * cn;
        }
        let (lo, hi) = crate::check::AREA_RANGE_M2;
        if !(lo..=hi).contains(&area) {
            return Err(SailError::invalid(
                "triangles",
                format!("a surface of total area in [{lo:e}, {hi:e}] m²"),
                area,
            ));
        }
        Ok(TriangleMesh {
            vertices,
            triangles,
        })
    }

    /// Vertices, body frame, m.
    pub fn vertices(&self) -> &[Vec3] {
        &self.vertices
    }

    /// Triangles as vertex indices.
    pub fn triangles(&self) -> &[[usize; 3]] {
        &self.triangles
    }

    /// Unit normal, area and centroid of every triangle.
    pub fn facets(&self) -> FacetSet {
        self.facets_of(0..self.triangles.len())
    }

    fn facets_of(&self, triangles: impl Iterator<Item = usize>) -> FacetSet {
        let mut f = FacetSet {
            exact: true,
            ..FacetSet::default()
        };
        for t in triangles.map(|j| &self.triangles[j]) {
            let (a, b, c) = (
                self.vertices[t[0]],
                self.vertices[t[1]],
                self.vertices[t[2]],
            );
            let cross = (b - a).cross(&(c - a));
            // validated non-degenerate: the scaled norm and normal are exact to rounding
            let norm = crate::math::norm_scaled(&cross);
            f.normals.push(cross / norm);
            f.areas.push(0.5 * norm);
            f.centroids.push((a + b + c) / 3.0);
        }
        f
    }

    /// The tensors of the whole mesh about the origin.
    ///
    /// # Errors
    /// Never for a validated mesh; fallible for symmetry with the other constructors.
    pub fn tensors(&self) -> Result<SailTensors> {
        SailTensors::from_facets(self.facets())
    }

    /// One set of tensors per optics group (eqs 9 and 14 with the optics inside the integrals):
    /// `groups[j]` is the group of triangle `j`; the result has `max(groups) + 1` entries, each
    /// for the triangles of that group.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `groups` if its length differs from the number of
    /// triangles or a group index is unused (every group from 0 to the maximum needs a triangle).
    pub fn tensors_by_group(&self, groups: &[usize]) -> Result<Vec<SailTensors>> {
        if groups.len() != self.triangles.len() {
            return Err(SailError::invalid(
                "groups",
                format!("one group index per triangle ({})", self.triangles.len()),
                groups.len(),
            ));
        }
        let count = groups.iter().max().map_or(0, |m| m + 1);
        // every group needs a triangle, so there are at most as many groups as triangles:
        // checked before the buckets are allocated
        if count > self.triangles.len() {
            return Err(SailError::invalid(
                "groups",
                format!(
                    "group indices below the number of triangles ({})",
                    self.triangles.len()
                ),
                count - 1,
            ));
        }
        let mut members: Vec<Vec<usize>> = vec![Vec::new(); count];
        for (j, g) in groups.iter().enumerate() {
            members[*g].push(j);
        }
        members
            .into_iter()
            .enumerate()
            .map(|(g, tris)| {
                if tris.is_empty() {
                    return Err(SailError::invalid(
                        "groups",
                        "every group from 0 to the maximum used",
                        g,
                    ));
                }
                SailTensors::from_facets(self.facets_of(tris.into_iter()))
            })
            .collect()
    }

    /// Reads a Wavefront OBJ file (all its models, triangulated) through the `tobj` crate.
    ///
    /// # Errors
    /// [`SailError::MeshFile`] naming the file if it cannot be read or parsed, or if its
    /// geometry is refused by [`TriangleMesh::new`] (the reason names the vertex or triangle).
    pub fn from_obj(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let opts = tobj::LoadOptions {
            triangulate: true,
            single_index: true,
            ..Default::default()
        };
        let bytes = read_bounded(path)?;
        let (models, _) = tobj::load_obj_buf(&mut bytes.as_slice(), &opts, |_| {
            Err(tobj::LoadError::OpenFileFailed)
        })
        .map_err(|e| mesh_err(path, e))?;
        let mut vertices = Vec::new();
        let mut triangles = Vec::new();
        for m in models {
            let base = vertices.len();
            vertices.extend(
                m.mesh
                    .positions
                    .chunks_exact(3)
                    .map(|p| Vec3::new(p[0] as f64, p[1] as f64, p[2] as f64)),
            );
            triangles.extend(m.mesh.indices.chunks_exact(3).map(|t| {
                [
                    base + t[0] as usize,
                    base + t[1] as usize,
                    base + t[2] as usize,
                ]
            }));
        }
        // bad geometry is the file's: name it, with the vertex or triangle inside it
        TriangleMesh::new(vertices, triangles).map_err(|e| mesh_err(path, e))
    }

    /// Reads an STL file (ASCII or binary) through the `stl_io` crate. The file's stored
    /// normals are ignored: the winding defines the sun-facing side.
    ///
    /// # Errors
    /// As [`TriangleMesh::from_obj`].
    pub fn from_stl(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let bytes = read_bounded(path)?;
        let m =
            stl_io::read_stl(&mut std::io::Cursor::new(bytes)).map_err(|e| mesh_err(path, e))?;
        let vertices = m
            .vertices
            .iter()
            .map(|v| Vec3::new(v[0] as f64, v[1] as f64, v[2] as f64))
            .collect();
        let triangles = m.faces.iter().map(|f| f.vertices).collect();
        TriangleMesh::new(vertices, triangles).map_err(|e| mesh_err(path, e))
    }
}

/// The largest mesh file read, bytes (1 GiB: ≈ 20 million binary-STL triangles).
pub const MAX_MESH_FILE_BYTES: u64 = 1 << 30;

/// The bytes of the regular file `path`, at most [`MAX_MESH_FILE_BYTES`] of them (a device
/// such as /dev/zero, a directory or a larger file is refused before anything is read).
fn read_bounded(path: &Path) -> Result<Vec<u8>> {
    use std::io::Read;
    let meta = std::fs::metadata(path).map_err(|e| mesh_err(path, e))?;
    if !meta.is_file() {
        return Err(mesh_err(path, "not a regular file"));
    }
    if meta.len() > MAX_MESH_FILE_BYTES {
        return Err(mesh_err(
            path,
            format!("larger than {MAX_MESH_FILE_BYTES} bytes ({})", meta.len()),
        ));
    }
    let file = std::fs::File::open(path).map_err(|e| mesh_err(path, e))?;
    let mut bytes = Vec::new();
    // the file may grow while it is read: never take more than the bound
    file.take(MAX_MESH_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| mesh_err(path, e))?;
    if bytes.len() as u64 > MAX_MESH_FILE_BYTES {
        return Err(mesh_err(path, "grew past the size bound while read"));
    }
    Ok(bytes)
}

fn mesh_err(path: &Path, e: impl std::fmt::Display) -> SailError {
    SailError::MeshFile {
        path: path.display().to_string(),
        reason: e.to_string(),
    }
}
