//! Golden run of Oscillator.fmu through the `fmi_core::Model` trait: every output, bit for bit,
//! at 21 times against `tests/golden/oscillator.txt` (see `fmi_core::golden`; re-bless an
//! intended change with `STAMAS_BLESS=1 cargo test -p fmu-oscillator --test golden` and give
//! the reason in the commit message). A forced, damped run with the brake switched on midway.
use fmi_core::golden::Recording;
use fmi_core::{CollectCtx, Model};
use oscillator::Oscillator;
use std::path::Path;

#[test]
fn golden_run_forced_then_braked() {
    let meta = fmi_core::Meta::<Oscillator>::build().unwrap();
    let t = &meta.table;
    let mut v = meta.defaults.clone();
    let h = meta.vars;
    h.force.set(&mut v, 0.7);
    let mut m = meta.model(&v).unwrap();
    let mut ctx = CollectCtx::default();
    m.initialize(&mut v, &mut ctx).unwrap();
    let mut rec = Recording::new(t, "Oscillator, forced then braked");
    rec.sample(0.0, &v);
    for k in 0..400 {
        if k == 200 {
            h.brake.set(&mut v, true);
        }
        let time = k as f64 * 0.01;
        m.do_step(&mut v, time, 0.01, &mut ctx).unwrap();
        if (k + 1) % 20 == 0 {
            rec.sample(time + 0.01, &v);
        }
    }
    rec.check(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/oscillator.txt"));
}
