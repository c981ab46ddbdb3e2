//! Golden run of LegCCU.fmu through the `fmi_core::Model` trait: every output, bit for bit,
//! at 21 times against `tests/golden/leg_ccu.txt` (see `fmi_core::golden`; re-bless an
//! intended change with `STAMAS_BLESS=1 cargo test -p fmu-leg-ccu --test golden` and give the
//! reason in the commit message). The exercise level stepped 1, 2, 3 under a swinging device
//! torque, a joint limit reached, then a broken joint latching the safety stop and level 0
//! releasing it.
use fmi_core::golden::Recording;
use fmi_core::{CollectCtx, Model};
use leg_ccu::LegCcu;
use std::path::Path;

#[test]
fn golden_run_levels_limit_break_and_release() {
    let meta = fmi_core::Meta::<LegCcu>::build().unwrap();
    let t = &meta.table;
    let mut v = meta.defaults.clone();
    let r = meta.vars;
    let mut m = meta.model(&v).unwrap();
    let mut ctx = CollectCtx::default();
    m.initialize(&mut v, &mut ctx).unwrap();
    let mut rec = Recording::new(t, "LegCCU, levels 1-3, a limit, a break, released");
    rec.sample(0.0, &v);
    for k in 0..400 {
        let time = k as f64 * 0.01;
        let level = match k {
            0..=99 => 1,
            100..=199 => 2,
            200..=349 => 3,
            _ => 0,
        };
        r.exercise_level.set(&mut v, level);
        for j in 1..=8 {
            let tau = (2.0 * time + j as f64).sin() * j as f64;
            r.tau_device.at(j - 1).set(&mut v, tau);
        }
        r.limit_active.at(3).set(&mut v, (150..200).contains(&k));
        r.broken.at(2).set(&mut v, (250..260).contains(&k));
        m.do_step(&mut v, time, 0.01, &mut ctx).unwrap();
        if (k + 1) % 20 == 0 {
            rec.sample(time + 0.01, &v);
        }
    }
    rec.check(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/leg_ccu.txt"));
}
