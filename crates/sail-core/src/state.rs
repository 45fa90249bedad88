//! The serialized form of optics, pressure models, tensors and sails: serde on the types
//! themselves, and a versioned JSON document for pickling and sail files.
//!
//! **Writing** serializes the fields as they are; in JSON every f64 is the shortest decimal
//! that reads back to the same bits (serde_json's `float_roundtrip` reads it so).
//!
//! **Reading** parses a plain state, then builds the value through the constructors' checks:
//! finite tensor entries ([`SailTensors::from_parts`]), facets as
//! [`SailTensors::from_facets`] takes them (equal, non-zero lengths, unit normals, areas > 0,
//! finite centroids), a cone half-angle in [0, π/2) with a unit axis, a finite normal set's
//! bounding cone containing its normals, optics ranges ([`Optics::new`]), a pressure > 0
//! ([`SolarPressure::point_source`]), at least one sail part ([`Sail::from_parts`]). A state no
//! constructor would accept is [`SailError::InvalidArgument`] naming the field as a path into
//! the value, e.g. `regions[0].facets.areas[3]` or `parts[1].optics.rho`, never a value that
//! later returns NaN. Normals and axes need only be unit to [`STATE_UNIT_TOLERANCE`] (looser
//! than the constructors' 1e-9): rotations are accepted to 1e-9, so the normals of rotated
//! tensors drift by about that much each time, and what was written must read back.
//!
//! **A JSON document** is `{"schema_version": 1, "type": T, "data": {…}}` with T one of
//! `"optics"`, `"solar_pressure"`, `"sail_tensors"`, `"sail"`: [`Optics::to_json`],
//! [`Optics::from_json`] and the same on [`SolarPressure`], [`SailTensors`] and [`Sail`].
//! Inside, vectors are `[x, y, z]`, 3×3 matrices nine numbers in column-major order
//! (nalgebra's form), rank-3 tensors `[[[T_000, T_001, T_002], …], …]`; a normal set is
//! `{"kind": "cone", "axis", "half_angle"}` or `{"kind": "finite", "normals", "bound_axis",
//! "bound_half_angle"}` (the bound may be left out: it is then computed as
//! [`NormalSet::finite`] does), `facets` is `null` or `{"normals", "areas", "centroids",
//! "exact"}`, a pressure model `{"kind": "point_source" | "finite_disk", "p_1au_n_m2"}`.

use crate::error::{Result, SailError};
use crate::math::{Mat3, Tensor3, Vec3};
use crate::optics::Optics;
use crate::pressure::SolarPressure;
use crate::sail::{Sail, SailPart};
use crate::surface::{FacetSet, NormalSet, Region};
use crate::tensors::SailTensors;
use serde::{Deserialize, Deserializer, Serialize};
use std::f64::consts::{FRAC_PI_2, PI};
use std::sync::Arc;

/// The version of the serialized form this build writes and reads.
pub const SCHEMA_VERSION: u32 = 1;

/// How far from unit length a stored normal or axis may be (see the module docs).
pub const STATE_UNIT_TOLERANCE: f64 = 1e-6;

/// How far outside its stored bounding cone a stored normal may be, radians: the same drift
/// under rotations accepted to 1e-9, with room for many of them.
pub const STATE_CONE_TOLERANCE: f64 = 1e-6;

/// `prefix.name`, or `name` at the top.
fn field(prefix: &str, name: &str) -> String {
    if prefix.is_empty() {
        name.to_string()
    } else {
        format!("{prefix}.{name}")
    }
}

/// The error with its argument name taken as a field of `prefix`.
fn within(prefix: &str, e: SailError) -> SailError {
    match e {
        SailError::InvalidArgument {
            name,
            expected,
            got,
        } if !prefix.is_empty() => SailError::InvalidArgument {
            name: field(prefix, &name),
            expected,
            got,
        },
        other => other,
    }
}

fn required<T>(value: Option<T>, name: String, what: &str) -> Result<T> {
    value.ok_or_else(|| SailError::invalid(name, what, "nothing"))
}

fn absent<T>(value: &Option<T>, name: String, kind: &str) -> Result<()> {
    match value {
        None => Ok(()),
        Some(_) => Err(SailError::invalid(
            name,
            format!("no such field for kind \"{kind}\""),
            "a value",
        )),
    }
}

fn unit_vector(v: &Vec3, name: String) -> Result<()> {
    if v.iter().all(|c| c.is_finite()) && (v.norm() - 1.0).abs() <= STATE_UNIT_TOLERANCE {
        Ok(())
    } else {
        Err(SailError::invalid(
            name,
            "a finite unit vector",
            [v.x, v.y, v.z],
        ))
    }
}

fn finite_entries<'a>(values: impl IntoIterator<Item = &'a f64>, name: String) -> Result<()> {
    match values.into_iter().find(|v| !v.is_finite()) {
        None => Ok(()),
        Some(v) => Err(SailError::invalid(name, "finite entries", v)),
    }
}

// ---------------------------------------------------------------------------------------------
// The states: what is read, before any check
// ---------------------------------------------------------------------------------------------

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct OpticsState {
    rho: f64,
    s: f64,
    b_front: f64,
    b_back: f64,
    eps_front: f64,
    eps_back: f64,
}

impl OpticsState {
    fn build(self, p: &str) -> Result<Optics> {
        Optics::new(
            self.rho,
            self.s,
            self.b_front,
            self.b_back,
            self.eps_front,
            self.eps_back,
        )
        .map_err(|e| within(p, e))
    }
}

#[derive(Deserialize)]
#[serde(rename_all = "snake_case")]
enum PressureKind {
    PointSource,
    FiniteDisk,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SolarPressureState {
    kind: PressureKind,
    p_1au_n_m2: f64,
}

impl SolarPressureState {
    fn build(self, p: &str) -> Result<SolarPressure> {
        match self.kind {
            PressureKind::PointSource => SolarPressure::point_source(self.p_1au_n_m2),
            PressureKind::FiniteDisk => SolarPressure::finite_disk(self.p_1au_n_m2),
        }
        .map_err(|e| within(p, e))
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FacetSetState {
    normals: Vec<Vec3>,
    areas: Vec<f64>,
    centroids: Vec<Vec3>,
    exact: bool,
}

impl FacetSetState {
    /// `p` names the facet set itself (its errors read `p.areas[3]`).
    fn build(self, p: &str) -> Result<FacetSet> {
        let f = FacetSet {
            normals: self.normals,
            areas: self.areas,
            centroids: self.centroids,
            exact: self.exact,
        };
        f.check(p, STATE_UNIT_TOLERANCE)?;
        Ok(f)
    }
}

#[derive(Deserialize)]
#[serde(rename_all = "snake_case")]
enum NormalKind {
    Cone,
    Finite,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct NormalSetState {
    kind: NormalKind,
    axis: Option<Vec3>,
    half_angle: Option<f64>,
    normals: Option<Vec<Vec3>>,
    bound_axis: Option<Vec3>,
    bound_half_angle: Option<f64>,
}

impl NormalSetState {
    fn build(self, p: &str) -> Result<NormalSet> {
        match self.kind {
            NormalKind::Cone => {
                absent(&self.normals, field(p, "normals"), "cone")?;
                absent(&self.bound_axis, field(p, "bound_axis"), "cone")?;
                absent(&self.bound_half_angle, field(p, "bound_half_angle"), "cone")?;
                let axis = required(self.axis, field(p, "axis"), "a unit vector")?;
                unit_vector(&axis, field(p, "axis"))?;
                let h = required(self.half_angle, field(p, "half_angle"), "an angle")?;
                if !(h.is_finite() && (0.0..FRAC_PI_2).contains(&h)) {
                    return Err(SailError::invalid(
                        field(p, "half_angle"),
                        "a finite angle in [0, π/2) rad",
                        h,
                    ));
                }
                Ok(NormalSet::Cone {
                    axis,
                    half_angle: h,
                })
            }
            NormalKind::Finite => {
                absent(&self.axis, field(p, "axis"), "finite")?;
                absent(&self.half_angle, field(p, "half_angle"), "finite")?;
                let normals = required(self.normals, field(p, "normals"), "a list of normals")?;
                for (i, n) in normals.iter().enumerate() {
                    unit_vector(n, format!("{}[{i}]", field(p, "normals")))?;
                }
                match (self.bound_axis, self.bound_half_angle) {
                    (None, None) => Ok(NormalSet::finite(normals)),
                    (Some(axis), Some(half)) => {
                        unit_vector(&axis, field(p, "bound_axis"))?;
                        if !(half.is_finite() && (0.0..=PI).contains(&half)) {
                            return Err(SailError::invalid(
                                field(p, "bound_half_angle"),
                                "a finite angle in [0, π] rad",
                                half,
                            ));
                        }
                        for (i, n) in normals.iter().enumerate() {
                            let angle = axis.cross(n).norm().atan2(axis.dot(n));
                            if angle.is_nan() || angle > half + STATE_CONE_TOLERANCE {
                                return Err(SailError::invalid(
                                    format!("{}[{i}]", field(p, "normals")),
                                    "a normal within bound_half_angle of bound_axis",
                                    format!("{angle} rad from it"),
                                ));
                            }
                        }
                        Ok(NormalSet::Finite {
                            normals: Arc::new(normals),
                            bound_axis: axis,
                            bound_half_angle: half,
                            bound_sin_cos: half.sin_cos(),
                        })
                    }
                    (None, Some(_)) => Err(SailError::invalid(
                        field(p, "bound_axis"),
                        "a unit vector (with bound_half_angle)",
                        "nothing",
                    )),
                    (Some(_), None) => Err(SailError::invalid(
                        field(p, "bound_half_angle"),
                        "an angle (with bound_axis)",
                        "nothing",
                    )),
                }
            }
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RegionState {
    normals: NormalSetState,
    facets: Option<FacetSetState>,
}

impl RegionState {
    fn build(self, p: &str) -> Result<Region> {
        Ok(Region {
            normals: self.normals.build(&field(p, "normals"))?,
            facets: self
                .facets
                .map(|f| f.build(&field(p, "facets")).map(Arc::new))
                .transpose()?,
        })
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SailTensorsState {
    j1: Vec3,
    j2: Mat3,
    j3: Tensor3,
    k2: Mat3,
    k3: Tensor3,
    l: Mat3,
    reference_point: Vec3,
    regions: Vec<RegionState>,
}

impl SailTensorsState {
    fn build(self, p: &str) -> Result<SailTensors> {
        finite_entries(self.j1.iter(), field(p, "j1"))?;
        finite_entries(self.j2.iter(), field(p, "j2"))?;
        finite_entries(self.j3.data.iter().flatten().flatten(), field(p, "j3"))?;
        finite_entries(self.k2.iter(), field(p, "k2"))?;
        finite_entries(self.k3.data.iter().flatten().flatten(), field(p, "k3"))?;
        finite_entries(self.l.iter(), field(p, "l"))?;
        finite_entries(self.reference_point.iter(), field(p, "reference_point"))?;
        let regions = self
            .regions
            .into_iter()
            .enumerate()
            .map(|(i, r)| r.build(&format!("{}[{i}]", field(p, "regions"))))
            .collect::<Result<Vec<_>>>()?;
        SailTensors::from_parts(
            self.j1,
            self.j2,
            self.j3,
            self.k2,
            self.k3,
            self.l,
            self.reference_point,
            regions,
        )
        .and_then(|t| t.check_invariants().map(|()| t))
        .map_err(|e| within(p, e))
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SailPartState {
    tensors: SailTensorsState,
    optics: OpticsState,
}

impl SailPartState {
    fn build(self, p: &str) -> Result<SailPart> {
        Ok(SailPart {
            tensors: self.tensors.build(&field(p, "tensors"))?,
            optics: self.optics.build(&field(p, "optics"))?,
        })
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SailState {
    parts: Vec<SailPartState>,
    pressure: SolarPressureState,
}

impl SailState {
    fn build(self, p: &str) -> Result<Sail> {
        if self.parts.is_empty() {
            return Err(SailError::invalid(
                field(p, "parts"),
                "at least one part",
                0,
            ));
        }
        let parts = self
            .parts
            .into_iter()
            .enumerate()
            .map(|(i, s)| s.build(&format!("{}[{i}]", field(p, "parts"))))
            .collect::<Result<Vec<_>>>()?;
        let pressure = self.pressure.build(&field(p, "pressure"))?;
        Sail::from_parts(parts, pressure).map_err(|e| within(p, e))
    }
}

// ---------------------------------------------------------------------------------------------
// serde: every type deserializes through its state and the checks
// ---------------------------------------------------------------------------------------------

macro_rules! deserialize_through {
    ($ty:ty, $state:ty, $name:expr) => {
        impl<'de> Deserialize<'de> for $ty {
            fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
                <$state>::deserialize(d)?
                    .build($name)
                    .map_err(serde::de::Error::custom)
            }
        }
    };
}

deserialize_through!(Optics, OpticsState, "");
deserialize_through!(SolarPressure, SolarPressureState, "");
deserialize_through!(FacetSet, FacetSetState, "facets");
deserialize_through!(NormalSet, NormalSetState, "");
deserialize_through!(Region, RegionState, "");
deserialize_through!(SailTensors, SailTensorsState, "");
deserialize_through!(SailPart, SailPartState, "");
deserialize_through!(Sail, SailState, "");

// ---------------------------------------------------------------------------------------------
// JSON documents
// ---------------------------------------------------------------------------------------------

/// `value` as a document of type `kind`.
fn write<T: Serialize>(kind: &str, value: &T) -> Result<String> {
    #[derive(Serialize)]
    struct Document<'a, T> {
        schema_version: u32,
        #[serde(rename = "type")]
        kind: &'a str,
        data: &'a T,
    }
    serde_json::to_string(&Document {
        schema_version: SCHEMA_VERSION,
        kind,
        data: value,
    })
    .map_err(|e| SailError::invalid(kind, "a value that serde_json can write", e.to_string()))
}

/// The `schema_version` of a document: only [`SCHEMA_VERSION`] is read (it is written first, so
/// another version is reported before its body is parsed).
struct Version;

impl<'de> Deserialize<'de> for Version {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let v = u64::deserialize(d)?;
        if v == u64::from(SCHEMA_VERSION) {
            Ok(Version)
        } else {
            Err(serde::de::Error::custom(format!(
                "schema version {v}, which this build does not read"
            )))
        }
    }
}

/// The `type` of a document: that of `S`.
struct Kind<S>(std::marker::PhantomData<S>);

impl<'de, S: Kinded> Deserialize<'de> for Kind<S> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let k = String::deserialize(d)?;
        if k == S::KIND {
            Ok(Kind(std::marker::PhantomData))
        } else {
            Err(serde::de::Error::custom(format!("type {k:?}")))
        }
    }
}

/// The document type of a state.
trait Kinded {
    const KIND: &'static str;
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, bound = "S: Kinded + Deserialize<'de>")]
struct Document<S> {
    #[allow(dead_code)]
    schema_version: Version,
    #[allow(dead_code)]
    #[serde(rename = "type")]
    kind: Kind<S>,
    data: S,
}

/// The state inside a document of `S`'s type. Errors name the field where reading failed: a
/// path into the value (e.g. `regions[0].facets.areas[3]`), `schema_version`, `type`, `data`
/// (the value as a whole), or `state` (not such a JSON document at all).
fn read<S: Kinded + for<'de> Deserialize<'de>>(json: &str) -> Result<S> {
    let mut de = serde_json::Deserializer::from_str(json);
    let doc: std::result::Result<Document<S>, _> = serde_path_to_error::deserialize(&mut de);
    let doc = doc
        .map_err(|e| (e.path().to_string(), e.into_inner()))
        .and_then(|d| de.end().map(|()| d).map_err(|e| (".".to_string(), e)));
    let (path, why) = match doc {
        Ok(d) => return Ok(d.data),
        Err(e) => e,
    };
    let kind = S::KIND;
    let (name, expected) = match path.as_str() {
        _ if why.classify() == serde_json::error::Category::Eof => ("state".to_string(), None),
        "." => ("state".to_string(), None),
        "schema_version" => (
            path.clone(),
            Some(format!("{SCHEMA_VERSION} (the schema this build reads)")),
        ),
        "type" => (path.clone(), Some(format!("\"{kind}\""))),
        p => match p.strip_prefix("data.") {
            Some(inner) => (inner.to_string(), Some(format!("a valid {kind} state"))),
            // the value as a whole (not an object, a field missing)
            None if p.starts_with("data") => ("data".to_string(), Some(format!("a {kind} state"))),
            // the document positional (an array) or otherwise not one
            None => ("state".to_string(), None),
        },
    };
    let expected = expected.unwrap_or_else(|| {
        format!(
            "a JSON document {{\"schema_version\": {SCHEMA_VERSION}, \"type\": \"{kind}\", \"data\": {{…}}}}"
        )
    });
    Err(SailError::invalid(name, expected, why.to_string()))
}

macro_rules! json_document {
    ($ty:ty, $state:ty, $kind:literal) => {
        impl $ty {
            #[doc = concat!(
                "This value as a JSON document (`\"type\": \"", $kind, "\"`, schema version ",
                "[`SCHEMA_VERSION`]); every f64 reads back to the same bits (see [`crate::state`])."
            )]
            ///
            /// # Errors
            /// [`SailError::InvalidArgument`] if serde_json cannot write it (it always can).
            pub fn to_json(&self) -> Result<String> {
                write($kind, self)
            }

            #[doc = concat!(
                "Reads a JSON document of `\"type\": \"", $kind, "\"` (as written by `to_json`), ",
                "checked as the constructors check their arguments (see [`crate::state`])."
            )]
            ///
            /// # Errors
            /// [`SailError::InvalidArgument`] naming `state` (not such a JSON document),
            /// `schema_version` (another version), `type` (another type), or the offending field
            /// as a path into the value (e.g. `regions[0].facets.areas[3]`).
            pub fn from_json(json: &str) -> Result<Self> {
                read::<$state>(json)?.build("")
            }
        }

        impl Kinded for $state {
            const KIND: &'static str = $kind;
        }
    };
}

json_document!(Optics, OpticsState, "optics");
json_document!(SolarPressure, SolarPressureState, "solar_pressure");
json_document!(SailTensors, SailTensorsState, "sail_tensors");
json_document!(Sail, SailState, "sail");
