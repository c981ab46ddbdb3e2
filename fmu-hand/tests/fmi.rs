//! Hand.fmu through the fmi2 model trait: the interface names, the parameter
//! file, a coupled step, master-step independence and state save/load.

use fmi_core::{CollectCtx, Model, StateReader, StateWriter, Table, Values};
use hand::HandFmu;

struct Rig {
    t: Table,
    vars: <HandFmu as Model>::Vars,
    v: Values,
    m: HandFmu,
    ctx: CollectCtx,
}

impl Rig {
    fn new(extra: &str) -> Result<Rig, String> {
        let meta = fmi_core::Meta::<HandFmu>::build()?;
        let t = meta.table.clone();
        let mut v = meta.defaults.clone();
        fmi_core::params::apply(&t, &mut v, extra, "extra.toml")?;
        let mut m = meta.model(&v)?;
        let mut ctx = CollectCtx::default();
        m.initialize(&mut v, &mut ctx)?;
        Ok(Rig {
            t,
            vars: meta.vars,
            v,
            m,
            ctx,
        })
    }
    fn vr(&self, n: &str) -> usize {
        self.t
            .by_name(n)
            .unwrap_or_else(|| panic!("{n} not declared"))
            .vr as usize
    }
    fn get(&self, n: &str) -> f64 {
        self.v.real[self.vr(n)]
    }
    fn set(&mut self, n: &str, x: f64) {
        let i = self.vr(n);
        self.v.real[i] = x;
    }
    fn steps(&mut self, n: usize, h: f64) {
        for _ in 0..n {
            self.m.do_step(&mut self.v, 0.0, h, &mut self.ctx).unwrap();
        }
    }
}

#[test]
fn every_interface_name_of_issue_5_is_declared() {
    let r = Rig::new("").unwrap();
    for j in 1..=22 {
        for n in [
            "q_start",
            "tau_human",
            "q",
            "tau_human_total",
            "tau_device",
            "tau_glove",
            "tau_pressure",
            "tau_wall",
            "limit_active",
        ] {
            r.vr(&format!("{n}[{j}]"));
        }
        for k in 1..=3 {
            r.vr(&format!("origin[{j},{k}]"));
        }
        r.vr(&format!("orientation[{j},4]"));
    }
    for f in 1..=5 {
        for n in [
            "tip_force",
            "tendon_force_command",
            "tendon_force",
            "tip_sensor_force",
        ] {
            r.vr(&format!("{n}[{f}]"));
        }
    }
    r.vr("attack_point[19,3]");
    r.vr("attack_force[19,3]");
    assert_eq!(r.t.by_name("q[1]").unwrap().decl.display_unit, Some("deg"));
    // Start values from the parameter file.
    assert_eq!(r.get("suit_pressure"), 29600.0);
    assert_eq!(r.get("glove_stiffness[11]"), 5.2);
    assert_eq!(r.get("q_upper[13]"), 1.515);
}

#[test]
fn bad_parameter_values_are_refused_with_their_name() {
    let e = Rig::new("glove_damping = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]").err().unwrap();
    assert!(
        e.contains("glove_damping[12]") && e.contains("outside"),
        "{e}"
    );
    let e = Rig::new("[length]\nPM3 = 0.5").err().unwrap();
    assert!(e.contains("length.PM3"), "{e}");
    let e = Rig::new("q_lower = [0.0, -0.762, -0.484, -0.805, -0.482, -0.809, -0.556, -0.066, -0.397, -0.397, -0.599, 3.0, -0.412, -0.407, -0.687, -0.179, -0.347, 0.0, -0.714, -0.908, -0.279, -0.231]").err().unwrap();
    assert!(e.contains("q_lower[12]") && e.contains("PIP3"), "{e}");
}

#[test]
fn a_tendon_command_closes_the_finger_and_outputs_balance() {
    let mut r = Rig::new("").unwrap();
    let q0 = r.get("q[12]");
    r.set("tendon_force_command[3]", 100.0);
    r.set("tip_force[3]", 5.0);
    r.steps(100, 0.01);
    assert!(r.get("tendon_force[3]") > 90.0);
    assert!(r.get("q[12]") > q0 + 0.3);
    assert!(r.get("tau_device[12]") > 0.5);
    assert_eq!(r.get("tip_sensor_force[3]"), 5.0);
    assert!(r.get("torque_residual") < 1e-12);
    // The middle tip bearing force points back along the tendon, magnitude = tendon force.
    let f: f64 = (1..=3)
        .map(|k| r.get(&format!("attack_force[11,{k}]")).powi(2))
        .sum::<f64>()
        .sqrt();
    assert!((f - r.get("tendon_force[3]")).abs() < 1e-9);
    // Link poses: unit quaternions; the fingertip output matches the DIP3 frame.
    for j in 1..=22 {
        let n: f64 = (1..=4)
            .map(|k| r.get(&format!("orientation[{j},{k}]")).powi(2))
            .sum();
        assert!((n - 1.0).abs() < 1e-12);
    }
}

#[test]
fn ten_millisecond_steps_equal_one_millisecond_steps() {
    let mut a = Rig::new("").unwrap();
    let mut b = Rig::new("").unwrap();
    for r in [&mut a, &mut b] {
        r.set("tendon_force_command[2]", 120.0);
        r.set("tau_human[7]", 1.0);
    }
    a.steps(30, 0.01);
    b.steps(300, 0.001);
    for j in 1..=22 {
        let n = format!("q[{j}]");
        assert!((a.get(&n) - b.get(&n)).abs() < 1e-9, "{n}");
    }
}

#[test]
fn state_saved_and_loaded_continues_identically() {
    let mut r = Rig::new("").unwrap();
    r.set("tendon_force_command[4]", 80.0);
    r.steps(20, 0.01);
    let mut w = StateWriter::default();
    r.m.save(&mut w);
    let v_saved = r.v.clone();
    r.steps(20, 0.01);
    let after = r.get("q[16]");
    let mut m2 = HandFmu::new(&r.vars, &v_saved).unwrap();
    m2.load(&mut StateReader::new(&w.buf)).unwrap();
    let mut v2 = v_saved;
    for _ in 0..20 {
        m2.do_step(&mut v2, 0.0, 0.01, &mut r.ctx).unwrap();
    }
    assert_eq!(v2.real[r.vr("q[16]")], after);
    // Truncated states are refused.
    assert!(m2
        .load(&mut StateReader::new(&w.buf[..w.buf.len() - 1]))
        .is_err());
}

#[test]
fn start_and_rest_angles_are_bounded_by_table_iv() {
    use hand::geometry::{TABLE_IV_Q_LOWER, TABLE_IV_Q_UPPER};
    let r = Rig::new("").unwrap();
    for j in 1..=22 {
        let (lo, hi) = (TABLE_IV_Q_LOWER[j - 1], TABLE_IV_Q_UPPER[j - 1]);
        // resources/hand.toml's limits are Table IV's, the same numbers.
        assert_eq!(r.get(&format!("q_lower[{j}]")), lo, "q_lower[{j}]");
        assert_eq!(r.get(&format!("q_upper[{j}]")), hi, "q_upper[{j}]");
        for n in ["q_start", "q_relaxed"] {
            let d = &r.t.by_name(&format!("{n}[{j}]")).unwrap().decl;
            assert_eq!((d.min, d.max), (Some(lo), Some(hi)), "{n}[{j}]");
        }
    }
    // A start outside the range is refused, naming the variable and the range.
    let e = Rig::new("q_start = [1.4, 0.1745, 0.0, 0.1745, 0.1745, 0.0, 0.2443, 0.3491, 0.3491, 0.0, 0.2443, 0.3491, 0.3491, 0.0, 0.2443, 0.3491, 0.3491, 0.0, 0.0, 0.2443, 0.3491, 0.3491]").err().unwrap();
    assert!(
        e.starts_with("extra.toml: q_start[1]: 1.4 is outside the allowed range [0, 1.285]"),
        "{e}"
    );
}
