//! Criterion benches: the Table I leg (forward dynamics, RNEA, CRBA, forward kinematics) and
//! the 22-joint five-finger test tree (all link poses plus the Jacobian of every link).
//!
//! Run: `cargo bench -p limb --bench dynamics`.
//!
//! Every bench runs twice: `wall/...` measures wall-clock time (criterion's default), and
//! `cpu/...` the calling thread's CPU time (`CLOCK_THREAD_CPUTIME_ID`), which excludes the time
//! the thread waits while other processes use the cores (the machine is shared). On an idle
//! machine the two agree.
use criterion::measurement::{Measurement, ValueFormatter, WallTime};
use criterion::{criterion_group, criterion_main, Criterion};
use limb::*;
use nalgebra::{SMatrix, SVector, Vector3};
use std::hint::black_box;
use std::time::Duration;

/// Thread CPU time as a criterion measurement.
struct CpuTime {
    wall: WallTime,
}

fn thread_cpu_time() -> Duration {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec; the clock id is a constant of the platform.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
    Duration::new(ts.tv_sec as u64, ts.tv_nsec as u32)
}

impl Measurement for CpuTime {
    type Intermediate = Duration;
    type Value = Duration;
    fn start(&self) -> Duration {
        thread_cpu_time()
    }
    fn end(&self, i: Duration) -> Duration {
        thread_cpu_time().saturating_sub(i)
    }
    fn add(&self, a: &Duration, b: &Duration) -> Duration {
        *a + *b
    }
    fn zero(&self) -> Duration {
        Duration::ZERO
    }
    fn to_f64(&self, v: &Duration) -> f64 {
        v.as_nanos() as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        self.wall.formatter()
    }
}

#[path = "../tests/common/mod.rs"]
mod common;

fn leg<M: Measurement + 'static>(c: &mut Criterion<M>, clock: &str) {
    let chain = leg::table_i_leg().unwrap();
    let mut ws = Workspace::<8>::new();
    let mut rng = common::Rng(7);
    let q = rng.vector::<8>(-1.0, 1.0);
    let qd = rng.vector::<8>(-1.0, 1.0);
    let qdd = rng.vector::<8>(-1.0, 1.0);
    let tau = rng.vector::<8>(-10.0, 10.0);
    let g = Vector3::new(0.0, 0.0, -9.81);
    c.bench_function(&format!("{clock}/leg/forward_dynamics"), |b| {
        b.iter(|| {
            forward_dynamics(
                &chain,
                &mut ws,
                black_box(&q),
                black_box(&qd),
                black_box(&tau),
                &g,
            )
        })
    });
    // What Leg.fmu evaluates per RK4 stage: the poses, then the dynamics on them with the
    // three device forces (band on the foot, EAP band on shank and thigh).
    let forces = [
        LinkForce {
            link: 6,
            point: Vector3::new(0.0, 0.0, 0.06),
            force: Vector3::new(1.0, 40.0, 2.0),
        },
        LinkForce {
            link: 3,
            point: Vector3::new(0.1, -0.05, 0.0),
            force: Vector3::new(5.0, -3.0, 0.0),
        },
        LinkForce {
            link: 2,
            point: Vector3::new(0.3, -0.05, 0.0),
            force: Vector3::new(-5.0, 3.0, 0.0),
        },
    ];
    c.bench_function(
        &format!("{clock}/leg/kinematics_and_forward_dynamics_at_poses"),
        |b| {
            b.iter(|| {
                forward_kinematics(&chain, &mut ws, black_box(&q));
                forward_dynamics_at_poses(
                    &chain,
                    &mut ws,
                    black_box(&qd),
                    black_box(&tau),
                    &forces,
                    &g,
                )
            })
        },
    );
    c.bench_function(&format!("{clock}/leg/rnea"), |b| {
        b.iter(|| {
            rnea(
                &chain,
                &mut ws,
                black_box(&q),
                black_box(&qd),
                black_box(&qdd),
                &g,
            )
        })
    });
    c.bench_function(&format!("{clock}/leg/crba"), |b| {
        b.iter(|| crba(&chain, &mut ws, black_box(&q)))
    });
    c.bench_function(&format!("{clock}/leg/forward_kinematics"), |b| {
        b.iter(|| {
            forward_kinematics(&chain, &mut ws, black_box(&q));
            ws.link_pose(7)
        })
    });
}

fn hand<M: Measurement + 'static>(c: &mut Criterion<M>, clock: &str) {
    let chain = common::hand_tree();
    let mut ws = Workspace::<22>::new();
    let mut rng = common::Rng(8);
    let q = rng.vector::<22>(-0.5, 1.0);
    let mut jacs = [SMatrix::<f64, 6, 22>::zeros(); 22];
    c.bench_function(
        &format!("{clock}/hand/poses_and_point_jacobian_into_each"),
        |b| {
            b.iter(|| {
                forward_kinematics(&chain, &mut ws, black_box(&q));
                for (i, j) in jacs.iter_mut().enumerate() {
                    point_jacobian_into(&chain, &ws, i, &Vector3::zeros(), j);
                }
                black_box(&jacs);
            })
        },
    );
    let mut all = LinkJacobians::<22>::new();
    c.bench_function(&format!("{clock}/hand/poses_and_link_jacobians"), |b| {
        b.iter(|| {
            forward_kinematics(&chain, &mut ws, black_box(&q));
            all.update(&chain, &ws);
            black_box(&all);
        })
    });
    c.bench_function(&format!("{clock}/hand/poses"), |b| {
        b.iter(|| {
            forward_kinematics(&chain, &mut ws, black_box(&q));
            ws.link_pose(21)
        })
    });
    let tips = common::hand_tips();
    let f = Vector3::new(0.0, 0.0, -1.0);
    c.bench_function(
        &format!("{clock}/hand/poses_and_tip_forces_to_torques"),
        |b| {
            b.iter(|| {
                forward_kinematics(&chain, &mut ws, black_box(&q));
                let mut tau = SVector::<f64, 22>::zeros();
                for (link, p) in &tips {
                    point_force_to_joint_torques(&chain, &ws, *link, p, &f, &mut tau);
                }
                tau
            })
        },
    );
}

fn config<M: Measurement>(m: M) -> Criterion<M> {
    Criterion::default()
        .with_measurement(m)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
}

fn wall(c: &mut Criterion<WallTime>) {
    leg(c, "wall");
    hand(c, "wall");
}

fn cpu(c: &mut Criterion<CpuTime>) {
    leg(c, "cpu");
    hand(c, "cpu");
}

criterion_group! {
    name = wall_benches;
    config = config(WallTime);
    targets = wall
}
criterion_group! {
    name = cpu_benches;
    config = config(CpuTime { wall: WallTime });
    targets = cpu
}
criterion_main!(wall_benches, cpu_benches);
