//! The derivatives against central differences of the model itself: the step's right-hand
//! side ([`LegModel::derivative`]) and the FMU's outputs (`Leg::outputs`), at 1,000 random
//! states within the ranges of motion, at states in wall contact, and at the kinks.
use super::*;
use crate::fmu::{Leg, RANGE_OF_MOTION_LOWER, RANGE_OF_MOTION_UPPER};
use crate::tests::{setup, start, vr};
use fmi_core::{Table, Values};
use nalgebra::Vector3;

/// xorshift64*: a fixed-seed generator, so every run tests the same states.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let r = (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * r
    }
}

/// The leg under test with its table and values, and the value references of the outputs.
struct Bench {
    leg: Leg,
    v: Values,
    out_vr: Vec<usize>,
    temperature_row: usize,
}

fn bench() -> Bench {
    let (t, mut v): (Table, Values) = setup();
    let (leg, _) = start(&mut v);
    let names = output_names();
    assert_eq!(names.len(), NY);
    let out_vr = names.iter().map(|n| vr(&t, n)).collect();
    let temperature_row = names.iter().position(|n| n == "sma_temperature").unwrap();
    Bench {
        leg,
        v,
        out_vr,
        temperature_row,
    }
}

/// A state within the ranges of motion: joint angles uniform in Table II's ranges (inside the
/// walls), speeds up to 2 rad/s, the wire between ambient and above `Af`, the ALAS torque and
/// the EAP force inside their ranges.
fn random_state(r: &mut Rng) -> State {
    let mut x = State::zeros();
    for i in 0..N {
        let (lo, hi) = (RANGE_OF_MOTION_LOWER[i], RANGE_OF_MOTION_UPPER[i]);
        x[i] = r.uniform(lo + 1e-3, hi - 1e-3);
        x[N + i] = r.uniform(-2.0, 2.0);
    }
    x[I_SEBS] = r.uniform(295.0, 365.0);
    x[I_ALAS] = r.uniform(-3.0, 3.0);
    x[I_EAP] = r.uniform(0.0, 20.0);
    x
}

fn random_inputs(r: &mut Rng) -> Inputs {
    let link = r.uniform(0.0, 9.0) as usize;
    Inputs {
        tau_human: JointVectorT::from_fn(|_, _| r.uniform(-5.0, 5.0)),
        band_cmd: r.uniform(-20.0, 160.0),
        alas_cmd: r.uniform(-4.0, 4.0),
        eapb_v: r.uniform(-500.0, 5500.0),
        f_ext_link: (link < N).then_some(link),
        f_ext: Vector3::from_fn(|_, _| r.uniform(-30.0, 30.0)),
        f_ext_point: Vector3::from_fn(|_, _| r.uniform(-0.05, 0.05)),
    }
}

type JointVectorT = crate::model::JointVector;

/// Sets input `k` ([`INPUT_NAMES`] order) of `u` to `value`.
fn set_input(u: &mut Inputs, k: usize, value: f64) {
    match k {
        _ if k < N => u.tau_human[k] = value,
        _ if k == N => u.band_cmd = value,
        _ if k == N + 1 => u.alas_cmd = value,
        _ if k == N + 2 => u.eapb_v = value,
        _ if k < N + 6 => u.f_ext[k - N - 3] = value,
        _ => u.f_ext_point[k - N - 6] = value,
    }
}

impl Bench {
    /// The model's own `f(x, u)` and outputs `y(x, u)` (the step's code and the FMU's).
    fn model(&mut self, x: &State, u: &Inputs) -> (State, Vec<f64>) {
        self.leg.model.set_state(*x).unwrap();
        self.leg.inputs = *u;
        let mut dx = State::zeros();
        self.leg.model.derivative(u, 0.0, &mut dx).unwrap();
        self.leg.outputs(&mut self.v);
        let y = self.out_vr.iter().map(|&r| self.v.real[r]).collect();
        (dx, y)
    }

    /// `[f; y]` as one vector.
    fn fy(&mut self, x: &State, u: &Inputs) -> Vec<f64> {
        let (dx, y) = self.model(x, u);
        dx.iter().copied().chain(y).collect()
    }

    /// Fourth-order central difference of `[f; y]` along column `col` (states, then inputs)
    /// with step `h`.
    fn difference(&mut self, x: &State, u: &Inputs, col: usize, h: f64) -> Vec<f64> {
        let mut at = |d: f64| {
            let (mut x, mut u) = (*x, *u);
            if col < S {
                x[col] += d;
            } else {
                let v = input_vector(&u)[col - S];
                set_input(&mut u, col - S, v + d);
            }
            self.fy(&x, &u)
        };
        let (p2, p1, m1, m2) = (at(2.0 * h), at(h), at(-h), at(-2.0 * h));
        (0..p1.len())
            .map(|r| (-p2[r] + 8.0 * p1[r] - 8.0 * m1[r] + m2[r]) / (12.0 * h))
            .collect()
    }
}

/// Column `col` of `[A B; C D]`.
fn column(j: &Jacobians, col: usize) -> Vec<f64> {
    let (top, bottom): (Vec<f64>, Vec<f64>) = if col < S {
        (
            j.a.column(col).iter().copied().collect(),
            j.c.column(col).iter().copied().collect(),
        )
    } else {
        (
            j.b.column(col - S).iter().copied().collect(),
            j.d.column(col - S).iter().copied().collect(),
        )
    };
    top.into_iter().chain(bottom).collect()
}

/// The difference step of column `col`: 1e-4 of the variable's size (at least 1e-4 in its
/// unit; the attack point, in metres, 1e-5; the wire temperature 2e-3 K).
fn step(x: &State, u: &Inputs, col: usize) -> f64 {
    if col >= S + N + 6 {
        return 1e-5;
    }
    if col == I_SEBS {
        // The wire's phase kinetics bends over a few kelvin: 1e-4 of 300 K would be too far.
        return 2e-3;
    }
    let v = if col < S {
        x[col]
    } else {
        input_vector(u)[col - S]
    };
    1e-4 * v.abs().max(1.0)
}

/// Compares the derivatives with differences at `(x, u)`: every entry within `tol` of the
/// difference relative to the largest entry of its row (the normwise relative error of each
/// derivative, row by row, over the states and inputs; a row's scale at least 1e-3 of its
/// value and of its unit). A column whose difference with the
/// step halved moves by more than `tol` straddles a kink of the model and is
/// skipped; returns the worst error and the number of columns skipped.
fn compare(b: &mut Bench, x: &State, u: &Inputs, tol: f64) -> (f64, usize) {
    b.leg.model.set_state(*x).unwrap();
    let jac = b.leg.model.jacobians(u).unwrap();
    let wire = b.leg.model.sebs().wire.is_some();
    let cols: Vec<Vec<f64>> = (0..S + NU)
        .map(|c| b.difference(x, u, c, step(x, u, c)))
        .collect();
    let halves: Vec<Vec<f64>> = (0..S + NU)
        .map(|c| b.difference(x, u, c, 0.5 * step(x, u, c)))
        .collect();
    let rows = S + NY;
    // Each row's scale: its largest difference, at least 1e-3 of the row's value (at least 1e-3
    // in its unit): a row that hardly moves (the foot's device torque, a sum of terms of
    // 10 N.m that nearly cancel) has differences of rounding noise, about 1e-11.
    let value = b.fy(x, u);
    let scale: Vec<f64> = (0..rows)
        .map(|r| {
            let floor = 1e-3 * value[r].abs().max(1.0);
            cols.iter().map(|c| c[r].abs()).fold(floor, f64::max)
        })
        .collect();
    let (mut worst, mut skipped) = (0.0f64, 0);
    for c in 0..S + NU {
        let exact = column(&jac, c);
        if (0..rows).any(|r| (cols[c][r] - halves[c][r]).abs() > tol * scale[r]) {
            skipped += 1;
            continue;
        }
        for r in 0..rows {
            if !wire && r == S + b.temperature_row {
                continue;
            }
            let e = (exact[r] - cols[c][r]).abs() / scale[r];
            assert!(
                e <= tol,
                "row {} column {}: exact {} difference {} (row scale {}) at x = {:?}, u = {:?}",
                row_name(r),
                col_name(c),
                exact[r],
                cols[c][r],
                scale[r],
                x.as_slice(),
                u
            );
            worst = worst.max(e);
        }
    }
    (worst, skipped)
}

fn row_name(r: usize) -> String {
    if r < S {
        format!("der({})", STATE_NAMES[r])
    } else {
        output_names()[r - S].clone()
    }
}

fn col_name(c: usize) -> &'static str {
    if c < S {
        STATE_NAMES[c]
    } else {
        INPUT_NAMES[c - S]
    }
}

#[test]
fn in_f64_the_derivative_code_computes_the_models_right_hand_side_and_outputs() {
    let mut b = bench();
    let mut r = Rng(0x5eed_0001);
    for _ in 0..200 {
        let (x, u) = (random_state(&mut r), random_inputs(&mut r));
        let (dx, y) = b.model(&x, &u);
        let (f, g) = b.leg.model.evaluate_f64(&u).unwrap();
        for i in 0..S {
            assert!((f[i] - dx[i]).abs() <= 1e-9 * (1.0 + dx[i].abs()), "{i}");
        }
        for k in 0..NY {
            if k == b.temperature_row && b.leg.model.sebs().wire.is_none() {
                continue;
            }
            let (want, got) = (y[k], g[k]);
            assert!(
                (want - got).abs() <= 1e-9 * (1.0 + want.abs()),
                "{}: {got} vs {want}",
                output_names()[k]
            );
        }
    }
}

#[test]
fn jacobians_match_central_differences_at_1000_random_states() {
    let mut b = bench();
    let mut r = Rng(0x5eed_0002);
    let (mut worst, mut skipped) = (0.0f64, 0);
    let states = 1000;
    for _ in 0..states {
        let (x, u) = (random_state(&mut r), random_inputs(&mut r));
        let (w, s) = compare(&mut b, &x, &u, 1e-6);
        worst = worst.max(w);
        skipped += s;
    }
    // Kinks (a clamp's end, a lag's switch) inside a difference stencil are rare.
    assert!(
        skipped * 1000 < states * (S + NU),
        "{skipped} columns skipped"
    );
    eprintln!(
        "worst relative error {worst:e}, {skipped} of {} columns at kinks",
        states * (S + NU)
    );
}

#[test]
fn jacobians_match_central_differences_in_wall_contact() {
    let mut b = bench();
    let mut r = Rng(0x5eed_0003);
    let mut skipped = 0;
    for k in 0..100 {
        let (mut x, u) = (random_state(&mut r), random_inputs(&mut r));
        // Two joints beyond a wall by up to 3 degrees, moving in (pushed back) or out.
        for i in [k % N, (k + 3) % N] {
            let over = r.uniform(1e-3, 0.05);
            x[i] = if k % 2 == 0 {
                RANGE_OF_MOTION_UPPER[i] + over
            } else {
                RANGE_OF_MOTION_LOWER[i] - over
            };
        }
        let (_, s) = compare(&mut b, &x, &u, 1e-6);
        skipped += s;
        assert!(b
            .leg
            .model
            .walls()
            .iter()
            .any(|w| w.penetration(x[k % N]) != 0.0));
    }
    assert!(skipped * 100 < 100 * (S + NU), "{skipped} columns skipped");
}

/// `d(dx/dt)/dx_col` by one-sided fourth-order differences on the side `sign` (+1 or -1).
fn one_sided(b: &mut Bench, x: &State, u: &Inputs, col: usize, sign: f64) -> State {
    let h = sign * 1e-5;
    let mut at = |d: f64| {
        let mut x = *x;
        x[col] += d;
        b.model(&x, u).0
    };
    let (f0, f1, f2, f3, f4) = (at(0.0), at(h), at(2.0 * h), at(3.0 * h), at(4.0 * h));
    (f0 * -25.0 + f1 * 48.0 - f2 * 36.0 + f3 * 16.0 - f4 * 3.0) / (12.0 * h)
}

fn assert_close(a: &State, b: &State, what: &str) {
    let scale = b.amax().max(1e-12);
    assert!((a - b).amax() <= 1e-5 * scale, "{what}: {a:?} vs {b:?}");
}

#[test]
fn at_a_wall_the_derivative_is_the_insides() {
    let mut b = bench();
    let mut r = Rng(0x5eed_0004);
    let u = random_inputs(&mut r);
    let knee = 3;
    let mut x = random_state(&mut r);
    x[knee] = RANGE_OF_MOTION_UPPER[knee];
    x[N + knee] = 0.5; // moving into the wall
    b.leg.model.set_state(x).unwrap();
    let a = b.leg.model.jacobians(&u).unwrap().a;
    let inside = one_sided(&mut b, &x, &u, knee, -1.0);
    let outside = one_sided(&mut b, &x, &u, knee, 1.0);
    let col: State = a.column(knee).into_owned();
    assert_close(&col, &inside, "inside");
    // The wall's stiffness makes the two sides differ: the test sees which one is returned.
    assert!((outside - inside).amax() > 1e3 * (col - inside).amax().max(1e-9));
}

#[test]
fn at_the_sma_austenite_start_the_derivative_is_the_untransformed_sides() {
    let mut b = bench();
    let mut r = Rng(0x5eed_0005);
    let mut u = random_inputs(&mut r);
    u.band_cmd = 80.0;
    let mut x = random_state(&mut r);
    let as_ = b
        .leg
        .model
        .sebs()
        .wire
        .unwrap()
        .transformation_temperatures()[2];
    x[I_SEBS] = as_;
    b.leg.model.set_state(x).unwrap();
    let a = b.leg.model.jacobians(&u).unwrap().a;
    let below = one_sided(&mut b, &x, &u, I_SEBS, -1.0);
    let col: State = a.column(I_SEBS).into_owned();
    assert_close(&col, &below, "below As");
}

#[test]
fn where_the_alas_lag_meets_its_command_the_derivative_is_the_falling_ones() {
    let mut b = bench();
    let mut r = Rng(0x5eed_0006);
    let mut u = random_inputs(&mut r);
    let mut x = random_state(&mut r);
    u.alas_cmd = 1.5;
    x[I_ALAS] = 1.5;
    b.leg.model.set_state(x).unwrap();
    let a = b.leg.model.jacobians(&u).unwrap().a;
    // The torque above the command falls towards it: the side of larger torque.
    let above = one_sided(&mut b, &x, &u, I_ALAS, 1.0);
    let below = one_sided(&mut b, &x, &u, I_ALAS, -1.0);
    let col: State = a.column(I_ALAS).into_owned();
    assert_close(&col, &above, "falling side");
    assert!((above[I_ALAS] - below[I_ALAS]).abs() > 0.1);
}

#[test]
fn directional_derivatives_are_the_jacobians_times_the_seeds() {
    let mut b = bench();
    let mut r = Rng(0x5eed_0007);
    for _ in 0..20 {
        let (x, u) = (random_state(&mut r), random_inputs(&mut r));
        b.leg.model.set_state(x).unwrap();
        let j = b.leg.model.jacobians(&u).unwrap();
        let dx = State::from_fn(|_, _| r.uniform(-1.0, 1.0));
        let du: [f64; NU] = core::array::from_fn(|_| r.uniform(-1.0, 1.0));
        let duv = SMatrix::<f64, NU, 1>::from_column_slice(&du);
        let (df, dy) = b.leg.model.directional_derivative(&u, &dx, &du).unwrap();
        let want_f = j.a * dx + j.b * duv;
        let want_y = j.c * dx + j.d * duv;
        assert!((df - want_f).amax() <= 1e-9 * want_f.amax().max(1.0));
        for k in 0..NY {
            assert!((dy[k] - want_y[k]).abs() <= 1e-9 * want_y.amax().max(1.0));
        }
        // And the state-only Jacobians are the full ones' A and B.
        let s = b.leg.model.state_jacobians(&u).unwrap();
        assert_eq!(s.a, j.a);
        assert_eq!(s.b, j.b);
    }
}

/// The largest difference between the analytic `A`, `B` and the forward-mode ones, relative
/// to the largest entry of the same row (the rows' scales differ by orders of magnitude).
fn analytic_vs_ad(b: &Bench, u: &Inputs) -> f64 {
    let fast = b.leg.model.state_jacobians(u).unwrap();
    let ad = b.leg.model.state_jacobians_ad(u).unwrap();
    let mut worst = 0.0f64;
    for r in 0..S {
        let scale = ad.a.row(r).amax().max(ad.b.row(r).amax()).max(1e-300);
        let d = (fast.a.row(r) - ad.a.row(r))
            .amax()
            .max((fast.b.row(r) - ad.b.row(r)).amax());
        worst = worst.max(d / scale);
    }
    worst
}

#[test]
fn analytic_state_jacobians_agree_with_forward_mode_at_random_states() {
    let mut b = bench();
    let mut r = Rng(0x5eed_0008);
    let mut worst = 0.0f64;
    for _ in 0..1000 {
        let (x, u) = (random_state(&mut r), random_inputs(&mut r));
        b.leg.model.set_state(x).unwrap();
        worst = worst.max(analytic_vs_ad(&b, &u));
    }
    eprintln!("largest relative difference {worst:e}");
    assert!(worst < 1e-12, "{worst:e}");
}

#[test]
fn analytic_state_jacobians_agree_with_forward_mode_in_wall_contact_and_broken() {
    let mut b = bench();
    let mut r = Rng(0x5eed_0009);
    let mut worst = 0.0f64;
    let mut pushing = 0;
    for k in 0..400 {
        let (mut x, u) = (random_state(&mut r), random_inputs(&mut r));
        // Two joints beyond a wall by up to 3 degrees, moving in or out; every fourth state
        // with a third joint broken (its residual damping).
        for i in [k % N, (k + 3) % N] {
            let over = r.uniform(1e-3, 0.05);
            x[i] = if k % 2 == 0 {
                RANGE_OF_MOTION_UPPER[i] + over
            } else {
                RANGE_OF_MOTION_LOWER[i] - over
            };
        }
        b.leg.model.set_state(x).unwrap();
        for (i, w) in b.leg.model.walls.iter_mut().enumerate() {
            w.set_broken(k % 4 == 3 && i == (k + 5) % N);
        }
        let parts = b.leg.model.parts(&u);
        pushing += parts.wall.iter().filter(|t| **t != 0.0).count();
        worst = worst.max(analytic_vs_ad(&b, &u));
    }
    eprintln!("largest relative difference {worst:e}, {pushing} walls pushing");
    assert!(pushing > 200, "{pushing}");
    assert!(worst < 1e-12, "{worst:e}");
}
