//! Golden run of HandCCU.fmu through the `fmi_core::Model` trait: every output, bit for bit,
//! at 21 times against `tests/golden/hand_ccu.txt` (see `fmi_core::golden`; re-bless an
//! intended change with `STAMAS_BLESS=1 cargo test -p fmu-hand-ccu --test golden` and give the
//! reason in the commit message). The fingertip forces ramp up at different rates, a joint
//! limit is reached, the controller is disabled and enabled again.
use fmi_core::golden::Recording;
use fmi_core::{CollectCtx, Model};
use hand_ccu::HandCcu;
use std::path::Path;

#[test]
fn golden_run_ramps_limit_disable_enable() {
    let meta = fmi_core::Meta::<HandCcu>::build().unwrap();
    let t = &meta.table;
    let mut v = meta.defaults.clone();
    let r = meta.vars;
    let mut m = meta.model(&v).unwrap();
    let mut ctx = CollectCtx::default();
    m.initialize(&mut v, &mut ctx).unwrap();
    let mut rec = Recording::new(t, "HandCCU, force ramps, a limit, disabled and enabled");
    rec.sample(0.0, &v);
    for k in 0..400 {
        let time = k as f64 * 0.01;
        for f in 1..=5 {
            r.tip_sensor_force.at(f - 1).set(&mut v, time * f as f64);
        }
        r.limit_active.at(6).set(&mut v, (120..220).contains(&k));
        r.enable.set(&mut v, !(280..320).contains(&k));
        m.do_step(&mut v, time, 0.01, &mut ctx).unwrap();
        if (k + 1) % 20 == 0 {
            rec.sample(time + 0.01, &v);
        }
    }
    rec.check(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/hand_ccu.txt"));
}
