//! Times the Leg's exact derivatives in-process and prints the medians as one JSON line (for
//! scripts/bench-derivatives, which times Pinocchio and MuJoCo on the same leg beside them):
//!
//! * `rigid_body_analytic`: `d qdd / d(q, qd, tau)` of the Table I/II chain alone (the 8 x 24
//!   matrix Pinocchio's `computeABADerivatives` gives), by the analytic derivatives
//!   (`limb::rnea_derivatives::forward_dynamics_derivatives`);
//! * `rigid_body`: the same by `limb::derivatives::forward_dynamics` in `Dual<24>` (one
//!   forward-mode pass);
//! * `state_jacobians`: the Leg's `A` (19 x 19) and `B` (19 x 17) with its walls, band, SMA
//!   wire, EAPB and lags (`LegModel::state_jacobians`, analytic);
//! * `state_jacobians_ad`: the same by forward-mode AD alone (`LegModel::state_jacobians_ad`);
//! * `state_jacobians_wall`: `state_jacobians` with the knee 0.02 rad beyond its upper wall and
//!   moving into it (the wall pushing: its damping's effective inertia differentiated too);
//! * `jacobians`: `A`, `B`, `C`, `D` (`LegModel::jacobians`, `NY` outputs);
//! * `directional`: one directional derivative of the state derivatives and the outputs;
//! * `derivative`: one evaluation of the right-hand side (the step's `f64` code), for scale.
//!
//! The pose: hip flexed 30 deg, knee flexed 47 deg (the paper's Fig. 8), every joint moving at
//! 0.3 rad/s, the band commanded 80 N with its wire at 340 K (inside the austenite band).
//!
//! `cargo run --release -p fmu-leg --example jacobian_timing [CALLS]`
use fmi_core::{CollectCtx, Model, ModelExchange};
use leg::{Inputs, Leg, State, N};
use limb::dual::Dual;
use nalgebra::Vector3;
use std::hint::black_box;
use std::time::Instant;

/// Median over 7 samples of the mean time of one call (ns).
fn per_call_ns(calls: usize, mut f: impl FnMut()) -> f64 {
    f();
    let mut samples: Vec<f64> = (0..7)
        .map(|_| {
            let t0 = Instant::now();
            for _ in 0..calls {
                f();
            }
            t0.elapsed().as_nanos() as f64 / calls as f64
        })
        .collect();
    samples.sort_by(f64::total_cmp);
    samples[3]
}

fn main() {
    let outputs = leg::model::NY;
    let calls: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().expect("CALLS must be a number"))
        .unwrap_or(2000);
    let meta = fmi_core::Meta::<Leg>::build().unwrap();
    let mut v = meta.defaults.clone();
    let mut leg = meta.model(&v).unwrap();
    leg.initialize(&mut v, &mut CollectCtx::default()).unwrap();
    let q = [
        0.05,
        -0.05,
        30f64.to_radians(),
        -47f64.to_radians(),
        0.05,
        0.1,
        -0.314,
        0.05,
    ];
    let qd = [0.3; N];
    let mut x = State::zeros();
    for i in 0..N {
        x[i] = q[i];
        x[N + i] = qd[i];
    }
    x[leg::model::I_SEBS] = 340.0;
    leg.set_continuous_states(x.as_slice()).unwrap();
    let u = Inputs {
        band_cmd: 80.0,
        ..Inputs::default()
    };
    let model = leg.model().clone();

    let chain = limb::leg::table_i_leg().unwrap();
    let g = Vector3::new(0.0, 0.0, -9.81);
    let tau = [1.0; N];
    type D = Dual<24>;
    let rigid = || {
        let qq: [D; N] = core::array::from_fn(|i| D::variable(q[i], i));
        let vv: [D; N] = core::array::from_fn(|i| D::variable(qd[i], N + i));
        let tt: [D; N] = core::array::from_fn(|i| D::variable(tau[i], 2 * N + i));
        limb::derivatives::forward_dynamics(&chain, &qq, &vv, &tt, &[], &g).unwrap()
    };
    let rigid_body = per_call_ns(calls, || {
        black_box(rigid());
    });
    let rigid_body_analytic = per_call_ns(calls, || {
        black_box(
            limb::rnea_derivatives::forward_dynamics_derivatives(
                &chain,
                black_box(&q),
                &qd,
                &tau,
                &[],
                &g,
            )
            .unwrap(),
        );
    });
    let state_jacobians = per_call_ns(calls, || {
        black_box(model.state_jacobians(black_box(&u)).unwrap());
    });
    let state_jacobians_ad = per_call_ns(calls, || {
        black_box(model.state_jacobians_ad(black_box(&u)).unwrap());
    });
    let mut walled = leg.model().clone();
    let mut xw = x;
    xw[3] = walled.walls()[3].limits().1 + 0.02;
    walled.set_state(xw).unwrap();
    assert!(
        walled.parts(&u).wall[3] < 0.0,
        "the knee's wall does not push"
    );
    let state_jacobians_wall = per_call_ns(calls, || {
        black_box(walled.state_jacobians(black_box(&u)).unwrap());
    });
    let jacobians = per_call_ns(calls, || {
        black_box(model.jacobians(black_box(&u)).unwrap());
    });
    let dx = State::from_element(1.0);
    let du = [1.0; leg::model::NU];
    let directional = per_call_ns(calls, || {
        black_box(model.directional_derivative(&u, &dx, &du).unwrap());
    });
    let mut m = model.clone();
    let mut d = State::zeros();
    let derivative = per_call_ns(calls, || {
        m.derivative(&u, 0.0, &mut d).unwrap();
        black_box(&d);
    });
    // The analytic rigid-body derivatives themselves, for the script to check against
    // Pinocchio's before it trusts the timings.
    let fd = limb::rnea_derivatives::forward_dynamics_derivatives(&chain, &q, &qd, &tau, &[], &g)
        .unwrap();
    let rows = |m: &[[f64; N]; N]| {
        let r: Vec<String> = m
            .iter()
            .map(|row| {
                let v: Vec<String> = row.iter().map(|v| format!("{v:?}")).collect();
                format!("[{}]", v.join(", "))
            })
            .collect();
        format!("[{}]", r.join(", "))
    };
    let list = |a: &[f64]| {
        a.iter()
            .map(|v| format!("{v:?}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!(
        "{{\"calls\": {calls}, \"outputs\": {outputs}, \"q\": [{}], \"qd\": [{}], \"tau\": [{}], \"gravity\": [0.0, 0.0, -9.81], \
         \"rigid_body_ns\": {rigid_body:.0}, \"rigid_body_analytic_ns\": {rigid_body_analytic:.0}, \
         \"state_jacobians_ns\": {state_jacobians:.0}, \
         \"state_jacobians_ad_ns\": {state_jacobians_ad:.0}, \
         \"state_jacobians_wall_ns\": {state_jacobians_wall:.0}, \
         \"jacobians_ns\": {jacobians:.0}, \"directional_ns\": {directional:.0}, \
         \"derivative_ns\": {derivative:.0}, \"ddq_dq\": {}, \"ddq_dv\": {}, \"minv\": {}}}",
        list(&q),
        list(&qd),
        list(&tau),
        rows(&fd.d_q),
        rows(&fd.d_qd),
        rows(&fd.m_inv)
    );
}
