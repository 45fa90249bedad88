//! Gauss' variational equations: element rates from a perturbing acceleration given in r,θ,h
//! or in t,n,h (paper 001 eqs 15 and 17 and the rest of the set; Battin 1999 §10.5, Walker,
//! Ireland & Owens 1985 for the equinoctial form).

use super::elements::{Equinoctial, Keplerian};
use super::frames::tnh_to_rth_by_angle;
use super::DEGENERATE;
use crate::check;
use crate::error::{Result, SailError};
use crate::math::Vec3;

/// Rates of the classical elements, per second (a in m/s). The rates of ω and f (and of M)
/// are `None` for a circular orbit (e < [`DEGENERATE`]) and that of Ω (and ω) for an equatorial
/// one (sin i < [`DEGENERATE`]), where these elements are undefined; use [`equinoctial_rates`] there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KeplerianRates {
    /// da/dt, m/s.
    pub a: f64,
    /// de/dt, 1/s.
    pub e: f64,
    /// di/dt, rad/s (eq 15).
    pub i: f64,
    /// dΩ/dt, rad/s.
    pub raan: Option<f64>,
    /// dω/dt, rad/s.
    pub argp: Option<f64>,
    /// df/dt (true anomaly, including the Keplerian motion h/r²), rad/s.
    pub true_anomaly: Option<f64>,
    /// dM/dt (mean anomaly, including the mean motion n), rad/s.
    pub mean_anomaly: Option<f64>,
    /// dθ/dt with θ = ω + f (argument of latitude), rad/s; regular at e = 0.
    pub argument_of_latitude: Option<f64>,
}

/// Rates of the modified equinoctial elements (p in m/s, L including the Keplerian motion).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquinoctialRates {
    /// dp/dt, m/s.
    pub p: f64,
    /// df/dt, 1/s.
    pub f: f64,
    /// dg/dt, 1/s.
    pub g: f64,
    /// dh/dt, 1/s.
    pub h: f64,
    /// dk/dt, 1/s.
    pub k: f64,
    /// dL/dt, rad/s.
    pub l: f64,
}

/// The r,θ,h components of an acceleration given in t,n,h, on the orbit `el`
/// ([`tnh_to_rth_by_angle`] with the flight-path angle of `el`).
pub fn rth_from_tnh_on(el: &Keplerian, a_tnh: &Vec3) -> Vec3 {
    tnh_to_rth_by_angle(el.flight_path_angle_sin_cos(), a_tnh)
}

/// Classical element rates for the acceleration `a_rth` (m/s², r,θ,h) on the orbit `el`
/// about a body with parameter `mu` (m³/s²). With p = a(1 − e²), h = √(μp), r = p/(1 + e cos f),
/// θ = ω + f:
///
/// - da/dt = (2a²/h)(e sin f a_r + (p/r) a_θ)
/// - de/dt = (1/h)(p sin f a_r + ((p + r) cos f + r e) a_θ)
/// - di/dt = (r cos θ / h) a_h (eq 15)
/// - dΩ/dt = r sin θ a_h / (h sin i)
/// - dω/dt = (−p cos f a_r + (p + r) sin f a_θ)/(h e) − r sin θ cos i a_h / (h sin i)
/// - df/dt = h/r² + (p cos f a_r − (p + r) sin f a_θ)/(h e)
/// - dM/dt = n + (b/(a h e))((p cos f − 2 r e) a_r − (p + r) sin f a_θ), b = a√(1 − e²)
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `mu_m3_s2` (not > 0), `a_rth` (not finite or above [`check::MAX_ACCELERATION_M_S2`]), `e`
/// (not an ellipse: the rates are those of bound orbits) or an element out of range (see
/// [`Keplerian::new`]).
pub fn keplerian_rates_rth(el: &Keplerian, mu: f64, a_rth: &Vec3) -> Result<KeplerianRates> {
    check::mu(mu)?;
    check::acceleration("a_rth", a_rth)?;
    Ok(GaussFrame::new(el, mu)?.rates_rth(a_rth))
}

/// What [`keplerian_rates_rth`] computes from the orbit alone, once for several
/// accelerations (the rates are linear in it: [`crate::guidance::attitude::GaussRows`] asks
/// for three). [`GaussFrame::rates_rth`] gives [`keplerian_rates_rth`]'s rates to the bit.
#[derive(Debug, Clone, Copy)]
pub(crate) struct GaussFrame {
    a: f64,
    e: f64,
    p: f64,
    h: f64,
    sf: f64,
    cf: f64,
    r: f64,
    sth: f64,
    cth: f64,
    si: f64,
    ci: f64,
    equatorial: bool,
    circular: bool,
    n: f64,
    b: f64,
}

impl GaussFrame {
    /// The frame of `el` about `mu` (m³/s²).
    ///
    /// # Errors
    /// As [`keplerian_rates_rth`] for `mu_m3_s2` and the elements.
    pub(crate) fn new(el: &Keplerian, mu: f64) -> Result<Self> {
        check::mu(mu)?;
        let el = el.validated()?;
        if el.e >= 1.0 {
            return Err(SailError::invalid("e", "an elliptic orbit (e < 1)", el.e));
        }
        let (a, e) = (el.a_m, el.e);
        let p = el.semi_latus_rectum_m();
        let h = (mu * p).sqrt();
        let (sf, cf) = el.true_anomaly_rad.sin_cos();
        let r = p / (1.0 + e * cf);
        let th = el.argument_of_latitude_rad();
        let (sth, cth) = th.sin_cos();
        let (si, ci) = el.i_rad.sin_cos();
        Ok(GaussFrame {
            a,
            e,
            p,
            h,
            sf,
            cf,
            r,
            sth,
            cth,
            si,
            ci,
            equatorial: si < DEGENERATE,
            circular: e < DEGENERATE,
            n: (mu / (a * a * a)).sqrt(),
            b: a * (1.0 - e * e).sqrt(),
        })
    }

    /// The rates for `a_rth` (m/s², r,θ,h; not checked).
    pub(crate) fn rates_rth(&self, a_rth: &Vec3) -> KeplerianRates {
        let (ar, at, ah) = (a_rth.x, a_rth.y, a_rth.z);
        let GaussFrame {
            a,
            e,
            p,
            h,
            sf,
            cf,
            r,
            sth,
            cth,
            si,
            ci,
            equatorial,
            circular,
            n,
            b,
        } = *self;
        let node = (!equatorial).then(|| r * sth * ah / (h * si));
        let peri_in_plane = (-p * cf * ar + (p + r) * sf * at) / (h * e);
        let argp = match (circular, node) {
            (false, Some(nd)) => Some(peri_in_plane - nd * ci),
            _ => None,
        };
        let f_rate = (!circular).then(|| h / (r * r) + (p * cf * ar - (p + r) * sf * at) / (h * e));
        let m_rate = (!circular)
            .then(|| n + b / (a * h * e) * ((p * cf - 2.0 * r * e) * ar - (p + r) * sf * at));
        // θ̇ = h/r² − r sin θ cos i a_h / (h sin i): the in-plane 1/e terms of ω̇ and ḟ cancel.
        let theta_rate = node.map(|nd| h / (r * r) - nd * ci);
        KeplerianRates {
            a: 2.0 * a * a / h * (e * sf * ar + p / r * at),
            e: (p * sf * ar + ((p + r) * cf + r * e) * at) / h,
            i: r * cth / h * ah,
            raan: node,
            argp,
            true_anomaly: f_rate,
            mean_anomaly: m_rate,
            argument_of_latitude: theta_rate,
        }
    }
}

/// Classical element rates for an acceleration given in t,n,h (converted with
/// [`rth_from_tnh_on`]).
/// In this frame da/dt = 2a²v a_t / μ (eq 17) and di/dt = (r cos θ / h) a_h (eq 15).
///
/// # Errors
/// As [`keplerian_rates_rth`], naming `a_tnh`.
pub fn keplerian_rates_tnh(el: &Keplerian, mu: f64, a_tnh: &Vec3) -> Result<KeplerianRates> {
    check::acceleration("a_tnh", a_tnh)?;
    keplerian_rates_rth(el, mu, &rth_from_tnh_on(el, a_tnh))
}

/// Modified-equinoctial element rates (Walker, Ireland & Owens 1985) for `a_rth` (r,θ,h).
/// With w = 1 + f cos L + g sin L, s² = 1 + h² + k², q = √(p/μ):
/// ṗ = 2p q a_θ / w; ḟ = q[a_r sin L + ((w + 1) cos L + f) a_θ / w − (h sin L − k cos L) g a_h / w];
/// ġ = q[−a_r cos L + ((w + 1) sin L + g) a_θ / w + (h sin L − k cos L) f a_h / w];
/// ḣ = q s² cos L a_h / (2w); k̇ = q s² sin L a_h / (2w);
/// L̇ = √(μp)(w/p)² + q (h sin L − k cos L) a_h / w. Regular at e = 0 and i = 0.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `mu_m3_s2` or `p_m` (not > 0) or `a_rth` (not
/// finite or above [`check::MAX_ACCELERATION_M_S2`]).
pub fn equinoctial_rates(el: &Equinoctial, mu: f64, a_rth: &Vec3) -> Result<EquinoctialRates> {
    check::mu(mu)?;
    check::positive("p_m", el.p_m, "m")?;
    check::acceleration("a_rth", a_rth)?;
    let (ar, at, ah) = (a_rth.x, a_rth.y, a_rth.z);
    let Equinoctial {
        p_m: p,
        f,
        g,
        h,
        k,
        l_rad: l,
    } = *el;
    let (sl, cl) = l.sin_cos();
    let w = 1.0 + f * cl + g * sl;
    let s2 = 1.0 + h * h + k * k;
    let q = (p / mu).sqrt();
    let z = h * sl - k * cl;
    Ok(EquinoctialRates {
        p: 2.0 * p * q * at / w,
        f: q * (ar * sl + ((w + 1.0) * cl + f) * at / w - z * g * ah / w),
        g: q * (-ar * cl + ((w + 1.0) * sl + g) * at / w + z * f * ah / w),
        h: q * s2 * cl * ah / (2.0 * w),
        k: q * s2 * sl * ah / (2.0 * w),
        l: (mu * p).sqrt() * (w / p).powi(2) + q * z * ah / w,
    })
}

/// The rate of the pericentre radius a(1 − e) (m/s): (1 − e) da/dt − a de/dt, for `a_rth`.
/// The paper (§V) suggests d(a(1 − e))/dt ≥ 0 as the constraint for eccentric orbits.
///
/// # Errors
/// As [`keplerian_rates_rth`].
pub fn perigee_radius_rate(el: &Keplerian, mu: f64, a_rth: &Vec3) -> Result<f64> {
    let r = keplerian_rates_rth(el, mu, a_rth)?;
    Ok((1.0 - el.e) * r.a - el.a_m * r.e)
}
