//! No heap allocation per step: a counting global allocator around `Hand::step` and the FMI
//! model's `do_step`. Only allocations of the test's own thread count (the test harness's
//! threads allocate at any time).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    static COUNT_HERE: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNT_HERE.try_with(|c| c.get()).unwrap_or(false) {
            ALLOCS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn stepping_does_not_allocate() {
    use fmi_core::{CollectCtx, Model};
    use hand::model::{Hand, HandParams, HandState, Inputs, JointVector};
    COUNT_HERE.with(|c| c.set(true));

    let p = HandParams::defaults();
    let mut h = Hand::new(p.clone()).unwrap();
    let mut s = HandState {
        q: JointVector::from_column_slice(&p.q_relaxed),
        tendon_force: [0.0; 5],
    };
    let inp = Inputs {
        tendon_force_command: [60.0, 70.0, 80.0, 70.0, 60.0],
        tip_force: [0.0, 0.0, 5.0, 0.0, 0.0],
        ..Default::default()
    };
    let before = ALLOCS.load(Ordering::Relaxed);
    for _ in 0..50 {
        h.step(&mut s, &inp, 0.002).unwrap();
    }
    assert_eq!(
        ALLOCS.load(Ordering::Relaxed) - before,
        0,
        "Hand::step allocated"
    );

    let meta = fmi_core::Meta::<hand::HandFmu>::build().unwrap();
    let t = &meta.table;
    let mut v = meta.defaults.clone();
    let mut m = meta.model(&v).unwrap();
    let mut ctx = CollectCtx::default();
    m.initialize(&mut v, &mut ctx).unwrap();
    let cmd = t.by_name("tendon_force_command[3]").unwrap().vr as usize;
    v.real[cmd] = 50.0;
    let before = ALLOCS.load(Ordering::Relaxed);
    for _ in 0..50 {
        m.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
    }
    assert_eq!(
        ALLOCS.load(Ordering::Relaxed) - before,
        0,
        "HandFmu::do_step allocated"
    );
}
