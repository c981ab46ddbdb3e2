//! Golden run of Astronaut.fmu through the `fmi_core::Model` trait: every output, bit for
//! bit, at 21 times against `tests/golden/astronaut.txt` (see `fmi_core::golden`; re-bless an
//! intended change with `STAMAS_BLESS=1 cargo test -p fmu-astronaut --test golden` and give
//! the reason in the commit message). The default intent, fed a leg that lags the pattern: every
//! joint swinging at its own phase.
use astronaut::Astronaut;
use fmi_core::golden::Recording;
use fmi_core::{CollectCtx, Model};
use std::path::Path;

#[test]
fn golden_run_default_intent_against_a_swinging_leg() {
    let meta = fmi_core::Meta::<Astronaut>::build().unwrap();
    let t = &meta.table;
    let mut v = meta.defaults.clone();
    let r = meta.vars;
    let mut m = meta.model(&v).unwrap();
    let mut ctx = CollectCtx::default();
    m.initialize(&mut v, &mut ctx).unwrap();
    let mut rec = Recording::new(t, "Astronaut, default intent, a swinging leg");
    rec.sample(0.0, &v);
    for k in 0..400 {
        let time = k as f64 * 0.01;
        for j in 1..=8 {
            let w = 2.0 * std::f64::consts::PI;
            let phase = j as f64 * 0.4;
            r.q.at(j - 1).set(&mut v, 0.3 * (w * time + phase).sin());
            r.qd.at(j - 1)
                .set(&mut v, 0.3 * w * (w * time + phase).cos());
        }
        m.do_step(&mut v, time, 0.01, &mut ctx).unwrap();
        if (k + 1) % 20 == 0 {
            rec.sample(time + 0.01, &v);
        }
    }
    rec.check(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/astronaut.txt"));
}
