//! The astronaut's body: the parameters `body_height`, `body_mass` and `scaling`, what
//! `scaling = from_body` changes (the segments by [`limb::leg::body_specs`], the devices'
//! attachment points with their segments), and the calculated parameters `derived.*` that
//! show the values the model uses in either mode.
//!
//! With `from_body`, the thigh, shank, foot and toes (DH lengths `dh_a[4]`, `dh_a[5]`,
//! `dh_a[8]`; `mass`, `com` and `inertia` of links 3, 4, 7, 8) follow from `body_height` and
//! `body_mass` (de Leva 1996, limb's `anthropometry` and `leg` module docs); every other
//! parameter keeps its value. The device is given for the paper's leg (Table I) and moves
//! with the segments that carry it, as OpenSim's Scale Tool moves a muscle's attachment
//! points with their bodies: each point on a link is multiplied by that link's segment
//! length over Table I's ([`limb::leg::segment_scale`]); the SEBS waist anchor, fixed to the
//! hip base frame (the pelvis), by `body_height / limb::leg::TABLE_STATURE`. The band's rest
//! and full lengths, and the EAP band's rest length, are lengths along their paths: each is
//! multiplied by its path's length at the straight leg (`q = 0`) after over before the
//! scaling, so that a band slack or taut at a pose stays so. The ALAS's cuffs carry its torque
//! as couples of pads `alas.lever_arm` apart across the ankle: the lever arm, a width of the
//! ankle, scales with the segment the ALAS joint moves (the foot's factor, which is
//! `body_height / TABLE_STATURE`: every length scales with stature).

use crate::fmu::{joint_specs, Vars};
use crate::model::N;
use fmi_core::handle::{Enumeration, Real, RealArray, RealMatrix};
use fmi_core::{Decl, Values};
use limb::anthropometry::{Body, Scaling, BODY_HEIGHT_RANGE, BODY_MASS_RANGE};
use limb::leg::{self, TABLE_MASS, TABLE_STATURE};
use limb::{forward_kinematics, Chain, Workspace};
use nalgebra::{SVector, Vector3};
use std::borrow::Cow;

fmi_core::variables! {
    /// `body_height`, `body_mass`, `scaling` and the `derived.*` calculated parameters
    /// (declared after `parameter_set`, so that every value reference before them stays as
    /// it was); `derived_x` is `derived.x`, the value of the parameter `x` the model uses.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct BodyVars;
    /// Declares them, with the Enumeration type `Scaling`.
    pub fn declare(t) {
        t.enumeration_type_values(
            "Scaling",
            &[
                (
                    "explicit",
                    Scaling::Explicit as i32,
                    "The segments as their parameters give them (the Leg: dh_a, mass, com, inertia, \
                     Tables I and II)",
                ),
                (
                    "from_body",
                    Scaling::FromBody as i32,
                    "The segments from body_height and body_mass (de Leva 1996, Table 4, men), the \
                     devices' attachment points with them",
                ),
            ],
        );
        let used = |what: &str| {
            Decl::calculated_parameter().desc(format!(
                "{what} as the model uses it: the parameter with scaling = explicit, from \
                 body_height and body_mass with from_body"
            ))
        };
        const XYZ: [&str; 3] = ["x", "y", "z"];
        let point = |what: &'static str| {
            move |k: usize| used(&format!("{what}, {}", XYZ[k - 1])).typ("Position")
        };
    } {
        /// Body height (stature, m).
        body_height: Real = t.real(
            "body_height",
            Decl::parameter()
                .typ("Length")
                .range(BODY_HEIGHT_RANGE.0, BODY_HEIGHT_RANGE.1)
                .desc(format!(
                    "Body height (stature), used with scaling = from_body; default {TABLE_STATURE} m, \
                     the paper's subject as de Leva's regression reads Table I (least squares); \
                     allowed: every stature of ANSUR II (1.409-1.993 m) with a margin"
                )),
        ),
        /// Body mass (kg).
        body_mass: Real = t.real(
            "body_mass",
            Decl::parameter()
                .typ("Mass")
                .range(BODY_MASS_RANGE.0, BODY_MASS_RANGE.1)
                .desc(format!(
                    "Body mass, used with scaling = from_body; default {TABLE_MASS} kg, the paper's \
                     subject as de Leva's regression reads Table II (least squares); allowed: every \
                     body mass of ANSUR II (35.8-144.2 kg) with a margin"
                )),
        ),
        /// Where the segments come from (Enumeration `Scaling`).
        scaling: Enumeration = t.enumeration(
            "scaling",
            "Scaling",
            Decl::parameter().desc(
                "Where the segments come from: explicit (1), their parameters dh_a, mass, com, \
                 inertia (Tables I and II); from_body (2), body_height and body_mass by de Leva \
                 (1996, J. Biomech. 29:1223, Table 4, men): thigh, shank, foot and toes, with the \
                 band's and the EAP band's attachment points and path lengths and the ALAS cuffs' \
                 lever arm scaled with their segments. derived.* shows the values used",
            ),
        ),
        /// `derived.dh_a[i]` (m).
        derived_dh_a: RealArray<N> = t.real_array("derived.dh_a", |i| {
            used(&format!("Modified-DH length a_(i-1) before joint {i}")).typ("Length")
        }),
        /// `derived.mass[i]` (kg).
        derived_mass: RealArray<N> = t.real_array("derived.mass", |i| {
            used(&format!("Mass of link {i}")).typ("Mass")
        }),
        /// `derived.com[i,k]` (m).
        derived_com: RealMatrix<N, 3> = t.real_matrix("derived.com", |i, k| {
            used(&format!(
                "Centre of gravity of link {i}, {} in the link frame",
                XYZ[k - 1]
            ))
            .typ("Length")
        }),
        /// `derived.inertia[i,k]` (kg.m2).
        derived_inertia: RealMatrix<N, 3> = t.real_matrix("derived.inertia", |i, k| {
            used(&format!(
                "Principal moment of inertia of link {i} about its centre of gravity, link-frame {} axis",
                XYZ[k - 1]
            ))
            .typ("Inertia")
        }),
        /// `derived.sebs.waist_anchor[k]` (m).
        derived_sebs_waist_anchor: RealArray<3> = t.real_array(
            "derived.sebs.waist_anchor",
            point("Elastic band's waist anchor in the hip base frame"),
        ),
        /// `derived.sebs.thigh_guide[k]` (m).
        derived_sebs_thigh_guide: RealArray<3> = t.real_array(
            "derived.sebs.thigh_guide",
            point("Elastic band's thigh guide in the frame of link 3"),
        ),
        /// `derived.sebs.shank_guide[k]` (m).
        derived_sebs_shank_guide: RealArray<3> = t.real_array(
            "derived.sebs.shank_guide",
            point("Elastic band's shank guide in the frame of link 4"),
        ),
        /// `derived.sebs.foot_anchor[k]` (m).
        derived_sebs_foot_anchor: RealArray<3> = t.real_array(
            "derived.sebs.foot_anchor",
            point("Elastic band's foot anchor in the frame of link sebs.foot_link"),
        ),
        /// `derived.sebs.rest_length` (m).
        derived_sebs_rest_length: Real = t.real(
            "derived.sebs.rest_length",
            used("Elastic band's rest length").typ("Length"),
        ),
        /// `derived.sebs.full_length` (m).
        derived_sebs_full_length: Real = t.real(
            "derived.sebs.full_length",
            used("Elastic band's path length at full extension").typ("Length"),
        ),
        /// `derived.eapb.thigh_anchor[k]` (m).
        derived_eapb_thigh_anchor: RealArray<3> = t.real_array(
            "derived.eapb.thigh_anchor",
            point("EAP band's proximal anchor in the frame of link eapb.thigh_link"),
        ),
        /// `derived.eapb.shank_anchor[k]` (m).
        derived_eapb_shank_anchor: RealArray<3> = t.real_array(
            "derived.eapb.shank_anchor",
            point("EAP band's distal anchor in the frame of link eapb.shank_link"),
        ),
        /// `derived.eapb.rest_length` (m).
        derived_eapb_rest_length: Real = t.real(
            "derived.eapb.rest_length",
            used("EAP band's rest length").typ("Length"),
        ),
        /// `derived.alas.lever_arm` (m).
        derived_alas_lever_arm: Real = t.real(
            "derived.alas.lever_arm",
            used("ALAS cuffs' lever arm").typ("Length"),
        ),
    }
}

/// The values of the `derived.*` calculated parameters (the parameters of the same names as
/// the model uses them), kept from the build of the physics and written at initialization.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Derived {
    dh_a: [f64; N],
    mass: [f64; N],
    com: [[f64; 3]; N],
    inertia: [[f64; 3]; N],
    sebs_waist_anchor: [f64; 3],
    sebs_thigh_guide: [f64; 3],
    sebs_shank_guide: [f64; 3],
    sebs_foot_anchor: [f64; 3],
    sebs_rest_length: f64,
    sebs_full_length: f64,
    eapb_thigh_anchor: [f64; 3],
    eapb_shank_anchor: [f64; 3],
    eapb_rest_length: f64,
    alas_lever_arm: f64,
}

impl Derived {
    /// Reads the used values out of `used` (the parameters after [`apply`]).
    pub(crate) fn read(used: &Values, r: &Vars) -> Self {
        Derived {
            dh_a: r.dh_a.get(used),
            mass: r.mass.get(used),
            com: r.com.get(used),
            inertia: r.inertia.get(used),
            sebs_waist_anchor: r.sebs_waist_anchor.get(used),
            sebs_thigh_guide: r.sebs_thigh_guide.get(used),
            sebs_shank_guide: r.sebs_shank_guide.get(used),
            sebs_foot_anchor: r.sebs_foot_anchor.get(used),
            sebs_rest_length: r.sebs_rest_length.get(used),
            sebs_full_length: r.sebs_full_length.get(used),
            eapb_thigh_anchor: r.eapb_thigh_anchor.get(used),
            eapb_shank_anchor: r.eapb_shank_anchor.get(used),
            eapb_rest_length: r.eapb_rest_length.get(used),
            alas_lever_arm: r.alas_lever_arm.get(used),
        }
    }

    /// Writes them into their `derived.*` variables.
    pub(crate) fn write(&self, v: &mut Values, r: &Vars) {
        let b = &r.body;
        b.derived_dh_a.set(v, self.dh_a);
        b.derived_mass.set(v, self.mass);
        b.derived_com.set(v, self.com);
        b.derived_inertia.set(v, self.inertia);
        b.derived_sebs_waist_anchor.set(v, self.sebs_waist_anchor);
        b.derived_sebs_thigh_guide.set(v, self.sebs_thigh_guide);
        b.derived_sebs_shank_guide.set(v, self.sebs_shank_guide);
        b.derived_sebs_foot_anchor.set(v, self.sebs_foot_anchor);
        b.derived_sebs_rest_length.set(v, self.sebs_rest_length);
        b.derived_sebs_full_length.set(v, self.sebs_full_length);
        b.derived_eapb_thigh_anchor.set(v, self.eapb_thigh_anchor);
        b.derived_eapb_shank_anchor.set(v, self.eapb_shank_anchor);
        b.derived_eapb_rest_length.set(v, self.eapb_rest_length);
        b.derived_alas_lever_arm.set(v, self.alas_lever_arm);
    }
}

/// The parameters the physics is built from: `v` itself with `scaling = explicit`; with
/// `from_body`, `v` with the segments and the devices' geometry of the module docs. Errors
/// name the parameter and its range.
pub(crate) fn apply<'a>(v: &'a Values, r: &Vars) -> Result<Cow<'a, Values>, String> {
    let b = &r.body;
    match b.scaling.get(v) {
        s if s == Scaling::Explicit as i32 => Ok(Cow::Borrowed(v)),
        s if s == Scaling::FromBody as i32 => {
            let body = Body::new(b.body_height.get(v), b.body_mass.get(v))?;
            Ok(Cow::Owned(from_body(v, r, &body)))
        }
        s => Err(format!("scaling: {s} is outside the allowed range [1, 2]")),
    }
}

/// The link (index 0..N) an Enumeration `LegLink` or `LegJoint` parameter names in `v`;
/// `None` out of range.
fn link_of(v: &Values, h: Enumeration) -> Option<usize> {
    let l = h.get(v);
    (1..=N as i32).contains(&l).then(|| l as usize - 1)
}

/// Multiplies the point `h` in `w` by `s`.
fn scale(w: &mut Values, h: RealArray<3>, s: f64) {
    for x in h.slice_mut(w) {
        *x *= s;
    }
}

/// Multiplies the length `h` in `w` by `s`.
fn scale_length(w: &mut Values, h: Real, s: f64) {
    let x = h.get(w);
    h.set(w, x * s);
}

/// `v` with the segments of `body` and the devices scaled with them (module docs).
fn from_body(v: &Values, r: &Vars, body: &Body) -> Values {
    let mut w = v.clone();
    let before = path_lengths(&w, r);
    let a = leg::body_dh_a(body);
    for i in [3, 4, 7] {
        r.dh_a.at(i).set(&mut w, a[i]);
    }
    for link in [2, 3, 6, 7] {
        let li = leg::body_inertia(link, body);
        r.mass.at(link).set(&mut w, li.mass);
        for k in 0..3 {
            r.com.at(link, k).set(&mut w, li.com[k]);
            r.inertia.at(link, k).set(&mut w, li.inertia[(k, k)]);
        }
    }
    scale(&mut w, r.sebs_waist_anchor, leg::stature_scale(body));
    scale(
        &mut w,
        r.sebs_thigh_guide,
        leg::segment_scale(crate::devices::THIGH, body),
    );
    scale(
        &mut w,
        r.sebs_shank_guide,
        leg::segment_scale(crate::devices::SHANK, body),
    );
    // (A link out of range is reported, with its name, where the devices are built.)
    for (link, point) in [
        (r.sebs_foot_link, r.sebs_foot_anchor),
        (r.eapb_thigh_link, r.eapb_thigh_anchor),
        (r.eapb_shank_link, r.eapb_shank_anchor),
    ] {
        if let Some(l) = link_of(v, link) {
            scale(&mut w, point, leg::segment_scale(l, body));
        }
    }
    if let Some(l) = link_of(v, r.alas_joint) {
        scale_length(&mut w, r.alas_lever_arm, leg::segment_scale(l, body));
    }
    if let (Some(b), Some(a)) = (before, path_lengths(&w, r)) {
        for (len, ratio) in [
            (r.sebs_rest_length, a.0 / b.0),
            (r.sebs_full_length, a.0 / b.0),
            (r.eapb_rest_length, a.1 / b.1),
        ] {
            if ratio.is_finite() {
                scale_length(&mut w, len, ratio);
            }
        }
    }
    w
}

/// The SEBS band's path length and the EAP band's length at the straight leg (`q = 0`) with
/// the kinematics and attachment points of `v`; `None` if they do not describe a chain or a
/// link (then the build of the physics reports the parameter).
fn path_lengths(v: &Values, r: &Vars) -> Option<(f64, f64)> {
    let mut specs = joint_specs(v, r);
    for s in &mut specs {
        s.inertia = leg::massless_frame();
    }
    let chain = Chain::<N>::new(&specs).ok()?;
    let mut ws = Workspace::<N>::new();
    forward_kinematics(&chain, &mut ws, &SVector::zeros());
    let p = |h: RealArray<3>| Vector3::from(h.get(v));
    let at = |link: Enumeration, h: RealArray<3>| ws.point_position(link_of(v, link)?, &p(h));
    let waist = p(r.sebs_waist_anchor);
    let thigh = ws.point_position(crate::devices::THIGH, &p(r.sebs_thigh_guide))?;
    let shank = ws.point_position(crate::devices::SHANK, &p(r.sebs_shank_guide))?;
    let foot = at(r.sebs_foot_link, r.sebs_foot_anchor)?;
    let sebs = (thigh - waist).norm() + (shank - thigh).norm() + (foot - shank).norm();
    let eapb = (at(r.eapb_shank_link, r.eapb_shank_anchor)?
        - at(r.eapb_thigh_link, r.eapb_thigh_anchor)?)
    .norm();
    Some((sebs, eapb))
}
