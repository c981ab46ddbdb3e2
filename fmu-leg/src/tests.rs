//! Unit tests of the leg model through the `fmi_core::Model` trait.
use super::*;
use crate::model::{I_ALAS, I_EAP, I_SEBS};
use fmi_core::{CollectCtx, Model, StateReader, StateWriter, Table, Values};
use limb::forward_dynamics;
use limb::OdeSystem;
use nalgebra::Vector3;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts heap allocations per thread, to prove `do_step` allocation-free.
struct Counting;
thread_local! {
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}
// SAFETY: forwards to the system allocator; only counts.
#[allow(unsafe_code)]
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCS.with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(p, l) }
    }
}
#[global_allocator]
static GLOBAL: Counting = Counting;

pub(crate) fn allocations() -> usize {
    ALLOCS.with(|c| c.get())
}

/// The model's shared data, built once for all tests (the table declared once, leg.toml
/// parsed once).
fn meta() -> &'static fmi_core::Meta<Leg> {
    static META: std::sync::OnceLock<fmi_core::Meta<Leg>> = std::sync::OnceLock::new();
    META.get_or_init(|| fmi_core::Meta::build().unwrap())
}

pub(crate) fn setup() -> (Table, Values) {
    let m = meta();
    (m.table.clone(), m.defaults.clone())
}

/// A leg built from `v` with the declared references.
pub(crate) fn new_leg(v: &Values) -> Result<Leg, String> {
    meta().model(v)
}

/// Every variable of the table is held by exactly one handle of [`crate::Vars`].
#[test]
fn the_handles_cover_the_table_exactly() {
    let m = meta();
    fmi_core::handle::check(&m.table, &m.vars).unwrap();
}

pub(crate) fn vr(t: &Table, name: &str) -> usize {
    t.by_name(name).unwrap_or_else(|| panic!("{name}")).vr as usize
}

pub(crate) fn start(v: &mut Values) -> (Leg, CollectCtx) {
    let mut leg = new_leg(v).unwrap();
    let mut ctx = CollectCtx::default();
    leg.initialize(v, &mut ctx).unwrap();
    (leg, ctx)
}

#[test]
fn relaxed_leg_in_microgravity_stays_put() {
    let (_t, mut v) = setup();
    let (mut leg, mut ctx) = start(&mut v);
    let x0 = *leg.state();
    for k in 0..20 {
        leg.do_step(&mut v, k as f64 * 0.01, 0.01, &mut ctx)
            .unwrap();
    }
    assert!((leg.state() - x0).norm() < 1e-12);
    assert!(ctx.messages.is_empty(), "{:?}", ctx.messages);
}

#[test]
fn chain_from_the_data_file_is_limbs_table_i_leg() {
    let (_t, v) = setup();
    let leg = new_leg(&v).unwrap();
    let ours = leg.chain().specs();
    let theirs = limb::leg::table_i_specs();
    let reference = limb::leg::table_i_leg().unwrap();
    assert_eq!(reference.specs(), &theirs[..]);
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-15 * (1.0 + a.abs().max(b.abs()));
    for i in 0..N {
        let (a, b) = (&ours[i], &theirs[i]);
        assert_eq!(a.name, b.name);
        assert_eq!(a.parent, b.parent);
        assert_eq!(a.offset, b.offset);
        let (Placement::ModifiedDh(ra), Placement::ModifiedDh(rb)) = (a.placement, b.placement)
        else {
            panic!("joint {i}: not modified DH");
        };
        for (x, y) in [
            (ra.alpha, rb.alpha),
            (ra.a, rb.a),
            (ra.theta, rb.theta),
            (ra.d, rb.d),
        ] {
            assert!(close(x, y), "joint {i}: DH {x} vs {y}");
        }
        assert!(close(a.inertia.mass, b.inertia.mass), "joint {i} mass");
        assert_eq!(a.armature, b.armature, "joint {i} armature");
        assert!(
            (a.inertia.com - b.inertia.com).norm() < 1e-15,
            "joint {i} com"
        );
        assert!(
            (a.inertia.inertia - b.inertia.inertia).norm() < 1e-15,
            "joint {i} inertia"
        );
        assert_eq!(
            a.limits.max_torque, b.limits.max_torque,
            "joint {i} max torque"
        );
        // The documented difference (README "Ranges of motion"): the ankle rotation widened
        // to -20 deg to hold the paper's relaxed pose (-18 deg). Ankle flexion is limb's
        // [-35, 20] deg too (dorsiflexion positive).
        let (lo, hi) = match i {
            6 => ((-20f64).to_radians(), 10f64.to_radians()),
            _ => (b.limits.lower, b.limits.upper),
        };
        assert!(
            close(a.limits.lower, lo) && close(a.limits.upper, hi),
            "joint {i} limits"
        );
    }
}

use limb::Placement;

fn run(v: &Values, h: f64, t_end: f64) -> (State, Vec<(Category, String)>) {
    let mut v = v.clone();
    let (mut leg, mut ctx) = start(&mut v);
    let n = (t_end / h).round() as usize;
    for k in 0..n {
        leg.do_step(&mut v, k as f64 * h, h, &mut ctx).unwrap();
    }
    (*leg.state(), ctx.messages)
}

use fmi_core::Category;

#[test]
fn one_and_ten_millisecond_steps_agree() {
    let (t, mut v) = setup();
    for k in 0..3 {
        v.real[vr(&t, &format!("gravity[{}]", k + 1))] = [0.0, -9.81, 0.0][k];
    }
    v.real[vr(&t, "tau_human[3]")] = 50.0;
    v.real[vr(&t, "tau_human[4]")] = 5.0;
    v.real[vr(&t, "band_force_command")] = 60.0;
    v.real[vr(&t, "alas_command")] = 2.0;
    v.real[vr(&t, "eapb_voltage")] = 3000.0;
    let (a, _) = run(&v, 0.001, 0.2);
    let (b, _) = run(&v, 0.01, 0.2);
    let d = (a - b).amax();
    assert!(d < 1e-9, "1 ms vs 10 ms differ by {d}");
    assert!(a[2] > 0.05, "the hip moved: {}", a[2]);
}

#[test]
fn do_step_does_not_allocate() {
    let (t, mut v) = setup();
    v.real[vr(&t, "gravity[2]")] = -9.81;
    v.real[vr(&t, "band_force_command")] = 60.0;
    v.integer[vr(&t, "f_ext_link")] = 4;
    v.real[vr(&t, "f_ext[1]")] = 3.0;
    let (mut leg, mut ctx) = start(&mut v);
    leg.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
    let before = allocations();
    for k in 1..50 {
        leg.do_step(&mut v, k as f64 * 0.001, 0.001, &mut ctx)
            .unwrap();
    }
    assert_eq!(allocations() - before, 0);
}

#[test]
fn wall_hit_at_speed_never_pulls_rebounds_little_and_holds() {
    let (t, mut v) = setup();
    // Knee moving towards its extension limit (+2 deg) at 3 rad/s, microgravity. The damping
    // term alone, 2 sqrt(K M_44) x 3 rad/s = 113 N.m with the old M_ii damping, no longer
    // decides anything: the wall holds (break torque 134 N.m on K |x| only).
    v.real[vr(&t, "qd_start[4]")] = 3.0;
    let mut leg = new_leg(&v).unwrap();
    let mut ctx = CollectCtx::default();
    leg.initialize(&mut v, &mut ctx).unwrap();
    let upper = 2f64.to_radians();
    let (mut hit, mut peak, mut v_in, mut v_out) = (None, 0.0f64, 0.0f64, None);
    for k in 0..400 {
        let before = leg.state()[N + 3];
        leg.do_step(&mut v, k as f64 * 0.001, 0.001, &mut ctx)
            .unwrap();
        let (q, qd) = (leg.state()[3], leg.state()[N + 3]);
        // The wall only ever pushes the knee back (towards flexion, negative torque).
        assert!(
            v.real[vr(&t, "tau_wall[4]")] <= 0.0,
            "the wall pulled at step {k}"
        );
        // Its elastic part, what a break is judged on, is -K x.
        let elastic = -1000.0 * (q - upper).max(0.0);
        assert!((v.real[vr(&t, "tau_wall_elastic[4]")] - elastic).abs() < 1e-9);
        if q > upper && hit.is_none() {
            hit = Some(k);
            v_in = before;
        }
        if hit.is_some() {
            peak = peak.max(q - upper);
            if q <= upper && v_out.is_none() {
                v_out = Some(-qd);
            }
        }
    }
    assert!(hit.is_some());
    assert!(peak > 0.0 && peak < 0.1, "penetration {peak}");
    // A clipped critically damped wall lets go at e^-2 = 0.135 of the impact speed (the
    // other joints, free in microgravity, and the knee spring change it a little).
    let v_out = v_out.expect("the knee left the wall");
    assert!(
        v_out > 0.0 && v_out < 0.16 * v_in,
        "left at {v_out} after {v_in}"
    );
    assert!(!leg.model.walls()[3].is_broken());
    assert!(
        ctx.messages.iter().any(|(c, m)| *c == Category::Events
            && m.contains("joint 4 (knee_flexion) reached its upper limit")),
        "{:?}",
        ctx.messages
    );
}

#[test]
fn wall_breaks_above_its_break_torque_and_names_the_joint() {
    let (t, mut v) = setup();
    v.real[vr(&t, "qd_start[4]")] = 3.0;
    v.real[vr(&t, "break_torque[4]")] = 5.0;
    let k_wall = v.real[vr(&t, "wall_stiffness[4]")];
    let upper = v.real[vr(&t, "q_upper[4]")];
    let mut leg = new_leg(&v).unwrap();
    let mut ctx = CollectCtx::default();
    leg.initialize(&mut v, &mut ctx).unwrap();
    let (mut max_elastic, mut max_q) = (0.0f64, 0.0f64);
    for k in 0..300 {
        leg.do_step(&mut v, k as f64 * 0.001, 0.001, &mut ctx)
            .unwrap();
        let q = leg.state()[3];
        if !v.boolean[vr(&t, "broken[4]")] {
            max_elastic = max_elastic.max(k_wall * (q - upper).max(0.0));
        }
        max_q = max_q.max(q);
    }
    assert!(v.boolean[vr(&t, "broken[4]")]);
    assert!(!v.boolean[vr(&t, "limit_active[4]")]);
    assert!(
        max_elastic <= 5.0,
        "elastic wall torque {max_elastic} above the break torque was held"
    );
    assert!(
        max_q > 10f64.to_radians(),
        "the broken knee went on past its limit: {max_q}"
    );
    let broke: Vec<_> = ctx
        .messages
        .iter()
        .filter(|(_, m)| m.contains("broke"))
        .collect();
    assert_eq!(broke.len(), 1, "{:?}", ctx.messages);
    assert!(
        broke[0]
            .1
            .contains("joint 4 (knee_flexion) broke: elastic wall torque"),
        "{}",
        broke[0].1
    );
}

/// Outputs of the default leg with the knee at `knee_deg`, the hip at `hip_deg`, the SMA at
/// `sma` N and the EAP band's electrostatic force `maxwell` N, at rest.
fn pose(
    t: &Table,
    v: &mut Values,
    leg: &mut Leg,
    hip_deg: f64,
    knee_deg: f64,
    sma: f64,
    maxwell: f64,
) {
    let mut x = *leg.state();
    x[2] = hip_deg.to_radians();
    x[3] = knee_deg.to_radians();
    x[I_SEBS] = sma;
    x[I_EAP] = maxwell;
    leg.model.x = x;
    leg.outputs(v);
    let _ = t;
}

#[test]
fn band_pulls_half_the_force_at_half_extension_and_maps_through_the_jacobian() {
    let (t, mut v) = setup();
    // The lag model, whose state slot is the SMA force itself.
    v.integer[vr(&t, "sebs.model")] = 1;
    let mut leg = new_leg(&v).unwrap();
    let mut ctx = CollectCtx::default();
    leg.initialize(&mut v, &mut ctx).unwrap();
    // Full extension: the straight leg's band path is sebs.full_length long.
    let full = v.real[vr(&t, "sebs.full_length")];
    let rest = v.real[vr(&t, "sebs.rest_length")];
    assert!((v.real[vr(&t, "band_length")] - full).abs() < 1e-6);
    // Bend the knee until the band is at 50 % extension, with the SMA at 80 N.
    let mut x = *leg.state();
    x[I_SEBS] = 80.0;
    let target = rest + 0.5 * (full - rest);
    let (mut lo, mut hi) = (-2.4, 0.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        x[3] = mid;
        leg.model.x = x;
        leg.outputs(&mut v);
        if v.real[vr(&t, "band_length")] > target {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    assert!((v.real[vr(&t, "band_extension")] - 0.5).abs() < 1e-9);
    assert!((v.real[vr(&t, "band_force")] - 40.0).abs() < 1e-7);
    // Virtual work: tau_device . dq = -F dL for a small joint motion (the guides' forces are
    // the vector sums of the band on either side, so the path's length is what counts).
    let tau: Vec<f64> = (1..=N)
        .map(|i| v.real[vr(&t, &format!("tau_device[{i}]"))])
        .collect();
    let l0 = v.real[vr(&t, "band_length")];
    for j in 0..N {
        let mut y = x;
        y[j] += 1e-6;
        leg.model.x = y;
        leg.outputs(&mut v);
        let dl = v.real[vr(&t, "band_length")] - l0;
        assert!(
            (tau[j] * 1e-6 + 40.0 * dl).abs() < 1e-9,
            "joint {j}: {} vs {}",
            tau[j] * 1e-6,
            -40.0 * dl
        );
    }
}

/// The SEBS resists knee extension (negative knee torque: knee flexion is negative) at every
/// knee angle where it pulls, from full flexion to the extension limit, with the hip straight
/// and flexed as in the paper's Fig. 8 (47 deg); its force grows as the leg stretches and is
/// the commanded force at full extension (Fig. 7). The review's figures were +0.32 N.m
/// (extending) at -5 deg, -7.1 at -30 and -12.1 at -60 (80 N, the old waist-to-foot line).
#[test]
fn band_resists_knee_extension_at_every_angle_and_its_force_grows_as_the_leg_stretches() {
    let (t, mut v) = setup();
    // The lag model, whose state slot is the SMA force itself.
    v.integer[vr(&t, "sebs.model")] = 1;
    let (mut leg, _) = start(&mut v);
    let tau4 = vr(&t, "tau_device[4]");
    let force = vr(&t, "band_force");
    for hip in [0.0, 47.0] {
        let mut last_force = -1.0;
        let mut pulled = 0;
        for knee in -140..=2 {
            pose(&t, &mut v, &mut leg, hip, knee as f64, 80.0, 0.0);
            let f = v.real[force];
            assert!(
                f >= last_force - 1e-12,
                "hip {hip}, knee {knee}: force fell to {f}"
            );
            last_force = f;
            if f > 0.0 {
                pulled += 1;
                assert!(
                    v.real[tau4] < 0.0,
                    "hip {hip}, knee {knee} deg: band torque {} does not resist extension",
                    v.real[tau4]
                );
            }
        }
        assert!(pulled > 100, "the band pulled at only {pulled} angles");
    }
    let mut rows = Vec::new();
    for knee in [-60.0, -30.0, -5.0] {
        pose(&t, &mut v, &mut leg, 0.0, knee, 80.0, 0.0);
        rows.push((knee, v.real[force], v.real[tau4]));
    }
    eprintln!("80 N, hip 0: (knee deg, band force N, knee torque N.m) {rows:?}");
    assert!(rows[0].1 < rows[1].1 && rows[1].1 < rows[2].1, "{rows:?}");
    assert!(rows.iter().all(|r| r.2 < 0.0), "{rows:?}");
    // At full extension (straight leg) the band pulls the whole commanded force.
    pose(&t, &mut v, &mut leg, 0.0, 0.0, 80.0, 0.0);
    assert!((v.real[force] - 80.0).abs() < 1e-3, "{}", v.real[force]);
}

/// The EAPB is a dielectric-elastomer band: prestretched it pulls (resisting knee extension)
/// at 0 V, and the voltage's electrostatic force lowers that pull, down to slack.
#[test]
fn eapb_voltage_relieves_the_prestretched_band() {
    let (t, mut v) = setup();
    // Default: just slack at the straight knee, so it does nothing at 0 V when flexed.
    let (mut leg, _) = start(&mut v);
    pose(&t, &mut v, &mut leg, 0.0, -5.0, 0.0, 0.0);
    assert_eq!(v.real[vr(&t, "eapb_force")], 0.0);
    // Prestretched (rest 0.30 m): 500 N/m x (0.343 - 0.30) m = 21.6 N at the straight knee.
    v.real[vr(&t, "eapb.rest_length")] = 0.30;
    let (mut leg, _) = start(&mut v);
    let mut tension = Vec::new();
    for maxwell in [0.0, 10.0, 20.0, 30.0] {
        pose(&t, &mut v, &mut leg, 0.0, -5.0, 0.0, maxwell);
        tension.push((
            v.real[vr(&t, "eapb_force")],
            v.real[vr(&t, "tau_device[4]")],
        ));
    }
    eprintln!("EAPB at knee -5 deg, F_M 0/10/20/30 N: (tension N, knee torque N.m) {tension:?}");
    assert!(tension[0].0 > 15.0 && tension[0].1 < 0.0, "{tension:?}");
    assert!(
        (tension[0].0 - tension[1].0 - 10.0).abs() < 1e-9,
        "{tension:?}"
    );
    assert!(
        tension[1].1 > tension[0].1 && tension[1].1 < 0.0,
        "{tension:?}"
    );
    assert_eq!(tension[3], (0.0, 0.0), "{tension:?}");
    // The electrostatic force follows gain V^2 through its lag.
    let gain = v.real[vr(&t, "eapb.gain")];
    v.real[vr(&t, "eapb_voltage")] = 3000.0;
    let (mut leg, mut ctx) = start(&mut v);
    for k in 0..1000 {
        leg.do_step(&mut v, k as f64 * 1e-3, 1e-3, &mut ctx)
            .unwrap();
    }
    let fm = v.real[vr(&t, "eapb_electrostatic_force")];
    assert!((fm - gain * 9e6).abs() < 1e-6 * gain * 9e6, "{fm}");
}

#[test]
fn sma_heats_fast_and_cools_slowly() {
    // The first-order lag option (sebs.model 1); the wire model: tests_sma.rs.
    let (t, mut v) = setup();
    v.integer[vr(&t, "sebs.model")] = 1;
    let (mut leg, mut ctx) = start(&mut v);
    v.real[vr(&t, "band_force_command")] = 80.0;
    for k in 0..500 {
        leg.do_step(&mut v, k as f64 * 0.001, 0.001, &mut ctx)
            .unwrap();
    }
    let heated = v.real[vr(&t, "sma_force")];
    assert!(
        (heated - 80.0 * (1.0 - (-1.0f64).exp())).abs() < 1e-6,
        "{heated}"
    );
    v.real[vr(&t, "band_force_command")] = 0.0;
    for k in 0..500 {
        leg.do_step(&mut v, 0.5 + k as f64 * 0.001, 0.001, &mut ctx)
            .unwrap();
    }
    let cooled = v.real[vr(&t, "sma_force")];
    assert!(
        (cooled - heated * (-0.5f64 / 4.8).exp()).abs() < 1e-6,
        "{cooled}"
    );
}

#[test]
fn bad_parameters_are_errors_naming_the_parameter() {
    let (t, v) = setup();
    for (name, value, expect) in [
        (
            "mass[3]",
            -1.0,
            "mass[3]: joint 3 (hip_flexion): mass must be >= 0",
        ),
        // Joints are numbered as the variables are: mass[4] is the knee's link.
        (
            "mass[4]",
            0.0,
            "inertia[4,1..3]: joint 4 (knee_flexion): inertia must be zero for a massless frame",
        ),
        ("q_lower[4]", 1.0, "q_lower[4] / q_upper[4]"),
        (
            "sebs.full_length",
            0.4,
            "sebs.full_length: 0.4 must be greater than sebs.rest_length 0.5",
        ),
        ("inertia[7,1]", 0.1, "inertia[7,1..3]"),
    ] {
        let mut w = v.clone();
        w.real[vr(&t, name)] = value;
        let e = new_leg(&w).unwrap_err();
        assert!(e.starts_with(expect), "{name}: {e}");
    }
}

#[test]
fn state_round_trips() {
    let (t, mut v) = setup();
    v.real[vr(&t, "qd_start[4]")] = 3.0;
    v.real[vr(&t, "break_torque[4]")] = 5.0;
    v.real[vr(&t, "band_force_command")] = 50.0;
    let (mut leg, mut ctx) = start(&mut v);
    for k in 0..100 {
        leg.do_step(&mut v, k as f64 * 0.001, 0.001, &mut ctx)
            .unwrap();
    }
    let mut w = StateWriter::default();
    leg.save(&mut w);
    let mut other = new_leg(&v).unwrap();
    other.load(&mut StateReader::new(&w.buf)).unwrap();
    assert_eq!(other.state(), leg.state());
    assert_eq!(other.model.walls(), leg.model.walls());
    let (mut v1, mut v2) = (v.clone(), v.clone());
    leg.do_step(&mut v1, 0.1, 0.01, &mut ctx).unwrap();
    other.do_step(&mut v2, 0.1, 0.01, &mut ctx).unwrap();
    assert_eq!(v1, v2);
    let e = other.load(&mut StateReader::new(&w.buf[..20])).unwrap_err();
    assert!(e.contains("state"), "{e}");
}

#[test]
fn derivative_with_link_forces_in_the_rnea_equals_jacobian_transpose_torques() {
    // Every load active: gravity, human torques, SEBS at 80 N, ALAS, EAPB, an external force
    // on the lower leg, walls in contact; a bent, moving leg.
    let (t, mut v) = setup();
    v.real[vr(&t, "gravity[2]")] = -9.81;
    v.integer[vr(&t, "sebs.model")] = 1; // the state slot is the SMA force
    let (mut leg, _ctx) = start(&mut v);
    leg.inputs.tau_human = JointVector::from_fn(|i, _| 3.0 - i as f64);
    leg.inputs.f_ext_link = Some(3);
    leg.inputs.f_ext = Vector3::new(4.0, -2.0, 7.0);
    leg.inputs.f_ext_point = Vector3::new(0.2, 0.03, -0.01);
    let mut x = *leg.state();
    for i in 0..N {
        x[i] = [0.1, -0.2, 0.9, -1.1, 0.3, -0.2, -0.4, 0.6][i];
        x[N + i] = 0.3 * (i as f64 - 3.5);
    }
    x[I_SEBS] = 80.0;
    x[I_ALAS] = 4.0;
    x[I_EAP] = 12.0;
    let inputs = leg.inputs;
    let mut rhs = leg.model.rhs(&inputs);
    let (tau, parts) = rhs.torques(&x);
    assert!(parts.wall.norm() > 0.0, "some wall in contact");
    assert!(parts.ext.norm() > 0.0 && parts.device.norm() > 0.0);
    let q: JointVector = x.fixed_rows::<N>(0).into_owned();
    let qd: JointVector = x.fixed_rows::<N>(N).into_owned();
    let want = forward_dynamics(rhs.chain, rhs.ws, &q, &qd, &tau, &rhs.p.gravity).unwrap();
    let mut dx = State::zeros();
    rhs.derivative(0.0, &x, &mut dx).unwrap();
    let got = dx.fixed_rows::<N>(N).into_owned();
    assert!((got - want).norm() < 1e-12 * want.norm(), "{got} vs {want}");
    assert_eq!(dx.fixed_rows::<N>(0).into_owned(), qd);
}

/// Sets the solver parameter (2: adaptive Dormand–Prince) with its tolerance.
fn adaptive(t: &Table, v: &mut Values, rtol: f64) {
    v.integer[vr(t, "solver")] = SolverItem::DormandPrince as i32;
    v.real[vr(t, "solver_tolerance")] = rtol;
}

/// The loads of `one_and_ten_millisecond_steps_agree`: the hip flexes under gravity and the
/// knee is pushed into its extension wall, which it hits hard enough to break.
fn loaded(t: &Table, v: &mut Values) {
    v.real[vr(t, "gravity[2]")] = -9.81;
    v.real[vr(t, "tau_human[3]")] = 50.0;
    v.real[vr(t, "tau_human[4]")] = 5.0;
    v.real[vr(t, "band_force_command")] = 60.0;
    v.real[vr(t, "alas_command")] = 2.0;
    v.real[vr(t, "eapb_voltage")] = 3000.0;
}

#[test]
fn adaptive_solver_agrees_with_fine_rk4_where_the_motion_is_smooth() {
    let (t, mut v) = setup();
    loaded(&t, &mut v);
    v.boolean[vr(&t, "limits_enabled")] = false;
    let mut fine = v.clone();
    fine.real[vr(&t, "max_step")] = 1e-4;
    let (reference, _) = run(&fine, 0.001, 0.5);
    adaptive(&t, &mut v, 1e-9);
    let (a, _) = run(&v, 0.001, 0.5);
    let (b, _) = run(&v, 0.01, 0.5);
    assert!(reference[2] > 0.3, "the hip moved: {}", reference[2]);
    let d_ref = (a - reference).fixed_rows::<N>(0).amax();
    let d_h = (a - b).fixed_rows::<N>(0).amax();
    assert!(d_ref < 1e-7, "solver 2 vs RK4 at 0.1 ms: {d_ref} rad");
    assert!(d_h < 1e-6, "solver 2 at 1 ms vs 10 ms: {d_h} rad");
}

#[test]
fn at_a_wall_break_rk4_converges_to_the_adaptive_solvers_answer() {
    // The knee is pushed into its extension wall (30 N.m of human torque against a 20 N.m
    // break torque): the elastic wall torque K x rises through 20 N.m and the wall breaks.
    // RK4 checks the walls after each internal step, so it breaks up to a step late; solver 2
    // stops at the break. Solver 2's answer is the same at every tolerance and communication
    // step, and RK4's approaches it as max_step shrinks, to first order.
    let (t, mut v) = setup();
    loaded(&t, &mut v);
    // The SEBS lag: solver 2 updates the wire model's transformation history only at events
    // and communication points (fmu-leg/README, "The SEBS actuator"), which leaves a 1e-5 rad
    // floor between the solvers while the wire heats through As; this test is about the wall.
    v.integer[vr(&t, "sebs.model")] = 1;
    v.real[vr(&t, "tau_human[4]")] = 30.0;
    v.real[vr(&t, "break_torque[4]")] = 20.0;
    let knee = |x: &State| x[3];
    let mut w = v.clone();
    adaptive(&t, &mut w, 1e-9);
    let (exact, msgs) = run(&w, 0.001, 0.5);
    assert!(
        msgs.iter()
            .any(|(_, m)| m.contains("joint 4 (knee_flexion) broke")),
        "{msgs:?}"
    );
    adaptive(&t, &mut w, 1e-7);
    let (loose, _) = run(&w, 0.01, 0.5);
    assert!((knee(&exact) - knee(&loose)).abs() < 1e-6);
    // RK4 breaks up to one internal step late, so its error is first order in max_step with a
    // factor that depends on where in its step the break falls: bounded by C max_step (the
    // break torque acting up to max_step too long on the knee's 0.35 kg.m2 for the 0.4 s left
    // gives C of order 10 rad/s), not falling by a fixed factor per decade.
    let mut last = f64::INFINITY;
    for max_step in [1e-3, 1e-4, 1e-5] {
        let mut r = v.clone();
        r.real[vr(&t, "max_step")] = max_step;
        let (x, _) = run(&r, 0.001, 0.5);
        let d = (knee(&x) - knee(&exact)).abs();
        eprintln!(
            "RK4 at {max_step} s: knee {:.4} deg, {d:e} rad off solver 2",
            knee(&x).to_degrees()
        );
        assert!(
            d < 10.0 * max_step,
            "RK4 at {max_step} s: knee off by {d} rad"
        );
        last = d;
    }
    assert!(last < 1e-3, "RK4 at 0.01 ms still off by {last} rad");
}

#[test]
fn adaptive_solver_breaks_a_wall_at_its_break_torque_located_in_time() {
    // The knee starts 1e-5 rad inside its +2 deg extension limit at rest and is pushed into the
    // wall with 12 N.m: its elastic wall torque rises towards 12 N.m and passes the 10 N.m
    // break torque inside the step.
    let (t, mut v) = setup();
    v.real[vr(&t, "q_start[4]")] = 2f64.to_radians() - 1e-5;
    v.real[vr(&t, "tau_human[4]")] = 12.0;
    v.real[vr(&t, "break_torque[4]")] = 10.0;
    adaptive(&t, &mut v, 1e-8);
    let mut leg = new_leg(&v).unwrap();
    let mut ctx = CollectCtx::default();
    leg.initialize(&mut v, &mut ctx).unwrap();
    // One 0.3 s communication step: the contact and the break happen inside it.
    leg.do_step(&mut v, 0.0, 0.3, &mut ctx).unwrap();
    assert!(v.boolean[vr(&t, "broken[4]")]);
    let msgs: Vec<&String> = ctx.messages.iter().map(|(_, m)| m).collect();
    let reached = msgs
        .iter()
        .position(|m| m.contains("joint 4 (knee_flexion) reached its upper limit"));
    let broke = msgs
        .iter()
        .position(|m| m.contains("joint 4 (knee_flexion) broke"));
    assert!(
        matches!((reached, broke), (Some(r), Some(b)) if r < b),
        "{msgs:?}"
    );
    // The event stops the integration where K |x| reaches 10 N.m: the torque the message
    // reports is the break torque itself.
    let m = msgs[broke.unwrap()];
    let torque: f64 = m
        .split("wall torque ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|x| x.parse().ok())
        .unwrap_or_else(|| panic!("no torque in {m}"));
    assert!((torque.abs() - 10.0).abs() < 1e-3, "{m}");
}

/// A deterministic uniform generator in [-1, 1) (SplitMix64).
fn splitmix(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

#[test]
fn adaptive_solver_survives_a_leg_with_broken_joints_under_random_torques() {
    // Up to 60 N.m on every joint, changed every 0.2 s, under earth gravity for 2 s. The
    // walls break on their elastic torque only; the toes' wall (30 N.m) and the ankle's
    // (33.1-69.5 N.m, cadaver failure moments, limb::leg) give way, and the broken joints are
    // then held by their end stops. Solver 2 must finish every run with a finite state and
    // energies.
    let (t, mut v) = setup();
    v.real[vr(&t, "gravity[2]")] = -9.81;
    adaptive(&t, &mut v, 1e-7);
    let tau0 = vr(&t, "tau_human[1]");
    let mut broken_runs = 0;
    for run_index in 0..5u64 {
        let mut v = v.clone();
        let (mut leg, mut ctx) = start(&mut v);
        let mut rng = run_index + 1;
        for k in 0..2000 {
            if k % 200 == 0 {
                for i in 0..N {
                    v.real[tau0 + i] = 60.0 * splitmix(&mut rng);
                }
            }
            leg.do_step(&mut v, k as f64 * 0.001, 0.001, &mut ctx)
                .unwrap_or_else(|e| panic!("run {run_index} failed at step {k}: {e:?}"));
        }
        assert!(leg.state().as_slice().iter().all(|x| x.is_finite()));
        let (ek, ep) = leg.energies();
        assert!(ek.is_finite() && ep.is_finite());
        if leg.model.walls().iter().any(|w| w.is_broken()) {
            broken_runs += 1;
        }
    }
    assert!(
        broken_runs >= 4,
        "the scenario broke joints in {broken_runs} of 5 runs"
    );
}

/// The review's fall: the leg let go from rest under 1 g with the hip flexed 1 rad and the knee
/// flexed 1 rad swings down, the knee reaching its extension wall at about 14 rad/s. A healthy
/// joint does not break in a plain fall: nothing breaks, with either solver (it broke hip
/// flexion and knee within 0.2 s when the break was judged on the damping term).
#[test]
fn a_leg_let_go_from_rest_under_gravity_breaks_nothing_with_either_solver() {
    let (t, mut v) = setup();
    v.real[vr(&t, "gravity[2]")] = -9.81;
    v.real[vr(&t, "q_start[3]")] = 1.0;
    v.real[vr(&t, "q_start[4]")] = -1.0;
    for solver in [1, 2] {
        let mut w = v.clone();
        if solver == 2 {
            adaptive(&t, &mut w, 1e-8);
        }
        let (mut leg, mut ctx) = start(&mut w);
        let (mut peak_speed, mut peak_ratio, mut peak_total) = (0.0f64, 0.0f64, 0.0f64);
        for k in 0..3000 {
            leg.do_step(&mut w, k as f64 * 1e-3, 1e-3, &mut ctx)
                .unwrap();
            peak_speed = peak_speed.max(leg.state()[N + 3].abs());
            for i in 0..N {
                let wall = &leg.model.walls()[i];
                let elastic = wall.elastic_torque(leg.state()[i]).abs();
                peak_ratio = peak_ratio.max(elastic / wall.break_torque);
                peak_total = peak_total.max(w.real[vr(&t, &format!("tau_wall[{}]", i + 1))].abs());
            }
        }
        eprintln!(
            "solver {solver}: peak knee speed {peak_speed:.1} rad/s, largest elastic wall torque \
             {:.0} % of its break torque, largest wall torque (with damping) {peak_total:.1} N.m",
            100.0 * peak_ratio
        );
        assert!(
            peak_speed > 10.0,
            "the fall is not the review's: {peak_speed} rad/s"
        );
        assert!(
            leg.model.walls().iter().all(|w| !w.is_broken()),
            "solver {solver}: {:?}",
            ctx.messages
        );
        assert!(peak_ratio < 0.8, "solver {solver}: {peak_ratio}");
    }
}

/// A real overload still breaks: 300 N.m of hyperextension on the knee breaks its wall (at
/// K x = 134 N.m, 7.7 deg past the limit), with either solver; 100 N.m is held.
#[test]
fn a_300_nm_hyperextension_breaks_the_knee_and_100_nm_does_not() {
    let (t, v) = setup();
    for solver in [1, 2] {
        for (torque, breaks) in [(100.0, false), (300.0, true)] {
            let mut w = v.clone();
            if solver == 2 {
                adaptive(&t, &mut w, 1e-8);
            }
            w.real[vr(&t, "tau_human[4]")] = torque;
            let (mut leg, mut ctx) = start(&mut w);
            // (Driven on by 300 N.m, the broken knee then rests on its end stop.)
            for k in 0..500 {
                leg.do_step(&mut w, k as f64 * 1e-3, 1e-3, &mut ctx)
                    .unwrap();
            }
            assert_eq!(
                w.boolean[vr(&t, "broken[4]")],
                breaks,
                "solver {solver}, {torque} N.m: {:?}",
                ctx.messages
            );
            if !breaks {
                // Held at the static penetration torque / K (0.1 rad) beyond +2 deg.
                let x = leg.state()[3] - 2f64.to_radians();
                assert!((x - torque / 1000.0).abs() < 5e-3, "{x}");
            }
        }
    }
}

#[test]
fn start_and_relaxed_angles_are_bounded_by_the_shipped_ranges_of_motion() {
    use std::f64::consts::PI;
    let (t, v) = setup();
    let decl = |n: String| t.by_name(&n).unwrap_or_else(|| panic!("{n}")).decl.clone();
    for i in 1..=N {
        let (lo, hi) = (RANGE_OF_MOTION_LOWER[i - 1], RANGE_OF_MOTION_UPPER[i - 1]);
        // resources/leg.toml's walls are Table II's ranges, the same numbers.
        assert_eq!(v.real[vr(&t, &format!("q_lower[{i}]"))], lo, "q_lower[{i}]");
        assert_eq!(v.real[vr(&t, &format!("q_upper[{i}]"))], hi, "q_upper[{i}]");
        for n in ["q_start", "q_relaxed"] {
            let d = decl(format!("{n}[{i}]"));
            assert_eq!((d.min, d.max), (Some(lo), Some(hi)), "{n}[{i}]");
        }
        let d = decl(format!("q_lower[{i}]"));
        assert_eq!((d.min, d.max), (Some(-PI), Some(PI)));
    }
    assert_eq!(decl("mass[3]".into()).max, Some(50.0));
    assert_eq!(decl("dh_a[4]".into()).max, Some(1.0));
    let damping = decl("damping[4]".into());
    assert_eq!(
        (damping.causality, damping.variability),
        (
            fmi_core::Causality::CalculatedParameter,
            fmi_core::Variability::Fixed
        )
    );
}

#[test]
fn the_toe_spring_holds_the_toes_under_gravity_with_either_solver() {
    // The leg hangs at its relaxed pose under 1 g with the foot horizontal: the toes' weight
    // moment about their joint, m g c = 0.2166 kg 9.81 m/s2 0.0346 m = 0.0735 N.m, on the
    // default 15 N.m/rad toe spring holds them 0.28 deg down (small-angle estimate), off their
    // -30 deg wall, with either solver and after the foot's swing has settled.
    let (t, mut v) = setup();
    v.real[vr(&t, "gravity[2]")] = -9.81;
    let k = v.real[vr(&t, "stiffness[8]")];
    let sag = -(limb::leg::TOES_MASS * 9.81 * limb::leg::TOES_COM / k).to_degrees();
    for solver in [1, 2] {
        let mut w = v.clone();
        if solver == 2 {
            adaptive(&t, &mut w, 1e-8);
        }
        let (x, msgs) = run(&w, 0.01, 5.0);
        assert!(
            !msgs.iter().any(|(_, m)| m.contains("toe_flexion")),
            "solver {solver}: {msgs:?}"
        );
        let toe = x[7].to_degrees();
        assert!(
            (toe - sag).abs() < 0.1 && x[N + 7].abs() < 1e-3,
            "solver {solver}: toe at {toe} deg, {} rad/s (estimate {sag} deg)",
            x[N + 7]
        );
    }
}
