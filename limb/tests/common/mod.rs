//! Shared test data: a deterministic random generator and a 22-joint five-finger hand tree.
#![allow(dead_code)]
use limb::{Chain, DhRow, JointSpec, LinkInertia};
use nalgebra::{Isometry3, Matrix3, SVector, Translation3, UnitQuaternion, Vector3};

/// SplitMix64: deterministic, dependency-free random numbers for tests.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [a, b).
    pub fn uniform(&mut self, a: f64, b: f64) -> f64 {
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        a + (b - a) * u
    }
    pub fn vector<const N: usize>(&mut self, a: f64, b: f64) -> SVector<f64, N> {
        SVector::from_fn(|_, _| self.uniform(a, b))
    }
    pub fn vec3(&mut self, a: f64, b: f64) -> Vector3<f64> {
        Vector3::new(self.uniform(a, b), self.uniform(a, b), self.uniform(a, b))
    }
}

/// A solid cylinder of mass `m`, length `l`, radius `r` along the link's x axis, centred at
/// `l/2` on it (a phalanx).
pub fn phalanx(m: f64, l: f64, r: f64) -> LinkInertia {
    let i_long = 0.5 * m * r * r;
    let i_perp = m * (3.0 * r * r + l * l) / 12.0;
    LinkInertia::new(
        m,
        Vector3::new(0.5 * l, 0.0, 0.0),
        Matrix3::from_diagonal(&Vector3::new(i_long, i_perp, i_perp)),
    )
}

fn root(x: f64, y: f64, yaw_deg: f64, roll_deg: f64) -> Isometry3<f64> {
    // Palm frame: y towards the fingers, z out of the palm's back, x towards the thumb.
    // The finger's first joint frame: x along the finger (rotated `yaw` about the palm
    // normal from +y), z = palm normal, rolled by `roll` about the finger.
    let along = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), core::f64::consts::FRAC_PI_2);
    let yaw = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw_deg.to_radians());
    let roll = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), roll_deg.to_radians());
    Isometry3::from_parts(Translation3::new(x, y, 0.0), yaw * along * roll)
}

/// A plausible 22-joint hand with Stillfried's joint structure (test and bench data only; the
/// Hand FMU has its own geometry): thumb CMC1.1, CMC1.2, MCP1.1, MCP1.2, IP1; index, middle,
/// ring MCPx.1 (ab/adduction), MCPx.2 (flexion), PIPx, DIPx; little IMC45, MCP5.1, MCP5.2,
/// PIP5, DIP5. The palm is the base; every finger's first joint has no parent.
/// Phalanx lengths (mm): index 47.4/28.6/21.9, middle 52.1/33.1/25.7 (figures reported for
/// the DLR hand model), ring 49/32/24, little 38/24/20, thumb MC1 54.2, PP1 32, DP1 24.
pub fn hand_specs() -> Vec<JointSpec> {
    let mm = 1e-3;
    let dh = |alpha_deg: f64, a_mm: f64| DhRow::from_degrees(alpha_deg, a_mm * mm, 0.0, 0.0);
    let mut s: Vec<JointSpec> = Vec::new();
    let tiny = LinkInertia::sphere(0.002, Vector3::zeros(), 0.004);
    // Thumb: 0..5
    s.push(JointSpec::transform(
        "CMC1.1",
        None,
        root(0.020, 0.010, 40.0, 60.0),
        tiny,
    ));
    s.push(JointSpec::modified_dh(
        "CMC1.2",
        Some(0),
        dh(90.0, 0.0),
        phalanx(0.030, 54.2 * mm, 0.010),
    ));
    s.push(JointSpec::modified_dh(
        "MCP1.1",
        Some(1),
        dh(-90.0, 54.2),
        tiny,
    ));
    s.push(JointSpec::modified_dh(
        "MCP1.2",
        Some(2),
        dh(90.0, 0.0),
        phalanx(0.015, 32.0 * mm, 0.009),
    ));
    s.push(JointSpec::modified_dh(
        "IP1",
        Some(3),
        dh(0.0, 32.0),
        phalanx(0.010, 24.0 * mm, 0.008),
    ));
    // Index, middle, ring: MCP.1 at the metacarpal head in the palm.
    let fingers = [
        ("2", 0.022, 0.085, 8.0, [47.4, 28.6, 21.9]),
        ("3", 0.002, 0.090, 0.0, [52.1, 33.1, 25.7]),
        ("4", -0.018, 0.085, -6.0, [49.0, 32.0, 24.0]),
    ];
    for (n, x, y, yaw, l) in fingers {
        let b = s.len();
        s.push(JointSpec::transform(
            format!("MCP{n}.1"),
            None,
            root(x, y, yaw, 0.0),
            tiny,
        ));
        s.push(JointSpec::modified_dh(
            format!("MCP{n}.2"),
            Some(b),
            dh(-90.0, 0.0),
            phalanx(0.020, l[0] * mm, 0.009),
        ));
        s.push(JointSpec::modified_dh(
            format!("PIP{n}"),
            Some(b + 1),
            dh(0.0, l[0]),
            phalanx(0.012, l[1] * mm, 0.008),
        ));
        s.push(JointSpec::modified_dh(
            format!("DIP{n}"),
            Some(b + 2),
            dh(0.0, l[1]),
            phalanx(0.008, l[2] * mm, 0.007),
        ));
    }
    // Little finger: IMC45 at the carpus, its link the 5th metacarpal (45.3 mm).
    let b = s.len();
    let mut imc = root(-0.025, 0.030, -12.0, 0.0);
    // IMC45 turns about an axis along the metacarpal: swap so z points along the bone.
    imc.rotation *=
        UnitQuaternion::from_axis_angle(&Vector3::y_axis(), core::f64::consts::FRAC_PI_2);
    s.push(JointSpec::transform(
        "IMC45",
        None,
        imc,
        LinkInertia::new(
            0.025,
            Vector3::new(0.0, 0.0, -0.022),
            Matrix3::from_diagonal(&Vector3::new(4.5e-6, 4.5e-6, 1.0e-6)),
        ),
    ));
    let mcp5 = Isometry3::from_parts(
        Translation3::new(0.0, 0.0, -0.0453),
        UnitQuaternion::from_axis_angle(&Vector3::y_axis(), -core::f64::consts::FRAC_PI_2),
    );
    s.push(JointSpec::transform("MCP5.1", Some(b), mcp5, tiny));
    let l = [38.0, 24.0, 20.0];
    s.push(JointSpec::modified_dh(
        "MCP5.2",
        Some(b + 1),
        dh(-90.0, 0.0),
        phalanx(0.015, l[0] * mm, 0.008),
    ));
    s.push(JointSpec::modified_dh(
        "PIP5",
        Some(b + 2),
        dh(0.0, l[0]),
        phalanx(0.009, l[1] * mm, 0.007),
    ));
    s.push(JointSpec::modified_dh(
        "DIP5",
        Some(b + 3),
        dh(0.0, l[1]),
        phalanx(0.006, l[2] * mm, 0.006),
    ));
    assert_eq!(s.len(), 22);
    s
}

/// The test hand as a chain.
pub fn hand_tree() -> Chain<22> {
    Chain::new(&hand_specs()).expect("test hand is valid")
}

/// Fingertip points: (link index, point in link frame) of the five distal links.
pub fn hand_tips() -> [(usize, Vector3<f64>); 5] {
    [
        (4, Vector3::new(0.024, 0.0, 0.0)),
        (8, Vector3::new(0.0219, 0.0, 0.0)),
        (12, Vector3::new(0.0257, 0.0, 0.0)),
        (16, Vector3::new(0.024, 0.0, 0.0)),
        (21, Vector3::new(0.020, 0.0, 0.0)),
    ]
}
