//! The hand's geometry: Stillfried's 22-joint structure rebuilt on one palm frame, built
//! into a [`limb::Chain`] from the parameters of `resources/hand.toml`.
//!
//! # Frames
//!
//! Palm frame (the chain's base): origin at the wrist centre, `x` distal along the middle
//! metacarpal, `y` radial (toward the thumb), `z` dorsal; the palm faces `-z` (a right hand).
//!
//! Every flexion joint turns about its local `z`; positive angles flex, and the flexion
//! (palmar) side of every flexion link is its local `+y`, the link's `x` running along its
//! bone. Placements (see the README for the sources of each number):
//!
//! * **Long fingers** (index, middle, ring, little): the MCP joint centre is
//!   `base_f + MC_f d_f` with `d_f = (cos g_f, sin g_f, 0)` the metacarpal direction. `MCPf.1`
//!   (ab/adduction) is an explicit frame there with `x = d_f`, `z = s_f e_z`
//!   (`s_f = -1` for index and middle, `+1` for ring and little, so that a positive angle
//!   always moves the finger toward the middle finger's line, adduction; Table IV's ranges are
//!   mostly negative, the larger spread). `MCPf.2` (flexion) follows by a modified-DH row
//!   `alpha = -s_f 90 deg, a = 0` (Table III's +-90 deg twist between the two MCP axes,
//!   which intersect: `a = 0`), `PIPf` by `(0, PP_f)`, `DIPf` by `(0, PM_f)`; the fingertip
//!   is `PD_f` along the distal link's `x`.
//! * **Little finger** carries `IMC45` first: an axis through the ring metacarpal's base along
//!   the ring metacarpal (`d_4`), positive cupping the palm (the little metacarpal moves
//!   palmar); `MCP5.1` hangs from its link.
//! * **Thumb**: `CMC1.1` is an explicit frame at `base_1` with `x = d_1` (the thumb metacarpal
//!   lying in the palm plane, `g_1` from the middle finger's direction), `z = e_z x d_1`
//!   in-plane, so positive angles abduct the thumb palmar (opposition). `CMC1.2`: modified DH
//!   `(-90 deg, 0)` (its axis is the palm normal at `CMC1.1 = 0`: flexion across the palm);
//!   `MCP1.1`: `(+90 deg, MC1)`; `MCP1.2`: `(-90 deg, 0)` (flexion, parallel to `CMC1.2` at
//!   zero); `IP1`: `(0, PP1)`; tip `PD1` along the distal link's `x`.
//!
//! # Lengths and the hand-length scaling
//!
//! Every length of the hand (`length.*`, `geometry.metacarpal_base`, `tendon.anchor`,
//! `tendon.bearing_distance.*`) is given for the reference hand of
//! [`REFERENCE_HAND_LENGTH`] = 193 mm (the median hand length of the 4082 men of ANSUR II,
//! Gordon et al. 2014) and multiplied by `s = hand_length / REFERENCE_HAND_LENGTH`
//! (geometric similarity). The bearings' and the tendon end's heights above the bone
//! (`tendon.bearing_height`, `tendon.tip_height`) are not scaled: they are mostly glove,
//! bearing and tendon, which do not grow with the hand.
//!
//! The phalanges come from Table III read in Craig's modified DH convention: a row gives the
//! axis of its joint; the joint centre is taken as the point of that axis closest to the
//! previous joint centre, and the bone length is the distance between successive centres
//! (joint centre to joint centre, as Buchholz et al. 1992 measure). Where a row's twist is
//! not small that distance is longer than the row's `a` (the common normal): index row 3
//! prints `a = 28.76` mm but its PIP centre lies 47.06 mm from the MCP. Eight of Table III's
//! lengths agree with Buchholz's segment/hand-length proportions within 1.5 % for one hand
//! length, 195.0 mm, which the table's lengths are therefore scaled from; the little
//! finger's middle phalanx (9.5 % off) and everything Table III does not give (distal
//! phalanges, the thumb's metacarpal) take Buchholz's proportion. The README lists every
//! segment and its source.
//!
//! Link masses are small placeholders: limb's [`Chain`] requires positive masses, but the
//! hand is quasi-static (inertia neglected, as the paper does) and they never enter the model.
//!
//! ```
//! let p = hand::geometry::HandGeometry::default_right_hand();
//! let chain = p.chain().unwrap();
//! assert_eq!(chain.name(11), Some("PIP3"));
//! assert_eq!(chain.parent(11), Some(Some(10)));
//! ```

use limb::{Chain, DhRow, JointLimits, JointSpec, LinkInertia};
use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};

/// Number of joints.
pub const JOINTS: usize = 22;
/// Number of fingers.
pub const FINGERS: usize = 5;

/// Joint names of Table IV, in the order of the `[j]` index.
pub const JOINT_NAMES: [&str; JOINTS] = [
    "CMC1.1", "CMC1.2", "MCP1.1", "MCP1.2", "IP1", "MCP2.1", "MCP2.2", "PIP2", "DIP2", "MCP3.1",
    "MCP3.2", "PIP3", "DIP3", "MCP4.1", "MCP4.2", "PIP4", "DIP4", "IMC45", "MCP5.1", "MCP5.2",
    "PIP5", "DIP5",
];

/// Finger names, in the order of the `[f]` index.
pub const FINGER_NAMES: [&str; FINGERS] = ["thumb", "index", "middle", "ring", "little"];

/// Segment names (Table IV nomenclature plus the long fingers' metacarpals), in the order of
/// [`HandGeometry::length`]; the FMI parameter of segment `S` is `length.S`.
pub const SEGMENT_NAMES: [&str; 19] = [
    "MC1", "PP1", "PD1", "MC2", "PP2", "PM2", "PD2", "MC3", "PP3", "PM3", "PD3", "MC4", "PP4",
    "PM4", "PD4", "MC5", "PP5", "PM5", "PD5",
];

/// Lower ends of the joints' ranges of motion, Table IV of the paper (rad), Table IV order.
pub const TABLE_IV_Q_LOWER: [f64; JOINTS] = [
    0.000, -0.762, -0.484, -0.805, -0.482, -0.809, -0.556, -0.066, -0.397, -0.397, -0.599, -0.126,
    -0.412, -0.407, -0.687, -0.179, -0.347, 0.000, -0.714, -0.908, -0.279, -0.231,
];
/// Upper ends of the joints' ranges of motion, Table IV of the paper (rad), Table IV order.
pub const TABLE_IV_Q_UPPER: [f64; JOINTS] = [
    1.285, 0.363, 0.336, 0.829, 1.317, 0.132, 1.152, 2.048, 1.366, 0.152, 1.483, 2.017, 1.515,
    0.250, 1.536, 1.980, 1.281, 0.503, 0.106, 1.659, 1.796, 1.376,
];

/// Hand length (wrist crease to the tip of the middle finger) of the hand the lengths of
/// `resources/hand.toml` describe (m): 193 mm, the median of the 4082 men of the 2012 U.S.
/// Army anthropometric survey (ANSUR II, Gordon et al. 2014, NATICK/TR-15/007; median of its
/// public data file, 5th percentile 177 mm, 95th 210 mm), taken as the 50th-percentile adult
/// male.
pub const REFERENCE_HAND_LENGTH: f64 = 0.193;

/// Allowed range of `hand_length` (m): the adult range with a margin (ANSUR II: women's 5th
/// percentile 165 mm, men's 95th 210 mm).
pub const HAND_LENGTH_RANGE: (f64, f64) = (0.14, 0.24);

/// Segments carrying a tendon bearing, in the order of [`HandGeometry::bearing_distance`]
/// (FMI parameter `tendon.bearing_distance.S`): the thumb's metacarpal and proximal phalanx,
/// and the proximal and middle phalanx of each long finger.
pub const BEARING_SEGMENTS: [&str; 10] = [
    "MC1", "PP1", "PP2", "PM2", "PP3", "PM3", "PP4", "PM4", "PP5", "PM5",
];

/// First joint of each finger.
pub const FINGER_FIRST_JOINT: [usize; FINGERS] = [0, 5, 9, 13, 17];
/// Number of joints of each finger.
pub const FINGER_JOINTS: [usize; FINGERS] = [5, 4, 4, 4, 5];
/// The distal joint (the link carrying the fingertip) of each finger.
pub const TIP_LINK: [usize; FINGERS] = [4, 8, 12, 16, 21];
/// Route points after the anchor per finger: bearings and the tip (thumb: MC1, PP1, tip;
/// long fingers: metacarpal, PP, PM, tip).
pub const ROUTE_POINTS: [usize; FINGERS] = [3, 4, 4, 4, 4];
/// Total number of tendon attack points (bearings and tips) of the hand.
pub const ATTACK_POINTS: usize = 19;

/// Finger of joint `j`.
pub fn finger_of(j: usize) -> usize {
    (0..FINGERS)
        .rev()
        .find(|&f| j >= FINGER_FIRST_JOINT[f])
        .unwrap_or(0)
}

/// Index of segment `name` in [`SEGMENT_NAMES`].
fn seg(name: &str) -> usize {
    SEGMENT_NAMES
        .iter()
        .position(|s| *s == name)
        .unwrap_or(usize::MAX)
}

/// Geometric data of the hand (what `resources/hand.toml` holds under `[length]`,
/// `[geometry]` and `[tendon]`, plus the ranges of motion).
#[derive(Clone, Debug, PartialEq)]
pub struct HandGeometry {
    /// Hand length (m); every length below is for [`REFERENCE_HAND_LENGTH`] and scaled by
    /// `hand_length / REFERENCE_HAND_LENGTH`.
    pub hand_length: f64,
    /// Segment lengths of the reference hand (m), in the order of [`SEGMENT_NAMES`].
    pub length: [f64; 19],
    /// Metacarpal base per finger, palm frame, reference hand (m); thumb: the CMC1 joint
    /// centre.
    pub metacarpal_base: [[f64; 3]; FINGERS],
    /// Metacarpal direction per finger in the palm plane (rad from `+x` toward `+y`).
    pub metacarpal_angle: [f64; FINGERS],
    /// Lower joint limits (rad), Table IV.
    pub q_lower: [f64; JOINTS],
    /// Upper joint limits (rad), Table IV.
    pub q_upper: [f64; JOINTS],
    /// Distance of the bearings from the bone axis, on the flexion side (m).
    pub bearing_height: f64,
    /// Distance of each bearing from the proximal joint of its segment, along the bone,
    /// reference hand (m), in the order of [`BEARING_SEGMENTS`]; Table IV's lengths.
    pub bearing_distance: [f64; 10],
    /// Position of the metacarpal bearings along the metacarpal (fraction of its length).
    pub metacarpal_fraction: f64,
    /// Distance of the tendon's end from the distal phalanx's axis, at its distal end (m).
    pub tip_height: f64,
    /// Fixed anchor (exit toward the actuator) of each tendon on the palm, palm frame,
    /// reference hand (m).
    pub anchor: [[f64; 3]; FINGERS],
}

/// One point of a tendon route: on a link (`Some(j)`, coordinates in link frame `j`) or
/// fixed on the palm (`None`, palm frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoutePoint {
    /// Link the point is fixed to, or `None` for the palm.
    pub link: Option<usize>,
    /// Coordinates in that link's frame (m).
    pub local: Vector3<f64>,
}

/// The route of every tendon: anchor, then [`ROUTE_POINTS`] bearings and tip per finger.
#[derive(Clone, Debug, PartialEq)]
pub struct Routes {
    /// Anchor per finger (palm frame).
    pub anchor: [Vector3<f64>; FINGERS],
    /// Route points per finger after the anchor (unused trailing entries for the thumb).
    pub points: [[RoutePoint; 4]; FINGERS],
}

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

fn frame(origin: Vector3<f64>, x: Vector3<f64>, z: Vector3<f64>) -> Isometry3<f64> {
    let y = z.cross(&x);
    let r = Matrix3::from_columns(&[x, y, z]);
    Isometry3::from_parts(
        Translation3::from(origin),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r)),
    )
}

fn dir(angle: f64) -> Vector3<f64> {
    Vector3::new(angle.cos(), angle.sin(), 0.0)
}

/// Small placeholder link mass (kg) for a segment of length `l`: 10 g per 25 mm, a sphere
/// of radius 8 mm at mid-segment (never used: the model is quasi-static).
fn link(l: f64) -> LinkInertia {
    LinkInertia::sphere(
        0.01 * (l / 0.025).max(0.1),
        Vector3::new(0.5 * l, 0.0, 0.0),
        0.008,
    )
}

impl HandGeometry {
    /// The default geometry (the values of `resources/hand.toml`).
    pub fn default_right_hand() -> Self {
        HandGeometry {
            hand_length: REFERENCE_HAND_LENGTH,
            // MC1 PP1 PD1 | MC2 PP2 PM2 PD2 | MC3 PP3 PM3 PD3 | MC4 PP4 PM4 PD4 | MC5 PP5 PM5 PD5
            length: [
                0.04844, 0.03748, 0.03049, 0.0470, 0.04658, 0.02794, 0.01872, 0.0488, 0.05147,
                0.03304, 0.02084, 0.0508, 0.04767, 0.03186, 0.02065, 0.0453, 0.03901, 0.02258,
                0.01795,
            ],
            metacarpal_base: [
                [0.0100, 0.0220, -0.0100],
                [0.0400, 0.0160, 0.0],
                [0.0400, 0.0040, 0.0],
                [0.0320, -0.0080, 0.0],
                [0.0300, -0.0180, 0.0],
            ],
            metacarpal_angle: [0.80, 0.10, 0.0, -0.10, -0.20],
            q_lower: TABLE_IV_Q_LOWER,
            q_upper: TABLE_IV_Q_UPPER,
            bearing_height: 0.012,
            bearing_distance: [
                0.0280, 0.0230, 0.0265, 0.0237, 0.0280, 0.0278, 0.0276, 0.0256, 0.0251, 0.0192,
            ],
            metacarpal_fraction: 0.8,
            tip_height: 0.008,
            anchor: [
                [0.0, 0.0, -0.02],
                [0.0, 0.010, -0.02],
                [0.0, 0.003, -0.02],
                [0.0, -0.006, -0.02],
                [0.0, -0.014, -0.02],
            ],
        }
    }

    /// Scale factor `s = hand_length / REFERENCE_HAND_LENGTH` of every length.
    pub fn scale(&self) -> f64 {
        self.hand_length / REFERENCE_HAND_LENGTH
    }

    /// Length of segment `name` (Table IV nomenclature) of this hand: the reference length
    /// times [`HandGeometry::scale`].
    pub fn len(&self, name: &str) -> f64 {
        self.length
            .get(seg(name))
            .map_or(f64::NAN, |l| l * self.scale())
    }

    /// Distance of the bearing on segment `name` from its proximal joint, this hand (m).
    pub fn bearing(&self, name: &str) -> f64 {
        BEARING_SEGMENTS
            .iter()
            .position(|s| *s == name)
            .map_or(f64::NAN, |i| self.bearing_distance[i] * self.scale())
    }

    /// Metacarpal base of finger `f`, palm frame, this hand (m).
    fn base(&self, f: usize) -> Vector3<f64> {
        v3(self.metacarpal_base[f]) * self.scale()
    }

    /// Sign `s_f` of the MCP ab/adduction axis (`z = s_f e_z`) of long finger `f` (1..=4).
    fn abduction_sign(f: usize) -> f64 {
        if f <= 2 {
            -1.0
        } else {
            1.0
        }
    }

    /// Frame of the IMC45 joint in the palm frame.
    fn imc45_frame(&self) -> Isometry3<f64> {
        let d4 = dir(self.metacarpal_angle[3]);
        frame(self.base(3), Vector3::z().cross(&d4), d4)
    }

    /// Frame of `MCPf.1` in the palm frame (long fingers, f = 1..=4).
    fn mcp_frame(&self, f: usize) -> Isometry3<f64> {
        let d = dir(self.metacarpal_angle[f]);
        let mc = self.len(&format!("MC{}", f + 1));
        let origin = self.base(f) + mc * d;
        frame(origin, d, Self::abduction_sign(f) * Vector3::z())
    }

    /// Joint specs in Table IV order.
    pub fn specs(&self) -> Vec<JointSpec> {
        let deg = |x: f64| x.to_radians();
        let l = |n: &str| self.len(n);
        let mut s: Vec<JointSpec> = Vec::with_capacity(JOINTS);
        // Thumb.
        let d1 = dir(self.metacarpal_angle[0]);
        let cmc = frame(self.base(0), d1, Vector3::z().cross(&d1));
        s.push(JointSpec::transform("CMC1.1", None, cmc, link(0.0)));
        s.push(JointSpec::modified_dh(
            "CMC1.2",
            Some(0),
            DhRow::new(deg(-90.0), 0.0, 0.0, 0.0),
            link(l("MC1")),
        ));
        s.push(JointSpec::modified_dh(
            "MCP1.1",
            Some(1),
            DhRow::new(deg(90.0), l("MC1"), 0.0, 0.0),
            link(0.0),
        ));
        s.push(JointSpec::modified_dh(
            "MCP1.2",
            Some(2),
            DhRow::new(deg(-90.0), 0.0, 0.0, 0.0),
            link(l("PP1")),
        ));
        s.push(JointSpec::modified_dh(
            "IP1",
            Some(3),
            DhRow::new(0.0, l("PP1"), 0.0, 0.0),
            link(l("PD1")),
        ));
        // Long fingers.
        for f in 1..FINGERS {
            let n = f + 1;
            let mut parent = None;
            let mut mcp = self.mcp_frame(f);
            if f == 4 {
                let imc = self.imc45_frame();
                s.push(JointSpec::transform("IMC45", None, imc, link(l("MC5"))));
                parent = Some(s.len() - 1);
                mcp = imc.inverse() * mcp;
            }
            let first = s.len();
            let sign = Self::abduction_sign(f);
            s.push(JointSpec::transform(
                format!("MCP{n}.1"),
                parent,
                mcp,
                link(0.0),
            ));
            s.push(JointSpec::modified_dh(
                format!("MCP{n}.2"),
                Some(first),
                DhRow::new(deg(-90.0 * sign), 0.0, 0.0, 0.0),
                link(l(&format!("PP{n}"))),
            ));
            s.push(JointSpec::modified_dh(
                format!("PIP{n}"),
                Some(first + 1),
                DhRow::new(0.0, l(&format!("PP{n}")), 0.0, 0.0),
                link(l(&format!("PM{n}"))),
            ));
            s.push(JointSpec::modified_dh(
                format!("DIP{n}"),
                Some(first + 2),
                DhRow::new(0.0, l(&format!("PM{n}")), 0.0, 0.0),
                link(l(&format!("PD{n}"))),
            ));
        }
        for (j, spec) in s.iter_mut().enumerate() {
            spec.limits = JointLimits::new(self.q_lower[j], self.q_upper[j]);
        }
        s
    }

    /// Checks the data and builds the chain. Errors name the parameter and the allowed range.
    pub fn chain(&self) -> Result<Chain<JOINTS>, String> {
        let (lo, hi) = HAND_LENGTH_RANGE;
        if !(self.hand_length.is_finite() && (lo..=hi).contains(&self.hand_length)) {
            return Err(format!(
                "hand_length: {} m is outside the allowed range [{lo}, {hi}]",
                self.hand_length
            ));
        }
        for (i, &x) in self.length.iter().enumerate() {
            if !(x.is_finite() && (0.001..=0.2).contains(&x)) {
                return Err(format!(
                    "length.{}: {x} m is outside the allowed range [0.001, 0.2]",
                    SEGMENT_NAMES[i]
                ));
            }
        }
        for (i, name) in BEARING_SEGMENTS.iter().enumerate() {
            let (x, l) = (self.bearing_distance[i], self.length[seg(name)]);
            if !(x.is_finite() && x > 0.0 && x < l) {
                return Err(format!(
                    "tendon.bearing_distance.{name}: {x} m must lie inside its segment, \
                     (0, length.{name} = {l}) m"
                ));
            }
        }
        for j in 0..JOINTS {
            if self.q_lower[j] > self.q_upper[j] {
                return Err(format!(
                    "q_lower[{0}] = {1} > q_upper[{0}] = {2} ({3}): the lower limit must not exceed \
                     the upper one",
                    j + 1,
                    self.q_lower[j],
                    self.q_upper[j],
                    JOINT_NAMES[j]
                ));
            }
        }
        Chain::<JOINTS>::new(&self.specs()).map_err(|e| format!("hand geometry: {e}"))
    }

    /// The tendon routes, with the metacarpal bearings placed on their segments at the zero
    /// pose. `chain` must be [`HandGeometry::chain`] of `self`.
    pub fn routes(&self) -> Routes {
        let h = self.bearing_height;
        let on = |j: usize, x: f64, y: f64| RoutePoint {
            link: Some(j),
            local: Vector3::new(x, y, 0.0),
        };
        let unused = RoutePoint {
            link: None,
            local: Vector3::zeros(),
        };
        let mut points = [[unused; 4]; FINGERS];
        // Thumb: MC1 bearing on CMC1.2's link, PP1 bearing on MCP1.2's link, tip on IP1's.
        points[0][0] = on(1, self.bearing("MC1"), h);
        points[0][1] = on(3, self.bearing("PP1"), h);
        points[0][2] = on(4, self.len("PD1"), self.tip_height);
        for f in 1..FINGERS {
            let n = f + 1;
            let first = FINGER_FIRST_JOINT[f] + usize::from(f == 4);
            // Metacarpal bearing: palm frame point at the zero pose.
            let d = dir(self.metacarpal_angle[f]);
            let mc = self.len(&format!("MC{n}"));
            let p = self.base(f) + self.metacarpal_fraction * mc * d - h * Vector3::z();
            points[f][0] = if f == 4 {
                let local = self.imc45_frame().inverse() * Point3::from(p);
                RoutePoint {
                    link: Some(17),
                    local: local.coords,
                }
            } else {
                RoutePoint {
                    link: None,
                    local: p,
                }
            };
            points[f][1] = on(first + 1, self.bearing(&format!("PP{n}")), h);
            points[f][2] = on(first + 2, self.bearing(&format!("PM{n}")), h);
            points[f][3] = on(first + 3, self.len(&format!("PD{n}")), self.tip_height);
        }
        Routes {
            anchor: core::array::from_fn(|f| v3(self.anchor[f]) * self.scale()),
            points,
        }
    }

    /// Fingertip of finger `f`: link and point (the distal end of the distal phalanx, on its
    /// axis).
    pub fn tip(&self, f: usize) -> (usize, Vector3<f64>) {
        let name = match f {
            0 => "PD1".to_string(),
            _ => format!("PD{}", f + 1),
        };
        (TIP_LINK[f], Vector3::new(self.len(&name), 0.0, 0.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn specs_are_in_table_iv_order_with_its_ranges() {
        let g = HandGeometry::default_right_hand();
        let c = g.chain().unwrap();
        for (j, n) in JOINT_NAMES.iter().enumerate() {
            assert_eq!(c.name(j), Some(*n));
            assert_eq!(c.limits(j).unwrap().lower, g.q_lower[j]);
            assert_eq!(c.limits(j).unwrap().upper, g.q_upper[j]);
        }
        for j in 0..JOINTS {
            let f = finger_of(j);
            assert!(j >= FINGER_FIRST_JOINT[f] && j < FINGER_FIRST_JOINT[f] + FINGER_JOINTS[f]);
        }
    }

    #[test]
    fn bad_lengths_and_limits_are_named() {
        let mut g = HandGeometry::default_right_hand();
        g.length[seg("PM3")] = -0.01;
        assert!(g
            .chain()
            .unwrap_err()
            .starts_with("length.PM3: -0.01 m is outside"));
        let mut g = HandGeometry::default_right_hand();
        g.bearing_distance[5] = 0.04;
        let e = g.chain().unwrap_err();
        assert!(
            e.starts_with("tendon.bearing_distance.PM3: 0.04 m must lie inside"),
            "{e}"
        );
        let mut g = HandGeometry::default_right_hand();
        g.q_lower[11] = 3.0;
        let e = g.chain().unwrap_err();
        assert!(
            e.starts_with("q_lower[12] = 3 > q_upper[12]") && e.contains("PIP3"),
            "{e}"
        );
    }
}
