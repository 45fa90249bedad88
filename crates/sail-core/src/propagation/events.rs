//! Event detection: zero crossings of a user function g(t, y), located on the integrator's
//! dense output by Brent's method, with a direction filter and an optional stop.
//!
//! A crossing is looked for between consecutive accepted steps: g changes sign from the start
//! of a step to its end. Two crossings inside one step cancel and are missed; bound the step
//! with [`super::IntegratorOptions::max_step`] when g can oscillate faster than the solution
//! (an event that is exactly zero at the start of the run is not reported).

use crate::error::{Result, SailError};
use std::fmt;

/// Which sign changes of g count.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Crossing {
    /// g goes from negative to non-negative.
    Rising,
    /// g goes from positive to non-positive.
    Falling,
    /// Either way (the default).
    #[default]
    Either,
}

impl Crossing {
    /// The crossing, if any, from `g0` to `g1` that this filter accepts (returns
    /// [`Crossing::Rising`] or [`Crossing::Falling`]).
    pub fn detect(self, g0: f64, g1: f64) -> Option<Crossing> {
        let rising = g0 < 0.0 && g1 >= 0.0;
        let falling = g0 > 0.0 && g1 <= 0.0;
        match self {
            Crossing::Rising if rising => Some(Crossing::Rising),
            Crossing::Falling if falling => Some(Crossing::Falling),
            Crossing::Either if rising => Some(Crossing::Rising),
            Crossing::Either if falling => Some(Crossing::Falling),
            _ => None,
        }
    }
}

type EventFn = dyn Fn(f64, &[f64]) -> f64 + Send + Sync;

/// A function g(t, y) whose zeros are events.
pub struct Event {
    /// Name for reports and errors.
    pub name: String,
    /// Which crossings count.
    pub direction: Crossing,
    /// Stop the integration at the first crossing that counts.
    pub terminal: bool,
    /// How closely the zero is located in t, s: the larger of this and 4ε|t| (the default,
    /// 0, locates it to machine precision).
    pub tolerance_s: f64,
    g: Box<EventFn>,
}

impl fmt::Debug for Event {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Event")
            .field("name", &self.name)
            .field("direction", &self.direction)
            .field("terminal", &self.terminal)
            .field("tolerance_s", &self.tolerance_s)
            .finish_non_exhaustive()
    }
}

impl Event {
    /// A non-terminal event on both crossing directions of `g(t, y)`.
    pub fn new(
        name: impl Into<String>,
        g: impl Fn(f64, &[f64]) -> f64 + Send + Sync + 'static,
    ) -> Self {
        Event {
            name: name.into(),
            direction: Crossing::Either,
            terminal: false,
            tolerance_s: 0.0,
            g: Box::new(g),
        }
    }

    /// The same event restricted to `direction`.
    pub fn direction(mut self, direction: Crossing) -> Self {
        self.direction = direction;
        self
    }

    /// The same event, stopping the integration.
    pub fn terminal(mut self) -> Self {
        self.terminal = true;
        self
    }

    /// The same event located to `tolerance_s` in t ([`Event::tolerance_s`]; a negative or
    /// NaN value counts as 0). The located state stays on the far side of the zero.
    pub fn tolerance(mut self, tolerance_s: f64) -> Self {
        self.tolerance_s = if tolerance_s > 0.0 { tolerance_s } else { 0.0 };
        self
    }

    /// g(t, y).
    ///
    /// # Errors
    /// [`SailError::Numerical`] naming the event and `t` when g is NaN.
    pub fn value(&self, t: f64, y: &[f64]) -> Result<f64> {
        let g = (self.g)(t, y);
        if g.is_nan() {
            Err(SailError::Numerical {
                what: format!("event `{}`: g(t, y) is NaN at t = {t:e}", self.name),
            })
        } else {
            Ok(g)
        }
    }
}

/// An event that happened.
#[derive(Debug, Clone, PartialEq)]
pub struct EventHit {
    /// Index of the event in the list given to the integrator.
    pub event: usize,
    /// Time of the zero.
    pub t: f64,
    /// State at `t` (from the dense output).
    pub y: Vec<f64>,
    /// [`Crossing::Rising`] or [`Crossing::Falling`].
    pub crossing: Crossing,
    /// The event function at (`t`, `y`): of the sign it crosses to (the zero is located at
    /// the end of its final bracket past it), or exactly zero.
    pub g: f64,
}

/// Apoapsis passages of an orbital state `[r, v]` (m, m/s): r·v goes from positive to negative.
/// (On a state of fewer than 6 components g is NaN, which the integrator reports as an error;
/// the same holds for [`periapsis`] and, below 3 components, [`radius_crossing`].)
pub fn apoapsis() -> Event {
    Event::new("apoapsis", radial_rate).direction(Crossing::Falling)
}

/// Periapsis passages of an orbital state `[r, v]`: r·v goes from negative to positive.
pub fn periapsis() -> Event {
    Event::new("periapsis", radial_rate).direction(Crossing::Rising)
}

/// |r| crossing `radius_m` for an orbital state `[r, v]`: g = |r| − radius, so
/// [`Crossing::Falling`] is "coming closer than". Non-terminal; chain `.terminal()` to stop.
pub fn radius_crossing(name: impl Into<String>, radius_m: f64) -> Event {
    Event::new(name, move |_, y| match y {
        [x, y, z, ..] => (x * x + y * y + z * z).sqrt() - radius_m,
        _ => f64::NAN, // not an orbital state: reported as an error by the integrator
    })
}

fn radial_rate(_t: f64, y: &[f64]) -> f64 {
    match y {
        [x, y, z, vx, vy, vz, ..] => x * vx + y * vy + z * vz,
        _ => f64::NAN, // not an orbital state: reported as an error by the integrator
    }
}

/// Brent's method for a root of `f` in [a, b] with f(a) = fa, f(b) = fb of opposite signs (or
/// one of them zero), to `tol` in t: the end of the final bracket on b's side (where f has
/// fb's sign: just past the crossing, for an event located from a to b), or an exact zero,
/// with f there.
///
/// # Errors
/// Whatever `f` returns.
pub(crate) fn brent(
    mut f: impl FnMut(f64) -> Result<f64>,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    tol: f64,
) -> Result<(f64, f64)> {
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    if fa == 0.0 {
        return Ok((a, fa));
    }
    if fb == 0.0 {
        return Ok((b, fb));
    }
    // the sign the result keeps
    let past = fb > 0.0;
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if fb == 0.0 {
            return Ok((b, fb));
        }
        if xm.abs() <= tol1 {
            return Ok(if (fb > 0.0) == past { (b, fb) } else { (c, fc) });
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            let min1 = 3.0 * xm * q - (tol1 * q).abs();
            let min2 = (e * q).abs();
            if 2.0 * p < min1.min(min2) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = f(b)?;
    }
    Ok(if (fb > 0.0) == past { (b, fb) } else { (c, fc) })
}
