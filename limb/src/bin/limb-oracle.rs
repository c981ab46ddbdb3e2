//! `limb-oracle`: reads a JSON request on stdin, writes `limb`'s kinematics and dynamics as
//! JSON on stdout (used by the Python oracle test against Pinocchio and the Robotics Toolbox).
//!
//! Request:
//!
//! ```json
//! { "chain": "table_i_leg",            // or "joints": [ {...}, ... ] (see below)
//!   "gravity": [0, 0, -9.81],
//!   "configs": [ { "q": [...], "qd": [...], "qdd": [...] }, ... ] }
//! ```
//!
//! A joint: `{"name": "j1", "parent": null | index, "convention": "modified" | "standard",
//! "alpha": rad, "a": m, "theta": rad, "d": m, "offset": rad, "mass": kg, "com": [3], "armature": kg.m2 (optional, 0),
//! "inertia": [[3], [3], [3]]}` (inertia about the centre of mass, link frame). Chains of 1 to
//! 12 joints and of 22 joints are supported.
//!
//! `"chain"` may also be `"hand_tree"`: the 22-joint five-finger test tree of limb's tests and
//! benches (`limb/tests/common/mod.rs`).
//!
//! Response: `{"n": N, "joints": [description], "results": [ {"poses": [4x4 row-major per
//! link], "joint_poses": [4x4 per joint frame], "mass_matrix": NxN, "rnea": [N],
//! "kinetic_energy": T, "potential_energy": V, "aba_derivatives": {"dqdd_dq": NxN,
//! "dqdd_dqd": NxN, "dqdd_dtau": NxN}, "analytic_derivatives": {the same three}} ]}`, the
//! derivatives of the forward dynamics at `q`, `qd` and the torques `rnea` (so at `qdd`) by
//! forward-mode AD ([`limb::derivatives`]) and by the analytic recursion
//! ([`limb::rnea_derivatives::forward_dynamics_derivatives`], the rigid-body part of the Leg's
//! `A` and `B`). The description of joint `i` gives
//! `parent` (-1 for the base), `placement` (4x4: parent joint frame to joint frame at q = 0,
//! offsets included), `mass`, `com` and `inertia` (about the centre of mass) in the joint frame:
//! enough to rebuild the chain in another library. On bad input: a message on stderr naming
//! the field, exit status 2.
use limb::dual::Dual;
use limb::{
    crba, forward_dynamics_at_poses, forward_kinematics, kinetic_energy, leg, potential_energy,
    rnea, Chain, DhRow, JointSpec, LinkInertia, Placement, Workspace,
};
use nalgebra::{Matrix3, SVector, Vector3};
use serde_json::{json, Value};
use std::io::Read;

#[path = "../../tests/common/mod.rs"]
mod common;

fn mat4(h: &nalgebra::Matrix4<f64>) -> Value {
    json!((0..4)
        .map(|r| (0..4).map(|c| h[(r, c)]).collect::<Vec<_>>())
        .collect::<Vec<_>>())
}

fn describe<const N: usize>(chain: &Chain<N>) -> Value {
    let joints: Vec<Value> = (0..N)
        .map(|i| {
            let p = chain.joint_placement(i).expect("i < N");
            let li = chain.joint_frame_inertia(i).expect("i < N");
            json!({
                "name": chain.name(i),
                "parent": chain.parent(i).flatten().map_or(-1, |p| p as i64),
                "placement": mat4(&p.to_homogeneous()),
                "mass": li.mass,
                "com": [li.com.x, li.com.y, li.com.z],
                "inertia": (0..3).map(|r| (0..3).map(|c| li.inertia[(r, c)]).collect::<Vec<_>>()).collect::<Vec<_>>(),
                "armature": chain.specs()[i].armature,
            })
        })
        .collect();
    json!(joints)
}
use std::process::ExitCode;

fn num(v: &Value, field: &str) -> Result<f64, String> {
    v.as_f64()
        .ok_or_else(|| format!("{field} must be a number, got {v}"))
}

fn vec_of(v: &Value, field: &str, len: usize) -> Result<Vec<f64>, String> {
    let a = v
        .as_array()
        .ok_or_else(|| format!("{field} must be an array of {len} numbers"))?;
    if a.len() != len {
        return Err(format!("{field} must have {len} entries, got {}", a.len()));
    }
    a.iter()
        .enumerate()
        .map(|(i, x)| num(x, &format!("{field}[{i}]")))
        .collect()
}

fn joint(v: &Value, i: usize) -> Result<JointSpec, String> {
    let f = |k: &str| format!("joints[{i}].{k}");
    let get = |k: &str| v.get(k).ok_or_else(|| format!("{} is missing", f(k)));
    let opt_num = |k: &str| -> Result<f64, String> {
        match v.get(k) {
            None => Ok(0.0),
            Some(x) => num(x, &f(k)),
        }
    };
    let name = v
        .get("name")
        .and_then(Value::as_str)
        .map(str::to_owned)
        .unwrap_or_else(|| format!("joint{}", i + 1));
    let parent = match v.get("parent") {
        None => i.checked_sub(1),
        Some(Value::Null) => None,
        Some(p) => Some(
            p.as_u64()
                .ok_or_else(|| format!("{} must be null or a joint index", f("parent")))?
                as usize,
        ),
    };
    let row = DhRow::new(
        opt_num("alpha")?,
        opt_num("a")?,
        opt_num("theta")?,
        opt_num("d")?,
    );
    let placement = match v
        .get("convention")
        .and_then(Value::as_str)
        .unwrap_or("modified")
    {
        "modified" => Placement::ModifiedDh(row),
        "standard" => Placement::StandardDh(row),
        other => {
            return Err(format!(
                "{} must be \"modified\" or \"standard\", got {other:?}",
                f("convention")
            ))
        }
    };
    let com = vec_of(get("com")?, &f("com"), 3)?;
    let rows = get("inertia")?
        .as_array()
        .ok_or_else(|| format!("{} must be a 3x3 array", f("inertia")))?;
    if rows.len() != 3 {
        return Err(format!("{} must have 3 rows", f("inertia")));
    }
    let mut inertia = Matrix3::zeros();
    for (r, row) in rows.iter().enumerate() {
        let x = vec_of(row, &format!("{}[{r}]", f("inertia")), 3)?;
        for c in 0..3 {
            inertia[(r, c)] = x[c];
        }
    }
    Ok(JointSpec {
        name,
        parent,
        placement,
        offset: opt_num("offset")?,
        inertia: LinkInertia::new(
            num(get("mass")?, &f("mass"))?,
            Vector3::new(com[0], com[1], com[2]),
            inertia,
        ),
        limits: Default::default(),
        armature: opt_num("armature")?,
    })
}

/// `d qdd / d(q, qd, tau)` at `(q, qd, tau)` by three forward-mode passes of `N` tangents.
fn aba_derivatives<const N: usize>(
    chain: &Chain<N>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    tau: &SVector<f64, N>,
    g: &Vector3<f64>,
) -> Result<Value, String> {
    let mut out = Vec::with_capacity(3);
    for pass in 0..3 {
        let seed = |v: &SVector<f64, N>, k: usize| -> [Dual<N>; N] {
            core::array::from_fn(|i| {
                if k == pass {
                    Dual::variable(v[i], i)
                } else {
                    Dual::constant(v[i])
                }
            })
        };
        let a = limb::derivatives::forward_dynamics(
            chain,
            &seed(q, 0),
            &seed(qd, 1),
            &seed(tau, 2),
            &[],
            g,
        )
        .ok_or("derivatives: mass matrix not positive-definite")?;
        let m: Vec<Vec<f64>> = (0..N).map(|r| a[r].eps.to_vec()).collect();
        out.push(m);
    }
    Ok(json!({ "dqdd_dq": out[0], "dqdd_dqd": out[1], "dqdd_dtau": out[2] }))
}

fn run<const N: usize>(chain: &Chain<N>, req: &Value) -> Result<Value, String> {
    let g = match req.get("gravity") {
        None => Vector3::new(0.0, 0.0, -9.81),
        Some(v) => {
            let g = vec_of(v, "gravity", 3)?;
            Vector3::new(g[0], g[1], g[2])
        }
    };
    let configs = req
        .get("configs")
        .and_then(Value::as_array)
        .ok_or("configs must be an array of {q, qd, qdd}")?;
    let mut ws = Workspace::<N>::new();
    let mut results = Vec::with_capacity(configs.len());
    for (k, c) in configs.iter().enumerate() {
        let read = |name: &str| -> Result<SVector<f64, N>, String> {
            match c.get(name) {
                None if name != "q" => Ok(SVector::zeros()),
                None => Err(format!("configs[{k}].q is missing")),
                Some(v) => Ok(SVector::from_column_slice(&vec_of(
                    v,
                    &format!("configs[{k}].{name}"),
                    N,
                )?)),
            }
        };
        let (q, qd, qdd) = (read("q")?, read("qd")?, read("qdd")?);
        forward_kinematics(chain, &mut ws, &q);
        let poses: Vec<Value> = (0..N)
            .map(|i| mat4(&ws.link_pose(i).expect("i < N").to_homogeneous()))
            .collect();
        let joint_poses: Vec<Value> = (0..N)
            .map(|i| mat4(&ws.joint_pose(i).expect("i < N").to_homogeneous()))
            .collect();
        let m = crba(chain, &mut ws, &q);
        let tau = rnea(chain, &mut ws, &q, &qd, &qdd, &g);
        // Forward dynamics as the FMUs run it (base-frame RNEA+CRBA on the kinematics' poses),
        // for the torques of this configuration: the oracle's ABA must give back qdd.
        forward_kinematics(chain, &mut ws, &q);
        let fd = forward_dynamics_at_poses(chain, &mut ws, &qd, &tau, &[], &g)
            .ok_or("forward dynamics failed: mass matrix not positive-definite")?;
        let m_fd = *ws.mass_matrix();
        let t = kinetic_energy(chain, &mut ws, &q, &qd);
        let v = potential_energy(chain, &mut ws, &q, &g);
        let derivatives = aba_derivatives(chain, &q, &qd, &tau, &g)?;
        let arr = |v: &SVector<f64, N>| -> [f64; N] { core::array::from_fn(|i| v[i]) };
        let analytic = limb::rnea_derivatives::forward_dynamics_derivatives(
            chain,
            &arr(&q),
            &arr(&qd),
            &arr(&tau),
            &[],
            &g,
        )
        .ok_or("analytic derivatives: mass matrix not positive-definite")?;
        let rows = |m: &[[f64; N]; N]| m.iter().map(|r| r.to_vec()).collect::<Vec<_>>();
        results.push(json!({
            "aba_derivatives": derivatives,
            "analytic_derivatives": {
                "dqdd_dq": rows(&analytic.d_q),
                "dqdd_dqd": rows(&analytic.d_qd),
                "dqdd_dtau": rows(&analytic.m_inv),
            },
            "poses": poses,
            "joint_poses": joint_poses,
            "mass_matrix": (0..N).map(|r| (0..N).map(|c| m[(r, c)]).collect::<Vec<_>>()).collect::<Vec<_>>(),
            "rnea": tau.iter().copied().collect::<Vec<_>>(),
            "forward_dynamics": fd.iter().copied().collect::<Vec<_>>(),
            "mass_matrix_fd": (0..N).map(|r| (0..N).map(|c| m_fd[(r, c)]).collect::<Vec<_>>()).collect::<Vec<_>>(),
            "kinetic_energy": t,
            "potential_energy": v,
        }));
    }
    Ok(json!({ "n": N, "joints": describe(chain), "results": results }))
}

fn dispatch(specs: &[JointSpec], req: &Value) -> Result<Value, String> {
    macro_rules! sizes {
        ($($n:literal)*) => {
            match specs.len() {
                $($n => run(&Chain::<$n>::new(specs).map_err(|e| e.to_string())?, req),)*
                n => Err(format!("joints: {n} joints not supported (1-12 or 22)")),
            }
        };
    }
    sizes!(1 2 3 4 5 6 7 8 9 10 11 12 22)
}

fn main_inner() -> Result<Value, String> {
    let mut input = String::new();
    std::io::stdin()
        .read_to_string(&mut input)
        .map_err(|e| format!("reading stdin: {e}"))?;
    let req: Value =
        serde_json::from_str(&input).map_err(|e| format!("request is not JSON: {e}"))?;
    match (req.get("chain"), req.get("joints")) {
        (Some(c), None) => match c.as_str() {
            Some("table_i_leg") => run(&leg::table_i_leg().map_err(|e| e.to_string())?, &req),
            Some("hand_tree") => run(&common::hand_tree(), &req),
            _ => Err(format!(
                "chain must be \"table_i_leg\" or \"hand_tree\", got {c}"
            )),
        },
        (None, Some(j)) => {
            let a = j.as_array().ok_or("joints must be an array")?;
            let specs = a
                .iter()
                .enumerate()
                .map(|(i, v)| joint(v, i))
                .collect::<Result<Vec<_>, _>>()?;
            dispatch(&specs, &req)
        }
        _ => Err("give exactly one of \"chain\" and \"joints\"".into()),
    }
}

fn main() -> ExitCode {
    match main_inner() {
        Ok(v) => {
            println!("{v}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("limb-oracle: {e}");
            ExitCode::from(2)
        }
    }
}
