//! Orbital elements: classical (Keplerian) and modified equinoctial (Walker, Ireland & Owens
//! 1985), and the conversions to and from an [`OrbitState`]. The state ⇄ element maps go
//! through the equinoctial elements, which are regular at e = 0 and i = 0 (singular only for
//! i = π, where the classical route is taken); the Keplerian angles that are undefined there are set by convention, with the one
//! tolerance [`super::DEGENERATE`]: an equatorial orbit (i below it) has Ω = 0, a circular one
//! (e below it) has ω = 0 and f = θ measured from the node (from +x if also equatorial).
//!
//! Ellipses (a > 0, e < 1) and hyperbolas (a < 0, e > 1) are both represented; the parabola
//! (e = 1, a infinite) is not.

use super::state::OrbitState;
use super::DEGENERATE;
use crate::check;
use crate::error::{Result, SailError};
use crate::math::Vec3;
use std::f64::consts::{PI, TAU};

/// Classical elements of a conic. Angles in radians; Ω, ω, f in [0, 2π).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Keplerian {
    /// Semi-major axis a, m: > 0 for an ellipse, < 0 for a hyperbola.
    pub a_m: f64,
    /// Eccentricity e ≥ 0, e ≠ 1.
    pub e: f64,
    /// Inclination i, 0 ≤ i ≤ π.
    pub i_rad: f64,
    /// Right ascension of the ascending node Ω (0 for an equatorial orbit).
    pub raan_rad: f64,
    /// Argument of pericentre ω (0 for a circular orbit).
    pub argp_rad: f64,
    /// True anomaly f.
    pub true_anomaly_rad: f64,
}

/// Modified equinoctial elements (p, f, g, h, k, L): p = a(1 − e²), (f, g) = e(cos ϖ, sin ϖ)
/// with ϖ = Ω + ω, (h, k) = tan(i/2)(cos Ω, sin Ω), true longitude L = ϖ + f.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equinoctial {
    /// Semi-latus rectum p, m.
    pub p_m: f64,
    /// e cos(Ω + ω).
    pub f: f64,
    /// e sin(Ω + ω).
    pub g: f64,
    /// tan(i/2) cos Ω.
    pub h: f64,
    /// tan(i/2) sin Ω.
    pub k: f64,
    /// True longitude L = Ω + ω + f, rad (not wrapped).
    pub l_rad: f64,
}

/// `x` wrapped into [0, 2π).
pub fn wrap_angle(x: f64) -> f64 {
    let y = x.rem_euclid(TAU);
    // rem_euclid can return TAU itself for tiny negative input
    if y >= TAU {
        0.0
    } else {
        y
    }
}

/// The largest eccentricity of an element set (a hyperbola this open is a straight line to
/// within 1e-6 rad).
pub const MAX_ECCENTRICITY: f64 = 1e6;
/// The largest tan(i/2) of equinoctial elements (h, k): inclinations up to π − 2e-8 rad, where
/// the set is singular at π.
pub const MAX_TAN_HALF_INCLINATION: f64 = 1e8;

/// The state of elements, held to [`check::position`] and [`check::velocity`] (an element set
/// far out on a hyperbola, or a tiny semi-latus rectum, can put it beyond them): errors name
/// `name`.
fn conic_state(name: &str, r: Vec3, v: Vec3) -> Result<OrbitState> {
    let state = OrbitState::new(r, v);
    check::position("r", &r)
        .and_then(|_| check::velocity("v", &v))
        .map_err(|e| match e {
            SailError::InvalidArgument { expected, got, .. } => SailError::InvalidArgument {
                name: name.to_string(),
                expected: format!("elements whose state has {expected}"),
                got,
            },
            other => other,
        })?;
    Ok(state)
}

impl Keplerian {
    /// Validated elements (Ω, ω and f are wrapped into [0, 2π)).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming the field: `e` not finite, negative or 1; `a_m`
    /// not finite, zero, or of the wrong sign for `e` (> 0 below e = 1, < 0 above);
    /// `i_rad` outside [0, π]; an angle not finite; `true_anomaly_rad` beyond the asymptotes
    /// of a hyperbola (1 + e cos f ≤ 0).
    pub fn new(
        a_m: f64,
        e: f64,
        i_rad: f64,
        raan_rad: f64,
        argp_rad: f64,
        true_anomaly_rad: f64,
    ) -> Result<Self> {
        if !(e.is_finite() && (0.0..=MAX_ECCENTRICITY).contains(&e) && e != 1.0) {
            return Err(SailError::invalid(
                "e",
                format!("an eccentricity in [0, {MAX_ECCENTRICITY:e}], ≠ 1"),
                e,
            ));
        }
        let elliptic = e < 1.0;
        if !(a_m.is_finite() && a_m != 0.0 && (a_m > 0.0) == elliptic) {
            return Err(SailError::invalid(
                "a_m",
                "a finite semi-major axis, > 0 m for e < 1 and < 0 m for e > 1",
                a_m,
            ));
        }
        if !(i_rad.is_finite() && (0.0..=PI).contains(&i_rad)) {
            return Err(SailError::invalid("i_rad", "an angle in [0, π] rad", i_rad));
        }
        check::finite("raan_rad", raan_rad)?;
        check::finite("argp_rad", argp_rad)?;
        check::finite("true_anomaly_rad", true_anomaly_rad)?;
        // only a hyperbola has asymptotes (for e < 1, 1 + e cos f ≥ 1 − e > 0)
        if !elliptic && 1.0 + e * true_anomaly_rad.cos() <= 0.0 {
            return Err(SailError::invalid(
                "true_anomaly_rad",
                "a true anomaly on the conic (1 + e cos f > 0)",
                true_anomaly_rad,
            ));
        }
        Ok(Keplerian {
            a_m,
            e,
            i_rad,
            raan_rad: wrap_angle(raan_rad),
            argp_rad: wrap_angle(argp_rad),
            true_anomaly_rad: wrap_angle(true_anomaly_rad),
        })
    }

    /// These elements, checked as [`Keplerian::new`] checks them (the fields are public).
    ///
    /// # Errors
    /// As [`Keplerian::new`].
    pub fn validated(&self) -> Result<Self> {
        Keplerian::new(
            self.a_m,
            self.e,
            self.i_rad,
            self.raan_rad,
            self.argp_rad,
            self.true_anomaly_rad,
        )
    }

    /// Elements of `state` about a body with gravitational parameter `mu_m3_s2`, through the
    /// equinoctial elements (the classical vector route for a retrograde equatorial orbit).
    ///
    /// # Errors
    /// As [`Equinoctial::from_state`] for a bad state or μ; [`SailError::InvalidArgument`]
    /// naming `r, v` for a parabolic orbit (e = 1).
    pub fn from_state(state: &OrbitState, mu_m3_s2: f64) -> Result<Self> {
        let mu = check::mu(mu_m3_s2)?;
        let w = state.orbit_normal()?;
        if 1.0 + w.z > DEGENERATE {
            // the elements come from the state: a parabola is the state's fault
            return Equinoctial::from_checked(state, mu, &w)
                .to_keplerian()
                .map_err(|e| e.renamed(|n| if n == "f, g" { "r, v".into() } else { n }));
        }
        // retrograde equatorial: i = π, Ω = 0, ω and f measured from +x in the plane
        let (r, v) = (&state.r_m, &state.v_m_s);
        let e_vec = ((v.norm_squared() - mu / r.norm()) * r - r.dot(v) * v) / mu;
        let e = e_vec.norm();
        if e == 1.0 {
            return Err(SailError::invalid(
                "r, v",
                "an ellipse or a hyperbola (e ≠ 1)",
                e,
            ));
        }
        let p = r.cross(v).norm_squared() / mu;
        // in-plane basis: p̂ = +x, q̂ = ĥ × p̂ = −y
        let ang = |u: &Vec3| (-u.y).atan2(u.x);
        let argp = if e > DEGENERATE { ang(&e_vec) } else { 0.0 };
        Ok(Keplerian {
            a_m: p / (1.0 - e * e),
            e,
            i_rad: PI,
            raan_rad: 0.0,
            argp_rad: wrap_angle(argp),
            true_anomaly_rad: wrap_angle(ang(r) - argp),
        })
    }

    /// The state on this conic about a body with parameter `mu_m3_s2` (perifocal frame rotated
    /// by ω, i, Ω; regular for every inclination).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `mu_m3_s2`, or a field out of range (see
    /// [`Keplerian::new`]).
    pub fn to_state(&self, mu_m3_s2: f64) -> Result<OrbitState> {
        let mu = check::mu(mu_m3_s2)?;
        let el = self.validated()?;
        let (si, ci) = el.i_rad.sin_cos();
        let (so, co) = el.raan_rad.sin_cos();
        let p_hat = Vec3::new(co, so, 0.0);
        let h_hat = Vec3::new(si * so, -si * co, ci);
        let q_hat = h_hat.cross(&p_hat);
        let (sw, cw) = el.argp_rad.sin_cos();
        let peri = cw * p_hat + sw * q_hat;
        let semi = -sw * p_hat + cw * q_hat;
        let (sf, cf) = el.true_anomaly_rad.sin_cos();
        let p = el.semi_latus_rectum_m();
        let r = p / (1.0 + el.e * cf);
        let vk = (mu / p).sqrt();
        conic_state(
            "a_m",
            r * (cf * peri + sf * semi),
            vk * (-sf * peri + (el.e + cf) * semi),
        )
    }

    /// The equinoctial elements of these.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming a field out of range (see [`Keplerian::new`]), or
    /// `i_rad` for i = π (where the equinoctial elements are singular).
    pub fn to_equinoctial(&self) -> Result<Equinoctial> {
        let k = self.validated()?;
        if PI - k.i_rad <= DEGENERATE {
            return Err(SailError::invalid(
                "i_rad",
                "an inclination < π (retrograde equatorial orbits are singular)",
                k.i_rad,
            ));
        }
        let lp = k.raan_rad + k.argp_rad;
        let ti = (0.5 * k.i_rad).tan();
        Ok(Equinoctial {
            p_m: k.semi_latus_rectum_m(),
            f: k.e * lp.cos(),
            g: k.e * lp.sin(),
            h: ti * k.raan_rad.cos(),
            k: ti * k.raan_rad.sin(),
            l_rad: lp + k.true_anomaly_rad,
        })
    }

    /// Argument of latitude θ = ω + f ∈ [0, 2π) (eq 15).
    pub fn argument_of_latitude_rad(&self) -> f64 {
        wrap_angle(self.argp_rad + self.true_anomaly_rad)
    }

    /// Semi-latus rectum p = a(1 − e²), m (> 0 for both ellipses and hyperbolas).
    pub fn semi_latus_rectum_m(&self) -> f64 {
        self.a_m * (1.0 - self.e * self.e)
    }

    /// Radius r = p / (1 + e cos f), m.
    pub fn radius_m(&self) -> f64 {
        self.semi_latus_rectum_m() / (1.0 + self.e * self.true_anomaly_rad.cos())
    }

    /// Specific orbital energy −μ/(2a), J/kg.
    pub fn specific_energy(&self, mu_m3_s2: f64) -> f64 {
        -mu_m3_s2 / (2.0 * self.a_m)
    }

    /// Mean anomaly: M = E − e sin E ∈ [0, 2π) on an ellipse, M = e sinh H − H on a
    /// hyperbola (not wrapped).
    pub fn mean_anomaly_rad(&self) -> f64 {
        let e = self.e;
        let (sf, cf) = self.true_anomaly_rad.sin_cos();
        if e < 1.0 {
            let ea = ((1.0 - e * e).sqrt() * sf).atan2(e + cf);
            wrap_angle(ea - e * ea.sin())
        } else {
            let f = if self.true_anomaly_rad > PI {
                self.true_anomaly_rad - TAU
            } else {
                self.true_anomaly_rad
            };
            let hyp = 2.0 * (((e - 1.0) / (e + 1.0)).sqrt() * (0.5 * f).tan()).atanh();
            e * hyp.sinh() - hyp
        }
    }

    /// (sin γ, cos γ) of the flight-path angle γ (between the velocity and the local
    /// horizontal): tan γ = e sin f / (1 + e cos f).
    pub fn flight_path_angle_sin_cos(&self) -> (f64, f64) {
        let (sf, cf) = self.true_anomaly_rad.sin_cos();
        let (vr, vt) = (self.e * sf, 1.0 + self.e * cf);
        let vn = vr.hypot(vt);
        (vr / vn, vt / vn)
    }
}

impl Equinoctial {
    /// Elements of `state` about a body with gravitational parameter `mu_m3_s2`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `r, v` for a zero, non-finite or rectilinear
    /// state, `mu_m3_s2` if not > 0, or `r, v` for an orbit with i = π (retrograde
    /// equatorial, where these elements are singular).
    pub fn from_state(state: &OrbitState, mu_m3_s2: f64) -> Result<Self> {
        let mu = check::mu(mu_m3_s2)?;
        let w = state.orbit_normal()?;
        if 1.0 + w.z <= DEGENERATE {
            return Err(SailError::invalid(
                "r, v",
                "an orbit with inclination < π (retrograde equatorial orbits are singular)",
                [w.x, w.y, w.z],
            ));
        }
        Ok(Equinoctial::from_checked(state, mu, &w))
    }

    /// The elements of a checked state with unit orbit normal `w` (1 + w_z > 0) and μ.
    fn from_checked(state: &OrbitState, mu: f64, w: &Vec3) -> Self {
        let (r, v) = (&state.r_m, &state.v_m_s);
        let hv = r.cross(v);
        let hn = hv.norm();
        let denom = 1.0 + w.z;
        let k = w.x / denom;
        let h = -w.y / denom;
        let s2 = 1.0 + h * h + k * k;
        let fhat = Vec3::new(1.0 - k * k + h * h, 2.0 * h * k, -2.0 * k) / s2;
        let ghat = Vec3::new(2.0 * h * k, 1.0 + k * k - h * h, 2.0 * h) / s2;
        let ecc = v.cross(&hv) / mu - r / r.norm();
        Equinoctial {
            p_m: hn * hn / mu,
            f: ecc.dot(&fhat),
            g: ecc.dot(&ghat),
            h,
            k,
            l_rad: wrap_angle(r.dot(&ghat).atan2(r.dot(&fhat))),
        }
    }

    /// The state about a body with parameter `mu_m3_s2`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `mu_m3_s2` or `p_m` if not > 0, or `f`, `g`,
    /// `h`, `k`, `l_rad` if not finite, or `f, g` if 1 + f cos L + g sin L ≤ 0 (no such point
    /// on the conic).
    pub fn to_state(&self, mu_m3_s2: f64) -> Result<OrbitState> {
        let mu = check::mu(mu_m3_s2)?;
        check::positive("p_m", self.p_m, "m")?;
        for (n, x) in [
            ("f", self.f),
            ("g", self.g),
            ("h", self.h),
            ("k", self.k),
            ("l_rad", self.l_rad),
        ] {
            check::finite(n, x)?;
        }
        if self.f.hypot(self.g) > MAX_ECCENTRICITY {
            return Err(SailError::invalid(
                "f, g",
                format!("an eccentricity √(f² + g²) ≤ {MAX_ECCENTRICITY:e}"),
                self.f.hypot(self.g),
            ));
        }
        if self.h.hypot(self.k) > MAX_TAN_HALF_INCLINATION {
            return Err(SailError::invalid(
                "h, k",
                format!("tan(i/2) = √(h² + k²) ≤ {MAX_TAN_HALF_INCLINATION:e} (i up to π − 2e-8)"),
                self.h.hypot(self.k),
            ));
        }
        let Equinoctial {
            p_m: p,
            f,
            g,
            h,
            k,
            l_rad: l,
        } = *self;
        let (sl, cl) = l.sin_cos();
        let w = 1.0 + f * cl + g * sl;
        if w <= 0.0 {
            return Err(SailError::invalid(
                "f, g",
                "elements with 1 + f cos L + g sin L > 0",
                w,
            ));
        }
        let r = p / w;
        let s2 = 1.0 + h * h + k * k;
        let a2 = h * h - k * k;
        let pos = Vec3::new(
            cl + a2 * cl + 2.0 * h * k * sl,
            sl - a2 * sl + 2.0 * h * k * cl,
            2.0 * (h * sl - k * cl),
        ) * (r / s2);
        let sq = (mu / p).sqrt();
        let vel = Vec3::new(
            sl + a2 * sl - 2.0 * h * k * cl + g - 2.0 * f * h * k + a2 * g,
            -cl + a2 * cl + 2.0 * h * k * sl - f + 2.0 * g * h * k + a2 * f,
            -2.0 * (h * cl + k * sl + f * h + g * k),
        ) * (-sq / s2);
        conic_state("p_m", pos, vel)
    }

    /// Eccentricity √(f² + g²).
    pub fn eccentricity(&self) -> f64 {
        self.f.hypot(self.g)
    }

    /// Inclination 2 atan √(h² + k²) and node (0 when equatorial), rad.
    fn inclination_and_node(&self) -> (f64, f64) {
        let i = 2.0 * self.h.hypot(self.k).atan();
        let raan = if i < DEGENERATE {
            0.0
        } else {
            self.k.atan2(self.h)
        };
        (i, raan)
    }

    /// The Keplerian elements (ω = 0 when e < [`DEGENERATE`], Ω = 0 when i < [`DEGENERATE`]).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `f, g` if e = 1 (a parabola) or not finite, or
    /// `p_m` if not > 0.
    pub fn to_keplerian(&self) -> Result<Keplerian> {
        check::positive("p_m", self.p_m, "m")?;
        let e = self.eccentricity();
        if !e.is_finite() || e == 1.0 {
            return Err(SailError::invalid(
                "f, g",
                "an ellipse or a hyperbola (e = √(f² + g²) ≠ 1)",
                e,
            ));
        }
        let (i, raan) = self.inclination_and_node();
        let lon_peri = if e < DEGENERATE {
            raan
        } else {
            self.g.atan2(self.f)
        };
        Ok(Keplerian {
            a_m: self.p_m / (1.0 - e * e),
            e,
            i_rad: i,
            raan_rad: wrap_angle(raan),
            argp_rad: wrap_angle(lon_peri - raan),
            true_anomaly_rad: wrap_angle(self.l_rad - lon_peri),
        })
    }

    /// Argument of latitude θ = L − Ω ∈ [0, 2π), regular at e = 0.
    pub fn argument_of_latitude_rad(&self) -> f64 {
        wrap_angle(self.l_rad - self.inclination_and_node().1)
    }
}
