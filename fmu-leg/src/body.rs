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

use crate::fmu::{joint_specs, Vrs};
use crate::model::N;
use fmi_core::{Decl, Table, Values};
use limb::anthropometry::{Body, Scaling, BODY_HEIGHT_RANGE, BODY_MASS_RANGE};
use limb::leg::{self, TABLE_MASS, TABLE_STATURE};
use limb::{forward_kinematics, Chain, Workspace};
use nalgebra::{SVector, Vector3};
use std::borrow::Cow;

/// Number of `derived.*` values.
const DERIVED: usize = 8 * N + 6 * 3 + 4;

/// Declares `body_height`, `body_mass`, `scaling` and the `derived.*` calculated parameters
/// (after `parameter_set`, so that every value reference before them stays as it was).
pub(crate) fn layout(t: &mut Table, r: &mut Vrs) {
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
    r.body_height = t.real_vr(
        "body_height",
        Decl::parameter()
            .typ("Length")
            .range(BODY_HEIGHT_RANGE.0, BODY_HEIGHT_RANGE.1)
            .desc(format!(
                "Body height (stature), used with scaling = from_body; default {TABLE_STATURE} m, \
                 the paper's subject as de Leva's regression reads Table I (least squares); \
                 allowed: every stature of ANSUR II (1.409-1.993 m) with a margin"
            )),
    ) as usize;
    r.body_mass = t.real_vr(
        "body_mass",
        Decl::parameter()
            .typ("Mass")
            .range(BODY_MASS_RANGE.0, BODY_MASS_RANGE.1)
            .desc(format!(
                "Body mass, used with scaling = from_body; default {TABLE_MASS} kg, the paper's \
                 subject as de Leva's regression reads Table II (least squares); allowed: every \
                 body mass of ANSUR II (35.8-144.2 kg) with a margin"
            )),
    ) as usize;
    r.scaling = t.enumeration_vr(
        "scaling",
        "Scaling",
        Decl::parameter().desc(
            "Where the segments come from: explicit (1), their parameters dh_a, mass, com, \
             inertia (Tables I and II); from_body (2), body_height and body_mass by de Leva \
             (1996, J. Biomech. 29:1223, Table 4, men): thigh, shank, foot and toes, with the \
             band's and the EAP band's attachment points and path lengths and the ALAS cuffs' \
             lever arm scaled with their segments. derived.* shows the values used",
        ),
    ) as usize;
    let used = |what: &str| {
        Decl::calculated_parameter().desc(format!(
            "{what} as the model uses it: the parameter with scaling = explicit, from \
             body_height and body_mass with from_body"
        ))
    };
    const XYZ: [&str; 3] = ["x", "y", "z"];
    r.derived_dh_a = t.real_array_vr("derived.dh_a", N, |i| {
        used(&format!("Modified-DH length a_(i-1) before joint {i}")).typ("Length")
    }) as usize;
    r.derived_mass = t.real_array_vr("derived.mass", N, |i| {
        used(&format!("Mass of link {i}")).typ("Mass")
    }) as usize;
    r.derived_com = t.real_matrix_vr("derived.com", N, 3, |i, k| {
        used(&format!(
            "Centre of gravity of link {i}, {} in the link frame",
            XYZ[k - 1]
        ))
        .typ("Length")
    }) as usize;
    r.derived_inertia = t.real_matrix_vr("derived.inertia", N, 3, |i, k| {
        used(&format!(
            "Principal moment of inertia of link {i} about its centre of gravity, link-frame {} axis",
            XYZ[k - 1]
        ))
        .typ("Inertia")
    }) as usize;
    let point = |t: &mut Table, name: &str, what: &str| {
        t.real_array_vr(name, 3, |k| {
            used(&format!("{what}, {}", XYZ[k - 1])).typ("Position")
        }) as usize
    };
    r.derived_sebs_waist_anchor = point(
        t,
        "derived.sebs.waist_anchor",
        "Elastic band's waist anchor in the hip base frame",
    );
    r.derived_sebs_thigh_guide = point(
        t,
        "derived.sebs.thigh_guide",
        "Elastic band's thigh guide in the frame of link 3",
    );
    r.derived_sebs_shank_guide = point(
        t,
        "derived.sebs.shank_guide",
        "Elastic band's shank guide in the frame of link 4",
    );
    r.derived_sebs_foot_anchor = point(
        t,
        "derived.sebs.foot_anchor",
        "Elastic band's foot anchor in the frame of link sebs.foot_link",
    );
    r.derived_sebs_rest_length = t.real_vr(
        "derived.sebs.rest_length",
        used("Elastic band's rest length").typ("Length"),
    ) as usize;
    r.derived_sebs_full_length = t.real_vr(
        "derived.sebs.full_length",
        used("Elastic band's path length at full extension").typ("Length"),
    ) as usize;
    r.derived_eapb_thigh_anchor = point(
        t,
        "derived.eapb.thigh_anchor",
        "EAP band's proximal anchor in the frame of link eapb.thigh_link",
    );
    r.derived_eapb_shank_anchor = point(
        t,
        "derived.eapb.shank_anchor",
        "EAP band's distal anchor in the frame of link eapb.shank_link",
    );
    r.derived_eapb_rest_length = t.real_vr(
        "derived.eapb.rest_length",
        used("EAP band's rest length").typ("Length"),
    ) as usize;
    r.derived_alas_lever_arm = t.real_vr(
        "derived.alas.lever_arm",
        used("ALAS cuffs' lever arm").typ("Length"),
    ) as usize;
}

/// `(parameter, derived.* variable, count)` of every derived value.
fn pairs(r: &Vrs) -> [(usize, usize, usize); 14] {
    [
        (r.dh_a, r.derived_dh_a, N),
        (r.mass, r.derived_mass, N),
        (r.com, r.derived_com, 3 * N),
        (r.inertia, r.derived_inertia, 3 * N),
        (r.sebs_waist_anchor, r.derived_sebs_waist_anchor, 3),
        (r.sebs_thigh_guide, r.derived_sebs_thigh_guide, 3),
        (r.sebs_shank_guide, r.derived_sebs_shank_guide, 3),
        (r.sebs_foot_anchor, r.derived_sebs_foot_anchor, 3),
        (r.sebs_rest_length, r.derived_sebs_rest_length, 1),
        (r.sebs_full_length, r.derived_sebs_full_length, 1),
        (r.eapb_thigh_anchor, r.derived_eapb_thigh_anchor, 3),
        (r.eapb_shank_anchor, r.derived_eapb_shank_anchor, 3),
        (r.eapb_rest_length, r.derived_eapb_rest_length, 1),
        (r.alas_lever_arm, r.derived_alas_lever_arm, 1),
    ]
}

/// The values of the `derived.*` calculated parameters, kept from the build of the physics
/// and written at initialization.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Derived([f64; DERIVED]);

impl Derived {
    /// Reads the used values out of `used` (the parameters after [`apply`]).
    pub(crate) fn read(used: &Values, r: &Vrs) -> Self {
        let mut d = [0.0; DERIVED];
        let mut k = 0;
        for (src, _, n) in pairs(r) {
            d[k..k + n].copy_from_slice(&used.real[src..src + n]);
            k += n;
        }
        Derived(d)
    }

    /// Writes them into their `derived.*` variables.
    pub(crate) fn write(&self, v: &mut Values, r: &Vrs) {
        let mut k = 0;
        for (_, dst, n) in pairs(r) {
            v.real[dst..dst + n].copy_from_slice(&self.0[k..k + n]);
            k += n;
        }
    }
}

/// The parameters the physics is built from: `v` itself with `scaling = explicit`; with
/// `from_body`, `v` with the segments and the devices' geometry of the module docs. Errors
/// name the parameter and its range.
pub(crate) fn apply<'a>(v: &'a Values, r: &Vrs) -> Result<Cow<'a, Values>, String> {
    match v.integer[r.scaling] {
        s if s == Scaling::Explicit as i32 => Ok(Cow::Borrowed(v)),
        s if s == Scaling::FromBody as i32 => {
            let body = Body::new(v.real[r.body_height], v.real[r.body_mass])?;
            Ok(Cow::Owned(from_body(v, r, &body)))
        }
        s => Err(format!("scaling: {s} is outside the allowed range [1, 2]")),
    }
}

/// `v` with the segments of `body` and the devices scaled with them (module docs).
fn from_body(v: &Values, r: &Vrs, body: &Body) -> Values {
    let mut w = v.clone();
    let before = path_lengths(&w, r);
    let a = leg::body_dh_a(body);
    for i in [3, 4, 7] {
        w.real[r.dh_a + i] = a[i];
    }
    for link in [2, 3, 6, 7] {
        let li = leg::body_inertia(link, body);
        w.real[r.mass + link] = li.mass;
        for k in 0..3 {
            w.real[r.com + 3 * link + k] = li.com[k];
            w.real[r.inertia + 3 * link + k] = li.inertia[(k, k)];
        }
    }
    let link_of = |vr: usize| {
        let l = v.integer[vr];
        (1..=N as i32).contains(&l).then(|| l as usize - 1)
    };
    let mut scale = |base: usize, s: f64| {
        for k in 0..3 {
            w.real[base + k] *= s;
        }
    };
    scale(r.sebs_waist_anchor, leg::stature_scale(body));
    scale(
        r.sebs_thigh_guide,
        leg::segment_scale(crate::devices::THIGH, body),
    );
    scale(
        r.sebs_shank_guide,
        leg::segment_scale(crate::devices::SHANK, body),
    );
    // (A link out of range is reported, with its name, where the devices are built.)
    for (link, point) in [
        (r.sebs_foot_link, r.sebs_foot_anchor),
        (r.eapb_thigh_link, r.eapb_thigh_anchor),
        (r.eapb_shank_link, r.eapb_shank_anchor),
    ] {
        if let Some(l) = link_of(link) {
            scale(point, leg::segment_scale(l, body));
        }
    }
    if let Some(l) = link_of(r.alas_joint) {
        w.real[r.alas_lever_arm] *= leg::segment_scale(l, body);
    }
    if let (Some(b), Some(a)) = (before, path_lengths(&w, r)) {
        for (len, ratio) in [
            (r.sebs_rest_length, a.0 / b.0),
            (r.sebs_full_length, a.0 / b.0),
            (r.eapb_rest_length, a.1 / b.1),
        ] {
            if ratio.is_finite() {
                w.real[len] *= ratio;
            }
        }
    }
    w
}

/// The SEBS band's path length and the EAP band's length at the straight leg (`q = 0`) with
/// the kinematics and attachment points of `v`; `None` if they do not describe a chain or a
/// link (then the build of the physics reports the parameter).
fn path_lengths(v: &Values, r: &Vrs) -> Option<(f64, f64)> {
    let mut specs = joint_specs(v, r);
    for s in &mut specs {
        s.inertia = leg::massless_frame();
    }
    let chain = Chain::<N>::new(&specs).ok()?;
    let mut ws = Workspace::<N>::new();
    forward_kinematics(&chain, &mut ws, &SVector::zeros());
    let p = |base: usize| Vector3::new(v.real[base], v.real[base + 1], v.real[base + 2]);
    let at = |link: usize, base: usize| {
        let l = v.integer[link];
        if (1..=N as i32).contains(&l) {
            ws.point_position(l as usize - 1, &p(base))
        } else {
            None
        }
    };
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
