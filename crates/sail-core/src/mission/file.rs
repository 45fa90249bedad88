//! Mission files: a LEO mission of the paper's study ([`LeoMission::paper`] and the choices
//! around it) as named arguments ([`MissionArguments`]) or as a TOML document of sections.
//!
//! The schema (every key optional; the defaults are [`MissionArguments::default`]):
//!
//! ```toml
//! schema_version = 1             # optional; 1 is the only version
//!
//! [orbit]
//! altitude_m = 700e3             # circular equatorial start, m above R_EARTH_PAPER_M
//!
//! [sail]
//! a0 = 2e-4                      # characteristic acceleration, m/s²
//!
//! [law]
//! name = "paper"                 # "paper", "paper_perigee", "srp_only" or "no_drag"
//! attitude = "recomputed"        # or "held" (the normal held fixed in t,n,h for hold_s)
//! hold_s = 60.0                  # s
//!
//! [environment]
//! shadow = "off"                 # "off", "cylindrical" or "conical"
//! j2 = false
//! atmosphere = "exponential"     # "none" or "nrlmsise00"
//! sun_longitude_deg = 0.0        # the Sun's ecliptic longitude at the start, deg
//! f107 = 150.0                   # NRLMSISE-00's space weather, held constant
//! f107_average = 150.0
//! ap = 15.0
//!
//! [run]
//! days = 365.25
//! mode = "full"                  # or "averaged"
//! sample_days = 1.0              # output cadence, days
//! floor_altitude_m = 0.0         # the run ends as an impact at this altitude, m
//! rtol = 1e-9
//! averaged_rtol = 1e-6
//! ```
//!
//! A number may be written as a TOML integer or float. [`MissionArguments::from_toml`] names
//! a key that is not in the schema, or a value of the wrong kind, by its dotted key
//! (`orbit.altitude_m`); [`mission_from_toml`] also names a value out of its range that way.
//!
//! ```
//! use sail_core::mission::file::{mission_from_toml, MissionArguments};
//! let text = "[orbit]\naltitude_m = 650e3\n[run]\ndays = 2\nmode = \"averaged\"\n";
//! let args = MissionArguments::from_toml(text)?;
//! assert_eq!((args.altitude_m, args.days, args.mode.as_str()), (650e3, 2.0, "averaged"));
//! assert_eq!(MissionArguments::from_toml(&args.to_toml())?, args);
//! let m = mission_from_toml(text)?;
//! assert_eq!(m.duration_s, 2.0 * 86400.0);
//! let err = mission_from_toml("[run]\ndays = -1\n").unwrap_err();
//! assert!(err.to_string().contains("`run.days`"));
//! # Ok::<(), sail_core::SailError>(())
//! ```

use super::heliocentric::DAY_S;
use super::leo::Shadow;
use super::leo_mission::{
    AttitudeMode, LeoAtmosphere, LeoMission, Propagation, SunStart, AVERAGED_RTOL, FULL_RTOL,
    PAPER_YEAR_S,
};
use super::msis_air::{MsisAlongOrbit, EQUINOX_2020_JD};
use super::table1::{paper_law, paper_law_perigee};
use crate::error::{Result, SailError};
use crate::steering::{InclinationGoal, InclinationOptimum, PlateSteering};
use std::sync::Arc;

/// The longest mission, days (about 274 years).
pub const MAX_DAYS: f64 = 1e5;

/// The largest mission document [`MissionArguments::from_toml`] reads, bytes (16 MiB).
pub const MAX_DOCUMENT_BYTES: usize = 1 << 24;

/// The kind of a key's value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueKind {
    /// A TOML integer or float (held as an `f64`).
    Number,
    /// A TOML string.
    Text,
    /// A TOML boolean.
    Bool,
}

impl ValueKind {
    /// How an error message names the kind: "a number", "a string", "a boolean".
    pub fn describe(self) -> &'static str {
        match self {
            ValueKind::Number => "a number",
            ValueKind::Text => "a string",
            ValueKind::Bool => "a boolean",
        }
    }
}

/// One key of the schema: its section, its name in the section, the [`MissionArguments`]
/// field (and the argument of the Python `Mission.leo_inclination`) it sets, and its kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SchemaKey {
    /// The section (`orbit`, `sail`, `law`, `environment`, `run`).
    pub section: &'static str,
    /// The key inside the section.
    pub key: &'static str,
    /// The argument it sets.
    pub argument: &'static str,
    /// Its value's kind.
    pub kind: ValueKind,
}

const fn key(
    section: &'static str,
    key: &'static str,
    argument: &'static str,
    kind: ValueKind,
) -> SchemaKey {
    SchemaKey {
        section,
        key,
        argument,
        kind,
    }
}

use ValueKind::{Bool, Number, Text};

/// Every key of the mission file, in the order of the module docs.
pub const SCHEMA: &[SchemaKey] = &[
    key("orbit", "altitude_m", "altitude_m", Number),
    key("sail", "a0", "a0", Number),
    key("law", "name", "law", Text),
    key("law", "attitude", "attitude", Text),
    key("law", "hold_s", "hold_s", Number),
    key("environment", "shadow", "shadow", Text),
    key("environment", "j2", "j2", Bool),
    key("environment", "atmosphere", "atmosphere", Text),
    key(
        "environment",
        "sun_longitude_deg",
        "sun_longitude_deg",
        Number,
    ),
    key("environment", "f107", "f107", Number),
    key("environment", "f107_average", "f107_average", Number),
    key("environment", "ap", "ap", Number),
    key("run", "days", "days", Number),
    key("run", "mode", "mode", Text),
    key("run", "sample_days", "sample_days", Number),
    key("run", "floor_altitude_m", "floor_altitude_m", Number),
    key("run", "rtol", "rtol", Number),
    key("run", "averaged_rtol", "averaged_rtol", Number),
];

/// The sections of [`SCHEMA`], in order.
pub const SECTIONS: &[&str] = &["orbit", "sail", "law", "environment", "run"];

/// The dotted key (`orbit.altitude_m`) of an argument, if it is one.
pub fn key_of(argument: &str) -> Option<String> {
    SCHEMA
        .iter()
        .find(|k| k.argument == argument)
        .map(|k| format!("{}.{}", k.section, k.key))
}

/// The law names [`MissionArguments::law`] accepts.
const LAWS: &str = "\"srp_only\", \"no_drag\", \"paper\" or \"paper_perigee\"";

/// A LEO mission of the paper's study by its named arguments (the Python
/// `Mission.leo_inclination`'s keywords; the keys of the mission file). Nothing is checked
/// until [`MissionArguments::build`].
#[derive(Debug, Clone, PartialEq)]
pub struct MissionArguments {
    /// Altitude of the circular equatorial start above R_E = 6378.16 km, m.
    pub altitude_m: f64,
    /// Characteristic acceleration, m/s².
    pub a0: f64,
    /// Duration, days (of 86 400 s), in (0, [`MAX_DAYS`]].
    pub days: f64,
    /// The law: "paper" (maximum di/dt with da/dt ≥ 0, paper 001 §III-C), "paper_perigee"
    /// (d(a(1 − e))/dt ≥ 0, the variant of §V), "srp_only" or "no_drag" (the analytic
    /// optima of §IV).
    pub law: String,
    /// "full" or "averaged" ([`Propagation`]).
    pub mode: String,
    /// "recomputed" or "held" ([`AttitudeMode`]).
    pub attitude: String,
    /// The interval of the "held" attitude, s.
    pub hold_s: f64,
    /// "off", "cylindrical" or "conical" ([`Shadow`]).
    pub shadow: String,
    /// J2 on.
    pub j2: bool,
    /// "exponential" (the study's table), "nrlmsise00" or "none".
    pub atmosphere: String,
    /// The run ends as an impact at this altitude, m.
    pub floor_altitude_m: f64,
    /// Output cadence, days.
    pub sample_days: f64,
    /// The integrator's relative tolerance in the full mode.
    pub rtol: f64,
    /// The integrator's relative tolerance in the averaged mode.
    pub averaged_rtol: f64,
    /// The study Sun's ecliptic longitude at t = 0, deg, in [−360, 360] (the paper: 0).
    pub sun_longitude_deg: f64,
    /// NRLMSISE-00's F10.7, held constant.
    pub f107: f64,
    /// NRLMSISE-00's 81-day mean F10.7, held constant.
    pub f107_average: f64,
    /// NRLMSISE-00's daily Ap, held constant.
    pub ap: f64,
}

impl Default for MissionArguments {
    /// The paper's study at 700 km, a0 = 0.2 mm/s², one year of 365.25 days, the paper's law.
    fn default() -> Self {
        MissionArguments {
            altitude_m: 700e3,
            a0: 2e-4,
            days: 365.25,
            law: "paper".into(),
            mode: "full".into(),
            attitude: "recomputed".into(),
            hold_s: 60.0,
            shadow: "off".into(),
            j2: false,
            atmosphere: "exponential".into(),
            floor_altitude_m: 0.0,
            sample_days: 1.0,
            rtol: FULL_RTOL,
            averaged_rtol: AVERAGED_RTOL,
            sun_longitude_deg: 0.0,
            f107: 150.0,
            f107_average: 150.0,
            ap: 15.0,
        }
    }
}

/// A value of a document, of one of the three kinds.
#[derive(Debug, Clone, PartialEq)]
enum Value<'a> {
    Number(f64),
    Text(&'a str),
    Bool(bool),
}

impl MissionArguments {
    /// The law of [`MissionArguments::law`] for this a0 (a law of its own: a law with state,
    /// the warm start of the constrained solver, starts afresh).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `law` (an unknown name) or `a0` (for the laws
    /// built around the plate).
    pub fn steering_law(&self) -> Result<Arc<dyn PlateSteering>> {
        Ok(match self.law.as_str() {
            "srp_only" => Arc::new(InclinationOptimum::srp_only(InclinationGoal::Raise)),
            "no_drag" => Arc::new(InclinationOptimum::no_drag(InclinationGoal::Raise)),
            "paper" => paper_law(self.a0)?,
            "paper_perigee" => paper_law_perigee(self.a0)?,
            other => return Err(invalid("law", LAWS, format!("{other:?}"))),
        })
    }

    /// The mission, every argument checked ([`LeoMission::validate`] included).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming the argument (`altitude_m`, `days`, `mode`,
    /// `hold_s`, `sample_days`, `floor_altitude_m`, ...) and its accepted range.
    pub fn build(&self) -> Result<LeoMission> {
        let law = self.steering_law()?;
        let duration = if self.days.is_finite() && self.days > 0.0 && self.days <= MAX_DAYS {
            self.days * DAY_S
        } else {
            return Err(invalid("days", "a duration in (0, 1e5] days", self.days));
        };
        let mut m = LeoMission::paper(self.altitude_m, self.a0, duration, law)?;
        m.propagation = match self.mode.as_str() {
            "full" => Propagation::Full,
            "averaged" => Propagation::Averaged,
            o => {
                return Err(invalid(
                    "mode",
                    "\"full\" or \"averaged\"",
                    format!("{o:?}"),
                ))
            }
        };
        m.attitude = match self.attitude.as_str() {
            "recomputed" => AttitudeMode::Recomputed,
            "held" => AttitudeMode::Held {
                interval_s: self.hold_s,
            },
            o => {
                let want = "\"recomputed\" or \"held\"";
                return Err(invalid("attitude", want, format!("{o:?}")));
            }
        };
        m.shadow = match self.shadow.as_str() {
            "off" => Shadow::Off,
            "cylindrical" => Shadow::Cylindrical,
            "conical" => Shadow::Conical,
            o => {
                let want = "\"off\", \"cylindrical\" or \"conical\"";
                return Err(invalid("shadow", want, format!("{o:?}")));
            }
        };
        let l = self.sun_longitude_deg;
        let lambda0 = if l.is_finite() && l.abs() <= 360.0 {
            l.to_radians()
        } else {
            let want = "an ecliptic longitude in [-360, 360] deg";
            return Err(invalid("sun_longitude_deg", want, l));
        };
        m.sun = SunStart::Circular {
            lambda0_rad: lambda0,
            period_s: PAPER_YEAR_S,
        };
        m.atmosphere = match self.atmosphere.as_str() {
            "exponential" => LeoAtmosphere::Exponential,
            "none" => LeoAtmosphere::None,
            "nrlmsise00" => {
                // the epoch at which the real Sun is at the study Sun's starting longitude
                let epoch = EQUINOX_2020_JD + lambda0 / std::f64::consts::TAU * 365.25;
                let air = MsisAlongOrbit::new(epoch, self.f107, self.f107_average, self.ap)?;
                LeoAtmosphere::Model(Arc::new(air))
            }
            o => {
                let want = "\"exponential\", \"nrlmsise00\" or \"none\"";
                return Err(invalid("atmosphere", want, format!("{o:?}")));
            }
        };
        m.j2 = self.j2;
        m.floor_altitude_m = self.floor_altitude_m;
        m.sample_step_s = self.sample_days * DAY_S;
        m.rtol = self.rtol;
        m.averaged_rtol = self.averaged_rtol;
        m.validate().map_err(|e| {
            e.renamed(|name| {
                match name.as_str() {
                    "sample_step_s" => "sample_days",
                    "attitude.interval_s" => "hold_s",
                    "initial" => "floor_altitude_m",
                    _ => return name,
                }
                .to_string()
            })
        })?;
        Ok(m)
    }

    /// [`MissionArguments::build`] with each error naming the argument by its dotted key in
    /// the mission file (`run.days` for `days`).
    ///
    /// # Errors
    /// As [`MissionArguments::build`].
    pub fn build_by_key(&self) -> Result<LeoMission> {
        self.build()
            .map_err(|e| e.renamed(|name| key_of(&name).unwrap_or(name)))
    }

    /// The arguments a TOML mission document (the schema of the module docs) gives, the rest
    /// at their defaults. Only the document's form is checked here; the ranges are
    /// [`MissionArguments::build`]'s (or [`mission_from_toml`]'s, which names them by key).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `document` (longer than [`MAX_DOCUMENT_BYTES`],
    /// or not TOML: the message gives the line and column), `schema_version` (not 1), a
    /// section or dotted key not in the schema, or a key whose value is of the wrong kind.
    pub fn from_toml(text: &str) -> Result<Self> {
        if text.len() > MAX_DOCUMENT_BYTES {
            let got = format!("{} bytes", text.len());
            return Err(invalid(
                "document",
                "a TOML document of at most 16 MiB",
                got,
            ));
        }
        let table: toml::Table = toml::from_str(text).map_err(|e| {
            let at = e.span().map_or(String::new(), |s| {
                let (line, column) = line_column(text, s.start);
                format!("line {line}, column {column}: ")
            });
            let message = e.message().split_whitespace().collect::<Vec<_>>().join(" ");
            invalid("document", "a TOML document", format!("{at}{message}"))
        })?;
        Self::from_table(&table)
    }

    /// The arguments a parsed mission document gives (as [`MissionArguments::from_toml`],
    /// for a document built in memory, e.g. from a Python dict).
    ///
    /// # Errors
    /// As [`MissionArguments::from_toml`], except `document`.
    pub fn from_table(table: &toml::Table) -> Result<Self> {
        let mut out = MissionArguments::default();
        for (section, body) in table {
            if section == "schema_version" {
                if body.as_integer() != Some(1) {
                    return Err(invalid("schema_version", "1", toml_value(body)));
                }
                continue;
            }
            if !SECTIONS.contains(&section.as_str()) {
                let known = format!(
                    "one of the sections schema_version, {}",
                    SECTIONS.join(", ")
                );
                return Err(invalid(section, &known, "an unknown key"));
            }
            let Some(body) = body.as_table() else {
                let got = format!("{} ({})", toml_value(body), body.type_str());
                return Err(invalid(section, "a table of keys", got));
            };
            for (name, value) in body {
                let dotted = format!("{section}.{name}");
                let Some(k) = SCHEMA
                    .iter()
                    .find(|k| k.section == section && k.key == name)
                else {
                    let keys: Vec<_> = SCHEMA
                        .iter()
                        .filter(|k| k.section == section)
                        .map(|k| k.key)
                        .collect();
                    let want = format!("one of the keys {}", keys.join(", "));
                    return Err(invalid(&dotted, &want, "an unknown key"));
                };
                let v = match (k.kind, value) {
                    (Number, toml::Value::Float(x)) => Value::Number(*x),
                    (Number, toml::Value::Integer(n)) => Value::Number(*n as f64),
                    (Text, toml::Value::String(s)) => Value::Text(s),
                    (Bool, toml::Value::Boolean(b)) => Value::Bool(*b),
                    _ => {
                        let got = format!("{} ({})", toml_value(value), value.type_str());
                        return Err(invalid(&dotted, k.kind.describe(), got));
                    }
                };
                out.set(k.argument, v);
            }
        }
        Ok(out)
    }

    fn set(&mut self, argument: &str, v: Value<'_>) {
        match (argument, v) {
            ("altitude_m", Value::Number(x)) => self.altitude_m = x,
            ("a0", Value::Number(x)) => self.a0 = x,
            ("days", Value::Number(x)) => self.days = x,
            ("hold_s", Value::Number(x)) => self.hold_s = x,
            ("floor_altitude_m", Value::Number(x)) => self.floor_altitude_m = x,
            ("sample_days", Value::Number(x)) => self.sample_days = x,
            ("rtol", Value::Number(x)) => self.rtol = x,
            ("averaged_rtol", Value::Number(x)) => self.averaged_rtol = x,
            ("sun_longitude_deg", Value::Number(x)) => self.sun_longitude_deg = x,
            ("f107", Value::Number(x)) => self.f107 = x,
            ("f107_average", Value::Number(x)) => self.f107_average = x,
            ("ap", Value::Number(x)) => self.ap = x,
            ("law", Value::Text(s)) => self.law = s.to_string(),
            ("mode", Value::Text(s)) => self.mode = s.to_string(),
            ("attitude", Value::Text(s)) => self.attitude = s.to_string(),
            ("shadow", Value::Text(s)) => self.shadow = s.to_string(),
            ("atmosphere", Value::Text(s)) => self.atmosphere = s.to_string(),
            ("j2", Value::Bool(b)) => self.j2 = b,
            // SCHEMA pairs each argument with its kind (the unit test checks every one)
            (a, v) => unreachable!("schema key {a} with a value {v:?} of another kind"),
        }
    }

    fn get(&self, argument: &str) -> Value<'_> {
        match argument {
            "altitude_m" => Value::Number(self.altitude_m),
            "a0" => Value::Number(self.a0),
            "days" => Value::Number(self.days),
            "hold_s" => Value::Number(self.hold_s),
            "floor_altitude_m" => Value::Number(self.floor_altitude_m),
            "sample_days" => Value::Number(self.sample_days),
            "rtol" => Value::Number(self.rtol),
            "averaged_rtol" => Value::Number(self.averaged_rtol),
            "sun_longitude_deg" => Value::Number(self.sun_longitude_deg),
            "f107" => Value::Number(self.f107),
            "f107_average" => Value::Number(self.f107_average),
            "ap" => Value::Number(self.ap),
            "law" => Value::Text(&self.law),
            "mode" => Value::Text(&self.mode),
            "attitude" => Value::Text(&self.attitude),
            "shadow" => Value::Text(&self.shadow),
            "atmosphere" => Value::Text(&self.atmosphere),
            "j2" => Value::Bool(self.j2),
            a => unreachable!("{a} is not a schema argument"),
        }
    }

    /// The value of `argument` (a [`SchemaKey::argument`], e.g. `"altitude_m"`) as TOML: a
    /// float, a string or a boolean, as the argument's [`ValueKind`]; `None` for a name that
    /// is not an argument.
    pub fn value(&self, argument: &str) -> Option<toml::Value> {
        SCHEMA
            .iter()
            .any(|k| k.argument == argument)
            .then(|| self.toml_value_of(argument))
    }

    fn toml_value_of(&self, argument: &str) -> toml::Value {
        match self.get(argument) {
            Value::Number(x) => toml::Value::Float(x),
            Value::Text(s) => toml::Value::String(s.to_string()),
            Value::Bool(b) => toml::Value::Boolean(b),
        }
    }

    /// The arguments as a TOML mission document of every key, which
    /// [`MissionArguments::from_toml`] reads back to equal arguments (numbers to the bit;
    /// NaN to a NaN).
    pub fn to_toml(&self) -> String {
        let mut table = toml::Table::new();
        table.insert("schema_version".into(), toml::Value::Integer(1));
        for section in SECTIONS {
            let mut body = toml::Table::new();
            for k in SCHEMA.iter().filter(|k| k.section == *section) {
                body.insert(k.key.into(), self.toml_value_of(k.argument));
            }
            table.insert(section.to_string(), toml::Value::Table(body));
        }
        table.to_string()
    }
}

/// The mission of a TOML mission document: [`MissionArguments::from_toml`] and then
/// [`MissionArguments::build`], every error naming the document's key (`run.days`).
///
/// # Errors
/// As [`MissionArguments::from_toml`] and [`MissionArguments::build`], the argument named by
/// its dotted key.
pub fn mission_from_toml(text: &str) -> Result<LeoMission> {
    MissionArguments::from_toml(text)?.build_by_key()
}

fn invalid(name: &str, expected: &str, got: impl std::fmt::Display) -> SailError {
    SailError::InvalidArgument {
        name: name.to_string(),
        expected: expected.to_string(),
        got: got.to_string(),
    }
}

/// A value as the error messages show it: short, on one line.
fn toml_value(v: &toml::Value) -> String {
    let s = match v {
        toml::Value::Table(_) => "a table".to_string(),
        toml::Value::Array(a) => format!("an array of {}", a.len()),
        other => other.to_string(),
    };
    if s.chars().count() > 60 {
        format!("{}…", s.chars().take(60).collect::<String>())
    } else {
        s
    }
}

/// The 1-based line and column (in characters) of the byte offset `at` of `text`.
fn line_column(text: &str, at: usize) -> (usize, usize) {
    let at = (0..=at.min(text.len()))
        .rev()
        .find(|&i| text.is_char_boundary(i))
        .unwrap_or(0);
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_schema_key_reads_writes_and_round_trips_its_kind() {
        let mut a = MissionArguments::default();
        for k in SCHEMA {
            let v = match k.kind {
                Number => Value::Number(1.5),
                Text => Value::Text("x"),
                Bool => Value::Bool(true),
            };
            a.set(k.argument, v.clone());
            assert_eq!(a.get(k.argument), v, "{}", k.argument);
        }
        assert_eq!(MissionArguments::from_toml(&a.to_toml()).unwrap(), a);
        let sections: Vec<_> = SCHEMA.iter().map(|k| k.section).collect();
        assert!(SECTIONS.iter().all(|s| sections.contains(s)));
    }

    #[test]
    fn the_default_document_is_the_paper_mission() {
        let m = mission_from_toml("").unwrap();
        assert_eq!(m.duration_s, PAPER_YEAR_S);
        assert_eq!(m.propagation, Propagation::Full);
        assert_eq!((m.rtol, FULL_RTOL), (1e-9, 1e-9));
        assert_eq!(m.averaged_rtol, AVERAGED_RTOL);
        let m = mission_from_toml("[run]\nmode = \"averaged\"\naveraged_rtol = 1e-8\n").unwrap();
        assert_eq!((m.rtol, m.averaged_rtol), (FULL_RTOL, 1e-8));
    }

    #[test]
    fn value_gives_every_argument_and_nothing_else() {
        let a = MissionArguments::default();
        for k in SCHEMA {
            let v = a.value(k.argument).unwrap();
            let kind = match v {
                toml::Value::Float(_) => ValueKind::Number,
                toml::Value::String(_) => ValueKind::Text,
                toml::Value::Boolean(_) => ValueKind::Bool,
                other => panic!("{}: {other:?}", k.argument),
            };
            assert_eq!(kind, k.kind, "{}", k.argument);
        }
        assert_eq!(a.value("averaged_rtol"), Some(toml::Value::Float(1e-6)));
        assert_eq!(a.value("orbit.altitude_m"), None);
        assert_eq!(a.value("period"), None);
    }

    #[test]
    fn errors_name_the_dotted_key_or_the_document() {
        let cases = [
            ("[orbit\naltitude_m = = 1\n", "`document`"),
            ("[orbit]\nperiod = 3\n", "`orbit.period`"),
            ("[vehicle]\n", "`vehicle`"),
            ("orbit = 3\n", "`orbit`"),
            ("schema_version = 2\n", "`schema_version`"),
            ("[orbit]\naltitude_m = \"700 km\"\n", "`orbit.altitude_m`"),
            ("[sail]\na0 = true\n", "`sail.a0`"),
            ("[environment]\nj2 = 1\n", "`environment.j2`"),
            ("[run]\ndays = -1\n", "`run.days`"),
            ("[run]\nsample_days = nan\n", "`run.sample_days`"),
            ("[law]\nname = \"bogus\"\n", "`law.name`"),
            ("[law]\nattitude = \"held\"\nhold_s = 0\n", "`law.hold_s`"),
            ("[orbit]\naltitude_m = -5.0\n", "`orbit.altitude_m`"),
            ("[run]\nrtol = 1.0\n", "`run.rtol`"),
            ("[run]\naveraged_rtol = 0.0\n", "`run.averaged_rtol`"),
        ];
        for (text, name) in cases {
            let e = mission_from_toml(text).unwrap_err().to_string();
            assert!(e.contains(name), "{text:?}: {e}");
            assert!(!e.contains('\n'), "{text:?}: one line, got {e}");
        }
        let e = mission_from_toml("a = 1\n\n[orbit\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3"), "{e}");
    }

    #[test]
    fn a_document_over_the_bound_is_refused_before_it_is_parsed() {
        let text = " ".repeat(MAX_DOCUMENT_BYTES + 1);
        let e = MissionArguments::from_toml(&text).unwrap_err().to_string();
        assert!(e.contains("16 MiB"), "{e}");
    }

    #[test]
    fn line_column_counts_characters_from_one() {
        assert_eq!(line_column("ab\ncé d", 7), (2, 4));
        assert_eq!(line_column("", 5), (1, 1));
    }
}
