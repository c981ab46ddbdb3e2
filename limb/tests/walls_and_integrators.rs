//! Joint-limit walls, their break threshold, and the integrators: energy conservation with the
//! adaptive Dormand–Prince integrator, event location at wall contact, the drop test.
mod common;
use limb::*;
use nalgebra::{SVector, Vector3};

const G: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

/// The Table I leg as a 16-state ODE `[q; qd]`, optionally with joint walls (no damping
/// anywhere unless the walls have it).
struct LegOde {
    chain: Chain<8>,
    ws: Workspace<8>,
    walls: Option<[JointWall; 8]>,
}

impl LegOde {
    fn new(walls: bool, wall_stiffness: f64) -> Self {
        let chain = leg::table_i_leg().unwrap();
        // Walls on hip flexion, knee and ankle flexion; the other joints move links of tiny
        // inertia (the placeholder links), where a stiff wall would make the ODE very stiff,
        // so their walls are moved out of reach.
        let walls = walls.then(|| {
            core::array::from_fn(|i| {
                let l = chain.limits(i).unwrap();
                let (lo, hi) = if [2, 3, 5].contains(&i) {
                    (l.lower, l.upper)
                } else {
                    (-1e3, 1e3)
                };
                JointWall::new(lo, hi, wall_stiffness, 0.0, f64::INFINITY).unwrap()
            })
        });
        LegOde {
            chain,
            ws: Workspace::new(),
            walls,
        }
    }

    fn energy(&mut self, x: &SVector<f64, 16>) -> (f64, f64) {
        let q = x.fixed_rows::<8>(0).into_owned();
        let qd = x.fixed_rows::<8>(8).into_owned();
        let t = kinetic_energy(&self.chain, &mut self.ws, &q, &qd);
        let mut v = potential_energy(&self.chain, &mut self.ws, &q, &G);
        if let Some(w) = &self.walls {
            for i in 0..8 {
                v += 0.5 * w[i].stiffness * w[i].penetration(q[i]).powi(2);
            }
        }
        (t, v)
    }
}

impl OdeSystem<16> for LegOde {
    fn derivative(
        &mut self,
        _t: f64,
        x: &SVector<f64, 16>,
        dx: &mut SVector<f64, 16>,
    ) -> Result<(), &'static str> {
        let q = x.fixed_rows::<8>(0).into_owned();
        let qd = x.fixed_rows::<8>(8).into_owned();
        let mut tau = SVector::<f64, 8>::zeros();
        if let Some(w) = &self.walls {
            for i in 0..8 {
                tau[i] = w[i].torque(q[i], qd[i]);
            }
        }
        let qdd = forward_dynamics(&self.chain, &mut self.ws, &q, &qd, &tau, &G)
            .ok_or("mass matrix not positive-definite")?;
        dx.fixed_rows_mut::<8>(0).copy_from(&qd);
        dx.fixed_rows_mut::<8>(8).copy_from(&qdd);
        Ok(())
    }
    fn event_count(&self) -> usize {
        if self.walls.is_some() {
            8
        } else {
            0
        }
    }
    fn events(&mut self, _t: f64, x: &SVector<f64, 16>, g: &mut [f64; MAX_EVENTS]) {
        if let Some(w) = &self.walls {
            for i in 0..8 {
                g[i] = w[i].contact_function(x[i]);
            }
        }
    }
}

fn start_state() -> SVector<f64, 16> {
    let mut x = SVector::<f64, 16>::zeros();
    // A swing: hip flexed, knee bent, some velocity on every joint.
    let q = [0.2, -0.1, 0.8, -0.9, 0.05, 0.1, 0.05, 0.2];
    let qd = [0.5, -0.4, 2.0, -1.5, 0.3, 0.6, -0.2, 1.0];
    for i in 0..8 {
        x[i] = q[i];
        x[8 + i] = qd[i];
    }
    x
}

#[test]
fn conservative_leg_energy_drift_below_1e9_of_peak_kinetic() {
    let mut sys = LegOde::new(false, 1.0);
    let mut x = start_state();
    let (t0, v0) = sys.energy(&x);
    let e0 = t0 + v0;
    let mut dp = Dopri5::new(Dopri5Options {
        rtol: 1e-11,
        atol: 1e-11,
        ..Default::default()
    })
    .unwrap();
    let mut t = 0.0;
    let mut peak_t = t0;
    let mut worst = 0.0f64;
    for k in 1..=200 {
        let out = dp
            .integrate(&mut sys, &mut t, &mut x, k as f64 * 0.05)
            .unwrap();
        assert_eq!(out, Dopri5Outcome::Reached);
        let (tk, vk) = sys.energy(&x);
        peak_t = peak_t.max(tk);
        worst = worst.max((tk + vk - e0).abs());
    }
    assert_eq!(t, 10.0);
    eprintln!(
        "energy drift {worst:e} J, peak kinetic {peak_t} J, ratio {:e}, {} steps",
        worst / peak_t,
        dp.accepted_steps()
    );
    assert!(
        worst < 1e-9 * peak_t,
        "drift {worst:e} vs peak kinetic {peak_t}"
    );
}

#[test]
fn undamped_walls_never_add_energy_and_contacts_are_located() {
    let k_wall = 500.0;
    let mut sys = LegOde::new(true, k_wall);
    let mut x = start_state();
    // Strong swing so that several joints hit their limits.
    for i in 0..8 {
        x[8 + i] *= 3.0;
    }
    let mut dp = Dopri5::new(Dopri5Options {
        rtol: 1e-12,
        atol: 1e-12,
        ..Default::default()
    })
    .unwrap();
    let mut t = 0.0;
    let (t0, v0) = sys.energy(&x);
    let e_start = t0 + v0;
    let mut peak_t = t0;
    let mut contacts = 0;
    let mut e_entry = [f64::NAN; 8];
    let mut worst_rise = f64::NEG_INFINITY;
    while t < 0.6 {
        let out = dp.integrate(&mut sys, &mut t, &mut x, 0.6).unwrap();
        let (tk, vk) = sys.energy(&x);
        peak_t = peak_t.max(tk);
        let e = tk + vk;
        if let Dopri5Outcome::Event(hit) = out {
            let i = hit.index;
            let w = sys.walls.as_ref().unwrap()[i];
            // Stopped within event_tol of the contact: the limit is not overshot by a step.
            assert!(
                w.penetration(x[i]).abs() < 1e-9,
                "joint {i} penetrated {} at the event",
                w.penetration(x[i])
            );
            if hit.before > 0.0 {
                contacts += 1;
                e_entry[i] = e;
            } else if e_entry[i].is_finite() {
                // Leaving the wall: no energy gained across the contact.
                assert!(
                    e <= e_entry[i] + 1e-9 * peak_t,
                    "joint {i}: energy rose across contact by {:e}",
                    e - e_entry[i]
                );
                worst_rise = worst_rise.max(e - e_entry[i]);
            }
        }
        assert!(
            e <= e_start + 1e-9 * peak_t,
            "energy rose by {:e}",
            e - e_start
        );
    }
    eprintln!(
        "{contacts} wall contacts, {} steps, peak kinetic {peak_t} J, largest energy change across a contact {worst_rise:e} J",
        dp.accepted_steps()
    );
    assert!(
        contacts >= 3,
        "only {contacts} wall contacts: test does not exercise the walls"
    );
}

/// One joint of inertia `m`, pushed into its upper limit by a constant torque, with a wall.
struct Drop {
    m: f64,
    push: f64,
    wall: JointWall,
}

impl OdeSystem<2> for Drop {
    fn derivative(
        &mut self,
        _t: f64,
        x: &SVector<f64, 2>,
        dx: &mut SVector<f64, 2>,
    ) -> Result<(), &'static str> {
        dx[0] = x[1];
        dx[1] = (self.push + self.wall.torque(x[0], x[1])) / self.m;
        Ok(())
    }
    fn event_count(&self) -> usize {
        2
    }
    fn events(&mut self, _t: f64, x: &SVector<f64, 2>, g: &mut [f64; MAX_EVENTS]) {
        g[0] = self.wall.contact_function(x[0]);
        g[1] = self.wall.break_function(x[0], x[1]);
    }
}

#[test]
fn drop_onto_critically_damped_wall_at_ten_velocities_never_recrosses() {
    let (m, k) = (0.05, 500.0);
    let b = wall_damping_critical(k, m).unwrap();
    for v in [0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 3.0, 5.0, 8.0, 12.0] {
        let mut sys = Drop {
            m,
            push: 0.3,
            wall: JointWall::new(-1.0, 0.5, k, b, f64::INFINITY).unwrap(),
        };
        let mut dp = Dopri5::new(Dopri5Options {
            rtol: 1e-10,
            atol: 1e-12,
            ..Default::default()
        })
        .unwrap();
        let (mut t, mut x) = (0.0, SVector::<f64, 2>::new(0.5 - 0.01, v));
        // Falls onto the limit: the first event is the contact.
        let out = dp.integrate(&mut sys, &mut t, &mut x, 5.0).unwrap();
        assert!(
            matches!(out, Dopri5Outcome::Event(e) if e.index == 0),
            "v={v}: {out:?}"
        );
        assert!((x[0] - 0.5).abs() < 1e-9);
        // From contact on the joint stays beyond the limit: no further contact event, and the
        // state is checked at many intermediate times too.
        let mut min_pen = f64::INFINITY;
        for _ in 0..500 {
            let t_next = t + 0.01;
            let out = dp.integrate(&mut sys, &mut t, &mut x, t_next).unwrap();
            assert_eq!(
                out,
                Dopri5Outcome::Reached,
                "v={v}: re-crossed the limit at t={t}"
            );
            min_pen = min_pen.min(sys.wall.penetration(x[0]));
        }
        assert!(min_pen > 0.0, "v={v}: came back to the limit");
        // At rest at the static penetration push/K.
        assert!(x[1].abs() < 1e-6, "v={v}: still moving {}", x[1]);
        assert!((sys.wall.penetration(x[0]) - 0.3 / k).abs() < 1e-7);
    }
}

#[test]
fn sampled_wall_with_discrete_optimal_damping_never_recrosses() {
    // Real-time loop: torque computed once per sample T and held, exact motion in between.
    let (m, k, h) = (0.05, 5000.0, 1e-3);
    let b = wall_damping_discrete(k, m, h).unwrap();
    assert!(b < wall_damping_critical(k, m).unwrap());
    let push = 0.3;
    for v in [0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 3.0, 5.0, 8.0, 12.0] {
        let mut wall = JointWall::new(-1.0, 0.5, k, b, f64::INFINITY).unwrap();
        let (mut q, mut qd) = (0.5 - 1e-4, v);
        let mut touched = false;
        for _ in 0..5000 {
            let out = wall.update(q, qd);
            let a = (push + out.torque) / m;
            q += qd * h + 0.5 * a * h * h;
            qd += a * h;
            if q > 0.5 {
                touched = true;
            } else {
                assert!(!touched, "v={v}: re-crossed the limit");
            }
        }
        assert!(touched);
        assert!(
            qd.abs() < 1e-9 && (q - 0.5 - push / k).abs() < 1e-9,
            "v={v}: not at rest"
        );
    }
    // The same loop with a much larger damping overshoots back out of the wall: the discrete
    // optimum is not just "more damping is safer".
    let b_big = 4.0 * wall_damping_critical(k, m).unwrap();
    let mut wall = JointWall::new(-1.0, 0.5, k, b_big, f64::INFINITY).unwrap();
    let (mut q, mut qd) = (0.5 - 1e-4, 2.0);
    let mut touched = false;
    let mut recrossed = false;
    for _ in 0..5000 {
        let a = (push + wall.update(q, qd).torque) / m;
        q += qd * h + 0.5 * a * h * h;
        qd += a * h;
        touched |= q > 0.5;
        recrossed |= touched && q <= 0.5;
    }
    assert!(
        recrossed,
        "expected the over-damped sampled wall to chatter out of contact"
    );
}

#[test]
fn break_threshold_fires_exactly_when_wall_torque_exceeds_it() {
    let (m, k) = (0.05, 500.0);
    let b = wall_damping_critical(k, m).unwrap();
    // Direct: just below holds, just above breaks, reported once.
    let t_break = 3.0;
    let mut w = JointWall::new(-1.0, 0.5, k, 0.0, t_break).unwrap();
    let below = 0.5 + (t_break / k) * (1.0 - 1e-12);
    let above = 0.5 + (t_break / k) * (1.0 + 1e-12);
    assert!(!w.update(below, 0.0).broke && !w.is_broken());
    assert!(w.update(above, 0.0).broke && w.is_broken());
    assert_eq!(w.update(above, 0.0).torque, 0.0);
    // In a drop. An undamped wall's torque K x grows continuously: the break event is located
    // where |tau| reaches the threshold. A critically damped wall's torque is largest at the
    // contact itself (it jumps to B v there, then decays: tau = m v w e^(-w t) (2 - w t)),
    // so it breaks at the contact when B v exceeds the threshold.
    let t_break = 8.0;
    for (damping, jumps) in [(0.0, false), (b, true)] {
        let mut broke_at = Vec::new();
        for v in [0.5, 1.0, 2.0, 4.0, 8.0] {
            let mut sys = Drop {
                m,
                push: 0.3,
                wall: JointWall::new(-1.0, 0.5, k, damping, t_break).unwrap(),
            };
            let mut dp = Dopri5::new(Dopri5Options {
                rtol: 1e-10,
                atol: 1e-12,
                ..Default::default()
            })
            .unwrap();
            let (mut t, mut x) = (0.0f64, SVector::<f64, 2>::new(0.49, v));
            let mut peak = 0.0f64;
            let mut broke = false;
            while t < 1.0 {
                let t_next = (t + 0.001).min(1.0);
                let before = sys.wall.torque(x[0], x[1]);
                let out = dp.integrate(&mut sys, &mut t, &mut x, t_next).unwrap();
                let tau = sys.wall.torque(x[0], x[1]);
                if let Dopri5Outcome::Event(e) = out {
                    if e.index == 1 {
                        assert!(
                            tau.abs() >= t_break,
                            "v={v}: |tau| {} below threshold at break",
                            tau.abs()
                        );
                        if jumps && sys.wall.penetration(x[0]).abs() < 1e-9 {
                            // Broke at the contact jump: no torque an instant before.
                            assert_eq!(before, 0.0);
                            assert!((tau.abs() - damping * x[1].abs()).abs() < 1e-5);
                        } else {
                            // Located where the continuous torque reaches the threshold.
                            assert!(
                                (tau.abs() - t_break).abs() < 1e-6,
                                "v={v}: |tau| {} at break",
                                tau.abs()
                            );
                        }
                        let o = sys.wall.update(x[0], x[1]);
                        assert!(o.broke && o.torque == 0.0);
                        broke = true;
                        broke_at.push(v);
                        continue;
                    }
                }
                if !sys.wall.is_broken() {
                    peak = peak.max(tau.abs());
                    assert!(
                        !sys.wall.update(x[0], x[1]).broke,
                        "v={v}: broke without an event"
                    );
                }
            }
            // Held exactly when the peak torque stayed at or below the threshold.
            assert_eq!(
                broke,
                peak > t_break || broke_at.contains(&v),
                "v={v}: peak {peak}"
            );
            if broke {
                // Once broken the joint passes through the limit freely.
                assert!(x[0] > 0.6, "v={v}: broken wall still holds at {}", x[0]);
            } else {
                assert!(peak <= t_break);
            }
        }
        // Peak torque grows with the impact velocity: slow drops hold, fast ones break.
        assert!(
            !broke_at.contains(&0.5) && broke_at.contains(&8.0),
            "B={damping}: {broke_at:?}"
        );
        assert!(
            broke_at.len() >= 2 && broke_at.len() <= 4,
            "B={damping}: {broke_at:?}"
        );
    }
}

#[test]
fn wall_torque_is_one_sided_and_unclipped() {
    let w = JointWall::new(-0.5, 0.5, 100.0, 2.0, f64::INFINITY).unwrap();
    assert_eq!(w.torque(0.0, 10.0), 0.0); // inside: nothing, whatever the speed
    assert!((w.torque(0.6, 0.0) + 10.0).abs() < 1e-12);
    assert!((w.torque(-0.6, 0.0) - 10.0).abs() < 1e-12);
    // Moving out fast while barely penetrating: the (unclipped) wall pulls.
    assert!(w.torque(0.501, -10.0) > 0.0);
    assert!(w.contact_function(0.0) > 0.0 && w.contact_function(0.6) < 0.0);
}

#[test]
fn rk4_fourth_order_and_dopri5_accuracy() {
    struct Osc;
    impl OdeSystem<2> for Osc {
        fn derivative(
            &mut self,
            _t: f64,
            x: &SVector<f64, 2>,
            dx: &mut SVector<f64, 2>,
        ) -> Result<(), &'static str> {
            dx[0] = x[1];
            dx[1] = -x[0];
            Ok(())
        }
    }
    let err = |h: f64| {
        let mut x = SVector::<f64, 2>::new(1.0, 0.0);
        let n = (1.0 / h).round() as usize;
        for i in 0..n {
            rk4_step(&mut Osc, i as f64 * h, &mut x, h).unwrap();
        }
        (x[0] - 1.0f64.cos()).abs()
    };
    let ratio = err(0.02) / err(0.01);
    assert!(
        (ratio - 16.0).abs() < 1.0,
        "RK4 error ratio {ratio}, expected 16"
    );
    let mut dp = Dopri5::new(Dopri5Options {
        rtol: 1e-10,
        atol: 1e-12,
        ..Default::default()
    })
    .unwrap();
    let (mut t, mut x) = (0.0, SVector::<f64, 2>::new(1.0, 0.0));
    dp.integrate(&mut Osc, &mut t, &mut x, 10.0).unwrap();
    assert_eq!(t, 10.0);
    assert!((x[0] - 10.0f64.cos()).abs() < 1e-8 && (x[1] + 10.0f64.sin()).abs() < 1e-8);
    // Bad options and arguments are errors naming the field.
    let e = Dopri5::new(Dopri5Options {
        rtol: -1.0,
        ..Default::default()
    })
    .unwrap_err();
    assert!(e.to_string().starts_with("rtol = -1"));
    let e = dp.integrate(&mut Osc, &mut t, &mut x, 5.0).unwrap_err();
    assert!(e.to_string().starts_with("t_end = 5"));
    assert!(rk4_step(&mut Osc, 0.0, &mut x, f64::NAN).is_err());
}

#[test]
fn failing_derivative_is_reported_not_panicked() {
    struct Bad;
    impl OdeSystem<1> for Bad {
        fn derivative(
            &mut self,
            t: f64,
            _x: &SVector<f64, 1>,
            dx: &mut SVector<f64, 1>,
        ) -> Result<(), &'static str> {
            if t > 0.5 {
                return Err("singular");
            }
            dx[0] = 1.0;
            Ok(())
        }
    }
    let mut dp = Dopri5::new(Dopri5Options::default()).unwrap();
    let (mut t, mut x) = (0.0, SVector::<f64, 1>::new(0.0));
    let e = dp.integrate(&mut Bad, &mut t, &mut x, 1.0).unwrap_err();
    assert!(matches!(
        e,
        IntegrateError::Derivative {
            reason: "singular",
            ..
        }
    ));
    assert!(t <= 0.5 && (x[0] - t).abs() < 1e-12);
}

#[test]
fn actuator_lags() {
    // Separate rise and fall time constants, saturation, exact steps independent of h.
    let mut a = FirstOrderLag::new(0.2, 2.0, 0.0, 10.0, 0.0).unwrap();
    let mut b = a;
    a.step(50.0, 0.2);
    for _ in 0..200 {
        b.step(50.0, 0.001);
    }
    assert!((a.value() - 10.0 * (1.0 - (-1.0f64).exp())).abs() < 1e-12);
    assert!((a.value() - b.value()).abs() < 1e-12);
    a.set_value(10.0);
    a.step(-5.0, 2.0); // cools towards the lower saturation 0 with tau_fall
    assert!((a.value() - 10.0 * (-1.0f64).exp()).abs() < 1e-12);
    assert!((a.derivative_at(0.0, 5.0) + 2.5).abs() < 1e-12);
    assert!((a.derivative_at(10.0, 5.0) - 25.0).abs() < 1e-12);
    assert!(FirstOrderLag::new(0.0, 1.0, 0.0, 1.0, 0.0)
        .unwrap_err()
        .to_string()
        .starts_with("tau_rise = 0"));
    assert!(
        FirstOrderLag::new(1.0, 1.0, 2.0, 1.0, 0.0)
            .unwrap_err()
            .field
            == "max"
    );
    let mut e = Eap::new(1e-6, 0.01, 1000.0).unwrap();
    assert_eq!(e.target_force(2000.0), 1.0); // voltage saturates at 1000 V
    assert!((e.target_force(-500.0) - 0.25).abs() < 1e-15);
    e.step(1000.0, 0.01);
    assert!((e.force() - (1.0 - (-1.0f64).exp())).abs() < 1e-12);
    assert!(Eap::new(-1.0, 0.01, 1.0).unwrap_err().field == "gain");
}

#[test]
fn spring_damper_and_damping_ratio() {
    let chain = leg::table_i_leg().unwrap();
    let mut ws = Workspace::<8>::new();
    let m = crba(&chain, &mut ws, &SVector::zeros());
    // The knee's 6 % of critical damping.
    let s = SpringDamper::with_damping_ratio(9.5, 0.06, m[(3, 3)], 0.0).unwrap();
    assert!((s.damping - 0.06 * 2.0 * (9.5 * m[(3, 3)]).sqrt()).abs() < 1e-15);
    assert!((s.torque(0.1, 1.0) - (-0.95 - s.damping)).abs() < 1e-15);
    assert!((s.energy(0.2) - 0.5 * 9.5 * 0.04).abs() < 1e-15);
    assert!(SpringDamper::new(-1.0, 0.0, 0.0).unwrap_err().field == "stiffness");
    assert!(damping_from_ratio(0.1, 1.0, 0.0).unwrap_err().field == "inertia");
    // Discrete optimum: zeta* = 1 - omega_n T / 4.
    let (k, mi, h) = (1000.0f64, 0.02f64, 1e-3);
    let wn = (k / mi).sqrt();
    let bstar = wall_damping_discrete(k, mi, h).unwrap();
    assert!((bstar / wall_damping_critical(k, mi).unwrap() - (1.0 - wn * h / 4.0)).abs() < 1e-12);
    assert!(wall_damping_discrete(k, mi, 5.0 / wn).unwrap_err().field == "sample_time");
}
