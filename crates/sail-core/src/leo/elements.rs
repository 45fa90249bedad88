//! Orbital elements: classical (Keplerian) and modified equinoctial (Walker, Ireland & Owens
//! 1985), and the conversions to and from an inertial state. The state ⇄ element maps go
//! through the equinoctial elements, which are regular at e = 0 and i = 0 (singular only for
//! i = π); the Keplerian angles that are undefined there are set by convention.

use super::{finite_vec, positive};
use crate::error::{Result, SailError};
use crate::Vec3;
use std::f64::consts::{PI, TAU};

/// Below this eccentricity the pericentre is undefined: ω is set to 0 and f = θ.
pub const E_CIRCULAR: f64 = 1e-14;
/// Below this inclination (rad) the node is undefined: Ω is set to 0.
pub const I_EQUATORIAL: f64 = 1e-14;

/// Classical elements of an elliptic orbit. Angles in radians, Ω, ω, f in [0, 2π).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Keplerian {
    /// Semi-major axis a, m (> 0).
    pub a: f64,
    /// Eccentricity e, 0 ≤ e < 1.
    pub e: f64,
    /// Inclination i, 0 ≤ i < π.
    pub i: f64,
    /// Right ascension of the ascending node Ω (0 for an equatorial orbit).
    pub raan: f64,
    /// Argument of pericentre ω (0 for a circular orbit).
    pub argp: f64,
    /// True anomaly f.
    pub true_anomaly: f64,
}

/// Modified equinoctial elements (p, f, g, h, k, L): p = a(1 − e²), (f, g) = e(cos ϖ, sin ϖ)
/// with ϖ = Ω + ω, (h, k) = tan(i/2)(cos Ω, sin Ω), true longitude L = ϖ + f.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equinoctial {
    /// Semi-latus rectum p, m.
    pub p: f64,
    /// e cos(Ω + ω).
    pub f: f64,
    /// e sin(Ω + ω).
    pub g: f64,
    /// tan(i/2) cos Ω.
    pub h: f64,
    /// tan(i/2) sin Ω.
    pub k: f64,
    /// True longitude L = Ω + ω + f, rad (not wrapped).
    pub l: f64,
}

fn wrap(x: f64) -> f64 {
    let y = x.rem_euclid(TAU);
    if y >= TAU {
        0.0
    } else {
        y
    }
}

impl Keplerian {
    /// Validated elements.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming the field: `a` not > 0, `e` outside [0, 1), `i`
    /// outside [0, π), or an angle not finite.
    pub fn new(a: f64, e: f64, i: f64, raan: f64, argp: f64, true_anomaly: f64) -> Result<Self> {
        positive("a", a)?;
        if !(e.is_finite() && (0.0..1.0).contains(&e)) {
            return Err(SailError::invalid("e", "a number in [0, 1)", e));
        }
        if !(i.is_finite() && (0.0..PI).contains(&i)) {
            return Err(SailError::invalid("i", "an angle in [0, π) rad", i));
        }
        for (n, v) in [
            ("raan", raan),
            ("argp", argp),
            ("true_anomaly", true_anomaly),
        ] {
            crate::error::finite(n, v)?;
        }
        Ok(Keplerian {
            a,
            e,
            i,
            raan: wrap(raan),
            argp: wrap(argp),
            true_anomaly: wrap(true_anomaly),
        })
    }

    /// Elements of the inertial state (`r` m, `v` m/s) about a body with parameter `mu` (m³/s²).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] for a bad state or `mu` (see [`Equinoctial::from_state`]) or
    /// naming `v` if the orbit is not elliptic (e ≥ 1).
    pub fn from_state(r: &Vec3, v: &Vec3, mu: f64) -> Result<Self> {
        Equinoctial::from_state(r, v, mu)?.to_keplerian()
    }

    /// The inertial state (r m, v m/s) about a body with parameter `mu`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `mu` if it is not > 0, or a field out of range.
    pub fn to_state(&self, mu: f64) -> Result<(Vec3, Vec3)> {
        self.to_equinoctial()?.to_state(mu)
    }

    /// The equinoctial elements of these.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming a field out of range (see [`Keplerian::new`]).
    pub fn to_equinoctial(&self) -> Result<Equinoctial> {
        let k = Keplerian::new(
            self.a,
            self.e,
            self.i,
            self.raan,
            self.argp,
            self.true_anomaly,
        )?;
        let lp = k.raan + k.argp;
        let ti = (0.5 * k.i).tan();
        Ok(Equinoctial {
            p: k.a * (1.0 - k.e * k.e),
            f: k.e * lp.cos(),
            g: k.e * lp.sin(),
            h: ti * k.raan.cos(),
            k: ti * k.raan.sin(),
            l: lp + k.true_anomaly,
        })
    }

    /// Argument of latitude θ = ω + f ∈ [0, 2π) (eq 15).
    pub fn argument_of_latitude(&self) -> f64 {
        wrap(self.argp + self.true_anomaly)
    }

    /// Semi-latus rectum p = a(1 − e²), m.
    pub fn semi_latus_rectum(&self) -> f64 {
        self.a * (1.0 - self.e * self.e)
    }

    /// Mean anomaly M ∈ [0, 2π) from the true anomaly.
    pub fn mean_anomaly(&self) -> f64 {
        let e = self.e;
        let (sf, cf) = self.true_anomaly.sin_cos();
        let ea = ((1.0 - e * e).sqrt() * sf).atan2(e + cf);
        wrap(ea - e * ea.sin())
    }
}

impl Equinoctial {
    /// Elements of the inertial state (`r`, `v`) about a body with parameter `mu`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `r, v` for a zero, non-finite or rectilinear state,
    /// `mu` if not > 0, or `r, v` for an orbit with i = π (retrograde equatorial, where these
    /// elements are singular).
    pub fn from_state(r: &Vec3, v: &Vec3, mu: f64) -> Result<Self> {
        positive("mu", mu)?;
        finite_vec("r", r)?;
        finite_vec("v", v)?;
        let hv = r.cross(v);
        let hn = hv.norm();
        if !(r.norm() > 0.0 && v.norm() > 0.0 && hn > 1e-12 * r.norm() * v.norm()) {
            return Err(SailError::invalid(
                "r, v",
                "a non-zero position and velocity that are not parallel",
                ([r.x, r.y, r.z], [v.x, v.y, v.z]),
            ));
        }
        let w = hv / hn;
        let denom = 1.0 + w.z;
        if denom <= 1e-12 {
            return Err(SailError::invalid(
                "r, v",
                "an orbit with inclination < π (retrograde equatorial orbits are singular)",
                [w.x, w.y, w.z],
            ));
        }
        let k = w.x / denom;
        let h = -w.y / denom;
        let s2 = 1.0 + h * h + k * k;
        let fhat = Vec3::new(1.0 - k * k + h * h, 2.0 * h * k, -2.0 * k) / s2;
        let ghat = Vec3::new(2.0 * h * k, 1.0 + k * k - h * h, 2.0 * h) / s2;
        let ecc = v.cross(&hv) / mu - r / r.norm();
        Ok(Equinoctial {
            p: hn * hn / mu,
            f: ecc.dot(&fhat),
            g: ecc.dot(&ghat),
            h,
            k,
            l: wrap(r.dot(&ghat).atan2(r.dot(&fhat))),
        })
    }

    /// The inertial state (r, v) about a body with parameter `mu`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `mu` or `p` if not > 0, or `f, g, h, k, l` if not
    /// finite, or `f, g` if 1 + f cos L + g sin L ≤ 0 (no such point on the conic).
    pub fn to_state(&self, mu: f64) -> Result<(Vec3, Vec3)> {
        positive("mu", mu)?;
        positive("p", self.p)?;
        for (n, x) in [
            ("f", self.f),
            ("g", self.g),
            ("h", self.h),
            ("k", self.k),
            ("l", self.l),
        ] {
            crate::error::finite(n, x)?;
        }
        let Equinoctial { p, f, g, h, k, l } = *self;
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
        Ok((pos, vel))
    }

    /// Eccentricity √(f² + g²).
    pub fn eccentricity(&self) -> f64 {
        self.f.hypot(self.g)
    }

    /// The Keplerian elements (ω = 0 when e < [`E_CIRCULAR`], Ω = 0 when i < [`I_EQUATORIAL`]).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `f, g` if e ≥ 1 (not an ellipse), or `p` if not > 0.
    pub fn to_keplerian(&self) -> Result<Keplerian> {
        positive("p", self.p)?;
        let e = self.eccentricity();
        if e.is_nan() || e >= 1.0 {
            return Err(SailError::invalid(
                "f, g",
                "an elliptic orbit (e = √(f² + g²) < 1)",
                e,
            ));
        }
        let tan_half_i = self.h.hypot(self.k);
        let i = 2.0 * tan_half_i.atan();
        let raan = if i < I_EQUATORIAL {
            0.0
        } else {
            self.k.atan2(self.h)
        };
        let lon_peri = if e < E_CIRCULAR {
            raan
        } else {
            self.g.atan2(self.f)
        };
        Ok(Keplerian {
            a: self.p / (1.0 - e * e),
            e,
            i,
            raan: wrap(raan),
            argp: wrap(lon_peri - raan),
            true_anomaly: wrap(self.l - lon_peri),
        })
    }

    /// Argument of latitude θ = L − Ω ∈ [0, 2π), regular at e = 0.
    pub fn argument_of_latitude(&self) -> f64 {
        let i = 2.0 * self.h.hypot(self.k).atan();
        let raan = if i < I_EQUATORIAL {
            0.0
        } else {
            self.k.atan2(self.h)
        };
        wrap(self.l - raan)
    }
}
