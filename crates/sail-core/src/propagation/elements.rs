//! Osculating conic elements of a two-body state, and back.
//!
//! Angles follow the usual conventions about the inertial z axis (the ecliptic pole for
//! heliocentric runs): inclination i ∈ [0, π], node Ω, argument of periapsis ω and true
//! anomaly f in [0, 2π). Degenerate cases are fixed by convention: an equatorial orbit
//! (sin i < 1e-12) has Ω = 0 and measures ω from +x; a circular one (e < 1e-12) has ω = 0
//! and measures f from the node (from +x if also equatorial).

use super::dynamics::{check_mu, OrbitState};
use crate::error::{Result, SailError};
use crate::Vec3;
use std::f64::consts::TAU;

/// Below this, e is taken as 0 and sin i as 0 for the angle conventions.
const DEGENERATE: f64 = 1e-12;

/// Osculating elements.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Elements {
    /// Semi-major axis a = −μ/(2ε), m: negative for a hyperbola, infinite for a parabola.
    pub a_m: f64,
    /// Eccentricity.
    pub e: f64,
    /// Semi-latus rectum p = h²/μ, m.
    pub p_m: f64,
    /// Inclination, rad.
    pub i_rad: f64,
    /// Right ascension (longitude) of the ascending node, rad.
    pub raan_rad: f64,
    /// Argument of periapsis, rad.
    pub argp_rad: f64,
    /// True anomaly, rad.
    pub true_anomaly_rad: f64,
    /// Specific orbital energy ε = v²/2 − μ/r, J/kg.
    pub energy_j_kg: f64,
    /// Specific angular momentum |r × v|, m²/s.
    pub h_m2_s: f64,
}

/// Specific orbital energy v²/2 − μ/r, J/kg (no checks).
pub fn specific_energy(state: &OrbitState, mu_m3_s2: f64) -> f64 {
    0.5 * state.v_m_s.norm_squared() - mu_m3_s2 / state.r_m.norm()
}

/// A circular orbit of radius `radius_m` in the x–y plane, prograde about +z, starting on +x.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `radius_m` unless finite and positive, or `mu_m3_s2`.
pub fn circular_orbit(mu_m3_s2: f64, radius_m: f64) -> Result<OrbitState> {
    check_mu(mu_m3_s2)?;
    if !(radius_m.is_finite() && radius_m > 0.0) {
        return Err(SailError::invalid(
            "radius_m",
            "a finite radius > 0 m",
            radius_m,
        ));
    }
    Ok(OrbitState::new(
        Vec3::new(radius_m, 0.0, 0.0),
        Vec3::new(0.0, (mu_m3_s2 / radius_m).sqrt(), 0.0),
    ))
}

fn wrap(x: f64) -> f64 {
    let w = x.rem_euclid(TAU);
    if w >= TAU {
        0.0
    } else {
        w
    }
}

/// The in-plane reference direction p̂ (ascending node, or +x for an equatorial orbit) and
/// q̂ = ĥ × p̂, for the orbit normal ĥ.
fn node_frame(h_hat: &Vec3) -> (Vec3, Vec3, f64) {
    let n = Vec3::z().cross(h_hat);
    let (p, raan) = if n.norm() > DEGENERATE {
        let p = n.normalize();
        (p, wrap(p.y.atan2(p.x)))
    } else {
        (Vec3::x(), 0.0)
    };
    (p, h_hat.cross(&p), raan)
}

impl Elements {
    /// The osculating elements of `state` about a body of gravitational parameter `mu_m3_s2`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `mu_m3_s2`, or `state` if it is not finite, r = 0,
    /// or r ∥ v (no orbit plane).
    pub fn from_state(state: &OrbitState, mu_m3_s2: f64) -> Result<Self> {
        let mu = check_mu(mu_m3_s2)?;
        state.validate("state")?;
        let (r, v) = (state.r_m, state.v_m_s);
        let h = r.cross(&v);
        let hn = h.norm();
        if hn.is_nan() || hn == 0.0 || hn <= DEGENERATE * r.norm() * v.norm() {
            return Err(SailError::invalid(
                "state",
                "position and velocity not parallel (an orbit plane)",
                state.to_array(),
            ));
        }
        let h_hat = h / hn;
        let rn = r.norm();
        let energy = 0.5 * v.norm_squared() - mu / rn;
        let e_vec = ((v.norm_squared() - mu / rn) * r - r.dot(&v) * v) / mu;
        let e = e_vec.norm();
        let (p_hat, q_hat, raan) = node_frame(&h_hat);
        let i = h_hat.z.clamp(-1.0, 1.0).acos();
        let argp = if e > DEGENERATE {
            wrap(e_vec.dot(&q_hat).atan2(e_vec.dot(&p_hat)))
        } else {
            0.0
        };
        let u = r.dot(&q_hat).atan2(r.dot(&p_hat));
        Ok(Elements {
            a_m: -mu / (2.0 * energy),
            e,
            p_m: hn * hn / mu,
            i_rad: i,
            raan_rad: raan,
            argp_rad: argp,
            true_anomaly_rad: wrap(u - argp),
            energy_j_kg: energy,
            h_m2_s: hn,
        })
    }

    /// Elements from (p, e, i, Ω, ω, f); a, ε and h are derived.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `p_m` (finite, > 0), `e` (finite, ≥ 0), an angle
    /// (finite), `true_anomaly_rad` (beyond the asymptote of a hyperbola: 1 + e cos f ≤ 0) or
    /// `mu_m3_s2`.
    pub fn from_conic(
        mu_m3_s2: f64,
        p_m: f64,
        e: f64,
        i_rad: f64,
        raan_rad: f64,
        argp_rad: f64,
        true_anomaly_rad: f64,
    ) -> Result<Self> {
        let mu = check_mu(mu_m3_s2)?;
        if !(p_m.is_finite() && p_m > 0.0) {
            return Err(SailError::invalid("p_m", "a finite length > 0 m", p_m));
        }
        if !(e.is_finite() && e >= 0.0) {
            return Err(SailError::invalid("e", "a finite eccentricity ≥ 0", e));
        }
        for (name, x) in [
            ("i_rad", i_rad),
            ("raan_rad", raan_rad),
            ("argp_rad", argp_rad),
            ("true_anomaly_rad", true_anomaly_rad),
        ] {
            crate::error::finite(name, x)?;
        }
        if 1.0 + e * true_anomaly_rad.cos() <= 0.0 {
            return Err(SailError::invalid(
                "true_anomaly_rad",
                "a true anomaly on the conic (1 + e cos f > 0)",
                true_anomaly_rad,
            ));
        }
        let energy = -mu * (1.0 - e * e) / (2.0 * p_m);
        Ok(Elements {
            a_m: -mu / (2.0 * energy),
            e,
            p_m,
            i_rad,
            raan_rad,
            argp_rad,
            true_anomaly_rad,
            energy_j_kg: energy,
            h_m2_s: (mu * p_m).sqrt(),
        })
    }

    /// Radius r = p / (1 + e cos f), m.
    pub fn radius_m(&self) -> f64 {
        self.p_m / (1.0 + self.e * self.true_anomaly_rad.cos())
    }

    /// The Cartesian state on this conic.
    ///
    /// # Errors
    /// As [`Elements::from_conic`] for the stored (p, e, angles).
    pub fn to_state(&self, mu_m3_s2: f64) -> Result<OrbitState> {
        let el = Elements::from_conic(
            mu_m3_s2,
            self.p_m,
            self.e,
            self.i_rad,
            self.raan_rad,
            self.argp_rad,
            self.true_anomaly_rad,
        )?;
        let (si, ci) = el.i_rad.sin_cos();
        let (so, co) = el.raan_rad.sin_cos();
        let p_hat = Vec3::new(co, so, 0.0);
        let h_hat = Vec3::new(si * so, -si * co, ci);
        let q_hat = h_hat.cross(&p_hat);
        let (sw, cw) = el.argp_rad.sin_cos();
        let peri = cw * p_hat + sw * q_hat;
        let semi = -sw * p_hat + cw * q_hat;
        let (sf, cf) = el.true_anomaly_rad.sin_cos();
        let r = el.radius_m();
        let vk = (mu_m3_s2 / el.p_m).sqrt();
        Ok(OrbitState::new(
            r * (cf * peri + sf * semi),
            vk * (-sf * peri + (el.e + cf) * semi),
        ))
    }
}
