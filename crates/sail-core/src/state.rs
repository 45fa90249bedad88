//! The serialized form of optics, pressure models, tensors, sails and the other values a user
//! keeps (plates, atmospheres, centres of pressure, runs): serde on the types themselves, and
//! a versioned JSON document for pickling and sail files.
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
//! The other values a user keeps are read through the same kind of checks: a flat plate through
//! [`FlatPlate::new`] (`{"a0", "area_to_mass", "sigma_n", "sigma_t", "vb_over_v"}`, the gas
//! parameters flat as the Python constructor takes them), NRLMSISE-00 as `{}` (it has no
//! parameters), centres of pressure with finite centres and `lambda_l`, residuals ≥ 0 and ranks
//! 0–3, a heliocentric run ([`HeliocentricRecord`]) with its time series as columns `t_s`,
//! `r_m`, `v_m_s`, `a_m`, `e`, `energy_j_kg` of one length ≥ 1, finite, `t_s` increasing from
//! ≥ 0 and `e` ≥ 0, a `mass_kg` in the mass range, `days` > 0 and a `summary` (finite, a law
//! name, integer step counts).
//!
//! **A JSON document** is `{"schema_version": 1, "type": T, "data": {…}}` with T one of
//! `"optics"`, `"solar_pressure"`, `"sail_tensors"`, `"sail"`, `"flat_plate"`,
//! `"nrlmsise00"`, `"centres_of_pressure"`, `"heliocentric_run"`: [`Optics::to_json`],
//! [`Optics::from_json`] and the same on [`SolarPressure`], [`SailTensors`], [`Sail`],
//! [`FlatPlate`], [`Nrlmsise00`], [`CentresOfPressure`] and [`HeliocentricRecord`].
//! Inside, vectors are `[x, y, z]`, 3×3 matrices nine numbers in column-major order
//! (nalgebra's form), rank-3 tensors `[[[T_000, T_001, T_002], …], …]`; a normal set is
//! `{"kind": "cone", "axis", "half_angle"}` or `{"kind": "finite", "normals", "bound_axis",
//! "bound_half_angle"}` (the bound may be left out: it is then computed as
//! [`NormalSet::finite`] does), `facets` is `null` or `{"normals", "areas", "centroids",
//! "exact"}`, a pressure model `{"kind": "point_source" | "finite_disk", "p_1au_n_m2"}`.

use crate::centres::CentresOfPressure;
use crate::error::{Result, SailError};
use crate::leo::msis::Nrlmsise00;
use crate::leo::{FlatPlate, FreeMolecular};
use crate::math::{Mat3, Tensor3, Vec3};
use crate::mission::{HeliocentricRecord, HeliocentricRun, Sample, Summary};
use crate::optics::Optics;
use crate::pressure::SolarPressure;
use crate::propagation::integrator::{Stats, Stop};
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
deserialize_through!(FlatPlate, FlatPlateState, "");
deserialize_through!(Nrlmsise00, Nrlmsise00State, "");
deserialize_through!(CentresOfPressure, CentresOfPressureState, "");
deserialize_through!(HeliocentricRecord, HeliocentricRecordState, "");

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
json_document!(FlatPlate, FlatPlateState, "flat_plate");
json_document!(Nrlmsise00, Nrlmsise00State, "nrlmsise00");
json_document!(
    CentresOfPressure,
    CentresOfPressureState,
    "centres_of_pressure"
);
json_document!(
    HeliocentricRecord,
    HeliocentricRecordState,
    "heliocentric_run"
);

// ---------------------------------------------------------------------------------------------
// Values a user keeps besides the sail: the LEO plate and atmosphere, centres of pressure,
// heliocentric runs. Each is written from a state and read back through the same checks.
// ---------------------------------------------------------------------------------------------

/// A value written and read through its state `S` (`S: From<&Self>` writes it, `S::build`
/// reads it with the checks).
macro_rules! serialize_through {
    ($ty:ty, $state:ty) => {
        impl Serialize for $ty {
            fn serialize<Z: serde::Serializer>(
                &self,
                s: Z,
            ) -> std::result::Result<Z::Ok, Z::Error> {
                <$state>::from(self).serialize(s)
            }
        }
    };
}

/// The flat plate as its constructor takes it (the gas parameters flat, as in Python).
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FlatPlateState {
    a0: f64,
    area_to_mass: f64,
    sigma_n: f64,
    sigma_t: f64,
    vb_over_v: f64,
}

impl From<&FlatPlate> for FlatPlateState {
    fn from(p: &FlatPlate) -> Self {
        FlatPlateState {
            a0: p.a0,
            area_to_mass: p.area_to_mass,
            sigma_n: p.gas.sigma_n,
            sigma_t: p.gas.sigma_t,
            vb_over_v: p.gas.vb_over_v,
        }
    }
}

impl FlatPlateState {
    fn build(self, p: &str) -> Result<FlatPlate> {
        FreeMolecular::new(self.sigma_n, self.sigma_t, self.vb_over_v)
            .and_then(|gas| FlatPlate::new(self.a0, self.area_to_mass, gas))
            .map_err(|e| within(p, e))
    }
}

/// NRLMSISE-00 has no parameters (every variation is on): its state is `{}`.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Nrlmsise00State {}

impl From<&Nrlmsise00> for Nrlmsise00State {
    fn from(_: &Nrlmsise00) -> Self {
        Nrlmsise00State {}
    }
}

impl Nrlmsise00State {
    fn build(self, _: &str) -> Result<Nrlmsise00> {
        Ok(Nrlmsise00::new())
    }
}

/// The most a centre-of-pressure fit's rank can be (three unknowns, the centre).
const MAX_FIT_RANK: usize = 3;

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct CentresOfPressureState {
    r_l: Vec3,
    residual_l: f64,
    r_l_iso: Vec3,
    lambda_l: f64,
    residual_l_iso: f64,
    r_k2: Vec3,
    residual_k2: f64,
    rank_k2: usize,
    r_k3: Vec3,
    residual_k3: f64,
    rank_k3: usize,
}

impl From<&CentresOfPressure> for CentresOfPressureState {
    fn from(c: &CentresOfPressure) -> Self {
        CentresOfPressureState {
            r_l: c.r_l,
            residual_l: c.residual_l,
            r_l_iso: c.r_l_iso,
            lambda_l: c.lambda_l,
            residual_l_iso: c.residual_l_iso,
            r_k2: c.r_k2,
            residual_k2: c.residual_k2,
            rank_k2: c.rank_k2,
            r_k3: c.r_k3,
            residual_k3: c.residual_k3,
            rank_k3: c.rank_k3,
        }
    }
}

/// A relative residual of a fit: finite and ≥ 0.
fn residual(value: f64, name: String) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(SailError::invalid(
            name,
            "a finite relative residual ≥ 0",
            value,
        ))
    }
}

fn rank(value: usize, name: String) -> Result<usize> {
    if value <= MAX_FIT_RANK {
        Ok(value)
    } else {
        Err(SailError::invalid(
            name,
            format!("a rank from 0 to {MAX_FIT_RANK}"),
            value,
        ))
    }
}

impl CentresOfPressureState {
    fn build(self, p: &str) -> Result<CentresOfPressure> {
        for (name, v) in [
            ("r_l", &self.r_l),
            ("r_l_iso", &self.r_l_iso),
            ("r_k2", &self.r_k2),
            ("r_k3", &self.r_k3),
        ] {
            finite_entries(v.iter(), field(p, name))?;
        }
        finite_entries([&self.lambda_l], field(p, "lambda_l"))?;
        Ok(CentresOfPressure {
            r_l: self.r_l,
            residual_l: residual(self.residual_l, field(p, "residual_l"))?,
            r_l_iso: self.r_l_iso,
            lambda_l: self.lambda_l,
            residual_l_iso: residual(self.residual_l_iso, field(p, "residual_l_iso"))?,
            r_k2: self.r_k2,
            residual_k2: residual(self.residual_k2, field(p, "residual_k2"))?,
            rank_k2: rank(self.rank_k2, field(p, "rank_k2"))?,
            r_k3: self.r_k3,
            residual_k3: residual(self.residual_k3, field(p, "residual_k3"))?,
            rank_k3: rank(self.rank_k3, field(p, "rank_k3"))?,
        })
    }
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct StatsState {
    accepted: usize,
    rejected: usize,
    failed: usize,
    evaluations: usize,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SummaryState {
    law: String,
    final_t_s: f64,
    final_a_au: f64,
    final_e: f64,
    final_energy_km2_s2: f64,
    initial_energy_km2_s2: f64,
    final_r_au: f64,
    stop: StopState,
    stats: StatsState,
}

/// Why a run ended ([`Stop`]).
#[derive(Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
enum StopState {
    Completed,
    StepBudget,
    Event(usize),
    Observer,
}

/// A heliocentric run with its time series as columns (one entry per sample in each).
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct HeliocentricRecordState {
    mass_kg: f64,
    days: f64,
    t_s: Vec<f64>,
    r_m: Vec<Vec3>,
    v_m_s: Vec<Vec3>,
    a_m: Vec<f64>,
    e: Vec<f64>,
    energy_j_kg: Vec<f64>,
    summary: SummaryState,
}

impl From<&HeliocentricRecord> for HeliocentricRecordState {
    fn from(r: &HeliocentricRecord) -> Self {
        let s = &r.run.samples;
        let m = &r.run.summary;
        HeliocentricRecordState {
            mass_kg: r.mass_kg,
            days: r.days,
            t_s: s.iter().map(|x| x.t_s).collect(),
            r_m: s.iter().map(|x| x.r_m).collect(),
            v_m_s: s.iter().map(|x| x.v_m_s).collect(),
            a_m: s.iter().map(|x| x.a_m).collect(),
            e: s.iter().map(|x| x.e).collect(),
            energy_j_kg: s.iter().map(|x| x.energy_j_kg).collect(),
            summary: SummaryState {
                law: m.law.clone(),
                final_t_s: m.final_t_s,
                final_a_au: m.final_a_au,
                final_e: m.final_e,
                final_energy_km2_s2: m.final_energy_km2_s2,
                initial_energy_km2_s2: m.initial_energy_km2_s2,
                final_r_au: m.final_r_au,
                stop: match m.stop {
                    Stop::Completed => StopState::Completed,
                    Stop::StepBudget => StopState::StepBudget,
                    Stop::Observer => StopState::Observer,
                    Stop::Event(i) => StopState::Event(i),
                },
                stats: StatsState {
                    accepted: m.stats.accepted,
                    rejected: m.stats.rejected,
                    failed: m.stats.failed,
                    evaluations: m.stats.evaluations,
                },
            },
        }
    }
}

/// Every entry of a column finite, naming the first that is not (`name[i]`).
fn finite_column(values: &[f64], name: String) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(SailError::invalid(
            format!("{name}[{i}]"),
            "a finite number",
            values[i],
        )),
    }
}

fn finite_vectors(values: &[Vec3], name: String) -> Result<()> {
    match values.iter().position(|v| !v.iter().all(|c| c.is_finite())) {
        None => Ok(()),
        Some(i) => Err(SailError::invalid(
            format!("{name}[{i}]"),
            "a finite vector",
            [values[i].x, values[i].y, values[i].z],
        )),
    }
}

impl SummaryState {
    fn build(self, p: &str) -> Result<Summary> {
        if self.law.is_empty() {
            return Err(SailError::invalid(
                field(p, "law"),
                "the name of a steering law",
                "an empty string",
            ));
        }
        for (name, v) in [
            ("final_t_s", self.final_t_s),
            ("final_a_au", self.final_a_au),
            ("final_energy_km2_s2", self.final_energy_km2_s2),
            ("initial_energy_km2_s2", self.initial_energy_km2_s2),
        ] {
            crate::check::finite(&field(p, name), v)?;
        }
        crate::check::non_negative(&field(p, "final_e"), self.final_e, "")?;
        crate::check::positive(&field(p, "final_r_au"), self.final_r_au, "AU")?;
        let s = self.stats;
        Ok(Summary {
            law: self.law,
            final_t_s: self.final_t_s,
            final_a_au: self.final_a_au,
            final_e: self.final_e,
            final_energy_km2_s2: self.final_energy_km2_s2,
            initial_energy_km2_s2: self.initial_energy_km2_s2,
            final_r_au: self.final_r_au,
            stop: match self.stop {
                StopState::Completed => Stop::Completed,
                StopState::StepBudget => Stop::StepBudget,
                StopState::Observer => Stop::Observer,
                StopState::Event(i) => Stop::Event(i),
            },
            stats: Stats {
                accepted: s.accepted,
                rejected: s.rejected,
                failed: s.failed,
                evaluations: s.evaluations,
            },
        })
    }
}

impl HeliocentricRecordState {
    fn build(self, p: &str) -> Result<HeliocentricRecord> {
        crate::check::mass(&field(p, "mass_kg"), self.mass_kg)?;
        crate::check::positive(&field(p, "days"), self.days, "days")?;
        let n = self.t_s.len();
        if n == 0 {
            return Err(SailError::invalid(
                field(p, "t_s"),
                "at least one sample",
                0,
            ));
        }
        for (name, len) in [
            ("r_m", self.r_m.len()),
            ("v_m_s", self.v_m_s.len()),
            ("a_m", self.a_m.len()),
            ("e", self.e.len()),
            ("energy_j_kg", self.energy_j_kg.len()),
        ] {
            if len != n {
                return Err(SailError::invalid(
                    field(p, name),
                    format!("one entry per sample ({n}, as in t_s)"),
                    format!("{len} entries"),
                ));
            }
        }
        finite_column(&self.t_s, field(p, "t_s"))?;
        finite_vectors(&self.r_m, field(p, "r_m"))?;
        finite_vectors(&self.v_m_s, field(p, "v_m_s"))?;
        finite_column(&self.a_m, field(p, "a_m"))?;
        finite_column(&self.e, field(p, "e"))?;
        finite_column(&self.energy_j_kg, field(p, "energy_j_kg"))?;
        if self.t_s[0] < 0.0 {
            return Err(SailError::invalid(
                format!("{}[0]", field(p, "t_s")),
                "a time ≥ 0 s (from the start)",
                self.t_s[0],
            ));
        }
        if let Some(i) = (1..n).find(|&i| self.t_s[i] <= self.t_s[i - 1]) {
            return Err(SailError::invalid(
                format!("{}[{i}]", field(p, "t_s")),
                format!("a time after t_s[{}] = {} s", i - 1, self.t_s[i - 1]),
                self.t_s[i],
            ));
        }
        if let Some(i) = self.e.iter().position(|e| *e < 0.0) {
            return Err(SailError::invalid(
                format!("{}[{i}]", field(p, "e")),
                "an eccentricity ≥ 0",
                self.e[i],
            ));
        }
        let summary = self.summary.build(&field(p, "summary"))?;
        let samples = (0..n)
            .map(|i| Sample {
                t_s: self.t_s[i],
                r_m: self.r_m[i],
                v_m_s: self.v_m_s[i],
                a_m: self.a_m[i],
                e: self.e[i],
                energy_j_kg: self.energy_j_kg[i],
            })
            .collect();
        Ok(HeliocentricRecord {
            run: HeliocentricRun { samples, summary },
            mass_kg: self.mass_kg,
            days: self.days,
        })
    }
}

serialize_through!(FlatPlate, FlatPlateState);
serialize_through!(Nrlmsise00, Nrlmsise00State);
serialize_through!(CentresOfPressure, CentresOfPressureState);
serialize_through!(HeliocentricRecord, HeliocentricRecordState);
