//! The leg exercise device of the paper's Fig. 2, free of FMI: the elastic band with its SMA
//! actuators (SEBS), the ankle lateral actuation (ALAS) and the electroactive polymer band
//! (EAPB): their constant parameters and the geometry of their lines of action.

use crate::model::N;
use limb::{Chain, Eap, FirstOrderLag, SmaHistory, SmaWire, Workspace};
use nalgebra::Vector3;

/// SEBS: an elastic band from a waist anchor (hip base frame) over two guides behind the
/// knee (one on the thigh, link 3, one on the shank, link 4) to a foot anchor, tensioned by
/// SMA actuators.
///
/// The band's path `waist -> thigh guide -> shank guide -> foot` has length `L` (the sum of
/// its three straight pieces) and tension
/// `F = F_sma clamp((L - L_rest) / (L_full - L_rest), 0, 1)`, `F_sma` following the commanded
/// force through the SMA actuator model the parameter `sebs.model` chooses ([`SmaModel`]):
/// the wire model with hysteresis ([`limb::SmaWire`]: wire temperature, Liang–Rogers phase
/// fraction, `F_sma = F_max (1 - xi)`) or the first-order lag (heating while it rises,
/// cooling while it falls). The leg's state slot `I_SEBS` holds the model's continuous
/// state: the wire temperature `T` (K) or `F_sma` itself (N). At the foot the
/// force acts along the last piece; at each guide it is the vector sum of the band on either
/// side (the paper's bearings, section III-B). The piece between the two guides is the only
/// one that spans the knee: with both guides behind the knee axis its length grows as the
/// knee extends (until the shank guide would pass the thigh guide, at 144° of flexion for the
/// default guides, beyond the 140° range), so the band resists knee extension at every knee
/// angle where it pulls, and `L`, hence `F`, grows as the leg stretches (Fig. 7). The
/// knee torque is `-F dL/dq_4`.
#[derive(Clone, Debug)]
pub struct Sebs {
    /// Waist anchor in the hip base frame (m).
    pub waist: Vector3<f64>,
    /// Guide on the thigh (link 3 frame, m), behind the knee.
    pub thigh_guide: Vector3<f64>,
    /// Guide on the shank (link 4 frame, m), behind the knee.
    pub shank_guide: Vector3<f64>,
    /// Link (index 0..N, distal of the shank) carrying the foot anchor.
    pub foot_link: usize,
    /// Foot anchor in the frame of `foot_link` (m).
    pub foot_anchor: Vector3<f64>,
    /// Rest length of the path (m): slack below it.
    pub rest_length: f64,
    /// Path length at full extension (m), where the band pulls the whole SMA force.
    pub full_length: f64,
    /// SMA lag of the band force, `[0, max_force]` (used by [`SmaModel::Lag`]).
    pub sma: FirstOrderLag,
    /// The SMA wire model (used by [`SmaModel::PhaseFraction`]); `None`: the lag.
    pub wire: Option<SmaWire>,
}

/// The SEBS actuator model (parameter `sebs.model`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SmaModel {
    /// 1: first-order lag of the force, time constants `sebs.heating_time`, `sebs.cooling_time`.
    Lag = 1,
    /// 2 (default): SMA wire with hysteresis: lumped thermal model, Liang–Rogers phase
    /// fraction, force loop driver ([`limb::SmaWire`]).
    PhaseFraction = 2,
}

/// Link index of the thigh (link 3), which carries the SEBS thigh guide.
pub const THIGH: usize = 2;
/// Link index of the shank (link 4), which carries the SEBS shank guide.
pub const SHANK: usize = 3;

/// ALAS: an SMA-lagged torque across one joint (the ankle ab/adduction), carried to the limb
/// by two cuffs ([`Alas::cuffs`]).
#[derive(Clone, Debug)]
pub struct Alas {
    /// Joint (index 0..N) the torque acts on.
    pub joint: usize,
    /// SMA lag of the torque magnitude, `[-max_torque, max_torque]`.
    pub lag: FirstOrderLag,
    /// Lever arm of each cuff (m): the distance between the two pads by which a cuff carries
    /// the torque as a couple ([`Alas::cuffs`]).
    pub lever_arm: f64,
}

/// Default ALAS cuff lever arm (m, parameter `alas.lever_arm`). A placeholder (no source
/// gives the ALAS cuffs): the medio-lateral width of an adult ankle and foot, where an ankle
/// orthosis puts its pads; plausible 0.05..0.15 m (scripts/studies/placeholders.toml).
pub const ALAS_LEVER_ARM: f64 = 0.1;

/// EAPB: a dielectric-elastomer (DE) band behind the knee, from a thigh anchor to a shank
/// anchor, stretched beyond its rest length by the leg.
///
/// Principle (Pelrine, Kornbluh, Pei, Joseph 2000, "High-speed electrically actuated
/// elastomers with strain greater than 100%", Science 287:836-839): a DE film between
/// compliant electrodes is squeezed by the electrostatic (Maxwell) pressure
/// `p = eps0 eps_r (V / z)^2` across its thickness `z`; being incompressible it expands in
/// area. Along a band held at a given length that expansion *relieves* its tension: the true
/// stress along the band is the elastic stress minus `eps0 eps_r E^2` (Suo 2010, "Theory of
/// dielectric elastomers", Acta Mech. Solida Sin. 23(6):549-578, uniaxial case). With `n`
/// films of width `w` the tension is
///
/// ```text
/// T = max(0, k (L - L_0) - F_M),    F_M = n eps0 eps_r w V^2 / z = gain V^2
/// ```
///
/// (`k` the band's stiffness, `L_0` its rest length; it cannot push, so it goes slack at 0).
/// So the sign: **voltage lowers the band's pull**. At 0 V the stretched band resists knee
/// extension passively; raising the voltage softens that resistance, down to none. `F_M`
/// reaches `gain V^2` through a first-order lag (electrical RC and viscoelastic relaxation
/// lumped, [`Eap`]).
#[derive(Clone, Debug)]
pub struct Eapb {
    /// Link (index 0..N) carrying the proximal anchor.
    pub thigh_link: usize,
    /// Proximal anchor in the frame of `thigh_link` (m).
    pub thigh_anchor: Vector3<f64>,
    /// Link (index 0..N) carrying the distal anchor.
    pub shank_link: usize,
    /// Distal anchor in the frame of `shank_link` (m).
    pub shank_anchor: Vector3<f64>,
    /// Band stiffness `k` (N/m).
    pub stiffness: f64,
    /// Band rest length `L_0` (m).
    pub rest_length: f64,
    /// The electrostatic force `F_M = gain V^2` and its lag.
    pub eap: Eap,
}

/// What [`Sebs::new`] builds the band from: the parameters `sebs.*` of the same names.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SebsSpec {
    /// Waist anchor in the hip base frame (m).
    pub waist_anchor: Vector3<f64>,
    /// Guide on the thigh, behind the knee, in the frame of link 3 (m).
    pub thigh_guide: Vector3<f64>,
    /// Guide on the shank, behind the knee, in the frame of link 4 (m).
    pub shank_guide: Vector3<f64>,
    /// Link (index 0..N) carrying the foot anchor: distal of the shank.
    pub foot_link: usize,
    /// Foot anchor in the frame of `foot_link` (m).
    pub foot_anchor: Vector3<f64>,
    /// Path length below which the band is slack (m).
    pub rest_length: f64,
    /// Path length at full extension, where the band pulls the whole SMA force (m); greater
    /// than `rest_length`.
    pub full_length: f64,
    /// SMA lag time constant while the force rises (heating, s).
    pub heating_time: f64,
    /// SMA lag time constant while the force falls (cooling, s).
    pub cooling_time: f64,
    /// Largest force of the SMA actuators (N).
    pub max_force: f64,
}

impl Sebs {
    /// The band of `spec`, driven by the SMA lag ([`SmaModel::Lag`]; [`Sebs::with_wire`]
    /// for the wire model). Errors name the parameter: `full_length` must exceed
    /// `rest_length`, the foot link be distal of the shank, the lag's constants valid.
    pub fn new(spec: &SebsSpec) -> Result<Self, String> {
        let SebsSpec {
            waist_anchor,
            thigh_guide,
            shank_guide,
            foot_link,
            foot_anchor,
            rest_length,
            full_length,
            heating_time,
            cooling_time,
            max_force,
        } = *spec;
        if full_length <= rest_length {
            return Err(format!(
                "sebs.full_length: {full_length} must be greater than sebs.rest_length {rest_length}"
            ));
        }
        if foot_link <= SHANK {
            return Err(format!(
                "sebs.foot_link: {} must be a link distal of the shank (5 to {N}): the band runs \
                 from the waist over the thigh and shank guides to the foot",
                foot_link + 1
            ));
        }
        let sma = FirstOrderLag::new(heating_time, cooling_time, 0.0, max_force, 0.0)
            .map_err(|e| format!("sebs: {e}"))?;
        Ok(Sebs {
            waist: waist_anchor,
            thigh_guide,
            shank_guide,
            foot_link,
            foot_anchor,
            rest_length,
            full_length,
            sma,
            wire: None,
        })
    }

    /// The same band driven by the SMA wire model `wire` ([`SmaModel::PhaseFraction`]).
    pub fn with_wire(self, wire: SmaWire) -> Self {
        Sebs {
            wire: Some(wire),
            ..self
        }
    }

    /// The actuator model in use.
    pub fn model(&self) -> SmaModel {
        if self.wire.is_some() {
            SmaModel::PhaseFraction
        } else {
            SmaModel::Lag
        }
    }

    /// The actuator's initial state (slot `I_SEBS`): the ambient temperature (K) of the cold,
    /// martensitic wire, or a force of 0 N for the lag.
    pub fn actuator_start(&self) -> f64 {
        self.wire.map_or(0.0, |w| w.ambient_temperature())
    }

    /// `F_sma` (N) at actuator state `s` with the wire's history `h` (the lag: `s` itself).
    #[inline]
    pub fn sma_force(&self, s: f64, h: &SmaHistory) -> f64 {
        match &self.wire {
            Some(w) => w.force(s, h),
            None => s,
        }
    }

    /// Rate of the actuator state for the band force command `cmd` (N): `dT/dt` of the wire
    /// (`None` if not finite) or the lag's `dF_sma/dt`.
    #[inline]
    pub fn actuator_rate(&self, cmd: f64, s: f64, h: &SmaHistory) -> Option<f64> {
        match &self.wire {
            Some(w) => w.temperature_rate(s, h, cmd),
            None => Some(self.sma.derivative_at(cmd, s)),
        }
    }

    /// Updates the wire's history after an accepted step ending at actuator state `s` (the
    /// lag has none).
    #[inline]
    pub fn settle(&self, s: f64, h: &mut SmaHistory) {
        if let Some(w) = &self.wire {
            w.settle(s, h);
        }
    }

    /// The band at the poses in `ws` with SMA force `sma_force` (N).
    #[inline]
    pub fn line(&self, ws: &Workspace<N>, sma_force: f64) -> BandLine {
        let pos = |l: usize, p: &Vector3<f64>| ws.point_position(l, p).unwrap_or_default();
        let thigh = pos(THIGH, &self.thigh_guide);
        let shank = pos(SHANK, &self.shank_guide);
        let foot = pos(self.foot_link, &self.foot_anchor);
        // Unit vectors along the three pieces, from the waist towards the foot.
        let unit = |d: Vector3<f64>| {
            let n = d.norm();
            (n, if n > 0.0 { d / n } else { Vector3::zeros() })
        };
        let (l1, u1) = unit(thigh - self.waist);
        let (l2, u2) = unit(shank - thigh);
        let (l3, u3) = unit(foot - shank);
        let length = l1 + l2 + l3;
        let extension =
            ((length - self.rest_length) / (self.full_length - self.rest_length)).clamp(0.0, 1.0);
        let force = sma_force * extension;
        BandLine {
            thigh,
            shank,
            foot,
            length,
            extension,
            force,
            // The band pulls each point towards its neighbours along the path.
            thigh_vector: (u2 - u1) * force,
            shank_vector: (u3 - u2) * force,
            vector: -u3 * force,
        }
    }
}

/// The SEBS band at one pose.
#[derive(Clone, Copy, Debug, Default)]
pub struct BandLine {
    /// Thigh guide in the hip base frame (m).
    pub thigh: Vector3<f64>,
    /// Shank guide in the hip base frame (m).
    pub shank: Vector3<f64>,
    /// Foot anchor in the hip base frame (m).
    pub foot: Vector3<f64>,
    /// Path length `L` (m).
    pub length: f64,
    /// Extension `clamp((L - L_rest) / (L_full - L_rest), 0, 1)`.
    pub extension: f64,
    /// Tension (N).
    pub force: f64,
    /// Force on the thigh guide (the band on either side), hip base frame (N).
    pub thigh_vector: Vector3<f64>,
    /// Force on the shank guide (the band on either side), hip base frame (N).
    pub shank_vector: Vector3<f64>,
    /// Force on the foot anchor in the hip base frame (N).
    pub vector: Vector3<f64>,
}

impl Alas {
    /// ALAS on joint `joint` with SMA time constants (s) and largest torque magnitude (N.m).
    pub fn new(
        joint: usize,
        heating_time: f64,
        cooling_time: f64,
        max_torque: f64,
    ) -> Result<Self, String> {
        let lag = FirstOrderLag::new(heating_time, cooling_time, -max_torque, max_torque, 0.0)
            .map_err(|e| format!("alas: {e}"))?;
        Ok(Alas {
            joint,
            lag,
            lever_arm: ALAS_LEVER_ARM,
        })
    }

    /// The same ALAS with cuffs of lever arm `lever_arm` (m, > 0 and finite).
    pub fn with_lever_arm(self, lever_arm: f64) -> Result<Self, String> {
        if !(lever_arm > 0.0 && lever_arm.is_finite()) {
            return Err(format!(
                "alas.lever_arm: {lever_arm} m must be > 0 and finite"
            ));
        }
        Ok(Alas { lever_arm, ..self })
    }

    /// Rate of the ALAS torque `y` under command `cmd`: a first-order lag towards the
    /// saturated command whose time constant is the heating one while the magnitude grows and
    /// the cooling one while it shrinks.
    #[inline]
    pub fn rate(&self, cmd: f64, y: f64) -> f64 {
        let target = self.lag.target(cmd);
        // Mirror negative commands so that "rising" means "growing in magnitude".
        if target < 0.0 || (target == 0.0 && y < 0.0) {
            -self.lag.derivative_at(-target, -y)
        } else {
            self.lag.derivative_at(target, y)
        }
    }
}

/// What [`Eapb::new`] builds the band from: the parameters `eapb.*` of the same names.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EapbSpec {
    /// Link (index 0..N) carrying the proximal anchor.
    pub thigh_link: usize,
    /// Proximal anchor in the frame of `thigh_link` (m).
    pub thigh_anchor: Vector3<f64>,
    /// Link (index 0..N) carrying the distal anchor.
    pub shank_link: usize,
    /// Distal anchor in the frame of `shank_link` (m).
    pub shank_anchor: Vector3<f64>,
    /// Band stiffness `k` (N/m), >= 0.
    pub stiffness: f64,
    /// Band rest length `L_0` (m), >= 0: slack below it at 0 V.
    pub rest_length: f64,
    /// Electrostatic (Maxwell) force per squared voltage, `F_M = gain V^2` (N/V^2).
    pub gain: f64,
    /// Time constant of the electrostatic force's first-order lag (s).
    pub time_constant: f64,
    /// Voltage saturation (V).
    pub max_voltage: f64,
}

impl Eapb {
    /// The DE band of `spec`. Errors name the parameter (`eapb.stiffness`, ...).
    pub fn new(spec: &EapbSpec) -> Result<Self, String> {
        let EapbSpec {
            thigh_link,
            thigh_anchor,
            shank_link,
            shank_anchor,
            stiffness,
            rest_length,
            gain,
            time_constant,
            max_voltage,
        } = *spec;
        let eap = Eap::new(gain, time_constant, max_voltage).map_err(|e| format!("eapb: {e}"))?;
        if !(stiffness >= 0.0 && stiffness.is_finite()) {
            return Err(format!(
                "eapb.stiffness: {stiffness} must be >= 0 and finite"
            ));
        }
        if !(rest_length >= 0.0 && rest_length.is_finite()) {
            return Err(format!(
                "eapb.rest_length: {rest_length} must be >= 0 and finite"
            ));
        }
        Ok(Eapb {
            thigh_link,
            thigh_anchor,
            shank_link,
            shank_anchor,
            stiffness,
            rest_length,
            eap,
        })
    }

    /// Tension `max(0, k (L - L_0) - F_M)` (N) of the band of length `length` (m) with
    /// electrostatic force `maxwell_force` (N).
    #[inline]
    pub fn tension(&self, length: f64, maxwell_force: f64) -> f64 {
        (self.stiffness * (length - self.rest_length) - maxwell_force).max(0.0)
    }

    /// The band at the poses in `ws` with electrostatic force `maxwell_force` (N).
    #[inline]
    pub fn line(&self, ws: &Workspace<N>, maxwell_force: f64) -> EapLine {
        // Tension along thigh point -> shank point.
        let thigh = ws
            .point_position(self.thigh_link, &self.thigh_anchor)
            .unwrap_or_default();
        let shank = ws
            .point_position(self.shank_link, &self.shank_anchor)
            .unwrap_or_default();
        let e = shank - thigh;
        let length = e.norm();
        let tension = self.tension(length, maxwell_force);
        let vector = if length > 0.0 {
            e * (-tension / length)
        } else {
            Vector3::zeros()
        };
        EapLine {
            thigh,
            shank,
            length,
            tension,
            vector,
        }
    }
}

/// The EAPB band at one pose.
#[derive(Clone, Copy, Debug, Default)]
pub struct EapLine {
    /// Proximal anchor in the hip base frame (m).
    pub thigh: Vector3<f64>,
    /// Distal anchor in the hip base frame (m).
    pub shank: Vector3<f64>,
    /// Band length (m).
    pub length: f64,
    /// Band tension (N).
    pub tension: f64,
    /// Force on the distal anchor in the hip base frame (N); the thigh gets its opposite.
    pub vector: Vector3<f64>,
}

/// One place where the device acts on the limb, and the force it applies there.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Contact {
    /// Link (index 0..N) the point is fixed to; `None`: the hip base (the pelvis).
    pub link: Option<usize>,
    /// The point in the frame of `link` (the hip base frame for `None`), m.
    pub local: Vector3<f64>,
    /// The point in the hip base frame (m).
    pub point: Vector3<f64>,
    /// The force on the limb at the point, hip base frame (N).
    pub force: Vector3<f64>,
}

/// The forces between the leg device and the leg at one state (section III-B: the actuator
/// forces "are transmitted by bearings and fixation points on the device structure"), each on
/// the limb, in the hip base frame. Their joint torques `sum_i J_i(q)^T F_i` are the device
/// torque `tau_device` (a test checks it).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Interface {
    /// SEBS waist anchor (on the pelvis, the hip base).
    pub sebs_waist_anchor: Contact,
    /// SEBS thigh guide (link 3).
    pub sebs_thigh_guide: Contact,
    /// SEBS shank guide (link 4).
    pub sebs_shank_guide: Contact,
    /// SEBS foot anchor (link `sebs.foot_link`).
    pub sebs_foot_anchor: Contact,
    /// EAPB proximal anchor (link `eapb.thigh_link`).
    pub eapb_thigh_anchor: Contact,
    /// EAPB distal anchor (link `eapb.shank_link`).
    pub eapb_shank_anchor: Contact,
    /// ALAS cuff proximal of its joint (on the joint's parent link, the shank for the ankle),
    /// its two pads.
    pub alas_shank_cuff: [Contact; 2],
    /// ALAS cuff distal of its joint (on the joint's own link, the foot side), its two pads.
    pub alas_foot_cuff: [Contact; 2],
}

impl Interface {
    /// Every contact: the SEBS's four, the EAPB's two, the ALAS cuffs' four pads.
    pub fn contacts(&self) -> [Contact; 10] {
        [
            self.sebs_waist_anchor,
            self.sebs_thigh_guide,
            self.sebs_shank_guide,
            self.sebs_foot_anchor,
            self.eapb_thigh_anchor,
            self.eapb_shank_anchor,
            self.alas_shank_cuff[0],
            self.alas_shank_cuff[1],
            self.alas_foot_cuff[0],
            self.alas_foot_cuff[1],
        ]
    }
}

impl Sebs {
    /// The band's forces on the limb at its waist anchor, its two guides and its foot anchor,
    /// from its line `band` (at the poses `band` was computed at). The band pulls each point
    /// towards its neighbours along the path: the waist anchor towards the thigh guide.
    pub fn contacts(&self, band: &BandLine) -> [Contact; 4] {
        let d = band.thigh - self.waist;
        let n = d.norm();
        let waist = if n > 0.0 {
            d / n * band.force
        } else {
            Vector3::zeros()
        };
        [
            Contact {
                link: None,
                local: self.waist,
                point: self.waist,
                force: waist,
            },
            Contact {
                link: Some(THIGH),
                local: self.thigh_guide,
                point: band.thigh,
                force: band.thigh_vector,
            },
            Contact {
                link: Some(SHANK),
                local: self.shank_guide,
                point: band.shank,
                force: band.shank_vector,
            },
            Contact {
                link: Some(self.foot_link),
                local: self.foot_anchor,
                point: band.foot,
                force: band.vector,
            },
        ]
    }
}

impl Eapb {
    /// The band's forces on the limb at its proximal and distal anchors, from its line `eap`:
    /// equal and opposite, along the band.
    pub fn contacts(&self, eap: &EapLine) -> [Contact; 2] {
        [
            Contact {
                link: Some(self.thigh_link),
                local: self.thigh_anchor,
                point: eap.thigh,
                force: -eap.vector,
            },
            Contact {
                link: Some(self.shank_link),
                local: self.shank_anchor,
                point: eap.shank,
                force: eap.vector,
            },
        ]
    }
}

/// A unit vector perpendicular to the unit axis `z`: `x` with its component along `z`
/// removed, or `y` so treated where `x` is (nearly) parallel to `z`.
fn perpendicular(z: &Vector3<f64>, x: Vector3<f64>, y: Vector3<f64>) -> Vector3<f64> {
    let e = x - z * z.dot(&x);
    if e.norm() > 1e-6 {
        e.normalize()
    } else {
        (y - z * z.dot(&y)).normalize()
    }
}

impl Alas {
    /// The two cuffs that carry the ALAS torque `torque` (N.m) across its joint at the poses
    /// in `ws`: `(proximal cuff, distal cuff)`, each as its two pads.
    ///
    /// A cuff strapped to a segment carries a torque as a couple: two pads `lever_arm` apart
    /// pressing in opposite directions. The distal cuff (on the joint's own link) takes the
    /// moment `torque z` about the joint axis `z`, the proximal one (on the parent link) its
    /// reaction `-torque z`; so the pair is, in joint space, exactly the torque `torque` on
    /// the joint and nothing on any other (a moment on a link and its opposite on the parent
    /// cancel on every joint above). Each cuff's pads lie on the joint axis' perpendicular
    /// through the joint centre, `c +- lever_arm / 2 e` (`e`: the link's x axis made
    /// perpendicular to `z`, fixed to the cuff's link), and take `+-(torque / lever_arm) z x e`:
    /// each pad's force is `|torque| / lever_arm`. Where along its segment a cuff sits does
    /// not change the torques (a couple is a free moment), only the points drawn.
    pub fn cuffs(
        &self,
        chain: &Chain<N>,
        ws: &Workspace<N>,
        torque: f64,
    ) -> ([Contact; 2], [Contact; 2]) {
        let j = self.joint;
        let (Some(joint), Some(link)) = (ws.joint_pose(j), ws.link_pose(j)) else {
            return Default::default();
        };
        let z = joint.rotation.column(2).into_owned();
        let centre = joint.translation;
        let parent = chain.parent(j).flatten();
        let (rp, tp) = match parent.and_then(|p| ws.link_pose(p)) {
            Some(pose) => (pose.rotation, pose.translation),
            None => (nalgebra::Matrix3::identity(), Vector3::zeros()),
        };
        let pad_force = torque / self.lever_arm;
        let cuff = |on: Option<usize>,
                    r: &nalgebra::Matrix3<f64>,
                    t: &Vector3<f64>,
                    sign: f64|
         -> [Contact; 2] {
            let e = perpendicular(&z, r.column(0).into_owned(), r.column(1).into_owned());
            let f = z.cross(&e) * (sign * pad_force);
            let half = e * (0.5 * self.lever_arm);
            let pad = |p: Vector3<f64>, force: Vector3<f64>| Contact {
                link: on,
                local: r.transpose() * (p - t),
                point: p,
                force,
            };
            [pad(centre + half, f), pad(centre - half, -f)]
        };
        (
            cuff(parent, &rp, &tp, -1.0),
            cuff(Some(j), &link.rotation, &link.translation, 1.0),
        )
    }
}
