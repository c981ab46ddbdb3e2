//! Proves that the per-step API does not touch the heap: a counting global allocator, and one
//! test in this binary so no other test thread allocates meanwhile (the count is also kept
//! per thread).
mod common;
use limb::*;
use nalgebra::{SMatrix, SVector, Vector3};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        COUNT.with(|c| c.set(c.get() + 1));
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        COUNT.with(|c| c.set(c.get() + 1));
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    COUNT.with(|c| c.get())
}

struct Leg {
    chain: Chain<8>,
    ws: Workspace<8>,
    walls: [JointWall; 8],
}

impl OdeSystem<16> for Leg {
    fn derivative(
        &mut self,
        _t: f64,
        x: &SVector<f64, 16>,
        dx: &mut SVector<f64, 16>,
    ) -> Result<(), &'static str> {
        let q = x.fixed_rows::<8>(0).into_owned();
        let qd = x.fixed_rows::<8>(8).into_owned();
        // Walls damped against the effective inertia 1 / (M^-1)_ii at this pose.
        let walls = self.walls;
        forward_kinematics(&self.chain, &mut self.ws, &q);
        let (qdd, _) = forward_dynamics_at_poses_with(
            &self.chain,
            &mut self.ws,
            &qd,
            &SVector::zeros(),
            &[],
            &Vector3::new(0.0, 0.0, -9.81),
            |w| SVector::from_fn(|i, _| walls[i].torque(q[i], qd[i], effective_inertia(w, i))),
        )
        .ok_or("singular")?;
        dx.fixed_rows_mut::<8>(0).copy_from(&qd);
        dx.fixed_rows_mut::<8>(8).copy_from(&qdd);
        Ok(())
    }
    fn event_count(&self) -> usize {
        8
    }
    fn events(&mut self, _t: f64, x: &SVector<f64, 16>, g: &mut [f64; MAX_EVENTS]) {
        for i in 0..8 {
            g[i] = self.walls[i].contact_function(x[i]);
        }
    }
}

#[test]
fn per_step_calls_do_not_allocate() {
    // Set-up may allocate.
    let chain = leg::table_i_leg().unwrap();
    let hand = common::hand_tree();
    let mut ws = Workspace::<8>::new();
    let mut hws = Workspace::<22>::new();
    let mut hjac = Box::new(LinkJacobians::<22>::new());
    let mut jac = SMatrix::<f64, 6, 22>::zeros();
    // Walls at every joint's range of motion (with massless links between the hip's and the
    // ankle's axes a free leg could otherwise swing into a gimbal pose, where M is singular).
    let walls = core::array::from_fn(|i| {
        JointWall::from_limits(chain.limits(i).unwrap(), 200.0, 1.0).unwrap()
    });
    let mut sys = Leg {
        chain: chain.clone(),
        ws: Workspace::new(),
        walls,
    };
    let mut dp = Dopri5::new(Dopri5Options::default()).unwrap();
    let mut lag = FirstOrderLag::new(0.5, 4.8, 0.0, 80.0, 0.0).unwrap();
    let mut eap = Eap::new(1e-6, 0.01, 1000.0).unwrap();
    let g = Vector3::new(0.0, 0.0, -9.81);
    let mut x = SVector::<f64, 16>::zeros();
    x[10] = 3.0; // hip flexion velocity: reaches the wall
    let mut t = 0.0;
    let mut sink = 0.0;

    let before = allocations();
    for k in 0..200 {
        let q = SVector::<f64, 8>::from_element(0.01 * k as f64);
        let qd = SVector::<f64, 8>::from_element(0.3);
        forward_kinematics(&chain, &mut ws, &q);
        let j = point_jacobian(&chain, &ws, 7, &Vector3::new(0.1, 0.0, 0.0)).unwrap();
        let mut tau = rnea(&chain, &mut ws, &q, &qd, &qd, &g);
        point_force_to_joint_torques(&chain, &ws, 4, &Vector3::zeros(), &Vector3::x(), &mut tau)
            .unwrap();
        wrench_to_joint_torques(
            &chain,
            &ws,
            6,
            &Vector3::zeros(),
            &Vector3::x(),
            &Vector3::y(),
            &mut tau,
        )
        .unwrap();
        forward_kinematics(&chain, &mut ws, &q);
        let (a2, e2) = forward_dynamics_at_poses_with(&chain, &mut ws, &qd, &tau, &[], &g, |w| {
            SVector::<f64, 8>::from_fn(|i, _| effective_inertia(w, i))
        })
        .unwrap();
        sink += a2[0] + e2[3];
        let m = crba(&chain, &mut ws, &q);
        let qdd = forward_dynamics(&chain, &mut ws, &q, &qd, &tau, &g).unwrap();
        let c = coriolis_matrix(&chain, &mut ws, &q, &qd);
        sink += j[(0, 0)]
            + m[(0, 0)]
            + qdd[0]
            + c[(1, 1)]
            + kinetic_energy(&chain, &mut ws, &q, &qd)
            + potential_energy(&chain, &mut ws, &q, &g)
            + nonlinear_effects(&chain, &mut ws, &q, &qd, &g)[2]
            + gravity_torques(&chain, &mut ws, &q, &g)[2]
            + point_velocity(&chain, &ws, 3, &Vector3::zeros(), &qd).unwrap()[0];
        // The hand tree: poses, all Jacobians, tip forces.
        let qh = SVector::<f64, 22>::from_element(0.005 * k as f64);
        forward_kinematics(&hand, &mut hws, &qh);
        hjac.update(&hand, &hws);
        point_jacobian_into(&hand, &hws, 21, &Vector3::new(0.02, 0.0, 0.0), &mut jac).unwrap();
        let mut th = SVector::<f64, 22>::zeros();
        for (link, p) in common::hand_tips() {
            point_force_to_joint_torques(&hand, &hws, link, &p, &Vector3::z(), &mut th).unwrap();
        }
        sink += th[3] + jac[(0, 0)] + hjac.get(12).unwrap()[(1, 10)];
        // Integrators, walls, lags.
        rk4_step(&mut sys, t, &mut x, 1e-3).unwrap();
        let t_next = t + 1e-3;
        t = t_next;
        let mut t2 = t;
        let mut x2 = x;
        let _ = dp.integrate(&mut sys, &mut t2, &mut x2, t + 2e-3).unwrap();
        sink +=
            sys.walls[2].update(x[2]).elastic_torque + lag.step(50.0, 1e-3) + eap.step(500.0, 1e-3);
        // Exact derivatives in dual numbers (limb::derivatives).
        let qq: [limb::dual::Dual<8>; 8] =
            core::array::from_fn(|i| limb::dual::Dual::variable(x[i], i));
        let vv = core::array::from_fn(|i| limb::dual::Dual::constant(x[8 + i]));
        let tt = [limb::dual::Dual::constant(1.0); 8];
        let a = limb::derivatives::forward_dynamics(&chain, &qq, &vv, &tt, &[], &g).unwrap();
        sink += a[3].eps[2];
        // The analytic derivatives (limb::rnea_derivatives), as the Leg's A and B use them.
        let (qf, vf): ([f64; 8], [f64; 8]) = (
            core::array::from_fn(|i| x[i]),
            core::array::from_fn(|i| x[8 + i]),
        );
        let d = limb::rnea_derivatives::forward_dynamics_derivatives(
            &chain,
            &qf,
            &vf,
            &[1.0; 8],
            &[],
            &g,
        )
        .unwrap();
        let poses = limb::derivatives::kinematics(&chain, &qf);
        let grad = limb::rnea_derivatives::mass_quadratic_gradient(&chain, &poses, &vf);
        sink += d.d_q[3][2] + d.d_qd[1][1] + d.m_inv[0][0] + grad[2];
    }
    let after = allocations();
    assert!(sink.is_finite());
    assert_eq!(
        after - before,
        0,
        "{} heap allocations in per-step calls",
        after - before
    );
    // The counter works: a Vec allocates.
    let v: Vec<u8> = Vec::with_capacity(16);
    assert!(allocations() > after);
    drop(v);
}
