//! What both faces in one library share, so that both keep the same guarantees with one
//! mechanism (the C side of each face, `fmi2::ffi` and `fmi3::ffi`, builds on it): the
//! panic hook, the per-thread depth of calls into the library (a call from a logger callback
//! into either face is refused without logging), the panic message, the pointer checks
//! that turn an array argument into a slice, the refusal of a busy instance, the freeing of
//! an instance, and the model data kept until the library is unloaded.

use crate::logger::{Sink, Status};
use crate::registry::{self, Freed, Registered};
use std::cell::{Cell, RefCell};
use std::os::raw::c_void;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Mutex, Once};

/// What the library lets go of when it is unloaded (each layer's shared model data).
static KEPT: Mutex<Vec<Box<dyn FnOnce() + Send>>> = Mutex::new(Vec::new());

/// Runs `release` when the library is unloaded: the shared data of a model is built once
/// per library, not once per instantiation, and still freed with the library. On Linux
/// `export_fmi2!` and `export_fmi3!` put [`release_kept`] into the library's `.fini_array`, which the dynamic
/// loader runs at `dlclose` (and at exit for a library still loaded); elsewhere the data
/// lives as long as the process.
pub fn keep_until_unload(release: Box<dyn FnOnce() + Send>) {
    KEPT.lock().unwrap_or_else(|e| e.into_inner()).push(release);
}

/// Lets go of everything [`keep_until_unload`] kept (the library's unload handler).
pub extern "C" fn release_kept() {
    let kept = std::mem::take(&mut *KEPT.lock().unwrap_or_else(|e| e.into_inner()));
    // Nothing may unwind out of the dynamic loader's call.
    let _ = catch_unwind(AssertUnwindSafe(move || kept.into_iter().for_each(|f| f())));
}

thread_local! {
    /// How many calls of this library are running on this thread (more than one only when
    /// the master's logger calls back into an FMU).
    static DEPTH: Cell<u32> = const { Cell::new(0) };
    static PANIC_AT: RefCell<String> = const { RefCell::new(String::new()) };
}

/// Installs (once per process, whichever face comes first) a panic hook that keeps panics inside FMU calls off stderr: their message
/// goes to the master's logger instead. Panics elsewhere in the process go to the previous hook.
pub fn install_panic_hook() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The hook captures nothing, so its Box allocates nothing that could outlive an
        // unloaded library. Outside FMU calls (only possible when the crate is linked into a
        // Rust program, as in tests) it prints like the default hook.
        std::panic::set_hook(Box::new(|info| {
            if DEPTH.with(Cell::get) > 0 {
                let at = info
                    .location()
                    .map(|l| format!("{}:{}", l.file(), l.line()))
                    .unwrap_or_default();
                PANIC_AT.with(|p| *p.borrow_mut() = at);
            } else {
                eprintln!("{info}");
            }
        }));
    });
}

/// The message of a caught panic, with where it happened.
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    let msg = if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(no message)".to_string()
    };
    let at = PANIC_AT.with(|p| std::mem::take(&mut *p.borrow_mut()));
    if at.is_empty() {
        format!("internal error (panic): {msg}")
    } else {
        format!("internal error (panic at {at}): {msg}")
    }
}

/// Checks an array argument and builds the slice: `Ok(&[])` for n = 0, an error naming the
/// argument for NULL with n > 0.
///
/// # Safety
/// If `p` is non-NULL it must point to `n` valid, initialized elements (the FMI contract).
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL and, by the caller's contract, valid for n elements.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// As [`slice()`], mutable.
///
/// # Safety
/// If `p` is non-NULL it must point to `n` writable elements.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL and, by the caller's contract, valid and writable for n elements.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// How many calls of this library are running on this thread.
pub fn depth() -> u32 {
    DEPTH.with(Cell::get)
}
/// Marks the start of a call on this thread.
pub fn enter() {
    DEPTH.with(|x| x.set(x.get() + 1));
}
/// Marks the end of a call on this thread.
pub fn leave() {
    DEPTH.with(|x| x.set(x.get().saturating_sub(1)));
}

/// Reports a call `name` refused because its instance is inside another call, through
/// the slot's `refusal` logger; silent when this thread is itself inside a call of this
/// library (the master's logger calling back), or the refusal would call the logger
/// again and recurse until the stack overflows.
pub fn refuse_busy(refusal: &impl Sink, name: &str) {
    if depth() > 0 {
        return;
    }
    let msg = format!(
        "{name}: refused: another call on this instance is still running (FMI forbids \
         concurrent calls on one instance; the instance is unchanged)"
    );
    // Logging must not unwind into the master either.
    let _ = catch_unwind(AssertUnwindSafe(|| {
        refusal.send(Status::Error, "logStatusError", &msg)
    }));
}

/// `fmi2FreeInstance` / `fmi3FreeInstance` (`name`): takes the instance out of the
/// registry and drops it; one that another call is still running on (a master bug) is
/// dropped by that call when it returns, and the master is warned (unless this thread is
/// inside a call of this library, see [`refuse_busy`]).
pub fn free_instance<S: Registered>(comp: *mut c_void, name: &str)
where
    S::Refusal: Sink,
{
    if let Freed::Deferred(sink) = registry::free::<S>(comp) {
        if depth() == 0 {
            let msg = format!(
                "{name}: another call on this instance is still running (FMI forbids \
                 concurrent calls on one instance): the instance is freed when that call \
                 returns"
            );
            let _ = catch_unwind(AssertUnwindSafe(|| {
                sink.send(Status::Warning, "logStatusWarning", &msg)
            }));
        }
    }
}
