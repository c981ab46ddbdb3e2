//! Passive joint models: the spring-damper that holds a joint near its relaxed angle, and the
//! one-sided, breakable joint-limit wall (section II-A of the paper).
//!
//! # Spring-damper
//!
//! `tau = -k (q - q_rest) - d qd`, with the damping usually given as a fraction `zeta` of the
//! critical damping of the joint alone: `d = zeta * 2 sqrt(k M_ii)` ([`damping_from_ratio`];
//! the paper uses `zeta = 0.06`, "6 % of the critical damping").
//!
//! # Joint-limit wall
//!
//! Beyond a limit the wall acts as a spring-damper on the penetration `x`, and not at all
//! inside the range of motion (unilateral). It only ever pushes the joint back into its range
//! (a wall never pulls):
//!
//! ```text
//! q > upper:  x = q - upper,  tau = min(0, -K x - B qd)
//! q < lower:  x = q - lower,  tau = max(0, -K x - B qd)
//! otherwise:  tau = 0
//! ```
//!
//! The damping is a fraction `zeta` (1 = critical) of the critical damping of the joint's
//! *effective* inertia: `B = zeta 2 sqrt(K m_eff)`, `m_eff = 1 / (M^-1)_ii`, the inertia the
//! wall feels when every other joint is free ([`crate::effective_inertia`]); it changes with
//! the pose, so callers pass it to [`JointWall::torque`] at every evaluation. (`M_ii`, the
//! inertia with every other joint locked, overstates it: at the leg's relaxed pose by a
//! factor of 3.4 for hip flexion and 3.6 for the knee, which overdamped those walls.)
//!
//! Because the torque is clipped so that it never pulls, a critically damped wall lets go
//! while the joint still moves out at `e^-2 = 0.135` of its impact speed (the restitution of
//! a clipped critically damped contact); a pulling wall would hold the joint at the limit but
//! is not what a joint's end stop does.
//!
//! Damping for no overshoot of the unclipped wall with effective inertia `m`:
//!
//! * continuous time (adaptive integration with event location): critical damping
//!   `B = 2 sqrt(K m)` ([`wall_damping_critical`]);
//! * discrete time, sample time `T`, torque held over the step (a real-time loop): the fastest
//!   decay without overshoot is a double real pole at `z = 1 - omega_n T`,
//!   `omega_n = sqrt(K / m)`, which gives `B* = 2 sqrt(K m) - K T / 2`
//!   (`zeta* = 1 - omega_n T / 4`, [`wall_damping_discrete`]). This formula was derived for
//!   this project and checked by simulation (see the tests); the paper's reference \[10\]
//!   (Hulin et al.) could not be consulted to confirm it.
//!
//! # Breaking
//!
//! The paper's wall "is deactivated" when the joint's maximum torque is exceeded (section
//! II-A). We judge that on the **elastic** wall torque `K |x|`, the load the joint's passive
//! structures (ligaments, capsule, bone contact) carry at the penetration `x`, not on the
//! damping term: `B qd` is largest at the instant of impact, when the joint has not yet been
//! deformed at all, and with `B` of a whole leg it exceeds any injury threshold at ordinary
//! speeds (the damping term alone reached the hip's 200 N·m at 1.4 rad/s). So a wall breaks
//! when `K |x| > break_torque` ([`JointWall::update`], [`JointWall::break_function`]), and the
//! break is reported once.
//!
//! # The broken joint
//!
//! A broken joint is still a joint: the torn ligaments and capsule no longer stop it at its
//! range of motion, but bone meets bone further on, and the torn tissue still resists motion.
//! From the break on, the wall acts at the **end stops** `end_lower`, `end_upper` (wider than
//! the range; the same stiffness and damping law, and it does not break again), and a
//! **residual damping** `tau = -c qd` acts everywhere ([`JointWall::with_broken_joint`],
//! [`JointWall::residual_torque`]). By default the end stops are at infinity and `c = 0`: the
//! broken joint is free.
use crate::chain::JointLimits;
use core::fmt;

/// A model parameter outside its allowed range.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// Name of the parameter (e.g. `"stiffness"`).
    pub field: &'static str,
    /// The value given.
    pub value: f64,
    /// The allowed range, in words (e.g. `"> 0 and finite"`).
    pub allowed: &'static str,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} = {} is out of range: must be {}",
            self.field, self.value, self.allowed
        )
    }
}

impl std::error::Error for ParamError {}

pub(crate) fn check(
    field: &'static str,
    value: f64,
    allowed: &'static str,
    ok: bool,
) -> Result<f64, ParamError> {
    if ok && !value.is_nan() {
        Ok(value)
    } else {
        Err(ParamError {
            field,
            value,
            allowed,
        })
    }
}

pub(crate) fn positive(field: &'static str, v: f64) -> Result<f64, ParamError> {
    check(field, v, "> 0 and finite", v > 0.0 && v.is_finite())
}

pub(crate) fn non_negative(field: &'static str, v: f64) -> Result<f64, ParamError> {
    check(field, v, ">= 0 and finite", v >= 0.0 && v.is_finite())
}

/// Damping from a fraction of critical damping: `d = zeta * 2 sqrt(k m)`.
///
/// `zeta >= 0`, `stiffness >= 0`, `inertia > 0` (the joint's diagonal mass-matrix entry
/// `M_ii`, kg·m²), all finite.
///
/// ```
/// let d = limb::damping_from_ratio(0.06, 15.0, 0.5).unwrap();
/// assert!((d - 0.06 * 2.0 * (15.0_f64 * 0.5).sqrt()).abs() < 1e-15);
/// assert!(limb::damping_from_ratio(-0.1, 15.0, 0.5).is_err());
/// ```
pub fn damping_from_ratio(zeta: f64, stiffness: f64, inertia: f64) -> Result<f64, ParamError> {
    non_negative("zeta", zeta)?;
    non_negative("stiffness", stiffness)?;
    positive("inertia", inertia)?;
    Ok(zeta * 2.0 * (stiffness * inertia).sqrt())
}

/// Critical damping of a wall of stiffness `K` against an effective inertia `m`:
/// `B = 2 sqrt(K m)` (no rebound in continuous time).
pub fn wall_damping_critical(stiffness: f64, inertia: f64) -> Result<f64, ParamError> {
    positive("stiffness", stiffness)?;
    positive("inertia", inertia)?;
    Ok(2.0 * (stiffness * inertia).sqrt())
}

/// Discrete-time optimal wall damping for sample time `T` (torque held over the step):
/// `B* = 2 sqrt(K m) - K T / 2`, the fastest decay without overshoot (double real pole at
/// `z = 1 - omega_n T`).
///
/// Needs `omega_n T < 4` (`omega_n = sqrt(K/m)`), else `B*` would not be positive and no
/// damping gives an overshoot-free sampled wall: that case is an error naming
/// `sample_time`.
///
/// ```
/// let b = limb::wall_damping_discrete(1000.0, 0.1, 1e-3).unwrap();
/// assert!((b - (2.0 * (100.0_f64).sqrt() - 0.5)).abs() < 1e-12);
/// assert!(limb::wall_damping_discrete(1e6, 0.01, 0.01).is_err());
/// ```
pub fn wall_damping_discrete(
    stiffness: f64,
    inertia: f64,
    sample_time: f64,
) -> Result<f64, ParamError> {
    positive("stiffness", stiffness)?;
    positive("inertia", inertia)?;
    positive("sample_time", sample_time)?;
    let wn = (stiffness / inertia).sqrt();
    check(
        "sample_time",
        sample_time,
        "< 4 / sqrt(stiffness / inertia)",
        wn * sample_time < 4.0,
    )?;
    Ok(2.0 * (stiffness * inertia).sqrt() - stiffness * sample_time / 2.0)
}

/// Passive spring-damper about a rest angle: `tau = -k (q - q_rest) - d qd`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringDamper {
    /// Stiffness k (N·m/rad), >= 0.
    pub stiffness: f64,
    /// Damping d (N·m·s/rad), >= 0.
    pub damping: f64,
    /// Rest angle (rad).
    pub rest_angle: f64,
}

impl SpringDamper {
    /// Checked constructor: `stiffness >= 0`, `damping >= 0`, `rest_angle` finite.
    pub fn new(stiffness: f64, damping: f64, rest_angle: f64) -> Result<Self, ParamError> {
        non_negative("stiffness", stiffness)?;
        non_negative("damping", damping)?;
        check("rest_angle", rest_angle, "finite", rest_angle.is_finite())?;
        Ok(SpringDamper {
            stiffness,
            damping,
            rest_angle,
        })
    }

    /// Damping as a fraction `zeta` of the critical damping `2 sqrt(k M_ii)`.
    ///
    /// ```
    /// let s = limb::SpringDamper::with_damping_ratio(15.0, 0.06, 0.4, 0.0).unwrap();
    /// assert!((s.torque(0.1, 0.0) + 1.5).abs() < 1e-15);
    /// ```
    pub fn with_damping_ratio(
        stiffness: f64,
        zeta: f64,
        inertia: f64,
        rest_angle: f64,
    ) -> Result<Self, ParamError> {
        let d = damping_from_ratio(zeta, stiffness, inertia)?;
        SpringDamper::new(stiffness, d, rest_angle)
    }

    /// Torque `-k (q - q_rest) - d qd` (N·m).
    #[inline]
    pub fn torque(&self, q: f64, qd: f64) -> f64 {
        -self.stiffness * (q - self.rest_angle) - self.damping * qd
    }

    /// Potential energy of the spring `1/2 k (q - q_rest)²` (J).
    pub fn energy(&self, q: f64) -> f64 {
        0.5 * self.stiffness * (q - self.rest_angle).powi(2)
    }
}

/// Result of one [`JointWall::update`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallOutput {
    /// Elastic wall torque `-K x` (N·m) the break was judged on; zero inside the range (once
    /// broken, that of the end stops).
    pub elastic_torque: f64,
    /// `true` while the joint is beyond a limit (once broken, beyond an end stop).
    pub in_contact: bool,
    /// `true` exactly on the update in which the wall broke.
    pub broke: bool,
}

/// One-sided spring-damper walls at both ends of a joint's range, breakable (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointWall {
    /// Lower limit (rad).
    pub lower: f64,
    /// Upper limit (rad).
    pub upper: f64,
    /// Wall stiffness K (N·m/rad).
    pub stiffness: f64,
    /// Wall damping as a fraction of critical damping of the effective inertia (1 = critical).
    pub damping_ratio: f64,
    /// Break threshold (N·m): the wall breaks when its elastic torque `K |x|` exceeds it;
    /// `+inf` never.
    pub break_torque: f64,
    /// Lower end stop of the broken joint (rad, `<= lower`; may be `-inf`).
    pub end_lower: f64,
    /// Upper end stop of the broken joint (rad, `>= upper`; may be `+inf`).
    pub end_upper: f64,
    /// Residual damping of the broken joint (N·m·s/rad, >= 0).
    pub broken_damping: f64,
    broken: bool,
}

impl JointWall {
    /// Checked constructor: `lower <= upper` (either may be infinite), `stiffness > 0`,
    /// `damping_ratio >= 0` and finite, `break_torque > 0` (may be `+inf`).
    pub fn new(
        lower: f64,
        upper: f64,
        stiffness: f64,
        damping_ratio: f64,
        break_torque: f64,
    ) -> Result<Self, ParamError> {
        check("lower", lower, "not NaN", !lower.is_nan())?;
        check("upper", upper, ">= lower", upper >= lower)?;
        positive("stiffness", stiffness)?;
        non_negative("damping_ratio", damping_ratio)?;
        check("break_torque", break_torque, "> 0", break_torque > 0.0)?;
        Ok(JointWall {
            lower,
            upper,
            stiffness,
            damping_ratio,
            break_torque,
            end_lower: f64::NEG_INFINITY,
            end_upper: f64::INFINITY,
            broken_damping: 0.0,
            broken: false,
        })
    }

    /// What holds the joint once the wall has broken (module docs): end stops at
    /// `end_lower <= lower` and `end_upper >= upper` (either may be infinite) and a residual
    /// damping `broken_damping >= 0` (N·m·s/rad, finite).
    ///
    /// ```
    /// let w = limb::JointWall::new(-1.0, 1.0, 100.0, 1.0, 5.0).unwrap()
    ///     .with_broken_joint(-1.5, 1.5, 0.2).unwrap();
    /// assert!(limb::JointWall::new(-1.0, 1.0, 100.0, 1.0, 5.0).unwrap()
    ///     .with_broken_joint(-0.5, 1.5, 0.2).is_err()); // inside the range
    /// # let _ = w;
    /// ```
    pub fn with_broken_joint(
        mut self,
        end_lower: f64,
        end_upper: f64,
        broken_damping: f64,
    ) -> Result<Self, ParamError> {
        check("end_lower", end_lower, "<= lower", end_lower <= self.lower)?;
        check("end_upper", end_upper, ">= upper", end_upper >= self.upper)?;
        non_negative("broken_damping", broken_damping)?;
        self.end_lower = end_lower;
        self.end_upper = end_upper;
        self.broken_damping = broken_damping;
        Ok(self)
    }

    /// The limits the wall acts at: the range `(lower, upper)` while it stands, the end stops
    /// `(end_lower, end_upper)` once broken.
    #[inline]
    pub fn limits(&self) -> (f64, f64) {
        if self.broken {
            (self.end_lower, self.end_upper)
        } else {
            (self.lower, self.upper)
        }
    }

    /// A wall at a joint's limits, breaking at the joint's `max_torque`.
    pub fn from_limits(
        limits: &JointLimits,
        stiffness: f64,
        damping_ratio: f64,
    ) -> Result<Self, ParamError> {
        JointWall::new(
            limits.lower,
            limits.upper,
            stiffness,
            damping_ratio,
            limits.max_torque,
        )
    }

    /// Penetration beyond the limits the wall acts at ([`JointWall::limits`]; rad): `q -
    /// upper` above, `q - lower` (negative) below, zero inside.
    #[inline]
    pub fn penetration(&self, q: f64) -> f64 {
        let (lower, upper) = self.limits();
        if q > upper {
            q - upper
        } else if q < lower {
            q - lower
        } else {
            0.0
        }
    }

    /// Signed distance to the nearer limit, `min(q - lower, upper - q)`: positive inside the
    /// range, zero at contact, negative beyond. Use it as an integrator event function
    /// ([`crate::OdeSystem::events`]) so that contact is located exactly.
    #[inline]
    pub fn contact_function(&self, q: f64) -> f64 {
        let (lower, upper) = self.limits();
        (q - lower).min(upper - q)
    }

    /// Damping `B = zeta 2 sqrt(K m)` for the effective inertia `m` (kg·m²; a non-positive or
    /// NaN `m` gives 0).
    #[inline]
    pub fn damping(&self, inertia: f64) -> f64 {
        if inertia > 0.0 {
            self.damping_ratio * 2.0 * (self.stiffness * inertia).sqrt()
        } else {
            0.0
        }
    }

    /// Elastic wall torque `-K x` (zero inside the range; once broken, that of the end stops).
    #[inline]
    pub fn elastic_torque(&self, q: f64) -> f64 {
        -self.stiffness * self.penetration(q)
    }

    /// Residual damping torque of the broken joint, `-broken_damping qd` (zero while the wall
    /// stands).
    #[inline]
    pub fn residual_torque(&self, qd: f64) -> f64 {
        if self.broken {
            -self.broken_damping * qd
        } else {
            0.0
        }
    }

    /// Wall torque at `(q, qd)` against the effective inertia `inertia` (`1 / (M^-1)_ii`),
    /// without changing state: `-K x - B qd`, clipped so that it only pushes back into the
    /// range; zero inside the range (once broken: the end stops', without the residual
    /// damping, [`JointWall::residual_torque`]). The pure function to use inside an ODE
    /// right-hand side.
    ///
    /// ```
    /// let w = limb::JointWall::new(-1.0, 1.0, 100.0, 1.0, 50.0).unwrap();
    /// let b = 2.0 * (100.0_f64 * 0.25).sqrt();
    /// assert!((w.torque(1.01, 0.5, 0.25) - (-1.0 - b * 0.5)).abs() < 1e-12); // pushes back
    /// assert_eq!(w.torque(1.01, -1.0, 0.25), 0.0); // leaving fast: would pull, so zero
    /// assert_eq!(w.torque(0.5, 3.0, 0.25), 0.0);   // inside the range
    /// ```
    #[inline]
    pub fn torque(&self, q: f64, qd: f64, inertia: f64) -> f64 {
        let x = self.penetration(q);
        if x == 0.0 {
            return 0.0;
        }
        let tau = -self.stiffness * x - self.damping(inertia) * qd;
        if x > 0.0 {
            tau.min(0.0)
        } else {
            tau.max(0.0)
        }
    }

    /// Margin to breaking, `break_torque - K |x|`: crosses zero when the wall breaks (an event
    /// function for the adaptive integrator). Continuous in time, since it depends on `q` only.
    /// `+inf` once broken (the end stops do not break).
    #[inline]
    pub fn break_function(&self, q: f64) -> f64 {
        if self.broken {
            f64::INFINITY
        } else {
            self.break_torque - self.elastic_torque(q).abs()
        }
    }

    /// Evaluates the wall at `q` and breaks it if its elastic torque `K |x|` exceeds
    /// `break_torque` (then `broke` is `true`, once, and the joint is held by its end stops
    /// from then on).
    ///
    /// ```
    /// let mut w = limb::JointWall::new(-1.0, 1.0, 100.0, 1.0, 5.0).unwrap()
    ///     .with_broken_joint(-1.5, 1.5, 0.2).unwrap();
    /// let held = w.update(1.04); // 4 N·m: holds
    /// assert!((held.elastic_torque + 4.0).abs() < 1e-9 && held.in_contact && !held.broke);
    /// let out = w.update(1.06); // 6 N·m > 5 N·m: breaks
    /// assert!(out.broke && out.elastic_torque == 0.0 && !out.in_contact && w.is_broken());
    /// assert_eq!(w.torque(1.06, 1.0, 1.0), 0.0); // free up to the end stop
    /// assert_eq!(w.residual_torque(1.0), -0.2); // but damped
    /// assert!(!w.update(1.06).broke); // reported once
    /// let stop = w.update(1.6); // against the end stop, which does not break
    /// assert!(stop.in_contact && (stop.elastic_torque + 10.0).abs() < 1e-9 && !stop.broke);
    /// assert!(w.torque(1.6, 1.0, 1.0) < 0.0);
    /// ```
    pub fn update(&mut self, q: f64) -> WallOutput {
        if !self.broken && self.elastic_torque(q).abs() > self.break_torque {
            self.broken = true;
            return WallOutput {
                elastic_torque: self.elastic_torque(q),
                in_contact: self.penetration(q) != 0.0,
                broke: true,
            };
        }
        WallOutput {
            elastic_torque: self.elastic_torque(q),
            in_contact: self.penetration(q) != 0.0,
            broke: false,
        }
    }

    /// `true` once the wall has broken.
    pub fn is_broken(&self) -> bool {
        self.broken
    }

    /// Restores a broken wall (e.g. on a model reset).
    pub fn repair(&mut self) {
        self.broken = false;
    }

    /// Sets the broken flag (e.g. when restoring a saved state).
    pub fn set_broken(&mut self, broken: bool) {
        self.broken = broken;
    }
}
