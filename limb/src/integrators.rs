//! ODE integrators for any system `dx/dt = f(t, x)` with a static state size `S`
//! (the leg's 16 states `[q; qd]`, the quasi-static hand's 22 joint angles, ...).
//!
//! * [`rk4_step`]: the classical fixed-step Runge–Kutta method of order 4 (deterministic,
//!   for real-time loops), and [`rk4_grid`] with [`grid_steps`]: the FMUs' fixed grid, an
//!   interval `h` split into `n = max(1, ceil((h / max_step) (1 - 1e-9)))` equal RK4 steps.
//! * [`Dopri5`]: Dormand–Prince 5(4) (Dormand & Prince 1980; Hairer, Nørsett, Wanner,
//!   *Solving ODEs I*, II.4–II.6) with local error control
//!   `err = rms_i( h (sum_j e_j k_j)_i / (atol + rtol max(|x0_i|, |x1_i|)) ) <= 1`,
//!   step-size update `h <- h min(5, max(0.2, 0.9 err^(-1/5)))`, the FSAL property and its
//!   4th-order continuous extension; it locates sign changes of the system's event
//!   functions ([`OdeSystem::events`], e.g. [`crate::JointWall::contact_function`]) on the
//!   continuous extension by the Illinois (modified regula falsi) method and stops there, so
//!   that a wall contact or a wall break is never stepped over.
//!
//! Both are allocation-free.
use core::fmt;
use nalgebra::SVector;

/// Largest number of event functions a system may declare.
pub const MAX_EVENTS: usize = 64;

/// A first-order ODE system `dx/dt = f(t, x)` with `S` states, optionally with event
/// functions whose sign changes the adaptive integrator locates.
pub trait OdeSystem<const S: usize> {
    /// Writes `f(t, x)` into `dx`. An `Err` (a short reason, e.g. "mass matrix not
    /// positive-definite") aborts the integration with [`IntegrateError::Derivative`].
    fn derivative(
        &mut self,
        t: f64,
        x: &SVector<f64, S>,
        dx: &mut SVector<f64, S>,
    ) -> Result<(), &'static str>;

    /// Number of event functions (at most [`MAX_EVENTS`]); none by default.
    fn event_count(&self) -> usize {
        0
    }

    /// Writes the event functions `g_k(t, x)`, `k < event_count()`, into `g`. An event is a
    /// sign change of some `g_k` (from non-zero to zero or to the other sign).
    fn events(&mut self, t: f64, x: &SVector<f64, S>, g: &mut [f64; MAX_EVENTS]) {
        let _ = (t, x, g);
    }
}

/// Why an integration stopped without result.
#[derive(Clone, Debug, PartialEq)]
pub enum IntegrateError {
    /// The system's derivative failed at time `t`.
    Derivative {
        /// Time of the failed evaluation.
        t: f64,
        /// The system's reason.
        reason: &'static str,
    },
    /// A stage value was not finite (NaN or infinity) at time `t`.
    NotFinite {
        /// Step start time.
        t: f64,
    },
    /// The step size fell below `h_min` at time `t`.
    StepTooSmall {
        /// Time reached.
        t: f64,
        /// Step size that was needed.
        h: f64,
    },
    /// More than `max_steps` steps were needed.
    TooManySteps {
        /// Time reached.
        t: f64,
    },
    /// An option or argument is out of range.
    BadArgument {
        /// Name of the option or argument.
        field: &'static str,
        /// The value given.
        value: f64,
        /// Allowed range in words.
        allowed: &'static str,
    },
}

impl fmt::Display for IntegrateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IntegrateError::Derivative { t, reason } => {
                write!(f, "derivative failed at t = {t}: {reason}")
            }
            IntegrateError::NotFinite { t } => write!(f, "state became NaN or infinite at t = {t}"),
            IntegrateError::StepTooSmall { t, h } => {
                write!(f, "step size {h:e} below h_min at t = {t}")
            }
            IntegrateError::TooManySteps { t } => write!(f, "max_steps exceeded at t = {t}"),
            IntegrateError::BadArgument {
                field,
                value,
                allowed,
            } => write!(f, "{field} = {value} is out of range: must be {allowed}"),
        }
    }
}

impl std::error::Error for IntegrateError {}

fn finite<const S: usize>(x: &SVector<f64, S>) -> bool {
    crate::dynamics::all_finite(x.as_slice())
}

fn eval<const S: usize, Sys: OdeSystem<S>>(
    sys: &mut Sys,
    t: f64,
    x: &SVector<f64, S>,
    dx: &mut SVector<f64, S>,
) -> Result<(), IntegrateError> {
    sys.derivative(t, x, dx)
        .map_err(|reason| IntegrateError::Derivative { t, reason })
}

/// One classical RK4 step of size `h` from `(t, x)`; on success `x` holds the state at
/// `t + h`, on error it is unchanged.
///
/// `k1 = f(t, x)`, `k2 = f(t + h/2, x + h/2 k1)`, `k3 = f(t + h/2, x + h/2 k2)`,
/// `k4 = f(t + h, x + h k3)`, `x <- x + h/6 (k1 + 2 k2 + 2 k3 + k4)`.
///
/// ```
/// use limb::{rk4_step, OdeSystem};
/// use nalgebra::SVector;
/// struct Decay;
/// impl OdeSystem<1> for Decay {
///     fn derivative(&mut self, _t: f64, x: &SVector<f64, 1>, dx: &mut SVector<f64, 1>)
///         -> Result<(), &'static str> { dx[0] = -x[0]; Ok(()) }
/// }
/// let mut x = SVector::<f64, 1>::new(1.0);
/// for i in 0..100 { rk4_step(&mut Decay, i as f64 * 0.01, &mut x, 0.01).unwrap(); }
/// assert!((x[0] - (-1.0f64).exp()).abs() < 1e-10);
/// ```
pub fn rk4_step<const S: usize, Sys: OdeSystem<S>>(
    sys: &mut Sys,
    t: f64,
    x: &mut SVector<f64, S>,
    h: f64,
) -> Result<(), IntegrateError> {
    if !(h.is_finite() && h >= 0.0) {
        return Err(IntegrateError::BadArgument {
            field: "h",
            value: h,
            allowed: ">= 0 and finite",
        });
    }
    let mut k1 = SVector::<f64, S>::zeros();
    let mut k2 = SVector::<f64, S>::zeros();
    let mut k3 = SVector::<f64, S>::zeros();
    let mut k4 = SVector::<f64, S>::zeros();
    eval(sys, t, x, &mut k1)?;
    eval(sys, t + 0.5 * h, &(*x + k1 * (0.5 * h)), &mut k2)?;
    eval(sys, t + 0.5 * h, &(*x + k2 * (0.5 * h)), &mut k3)?;
    eval(sys, t + h, &(*x + k3 * h), &mut k4)?;
    let y = *x + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
    if !finite(&y) {
        return Err(IntegrateError::NotFinite { t });
    }
    *x = y;
    Ok(())
}

/// Most internal steps [`grid_steps`] allows in one interval.
pub const MAX_GRID_STEPS: usize = 10_000_000;

/// Relative tolerance of [`grid_steps`]: a quotient `h / max_step` within this fraction above
/// an integer counts as that integer.
pub const GRID_TOLERANCE: f64 = 1e-9;

/// Number of equal steps of at most `max_step` (up to the relative [`GRID_TOLERANCE`]) that
/// cover an interval of length `h`, the fixed-grid rule of every FMU's integration:
///
/// ```text
/// n = max(1, ceil((h / max_step) (1 - 1e-9)))
/// ```
///
/// The tolerance absorbs the rounding of the quotient, so a step that is a multiple of
/// `max_step` takes exactly that many steps even when it was computed (`(0.1 + 0.2) / 0.1` is
/// `3.0000000000000004`; a master's `t_(k+1) - t_k` carries a relative error of about
/// `1e-16 t / h`), and every internal step `h / n` stays below `max_step (1 + 1e-9)`. A
/// communication step of `m max_step` thus integrates on the grid of `m` steps of `max_step`
/// (equal to rounding). Errors: `h` negative or not finite, `max_step` not positive and
/// finite, or more than
/// [`MAX_GRID_STEPS`] steps.
///
/// ```
/// use limb::grid_steps;
/// assert_eq!(grid_steps(0.01, 0.001), Ok(10));
/// assert_eq!(grid_steps(0.001, 0.001), Ok(1));
/// assert_eq!(grid_steps(0.0015, 0.001), Ok(2));
/// assert_eq!(grid_steps(0.1 + 0.2, 0.1), Ok(3));
/// assert_eq!(grid_steps(0.0, 0.001), Ok(1));
/// assert!(grid_steps(100.0, 1e-6).is_err()); // 1e8 steps
/// ```
pub fn grid_steps(h: f64, max_step: f64) -> Result<usize, IntegrateError> {
    if !(h.is_finite() && h >= 0.0) {
        return Err(IntegrateError::BadArgument {
            field: "h",
            value: h,
            allowed: ">= 0 and finite",
        });
    }
    if !(max_step.is_finite() && max_step > 0.0) {
        return Err(IntegrateError::BadArgument {
            field: "max_step",
            value: max_step,
            allowed: "> 0 and finite",
        });
    }
    let n = (h / max_step * (1.0 - GRID_TOLERANCE)).ceil().max(1.0);
    if n > MAX_GRID_STEPS as f64 {
        return Err(IntegrateError::BadArgument {
            field: "h / max_step",
            value: h / max_step,
            allowed: "at most 1e7 internal steps",
        });
    }
    Ok(n as usize)
}

/// Classical RK4 on a fixed grid: `n` equal steps of `dt = h / n` from `(t, x)`, step `k`
/// starting at `t + k dt` ([`rk4_step`] each), calling `after(sys, x_k)` after each with the
/// state reached (where a model updates what may change only between steps, e.g. its walls).
/// On success `x` holds the state at `t + h`; on error `x` is unchanged (undoing what `after`
/// changed is the caller's).
///
/// Finiteness: [`rk4_step`] refuses any step whose result is not finite
/// ([`IntegrateError::NotFinite`]), so no NaN reaches `after` or `x`; a caller needs no check
/// of its own.
///
/// ```
/// use limb::{grid_steps, rk4_grid, OdeSystem};
/// use nalgebra::SVector;
/// struct Decay;
/// impl OdeSystem<1> for Decay {
///     fn derivative(&mut self, _t: f64, x: &SVector<f64, 1>, dx: &mut SVector<f64, 1>)
///         -> Result<(), &'static str> { dx[0] = -x[0]; Ok(()) }
/// }
/// // One interval of 0.5 on the grid of 1/16 equals eight intervals of 1/16, bit for bit.
/// let mut a = SVector::<f64, 1>::new(1.0);
/// let n = grid_steps(0.5, 0.0625).unwrap();
/// assert_eq!(n, 8);
/// rk4_grid(&mut Decay, 0.0, &mut a, 0.5, n, |_, _| {}).unwrap();
/// let mut b = SVector::<f64, 1>::new(1.0);
/// for k in 0..8 {
///     rk4_grid(&mut Decay, k as f64 * 0.0625, &mut b, 0.0625, 1, |_, _| {}).unwrap();
/// }
/// assert_eq!(a, b);
/// assert!((a[0] - (-0.5f64).exp()).abs() < 1e-7);
/// ```
pub fn rk4_grid<const S: usize, Sys: OdeSystem<S>>(
    sys: &mut Sys,
    t: f64,
    x: &mut SVector<f64, S>,
    h: f64,
    n: usize,
    mut after: impl FnMut(&mut Sys, &SVector<f64, S>),
) -> Result<(), IntegrateError> {
    let n = n.max(1);
    let dt = h / n as f64;
    let mut y = *x;
    for k in 0..n {
        rk4_step(sys, t + k as f64 * dt, &mut y, dt)?;
        after(sys, &y);
    }
    *x = y;
    Ok(())
}

/// Options of [`Dopri5`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dopri5Options {
    /// Relative tolerance (> 0).
    pub rtol: f64,
    /// Absolute tolerance (> 0).
    pub atol: f64,
    /// First step size; 0 chooses one from the initial derivative.
    pub h_init: f64,
    /// Largest step size (> 0, may be `inf`).
    pub h_max: f64,
    /// Smallest step size before giving up (>= 0).
    pub h_min: f64,
    /// Most steps (accepted + rejected) per [`Dopri5::integrate`] call.
    pub max_steps: usize,
    /// Width of the time bracket within which an event is located (> 0, s).
    pub event_tol: f64,
}

impl Default for Dopri5Options {
    fn default() -> Self {
        Dopri5Options {
            rtol: 1e-8,
            atol: 1e-10,
            h_init: 0.0,
            h_max: f64::INFINITY,
            h_min: 0.0,
            max_steps: 1_000_000,
            event_tol: 1e-12,
        }
    }
}

/// An event located by [`Dopri5::integrate`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventHit {
    /// Index `k` of the event function that changed sign.
    pub index: usize,
    /// Time at which the integration stopped: within `event_tol` after the sign change,
    /// on the side where `g_k` has its new sign (or is zero).
    pub t: f64,
    /// `g_k` at the start of the step (its old sign).
    pub before: f64,
    /// `g_k` at the returned state.
    pub after: f64,
}

/// How [`Dopri5::integrate`] ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Dopri5Outcome {
    /// `t_end` was reached.
    Reached,
    /// An event stopped the integration before `t_end`.
    Event(EventHit),
}

/// Adaptive Dormand–Prince 5(4) integrator with event location (module docs).
///
/// ```
/// use limb::{Dopri5, Dopri5Options, Dopri5Outcome, OdeSystem, MAX_EVENTS};
/// use nalgebra::SVector;
/// // A ball falling from 1 m: stop when it reaches the floor.
/// struct Ball;
/// impl OdeSystem<2> for Ball {
///     fn derivative(&mut self, _t: f64, x: &SVector<f64, 2>, dx: &mut SVector<f64, 2>)
///         -> Result<(), &'static str> { dx[0] = x[1]; dx[1] = -9.81; Ok(()) }
///     fn event_count(&self) -> usize { 1 }
///     fn events(&mut self, _t: f64, x: &SVector<f64, 2>, g: &mut [f64; MAX_EVENTS]) {
///         g[0] = x[0];
///     }
/// }
/// let mut dp = Dopri5::new(Dopri5Options::default()).unwrap();
/// let (mut t, mut x) = (0.0, SVector::<f64, 2>::new(1.0, 0.0));
/// let out = dp.integrate(&mut Ball, &mut t, &mut x, 10.0).unwrap();
/// assert!(matches!(out, Dopri5Outcome::Event(e) if e.index == 0));
/// assert!((t - (2.0 / 9.81f64).sqrt()).abs() < 1e-9);
/// ```
#[derive(Clone, Debug)]
pub struct Dopri5 {
    opts: Dopri5Options,
    h_next: f64,
    accepted: u64,
    rejected: u64,
}

// Dormand–Prince 5(4) tableau.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Continuous extension (Hairer's dopri5 `contd5`).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

struct Dense<const S: usize> {
    r1: SVector<f64, S>,
    r2: SVector<f64, S>,
    r3: SVector<f64, S>,
    r4: SVector<f64, S>,
    r5: SVector<f64, S>,
}

impl<const S: usize> Dense<S> {
    fn at(&self, th: f64) -> SVector<f64, S> {
        let th1 = 1.0 - th;
        self.r1 + (self.r2 + (self.r3 + (self.r4 + self.r5 * th1) * th) * th1) * th
    }
}

fn crossed(before: f64, after: f64) -> bool {
    before != 0.0 && (after == 0.0 || (after > 0.0) != (before > 0.0))
}

impl Dopri5 {
    /// Checks the options: `rtol > 0`, `atol > 0`, `h_init >= 0`, `h_max > 0`,
    /// `0 <= h_min <= h_max`, `max_steps >= 1`, `event_tol > 0`.
    pub fn new(opts: Dopri5Options) -> Result<Self, IntegrateError> {
        let bad = |field, value, allowed| {
            Err(IntegrateError::BadArgument {
                field,
                value,
                allowed,
            })
        };
        let o = &opts;
        if !(o.rtol > 0.0 && o.rtol.is_finite()) {
            return bad("rtol", o.rtol, "> 0 and finite");
        }
        if !(o.atol > 0.0 && o.atol.is_finite()) {
            return bad("atol", o.atol, "> 0 and finite");
        }
        if !(o.h_init >= 0.0 && o.h_init.is_finite()) {
            return bad("h_init", o.h_init, ">= 0 and finite");
        }
        if o.h_max.is_nan() || o.h_max <= 0.0 {
            return bad("h_max", o.h_max, "> 0");
        }
        if !(o.h_min >= 0.0 && o.h_min <= o.h_max) {
            return bad("h_min", o.h_min, ">= 0 and <= h_max");
        }
        if o.max_steps == 0 {
            return bad("max_steps", 0.0, ">= 1");
        }
        if !(o.event_tol > 0.0 && o.event_tol.is_finite()) {
            return bad("event_tol", o.event_tol, "> 0 and finite");
        }
        Ok(Dopri5 {
            opts,
            h_next: opts.h_init,
            accepted: 0,
            rejected: 0,
        })
    }

    /// The options.
    pub fn options(&self) -> &Dopri5Options {
        &self.opts
    }

    /// Accepted steps since creation.
    pub fn accepted_steps(&self) -> u64 {
        self.accepted
    }

    /// Rejected steps since creation.
    pub fn rejected_steps(&self) -> u64 {
        self.rejected
    }

    /// Forgets the step size carried over from the last call (after a discontinuity).
    pub fn reset_step_size(&mut self) {
        self.h_next = self.opts.h_init;
    }

    /// Integrates from `(*t, *x)` towards `t_end >= *t`. Stops at `t_end`
    /// ([`Dopri5Outcome::Reached`], `*t == t_end` exactly) or at the first located sign change
    /// of an event function ([`Dopri5Outcome::Event`]); `*t` and `*x` then hold the state
    /// reached. On error they hold the last accepted state.
    pub fn integrate<const S: usize, Sys: OdeSystem<S>>(
        &mut self,
        sys: &mut Sys,
        t: &mut f64,
        x: &mut SVector<f64, S>,
        t_end: f64,
    ) -> Result<Dopri5Outcome, IntegrateError> {
        if !(t_end >= *t && t_end.is_finite()) {
            return Err(IntegrateError::BadArgument {
                field: "t_end",
                value: t_end,
                allowed: ">= t and finite",
            });
        }
        if !finite(x) {
            return Err(IntegrateError::NotFinite { t: *t });
        }
        if t_end == *t {
            return Ok(Dopri5Outcome::Reached);
        }
        let o = self.opts;
        let ne = sys.event_count().min(MAX_EVENTS);
        let mut g0 = [0.0; MAX_EVENTS];
        let mut g1 = [0.0; MAX_EVENTS];
        if ne > 0 {
            sys.events(*t, x, &mut g0);
        }
        let mut k1 = SVector::<f64, S>::zeros();
        let mut k2 = SVector::<f64, S>::zeros();
        let mut k3 = SVector::<f64, S>::zeros();
        let mut k4 = SVector::<f64, S>::zeros();
        let mut k5 = SVector::<f64, S>::zeros();
        let mut k6 = SVector::<f64, S>::zeros();
        let mut k7 = SVector::<f64, S>::zeros();
        eval(sys, *t, x, &mut k1)?;
        let mut h = self.h_next;
        if h <= 0.0 {
            // Hairer's first guess: h = 0.01 |x| / |f| in the error norm.
            let mut d0 = 0.0;
            let mut d1 = 0.0;
            for i in 0..S {
                let sc = o.atol + o.rtol * x[i].abs();
                d0 += (x[i] / sc).powi(2);
                d1 += (k1[i] / sc).powi(2);
            }
            h = if d0 < 1e-10 || d1 < 1e-10 {
                1e-6
            } else {
                0.01 * (d0 / d1).sqrt()
            };
        }
        let mut steps = 0usize;
        loop {
            if steps >= o.max_steps {
                self.h_next = h;
                return Err(IntegrateError::TooManySteps { t: *t });
            }
            steps += 1;
            h = h.min(o.h_max);
            let remaining = t_end - *t;
            let last = h >= remaining;
            let hs = if last { remaining } else { h };
            if !last && hs < o.h_min {
                return Err(IntegrateError::StepTooSmall { t: *t, h: hs });
            }
            let t0 = *t;
            let y0 = *x;
            eval(sys, t0 + C2 * hs, &(y0 + k1 * (A21 * hs)), &mut k2)?;
            eval(
                sys,
                t0 + C3 * hs,
                &(y0 + (k1 * A31 + k2 * A32) * hs),
                &mut k3,
            )?;
            eval(
                sys,
                t0 + C4 * hs,
                &(y0 + (k1 * A41 + k2 * A42 + k3 * A43) * hs),
                &mut k4,
            )?;
            eval(
                sys,
                t0 + C5 * hs,
                &(y0 + (k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * hs),
                &mut k5,
            )?;
            eval(
                sys,
                t0 + hs,
                &(y0 + (k1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * hs),
                &mut k6,
            )?;
            let y1 = y0 + (k1 * A71 + k3 * A73 + k4 * A74 + k5 * A75 + k6 * A76) * hs;
            let t1 = if last { t_end } else { t0 + hs };
            eval(sys, t1, &y1, &mut k7)?;
            let e = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * hs;
            let mut err = 0.0;
            for i in 0..S {
                let sc = o.atol + o.rtol * y0[i].abs().max(y1[i].abs());
                err += (e[i] / sc).powi(2);
            }
            err = (err / S.max(1) as f64).sqrt();
            if !err.is_finite() || !finite(&y1) {
                self.rejected += 1;
                h = hs * 0.2;
                if h < o.h_min || h == 0.0 {
                    return Err(IntegrateError::NotFinite { t: t0 });
                }
                continue;
            }
            let fac = if err == 0.0 {
                5.0
            } else {
                (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
            };
            if err > 1.0 {
                self.rejected += 1;
                h = hs * fac.min(1.0);
                continue;
            }
            self.accepted += 1;
            // Events on the accepted step.
            if ne > 0 {
                sys.events(t1, &y1, &mut g1);
                if (0..ne).any(|k| crossed(g0[k], g1[k])) {
                    let dense = Dense {
                        r1: y0,
                        r2: y1 - y0,
                        r3: k1 * hs - (y1 - y0),
                        r4: (y1 - y0) - k7 * hs - (k1 * hs - (y1 - y0)),
                        r5: (k1 * D1 + k3 * D3 + k4 * D4 + k5 * D5 + k6 * D6 + k7 * D7) * hs,
                    };
                    let mut best: Option<(usize, f64)> = None;
                    for k in 0..ne {
                        if !crossed(g0[k], g1[k]) {
                            continue;
                        }
                        let th = locate(sys, &dense, t0, hs, k, g0[k], g1[k], o.event_tol, ne);
                        if best.is_none_or(|(_, b)| th < b) {
                            best = Some((k, th));
                        }
                    }
                    let (k, th) = best.expect("a crossing was found above");
                    let (te, ye) = if th >= 1.0 {
                        (t1, y1)
                    } else {
                        (t0 + th * hs, dense.at(th))
                    };
                    let mut ge = [0.0; MAX_EVENTS];
                    sys.events(te, &ye, &mut ge);
                    *t = te;
                    *x = ye;
                    self.h_next = h;
                    return Ok(Dopri5Outcome::Event(EventHit {
                        index: k,
                        t: te,
                        before: g0[k],
                        after: ge[k],
                    }));
                }
                g0 = g1;
            }
            *t = t1;
            *x = y1;
            k1 = k7;
            if last {
                // Keep the step size the controller wanted, not the shortened last one.
                self.h_next = if hs < h { h } else { hs * fac };
                return Ok(Dopri5Outcome::Reached);
            }
            h = hs * fac;
        }
    }
}

/// Illinois iteration on the continuous extension for the sign change of `g_k` within the
/// step; returns theta in (0, 1] on the new-sign side, within `tol / h` of the root.
#[allow(clippy::too_many_arguments)]
fn locate<const S: usize, Sys: OdeSystem<S>>(
    sys: &mut Sys,
    dense: &Dense<S>,
    t0: f64,
    h: f64,
    k: usize,
    g_lo0: f64,
    g_hi0: f64,
    tol: f64,
    _ne: usize,
) -> f64 {
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    let (mut glo, mut ghi) = (g_lo0, g_hi0);
    let mut side = 0i8;
    let mut g = [0.0; MAX_EVENTS];
    for _ in 0..200 {
        if (hi - lo) * h <= tol {
            break;
        }
        let mut th = if ghi == glo {
            0.5 * (lo + hi)
        } else {
            hi - ghi * (hi - lo) / (ghi - glo)
        };
        // Keep the trial strictly inside, at a useful distance from the ends.
        let w = hi - lo;
        let margin = (0.5 * tol / h).min(0.25 * w);
        if !(th > lo + margin && th < hi - margin) {
            th = 0.5 * (lo + hi);
        }
        let y = dense.at(th);
        sys.events(t0 + th * h, &y, &mut g);
        let gm = g[k];
        if crossed(g_lo0, gm) {
            hi = th;
            ghi = gm;
            if side == 1 {
                glo *= 0.5;
            }
            side = 1;
        } else {
            lo = th;
            glo = gm;
            if side == -1 {
                ghi *= 0.5;
            }
            side = -1;
        }
    }
    hi
}

#[cfg(test)]
mod grid_tests {
    use super::*;

    /// The rule agrees with the two it replaced (Leg.fmu's `ceil(h / max_step - 1e-9)` and
    /// Hand.fmu's `ceil(h / max_step (1 - 1e-12))`, both at least 1) on every pair of
    /// communication step and internal step the tests, scripts and defaults use, and on
    /// masters' steps computed as `t_(k+1) - t_k`.
    #[test]
    fn grid_steps_match_the_rules_they_replace_on_the_steps_in_use() {
        let leg = |h: f64, m: f64| (h / m - 1e-9).ceil().max(1.0) as usize;
        let hand = |h: f64, m: f64| (h / m * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        let steps = [
            1e-5, 1e-4, 2e-4, 2.5e-4, 5e-4, 1e-3, 1.5e-3, 2e-3, 2.5e-3, 3e-3, 5e-3, 0.01, 0.02,
            0.025, 0.05, 0.1, 0.2, 0.25, 0.3, 0.5, 1.0, 2.0, 5.0,
        ];
        let max_steps = [1e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 0.01, 0.1];
        let mut compared = 0;
        for &m in &max_steps {
            for &h in &steps {
                let n = grid_steps(h, m).unwrap();
                assert_eq!(n, leg(h, m), "h = {h}, max_step = {m}");
                assert_eq!(n, hand(h, m), "h = {h}, max_step = {m}");
                compared += 1;
            }
            // A master stepping 1 ms or 10 ms by time differences over 100 s: Leg's rule holds
            // (Hand's 1e-12 took an extra substep for many of these; the new rule does not).
            for h0 in [1e-3, 1e-2] {
                for k in [1u32, 7, 999, 12345, 99_999] {
                    let t0 = f64::from(k) * h0;
                    let h = (f64::from(k) + 1.0) * h0 - t0;
                    if h / m > 1e6 {
                        continue;
                    }
                    assert_eq!(
                        grid_steps(h, m).unwrap(),
                        leg(h, m),
                        "h = {h:e}, max_step = {m}"
                    );
                    compared += 1;
                }
            }
        }
        assert!(compared > 250);
        assert!(grid_steps(f64::NAN, 1e-3).is_err());
        assert!(grid_steps(1e-3, 0.0).is_err());
        assert_eq!(grid_steps(0.1, 1e-8), Ok(10_000_000));
        assert!(grid_steps(0.1000001, 1e-8).is_err());
    }
}
