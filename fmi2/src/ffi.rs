//! The C side: every `fmi2*` entry point's body, generic over the model.
//!
//! [`crate::export_fmi2!`] emits the `#[no_mangle] extern "C"` functions; each one only calls
//! the function of the same name here. This module is the one place where raw pointers from
//! the master become Rust references and slices, always in the same order:
//!
//! 1. the component must be non-NULL and one this library created and has not freed (a
//!    registry of live instances, so that a stale or foreign pointer is refused, not
//!    dereferenced);
//! 2. the instance must not be inside another call (FMI forbids concurrent calls on one
//!    instance; a busy flag turns a violation into `fmi2Error` instead of a data race).
//!    Steps 1 and 2 happen under the registry's lock, and `fmi2FreeInstance` removes an
//!    instance under the same lock, so no call can reach an instance that a concurrent free
//!    is dropping. A free that finds the instance busy takes it out of the registry (later
//!    calls are refused) and leaves the drop to the running call, which frees it when it
//!    returns (the registry and these flags: [`crate::registry`], shared with FMI 3.0). A call that finds the instance busy while this thread is already inside a
//!    call of this library (a master's logger calling back into the FMU) is refused
//!    without logging, so that the refusal cannot recurse through the logger;
//! 3. every array pointer with a count > 0 must be non-NULL; only then is the slice built;
//! 4. the body runs under `catch_unwind`: a panic becomes `fmi2Fatal` with its message logged.

use crate::state::{c_name, FACE};
use fmi_core::exchange::{Exchange, ModelExchange};
use fmi_core::instance::{Instance, Logger, Meta, Sink, Status};
use fmi_core::model::Model;
use fmi_core::registry::{self, Claim};
use fmi_core::resources::ParameterSource;
use fmi_core::shared::{
    self, install_panic_hook, keep_until_unload, panic_message, slice, slice_mut,
};
use fmi_core::state::Func;
use fmi_sys::fmi2 as c;
/// The FMI 2.0 C types and function types (from the standard headers, by `fmi-sys`).
pub use fmi_sys::fmi2 as sys;
use std::ffi::{CStr, CString};
use std::os::raw::{c_char, c_int, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Arc, Mutex, Weak};

pub use c::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Integer,
    fmi2Real, fmi2Status, fmi2StatusKind, fmi2String, fmi2Type, fmi2ValueReference,
};

/// Where the macro keeps a model's [`Meta`]: shared by the live instances, built by the first
/// instantiation and kept until the library is unloaded ([`keep_until_unload`]): an
/// instantiation then costs a copy of the start values, not a declaration, a parameter file
/// and an XML with its hash; and unloading the library after freeing every instance still
/// leaves no memory behind.
pub type MetaCell<M> = Mutex<Weak<Meta<M>>>;

/// The model's shared data: the live one, or a new one (kept until the library is
/// unloaded).
pub fn meta_for<M: Model>(cell: &'static MetaCell<M>) -> Result<Arc<Meta<M>>, String> {
    let mut weak = cell.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(m) = weak.upgrade() {
        return Ok(m);
    }
    let m = Arc::new(Meta::build_with(crate::xml::model_description)?);
    *weak = Arc::downgrade(&m);
    let kept = Arc::clone(&m);
    keep_until_unload(Box::new(move || {
        drop(kept);
        release_meta(cell);
    }));
    Ok(m)
}

/// Lets go of the cell's weak reference once no instance uses the data any more, so the
/// allocation itself is freed too.
fn release_meta<M: Model>(cell: &MetaCell<M>) {
    let mut weak = cell.lock().unwrap_or_else(|e| e.into_inner());
    if weak.strong_count() == 0 {
        *weak = Weak::new();
    }
}

fn status(s: Status) -> fmi2Status {
    match s {
        Status::Ok => c::fmi2Status_fmi2OK,
        Status::Warning => c::fmi2Status_fmi2Warning,
        Status::Discard => c::fmi2Status_fmi2Discard,
        Status::Error => c::fmi2Status_fmi2Error,
        Status::Fatal => c::fmi2Status_fmi2Fatal,
    }
}

const ERROR: fmi2Status = c::fmi2Status_fmi2Error;

/// The master's logger callback as a [`Sink`].
#[derive(Clone)]
struct CallbackSink {
    logger: unsafe extern "C" fn(
        c::fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
    /// `componentEnvironment`, kept as an address (it is only passed back to the master).
    env: usize,
    name: CString,
}

fn c_string(s: &str) -> CString {
    // Interior NULs cannot travel through C strings: drop them.
    CString::new(s.replace('\0', "")).unwrap_or_default()
}

impl Sink for CallbackSink {
    fn send(&self, s: Status, category: &str, message: &str) {
        // Masters pass the message to printf-style formatting: a lone `%` must be `%%`.
        let msg = c_string(&message.replace('%', "%%"));
        let cat = c_string(category);
        // SAFETY: the callback pointer came from the master's fmi2CallbackFunctions (checked
        // non-NULL at instantiation) and the standard requires it to stay valid for the
        // instance's lifetime; all string arguments are valid NUL-terminated strings that
        // outlive the call, and the variadic part is empty, as `msg` contains no unescaped `%`.
        unsafe {
            (self.logger)(
                self.env as *mut c_void,
                self.name.as_ptr(),
                status(s),
                cat.as_ptr(),
                msg.as_ptr(),
            )
        }
    }
}

/// An instance as the master holds it ([`crate::registry::Slot`]).
type Slot<M> = registry::Slot<Instance<M>, CallbackSink, MetaCell<M>>;

/// Runs `body` with the instance behind `comp`, after steps 1, 2 and 4 of the module docs.
fn with<M: Model>(
    comp: fmi2Component,
    f: Func,
    body: impl FnOnce(&mut Instance<M>, &mut Vec<CString>) -> Result<Status, Status>,
) -> fmi2Status {
    let mut held = match registry::claim::<Slot<M>>(comp) {
        Claim::Unknown => return ERROR,
        Claim::Busy(refusal) => {
            shared::refuse_busy(&refusal, c_name(f));
            return ERROR;
        }
        Claim::Claimed(held) => held,
    };
    shared::enter();
    let (inst, strings) = held.parts();
    let r = catch_unwind(AssertUnwindSafe(|| body(inst, strings)));
    let s = match r {
        Ok(Ok(s)) | Ok(Err(s)) => s,
        Err(payload) => {
            let msg = panic_message(payload.as_ref());
            // Logging itself must not unwind out of here either.
            catch_unwind(AssertUnwindSafe(|| inst.fatal(f, &msg))).unwrap_or(Status::Fatal)
        }
    };
    shared::leave();
    drop(held);
    status(s)
}

fn null_arg<M: Model>(
    inst: &mut Instance<M>,
    f: Func,
    arg: &str,
    n: usize,
) -> Result<Status, Status> {
    inst.fail(f, &format!("{arg} is NULL with n{arg} = {n}"))
        .map(|()| Status::Ok)
}

fn null_ptr<M: Model>(inst: &mut Instance<M>, f: Func, arg: &str) -> Result<Status, Status> {
    inst.fail(f, &format!("{arg} is NULL")).map(|()| Status::Ok)
}

fn ok(r: Result<(), Status>) -> Result<Status, Status> {
    r.map(|()| Status::Ok)
}

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// Reads a C string argument; `None` for NULL or invalid UTF-8.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string.
unsafe fn str_arg<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated by the FMI contract.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

/// Reads a C string argument as bytes; `None` for NULL.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string.
unsafe fn bytes_arg<'a>(p: fmi2String) -> Option<&'a [u8]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated by the FMI contract.
    Some(unsafe { CStr::from_ptr(p) }.to_bytes())
}

/// `fmi2Instantiate` of a Co-Simulation-only model (`fmi2ModelExchange` is refused).
///
/// # Safety
/// Pointer arguments are NULL or valid as the FMI standard describes.
#[allow(clippy::too_many_arguments)] // the arguments of fmi2Instantiate
pub unsafe fn instantiate<M: Model>(
    meta: &'static MetaCell<M>,
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: forwarded unchanged.
    unsafe {
        instantiate_with::<M>(
            meta,
            instance_name,
            fmu_type,
            guid,
            resource_location,
            functions,
            visible,
            logging_on,
            None,
        )
    }
}

/// `fmi2Instantiate`; `exchange` is `Some` for a model exported with its Model Exchange entry
/// points (then `fmi2ModelExchange` makes an instance of Model Exchange).
///
/// # Safety
/// Pointer arguments are NULL or valid as the FMI standard describes.
#[allow(clippy::too_many_arguments)] // the arguments of fmi2Instantiate, and the interface
pub unsafe fn instantiate_with<M: Model>(
    meta: &'static MetaCell<M>,
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
    exchange: Option<Exchange<M>>,
) -> fmi2Component {
    install_panic_hook();
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-NULL; the master passes a valid fmi2CallbackFunctions struct.
    let cb = unsafe { *functions };
    let Some(logger_fn) = cb.logger else {
        // No way to report anything: refuse, as the standard requires a logger.
        return std::ptr::null_mut();
    };
    // SAFETY: NULL or a NUL-terminated string, per the FMI contract.
    let name = unsafe { str_arg(instance_name) };
    let sink = CallbackSink {
        logger: logger_fn,
        env: cb.componentEnvironment as usize,
        name: c_string(name.unwrap_or("")),
    };
    shared::enter();
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: as above, for every string argument; the resource location is read as
        // bytes (a file URI need not be UTF-8: an unpack folder's name may be Latin-1).
        let (guid, res) = unsafe { (str_arg(guid), bytes_arg(resource_location)) };
        instantiate_safe::<M>(
            meta,
            name,
            fmu_type,
            guid,
            res,
            sink,
            logging_on != 0,
            exchange,
        )
    }));
    shared::leave();
    release_meta(meta);
    match r {
        Ok(Some(b)) => registry::register(b),
        _ => std::ptr::null_mut(),
    }
}

#[allow(clippy::too_many_arguments)] // those of `instantiate_with`
fn instantiate_safe<M: Model>(
    meta: &'static MetaCell<M>,
    name: Option<&str>,
    fmu_type: fmi2Type,
    guid: Option<&str>,
    resources: Option<&[u8]>,
    sink: CallbackSink,
    logging_on: bool,
    exchange: Option<Exchange<M>>,
) -> Option<Box<Slot<M>>> {
    let f = "fmi2Instantiate";
    let meta_cell = meta;
    let fail = |sink: &CallbackSink, msg: String| {
        sink.send(Status::Error, "logStatusError", &format!("{f}: {msg}"));
        None
    };
    let meta = match meta_for::<M>(meta) {
        Ok(m) => m,
        Err(e) => return fail(&sink, format!("the model is inconsistent: {e}")),
    };
    let Some(name) = name.filter(|n| !n.is_empty()) else {
        return fail(&sink, "instanceName is NULL or empty".into());
    };
    let offers_me = exchange.is_some() && meta.table.event_indicators.is_some();
    let model_exchange = match fmu_type {
        c::fmi2Type_fmi2CoSimulation => false,
        c::fmi2Type_fmi2ModelExchange if offers_me => true,
        c::fmi2Type_fmi2ModelExchange => {
            return fail(
                &sink,
                "fmuType = fmi2ModelExchange (0): this FMU supports only fmi2CoSimulation (1) \
                 (its modelDescription.xml has no <ModelExchange> element)"
                    .into(),
            )
        }
        t if offers_me => {
            return fail(
                &sink,
                format!(
                    "fmuType = {t}: this FMU supports fmi2ModelExchange (0) and \
                     fmi2CoSimulation (1)"
                ),
            )
        }
        t => {
            return fail(
                &sink,
                format!("fmuType = {t}: this FMU supports only fmi2CoSimulation (1)"),
            )
        }
    };
    match guid {
        Some(g) if g == meta.guid.as_str() => {}
        Some(g) => {
            return fail(
                &sink,
                format!("GUID {g} does not match the FMU's GUID {}", meta.guid),
            )
        }
        None => return fail(&sink, "fmuGUID is NULL".into()),
    }
    let refusal = sink.clone();
    let logger = Logger::new(Box::new(sink), logging_on);
    let text = match fmi_core::resources::read_parameter_file(resources, M::INFO.parameter_file) {
        Ok(ParameterSource::File { path, text }) => Some((path, text)),
        Ok(ParameterSource::BuiltIn(warning)) => {
            // Sent whatever the logging switch: the master should know its instance does not
            // read the parameter file it may think it ships.
            logger.always(fmi_core::Category::Warning, &format!("{f}: {warning}"));
            None
        }
        Ok(ParameterSource::None) => None,
        Err(e) => {
            logger.log(fmi_core::Category::Error, &format!("{f}: {e}"));
            return None;
        }
    };
    let params = text.as_ref().map(|(p, t)| (p.as_str(), t.as_str()));
    let made = Instance::<M>::new(meta, &FACE, name, logger, params).map(|mut i| {
        if model_exchange {
            i.set_exchange(exchange);
        }
        i
    });
    match made {
        Ok(inst) => {
            // An edited parameter file takes effect, but tools show the XML's start values:
            // say which differ (whatever the logging switch, like the built-in warning).
            if let Some((path, _)) = params.filter(|(_, t)| *t != M::PARAMETERS) {
                for m in inst.meta().differences_from_declared(inst.values(), path) {
                    inst.logger()
                        .always(fmi_core::Category::Warning, &format!("{f}: {m}"));
                }
            }
            Some(Slot::<M>::new(inst, refusal, meta_cell, release_meta::<M>))
        }
        Err((logger, e)) => {
            logger.log(fmi_core::Category::Error, &format!("{f}: {e}"));
            None
        }
    }
}

/// `fmi2FreeInstance`: works in every state, after any error, and on NULL. An instance that
/// another call is still running on (a master bug) is taken out of the registry at once, so
/// that every later call is refused, and dropped by that call when it returns: never leaked,
/// never dropped under a running call.
pub fn free_instance<M: Model>(_meta: &MetaCell<M>, comp: fmi2Component) {
    shared::free_instance::<Slot<M>>(comp, "fmi2FreeInstance");
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `categories` is NULL or points to `n` strings.
pub unsafe fn set_debug_logging<M: Model>(
    comp: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let f = Func::SetDebugLogging;
    with::<M>(comp, f, |inst, _| {
        // SAFETY: the FMI contract: NULL or n pointers.
        let Some(cats) = (unsafe { slice(categories, n) }) else {
            return null_arg(inst, f, "categories", n);
        };
        let mut names = Vec::with_capacity(n);
        for &p in cats {
            // SAFETY: each element is NULL or a NUL-terminated string.
            match unsafe { bytes_arg(p) } {
                Some(b) => names.push(String::from_utf8_lossy(b)),
                None => return null_ptr(inst, f, "an element of categories"),
            }
        }
        // A name that is not UTF-8 is no category of this FMU: ignored with the warning of
        // every unknown category (shown with U+FFFD for the bad bytes), not an error.
        let names: Vec<&str> = names.iter().map(|s| s.as_ref()).collect();
        inst.set_debug_logging(on != 0, &names)
    })
}

/// `fmi2SetupExperiment`.
pub fn setup_experiment<M: Model>(
    comp: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    with::<M>(comp, Func::SetupExperiment, |inst, _| {
        ok(inst.setup_experiment(
            (tolerance_defined != 0).then_some(tolerance),
            start,
            (stop_defined != 0).then_some(stop),
        ))
    })
}

/// `fmi2EnterInitializationMode`.
pub fn enter_initialization_mode<M: Model>(comp: fmi2Component) -> fmi2Status {
    with::<M>(comp, Func::EnterInitializationMode, |i, _| {
        ok(i.enter_initialization_mode())
    })
}

/// `fmi2ExitInitializationMode`.
pub fn exit_initialization_mode<M: Model>(comp: fmi2Component) -> fmi2Status {
    with::<M>(comp, Func::ExitInitializationMode, |i, _| {
        ok(i.exit_initialization_mode())
    })
}

/// `fmi2Terminate`.
pub fn terminate<M: Model>(comp: fmi2Component) -> fmi2Status {
    with::<M>(comp, Func::Terminate, |i, _| ok(i.terminate()))
}

/// `fmi2Reset`.
pub fn reset<M: Model>(comp: fmi2Component) -> fmi2Status {
    with::<M>(comp, Func::Reset, |i, _| ok(i.reset()))
}

macro_rules! get_fn {
    ($(#[$doc:meta])* $name:ident, $ty:ty, $method:ident, $func:expr, $conv:expr, $inner:ty) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `vr` and `value` are NULL or point to `nvr` elements.
        pub unsafe fn $name<M: Model>(
            comp: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $ty,
        ) -> fmi2Status {
            let f = $func;
            with::<M>(comp, f, |inst, _| {
                // SAFETY: the FMI contract: NULL or nvr elements.
                let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
                    return null_arg(inst, f, "vr", nvr);
                };
                // SAFETY: as above, writable.
                let Some(out) = (unsafe { slice_mut(value, nvr) }) else {
                    return inst.fail(f, &format!("value is NULL with nvr = {nvr}")).map(|()| Status::Ok);
                };
                let mut tmp: Vec<$inner> = vec![Default::default(); nvr];
                inst.$method(vrs, &mut tmp)?;
                for (o, x) in out.iter_mut().zip(tmp) {
                    *o = $conv(x);
                }
                Ok(Status::Ok)
            })
        }
    };
}

/// `fmi2GetReal`.
///
/// # Safety
/// `vr` and `value` are NULL or point to `nvr` elements.
pub unsafe fn get_real<M: Model>(
    comp: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    let f = Func::GetReal;
    with::<M>(comp, f, |inst, _| {
        // SAFETY: the FMI contract: NULL or nvr elements.
        let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
            return null_arg(inst, f, "vr", nvr);
        };
        // SAFETY: as above, writable.
        let Some(out) = (unsafe { slice_mut(value, nvr) }) else {
            return inst
                .fail(f, &format!("value is NULL with nvr = {nvr}"))
                .map(|()| Status::Ok);
        };
        ok(inst.get_real(vrs, out))
    })
}

get_fn!(
    /// `fmi2GetInteger`.
    get_integer, fmi2Integer, get_integer, Func::GetInteger, |x: i32| x, i32
);
get_fn!(
    /// `fmi2GetBoolean`.
    get_boolean, fmi2Boolean, get_boolean, Func::GetBoolean, |x: bool| x as c_int, bool
);

/// `fmi2GetString`: the strings stay valid until the next call on the instance.
///
/// # Safety
/// `vr` and `value` are NULL or point to `nvr` elements.
pub unsafe fn get_string<M: Model>(
    comp: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    let f = Func::GetString;
    with::<M>(comp, f, |inst, strings| {
        // SAFETY: the FMI contract: NULL or nvr elements.
        let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
            return null_arg(inst, f, "vr", nvr);
        };
        // SAFETY: as above, writable.
        let Some(out) = (unsafe { slice_mut(value, nvr) }) else {
            return inst
                .fail(f, &format!("value is NULL with nvr = {nvr}"))
                .map(|()| Status::Ok);
        };
        let got = inst.get_string(vrs)?;
        *strings = got.into_iter().map(c_string).collect();
        for (o, s) in out.iter_mut().zip(strings.iter()) {
            *o = s.as_ptr();
        }
        Ok(Status::Ok)
    })
}

/// The body of every `fmi2Set*`: checks both arrays, then hands the slices to `apply`.
///
/// # Safety
/// `vr` and `value` are NULL or point to `nvr` elements.
unsafe fn set_with<M: Model, T>(
    comp: fmi2Component,
    f: Func,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    apply: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> Result<(), Status>,
) -> fmi2Status {
    with::<M>(comp, f, |inst, _| {
        // SAFETY: the FMI contract: NULL or nvr elements.
        let (Some(vrs), Some(xs)) = (unsafe { (slice(vr, nvr), slice(value, nvr)) }) else {
            return null_arg_pair(inst, f, vr.is_null(), nvr);
        };
        ok(apply(inst, vrs, xs))
    })
}

fn null_arg_pair<M: Model>(
    inst: &mut Instance<M>,
    f: Func,
    vr_null: bool,
    n: usize,
) -> Result<Status, Status> {
    if vr_null {
        null_arg(inst, f, "vr", n)
    } else {
        inst.fail(f, &format!("value is NULL with nvr = {n}"))
            .map(|()| Status::Ok)
    }
}

/// `fmi2SetReal`.
///
/// # Safety
/// `vr` and `value` are NULL or point to `nvr` elements.
pub unsafe fn set_real<M: Model>(
    comp: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded; `set_with` checks the pointers.
    unsafe {
        set_with::<M, _>(comp, Func::SetReal, vr, nvr, value, |i, v, x| {
            i.set_real(v, x)
        })
    }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// `vr` and `value` are NULL or point to `nvr` elements.
pub unsafe fn set_integer<M: Model>(
    comp: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded; `set_with` checks the pointers.
    unsafe {
        set_with::<M, _>(comp, Func::SetInteger, vr, nvr, value, |i, v, x| {
            i.set_integer(v, x)
        })
    }
}

/// `fmi2SetBoolean`: any non-zero value is true.
///
/// # Safety
/// `vr` and `value` are NULL or point to `nvr` elements.
pub unsafe fn set_boolean<M: Model>(
    comp: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded; `set_with` checks the pointers.
    unsafe {
        set_with::<M, _>(comp, Func::SetBoolean, vr, nvr, value, |i, v, x| {
            let bools: Vec<bool> = x.iter().map(|&b| b != 0).collect();
            i.set_boolean(v, &bools)
        })
    }
}

/// `fmi2SetString`: a NULL element or one that is not UTF-8 is refused.
///
/// # Safety
/// `vr` and `value` are NULL or point to `nvr` elements; each string NULL or NUL-terminated.
pub unsafe fn set_string<M: Model>(
    comp: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let apply = |i: &mut Instance<M>, v: &[u32], x: &[fmi2String]| {
        // SAFETY: each element is NULL or NUL-terminated (the FMI contract).
        let strs: Vec<Option<&str>> = x.iter().map(|&p| unsafe { str_arg(p) }).collect();
        i.set_string(v, &strs)
    };
    // SAFETY: forwarded; `set_with` checks the pointers.
    unsafe { set_with::<M, _>(comp, Func::SetString, vr, nvr, value, apply) }
}

/// `fmi2DoStep`.
pub fn do_step<M: Model>(
    comp: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    no_set_prior: fmi2Boolean,
) -> fmi2Status {
    with::<M>(comp, Func::DoStep, |inst, _| {
        inst.do_step(t, h, no_set_prior != 0)
    })
}

/// `fmi2CancelStep`: never legal, as this FMU steps synchronously.
pub fn cancel_step<M: Model>(comp: fmi2Component) -> fmi2Status {
    with::<M>(comp, Func::CancelStep, |inst, _| {
        ok(inst.enter(Func::CancelStep))
    })
}

/// `fmi2SetTime` (Model Exchange).
pub fn set_time<M: ModelExchange>(comp: fmi2Component, t: fmi2Real) -> fmi2Status {
    with::<M>(comp, Func::SetTime, |inst, _| ok(inst.set_time(t)))
}

/// `fmi2SetContinuousStates` (Model Exchange).
///
/// # Safety
/// `x` is NULL or points to `nx` elements.
pub unsafe fn set_continuous_states<M: ModelExchange>(
    comp: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    let f = Func::SetContinuousStates;
    with::<M>(comp, f, |inst, _| {
        // SAFETY: the FMI contract: NULL or nx elements.
        let Some(x) = (unsafe { slice(x, nx) }) else {
            return inst
                .fail(f, &format!("x is NULL with nx = {nx}"))
                .map(|()| Status::Ok);
        };
        inst.set_continuous_states(x)
    })
}

/// The body of the four Model Exchange getters of a Real array: NULL check, slice, call.
///
/// # Safety
/// `p` is NULL or points to `n` writable elements.
unsafe fn get_array<M: ModelExchange>(
    comp: fmi2Component,
    f: Func,
    arg: &str,
    p: *mut fmi2Real,
    count: &str,
    n: usize,
    get: impl FnOnce(&mut Instance<M>, &mut [f64]) -> Result<Status, Status>,
) -> fmi2Status {
    with::<M>(comp, f, |inst, _| {
        // SAFETY: the FMI contract: NULL or n writable elements.
        let Some(out) = (unsafe { slice_mut(p, n) }) else {
            return inst
                .fail(f, &format!("{arg} is NULL with {count} = {n}"))
                .map(|()| Status::Ok);
        };
        get(inst, out)
    })
}

/// `fmi2GetContinuousStates` (Model Exchange).
///
/// # Safety
/// `x` is NULL or points to `nx` writable elements.
pub unsafe fn get_continuous_states<M: ModelExchange>(
    comp: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    let f = Func::GetContinuousStates;
    // SAFETY: forwarded; `get_array` checks the pointer.
    unsafe {
        get_array::<M>(comp, f, "x", x, "nx", nx, |i, o| {
            ok(i.get_continuous_states(o))
        })
    }
}

/// `fmi2GetNominalsOfContinuousStates` (Model Exchange).
///
/// # Safety
/// `x` is NULL or points to `nx` writable elements.
pub unsafe fn get_nominals<M: ModelExchange>(
    comp: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    let f = Func::GetNominalsOfContinuousStates;
    // SAFETY: forwarded; `get_array` checks the pointer.
    unsafe {
        get_array::<M>(comp, f, "x_nominal", x, "nx", nx, |i, o| {
            ok(i.get_nominals(o))
        })
    }
}

/// `fmi2GetDerivatives` (Model Exchange).
///
/// # Safety
/// `dx` is NULL or points to `nx` writable elements.
pub unsafe fn get_derivatives<M: ModelExchange>(
    comp: fmi2Component,
    dx: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    let f = Func::GetDerivatives;
    // SAFETY: forwarded; `get_array` checks the pointer.
    unsafe {
        get_array::<M>(comp, f, "derivatives", dx, "nx", nx, |i, o| {
            i.get_derivatives(o)
        })
    }
}

/// `fmi2GetEventIndicators` (Model Exchange).
///
/// # Safety
/// `z` is NULL or points to `ni` writable elements.
pub unsafe fn get_event_indicators<M: ModelExchange>(
    comp: fmi2Component,
    z: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    let f = Func::GetEventIndicators;
    // SAFETY: forwarded; `get_array` checks the pointer.
    unsafe {
        get_array::<M>(comp, f, "eventIndicators", z, "ni", ni, |i, o| {
            i.get_event_indicators(o)
        })
    }
}

/// `fmi2EnterEventMode` (Model Exchange).
pub fn enter_event_mode<M: ModelExchange>(comp: fmi2Component) -> fmi2Status {
    with::<M>(comp, Func::EnterEventMode, |i, _| ok(i.enter_event_mode()))
}

/// `fmi2EnterContinuousTimeMode` (Model Exchange).
pub fn enter_continuous_time_mode<M: ModelExchange>(comp: fmi2Component) -> fmi2Status {
    with::<M>(comp, Func::EnterContinuousTimeMode, |i, _| {
        ok(i.enter_continuous_time_mode())
    })
}

/// `fmi2NewDiscreteStates` (Model Exchange): fills `*info`.
///
/// # Safety
/// `info` is NULL or points to an `fmi2EventInfo`.
pub unsafe fn new_discrete_states<M: ModelExchange>(
    comp: fmi2Component,
    info: *mut c::fmi2EventInfo,
) -> fmi2Status {
    let f = Func::NewDiscreteStates;
    with::<M>(comp, f, |inst, _| {
        if info.is_null() {
            return null_ptr(inst, f, "fmi2eventInfo");
        }
        let u = inst.new_discrete_states()?;
        let b = |x: bool| fmi2Boolean::from(x);
        let out = c::fmi2EventInfo {
            newDiscreteStatesNeeded: b(u.new_discrete_states_needed),
            terminateSimulation: b(u.terminate),
            nominalsOfContinuousStatesChanged: b(u.nominals_changed),
            valuesOfContinuousStatesChanged: b(u.states_changed),
            nextEventTimeDefined: b(u.next_event_time.is_some()),
            nextEventTime: u.next_event_time.unwrap_or(0.0),
        };
        // SAFETY: non-NULL, points to an fmi2EventInfo the master owns.
        unsafe { *info = out };
        Ok(Status::Ok)
    })
}

/// `fmi2CompletedIntegratorStep` (Model Exchange).
///
/// # Safety
/// `enter_event_mode` and `terminate` are NULL or point to an `fmi2Boolean`.
pub unsafe fn completed_integrator_step<M: ModelExchange>(
    comp: fmi2Component,
    no_set_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate: *mut fmi2Boolean,
) -> fmi2Status {
    let f = Func::CompletedIntegratorStep;
    with::<M>(comp, f, |inst, _| {
        if enter_event_mode.is_null() {
            return null_ptr(inst, f, "enterEventMode");
        }
        if terminate.is_null() {
            return null_ptr(inst, f, "terminateSimulation");
        }
        let (event, stop) = inst.completed_integrator_step(no_set_prior != 0)?;
        // SAFETY: both non-NULL, pointing to fmi2Booleans the master owns.
        unsafe {
            *enter_event_mode = fmi2Boolean::from(event);
            *terminate = fmi2Boolean::from(stop);
        }
        Ok(Status::Ok)
    })
}

/// `fmi2GetFMUstate`.
///
/// # Safety
/// `state` is NULL or points to an `fmi2FMUstate`.
pub unsafe fn get_fmu_state<M: Model>(comp: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let f = Func::GetFMUstate;
    with::<M>(comp, f, |inst, _| {
        if state.is_null() {
            return null_ptr(inst, f, "FMUstate");
        }
        // SAFETY: non-NULL, points to an fmi2FMUstate the master owns.
        let existing = unsafe { *state } as usize;
        let addr = inst.get_fmu_state(existing)?;
        // SAFETY: as above.
        unsafe { *state = addr as fmi2FMUstate };
        Ok(Status::Ok)
    })
}

/// `fmi2SetFMUstate`: only states this instance created are accepted (compared by address,
/// never dereferenced).
pub fn set_fmu_state<M: Model>(comp: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with::<M>(comp, Func::SetFMUstate, |inst, _| {
        inst.set_fmu_state(state as usize)
    })
}

/// `fmi2FreeFMUstate`: frees the state and sets `*state` to NULL.
///
/// # Safety
/// `state` is NULL or points to an `fmi2FMUstate`.
pub unsafe fn free_fmu_state<M: Model>(
    comp: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = Func::FreeFMUstate;
    with::<M>(comp, f, |inst, _| {
        if state.is_null() {
            return null_ptr(inst, f, "FMUstate");
        }
        // SAFETY: non-NULL, points to an fmi2FMUstate the master owns.
        let addr = unsafe { *state } as usize;
        inst.free_fmu_state(addr)?;
        // SAFETY: as above.
        unsafe { *state = std::ptr::null_mut() };
        Ok(Status::Ok)
    })
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `size` is NULL or points to a `size_t`.
pub unsafe fn serialized_size<M: Model>(
    comp: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let f = Func::SerializedFMUstateSize;
    with::<M>(comp, f, |inst, _| {
        if size.is_null() {
            return null_ptr(inst, f, "size");
        }
        let n = inst.serialized_size(state as usize)?;
        // SAFETY: non-NULL, points to a size_t the master owns.
        unsafe { *size = n };
        Ok(Status::Ok)
    })
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// `bytes` is NULL or points to `size` writable bytes.
pub unsafe fn serialize<M: Model>(
    comp: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let f = Func::SerializeFMUstate;
    with::<M>(comp, f, |inst, _| {
        // SAFETY: the FMI contract: NULL or size writable bytes.
        let Some(out) = (unsafe { slice_mut(bytes.cast::<u8>(), size) }) else {
            return inst
                .fail(f, &format!("serializedState is NULL with size = {size}"))
                .map(|()| Status::Ok);
        };
        ok(inst.serialize_into(state as usize, out))
    })
}

/// `fmi2DeSerializeFMUstate`.
///
/// # Safety
/// `bytes` is NULL or points to `size` bytes; `state` NULL or points to an `fmi2FMUstate`.
pub unsafe fn deserialize<M: Model>(
    comp: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = Func::DeSerializeFMUstate;
    with::<M>(comp, f, |inst, _| {
        // SAFETY: the FMI contract: NULL or size bytes.
        let Some(blob) = (unsafe { slice(bytes.cast::<u8>(), size) }) else {
            return inst
                .fail(f, &format!("serializedState is NULL with size = {size}"))
                .map(|()| Status::Ok);
        };
        if state.is_null() {
            return null_ptr(inst, f, "FMUstate");
        }
        let addr = inst.deserialize(blob)?;
        // SAFETY: non-NULL, points to an fmi2FMUstate the master owns.
        unsafe { *state = addr as fmi2FMUstate };
        Ok(Status::Ok)
    })
}

/// `fmi2GetDirectionalDerivative`: `dvUnknown = J dvKnown` for a model that gives its exact
/// Jacobian ([`Model::DIRECTIONAL_DERIVATIVES`]); refused for the others
/// (`providesDirectionalDerivative="false"`).
///
/// # Safety
/// Each pointer is NULL or points to as many elements as its size argument says.
pub unsafe fn get_directional_derivative<M: Model>(
    comp: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    let f = Func::GetDirectionalDerivative;
    with::<M>(comp, f, |inst, _| {
        if !M::DIRECTIONAL_DERIVATIVES {
            return ok(inst.unsupported(
                f,
                "this FMU does not provide directional derivatives (providesDirectionalDerivative=false)",
            ));
        }
        let null = |inst: &mut Instance<M>, arg: &str, size: &str, n: usize| {
            inst.fail(f, &format!("{arg} is NULL with {size} = {n}"))
                .map(|()| Status::Ok)
        };
        // SAFETY: the FMI contract: NULL or nUnknown elements.
        let Some(unknowns) = (unsafe { slice(unknown, n_unknown) }) else {
            return null(inst, "vUnknown_ref", "nUnknown", n_unknown);
        };
        // SAFETY: the FMI contract: NULL or nKnown elements.
        let Some(knowns) = (unsafe { slice(known, n_known) }) else {
            return null(inst, "vKnown_ref", "nKnown", n_known);
        };
        // SAFETY: as above.
        let Some(seed) = (unsafe { slice(dv_known, n_known) }) else {
            return null(inst, "dvKnown", "nKnown", n_known);
        };
        // SAFETY: the FMI contract: NULL or nUnknown writable elements.
        let Some(out) = (unsafe { slice_mut(dv_unknown, n_unknown) }) else {
            return null(inst, "dvUnknown", "nUnknown", n_unknown);
        };
        ok(inst.get_directional_derivative(unknowns, knowns, seed, out))
    })
}

/// `fmi2SetRealInputDerivatives`: not supported (`canInterpolateInputs="false"`).
pub fn set_real_input_derivatives<M: Model>(comp: fmi2Component) -> fmi2Status {
    with::<M>(comp, Func::SetRealInputDerivatives, |inst, _| {
        ok(inst.unsupported(
            Func::SetRealInputDerivatives,
            "this FMU holds inputs constant over a step (canInterpolateInputs=false)",
        ))
    })
}

/// `fmi2GetRealOutputDerivatives`: not supported (`maxOutputDerivativeOrder="0"`).
pub fn get_real_output_derivatives<M: Model>(comp: fmi2Component) -> fmi2Status {
    with::<M>(comp, Func::GetRealOutputDerivatives, |inst, _| {
        ok(inst.unsupported(
            Func::GetRealOutputDerivatives,
            "this FMU provides no output derivatives (maxOutputDerivativeOrder=0)",
        ))
    })
}

/// `fmi2GetStatus`: only meaningful for asynchronous steps, which this FMU does not do:
/// `fmi2Discard` ("not available"), as the standard prescribes.
///
/// # Safety
/// `value` is NULL or points to an `fmi2Status`.
pub unsafe fn get_status<M: Model>(
    comp: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    let f = Func::GetStatus;
    with::<M>(comp, f, |inst, _| {
        inst.enter(f)?;
        if value.is_null() {
            return null_ptr(inst, f, "value");
        }
        let _ = kind;
        Ok(Status::Discard)
    })
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
///
/// # Safety
/// `value` is NULL or points to an `fmi2Real`.
pub unsafe fn get_real_status<M: Model>(
    comp: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    let f = Func::GetRealStatus;
    with::<M>(comp, f, |inst, _| {
        if value.is_null() {
            return null_ptr(inst, f, "value");
        }
        if kind != c::fmi2StatusKind_fmi2LastSuccessfulTime {
            inst.enter(f)?;
            return Ok(Status::Discard);
        }
        let t = inst.last_successful_time()?;
        // SAFETY: non-NULL, points to an fmi2Real the master owns.
        unsafe { *value = t };
        Ok(Status::Ok)
    })
}

/// `fmi2GetIntegerStatus`: no Integer status is defined for CS: `fmi2Discard`.
///
/// # Safety
/// `value` is NULL or points to an `fmi2Integer`.
pub unsafe fn get_integer_status<M: Model>(
    comp: fmi2Component,
    _kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let f = Func::GetIntegerStatus;
    with::<M>(comp, f, |inst, _| {
        inst.enter(f)?;
        if value.is_null() {
            return null_ptr(inst, f, "value");
        }
        Ok(Status::Discard)
    })
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated`.
///
/// # Safety
/// `value` is NULL or points to an `fmi2Boolean`.
pub unsafe fn get_boolean_status<M: Model>(
    comp: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    let f = Func::GetBooleanStatus;
    with::<M>(comp, f, |inst, _| {
        if value.is_null() {
            return null_ptr(inst, f, "value");
        }
        if kind != c::fmi2StatusKind_fmi2Terminated {
            inst.enter(f)?;
            return Ok(Status::Discard);
        }
        let b = inst.terminated_status()?;
        // SAFETY: non-NULL, points to an fmi2Boolean the master owns.
        unsafe { *value = b as fmi2Boolean };
        Ok(Status::Ok)
    })
}

/// `fmi2GetStringStatus`: `fmi2PendingStatus` only exists for asynchronous steps:
/// `fmi2Discard`.
///
/// # Safety
/// `value` is NULL or points to an `fmi2String`.
pub unsafe fn get_string_status<M: Model>(
    comp: fmi2Component,
    _kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    let f = Func::GetStringStatus;
    with::<M>(comp, f, |inst, _| {
        inst.enter(f)?;
        if value.is_null() {
            return null_ptr(inst, f, "value");
        }
        Ok(Status::Discard)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{c_logger, capture_logs, last_logged};
    use fmi_core::{Ctx, Decl, ModelInfo, StateReader, StateWriter, StepError, Table, Values};

    /// A model that discards or panics on demand: `mode` 1 discards the step, 2 panics, 3
    /// writes its output and its internal count, then fails, 4 ends the simulation half way
    /// through the step with its output there.
    #[derive(Clone, Debug, Default)]
    struct Bomb {
        count: u64,
    }

    impl Model for Bomb {
        const INFO: ModelInfo = ModelInfo {
            model_name: "Bomb",
            model_identifier: "Bomb",
            description: "discards or panics on demand",
            version: "1",
            author: "t",
            parameter_file: None,
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
            tolerance: 1e-6,
        };
        type Vars = ();
        fn declare(t: &mut Table) {
            let _ = t.real(
                "mode",
                Decl::input(0.0)
                    .range(0.0, 4.0)
                    .desc("0 step, 1 discard, 2 panic, 3 fail after writing, 4 end half way"),
            );
            let _ = t.real("y", Decl::output().desc("time after the step"));
        }
        fn new(_: &(), _: &Values) -> Result<Self, String> {
            Ok(Bomb::default())
        }
        fn initialize(&mut self, v: &mut Values, _: &mut dyn Ctx) -> Result<(), String> {
            v.real[1] = 0.0;
            Ok(())
        }
        fn do_step(
            &mut self,
            v: &mut Values,
            t: f64,
            h: f64,
            _: &mut dyn Ctx,
        ) -> Result<(), StepError> {
            match v.real[0] as i32 {
                1 => Err(StepError::Discard("asked to discard".into())),
                2 => panic!("asked to panic at t = {t}"),
                3 => {
                    v.real[1] = 99.0;
                    self.count += 1000;
                    Err(StepError::Error("asked to fail".into()))
                }
                4 => {
                    v.real[1] = t + h / 2.0;
                    self.count += 1;
                    Err(StepError::Terminate(t + h / 2.0, "asked to stop".into()))
                }
                _ => {
                    v.real[1] = t + h;
                    self.count += 1;
                    Ok(())
                }
            }
        }
        fn save(&self, w: &mut StateWriter) {
            w.u64(self.count);
        }
        fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
            self.count = r.u64()?;
            Ok(())
        }
    }

    static CELL: MetaCell<Bomb> = Mutex::new(Weak::new());

    fn start(name: &std::ffi::CStr, cb: &fmi2CallbackFunctions) -> fmi2Component {
        let guid = CString::new(meta_for::<Bomb>(&CELL).unwrap().guid.clone()).unwrap();
        // SAFETY: valid strings and callbacks; the component is checked before use.
        unsafe {
            let c = instantiate::<Bomb>(
                &CELL,
                name.as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                cb,
                0,
                1,
            );
            assert!(!c.is_null());
            assert_eq!(
                setup_experiment::<Bomb>(c, 0, 0.0, 0.0, 0, 0.0),
                c::fmi2Status_fmi2OK
            );
            assert_eq!(enter_initialization_mode::<Bomb>(c), c::fmi2Status_fmi2OK);
            assert_eq!(exit_initialization_mode::<Bomb>(c), c::fmi2Status_fmi2OK);
            c
        }
    }

    #[test]
    fn a_panic_becomes_fatal_with_its_message_logged_and_the_instance_can_still_be_freed() {
        assert!(capture_logs(), "another log logger is installed");
        let cb = c_logger();
        let c = start(c"bomb-panic", &cb);
        let (vr, two) = ([0u32], [2.0]);
        // SAFETY: arrays of the stated length; `c` is live until freed.
        unsafe {
            assert_eq!(
                set_real::<Bomb>(c, vr.as_ptr(), 1, two.as_ptr()),
                c::fmi2Status_fmi2OK
            );
            assert_eq!(do_step::<Bomb>(c, 0.0, 0.1, 0), c::fmi2Status_fmi2Fatal);
            let (_, msg) = last_logged("bomb-panic");
            assert!(
                msg.contains("fmi2DoStep: internal error (panic at")
                    && msg.contains("asked to panic at t = 0"),
                "{msg}"
            );
            // Fatal: nothing but fmi2FreeInstance is allowed any more.
            assert_eq!(do_step::<Bomb>(c, 0.1, 0.1, 0), c::fmi2Status_fmi2Error);
            assert_eq!(reset::<Bomb>(c), c::fmi2Status_fmi2Error);
            free_instance::<Bomb>(&CELL, c);
            assert_eq!(
                reset::<Bomb>(c),
                c::fmi2Status_fmi2Error,
                "a freed component is refused"
            );
        }
    }

    #[test]
    fn a_discarded_step_leaves_the_instance_in_step_failed() {
        assert!(capture_logs(), "another log logger is installed");
        let cb = c_logger();
        let c = start(c"bomb-discard", &cb);
        let (vr, one, zero) = ([0u32], [1.0], [0.0]);
        // SAFETY: arrays and out-pointers of the stated length; `c` is live until freed.
        unsafe {
            assert_eq!(do_step::<Bomb>(c, 0.0, 0.1, 0), c::fmi2Status_fmi2OK);
            assert_eq!(
                set_real::<Bomb>(c, vr.as_ptr(), 1, one.as_ptr()),
                c::fmi2Status_fmi2OK
            );
            assert_eq!(do_step::<Bomb>(c, 0.1, 0.1, 0), c::fmi2Status_fmi2Discard);
            assert!(last_logged("bomb-discard").1.contains("asked to discard"));
            let mut terminated = 0;
            let s =
                get_boolean_status::<Bomb>(c, c::fmi2StatusKind_fmi2Terminated, &mut terminated);
            assert_eq!((s, terminated), (c::fmi2Status_fmi2OK, 1));
            let mut t = 0.0;
            let s = get_real_status::<Bomb>(c, c::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t);
            assert_eq!((s, t), (c::fmi2Status_fmi2OK, 0.1));
            // StepFailed: no further step, and no sets; terminate is allowed.
            assert_eq!(
                set_real::<Bomb>(c, vr.as_ptr(), 1, zero.as_ptr()),
                c::fmi2Status_fmi2Error
            );
            free_instance::<Bomb>(&CELL, c);
            let c = start(c"bomb-discard-2", &cb);
            assert_eq!(
                set_real::<Bomb>(c, vr.as_ptr(), 1, one.as_ptr()),
                c::fmi2Status_fmi2OK
            );
            assert_eq!(do_step::<Bomb>(c, 0.0, 0.1, 0), c::fmi2Status_fmi2Discard);
            assert_eq!(do_step::<Bomb>(c, 0.0, 0.1, 0), c::fmi2Status_fmi2Error);
            assert!(last_logged("bomb-discard-2")
                .1
                .contains("illegal call in state StepFailed"));
            free_instance::<Bomb>(&CELL, c);
        }
    }

    #[test]
    fn a_model_that_ends_the_simulation_discards_with_terminated_and_keeps_its_outputs() {
        assert!(capture_logs(), "another log logger is installed");
        let cb = c_logger();
        let c = start(c"bomb-end", &cb);
        let (vr, four, y) = ([0u32], [4.0], [1u32]);
        // SAFETY: arrays and out-pointers of the stated length; `c` is live until freed.
        unsafe {
            assert_eq!(do_step::<Bomb>(c, 0.0, 0.1, 0), c::fmi2Status_fmi2OK);
            assert_eq!(
                set_real::<Bomb>(c, vr.as_ptr(), 1, four.as_ptr()),
                c::fmi2Status_fmi2OK
            );
            assert_eq!(do_step::<Bomb>(c, 0.1, 0.1, 0), c::fmi2Status_fmi2Discard);
            assert!(last_logged("bomb-end").1.contains("asked to stop"));
            let mut terminated = 0;
            let s =
                get_boolean_status::<Bomb>(c, c::fmi2StatusKind_fmi2Terminated, &mut terminated);
            assert_eq!((s, terminated), (c::fmi2Status_fmi2OK, 1));
            let mut t = 0.0;
            let s = get_real_status::<Bomb>(c, c::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t);
            assert_eq!((s, t), (c::fmi2Status_fmi2OK, 0.1 + 0.1 / 2.0));
            // The outputs are those where the model ended, not rolled back.
            let mut out = [0.0];
            assert_eq!(
                get_real::<Bomb>(c, y.as_ptr(), 1, out.as_mut_ptr()),
                c::fmi2Status_fmi2OK
            );
            assert_eq!(out[0], t);
            assert_eq!(do_step::<Bomb>(c, t, 0.1, 0), c::fmi2Status_fmi2Error);
            free_instance::<Bomb>(&CELL, c);
            let c = start(c"bomb-end-2", &cb);
            assert_eq!(
                set_real::<Bomb>(c, vr.as_ptr(), 1, four.as_ptr()),
                c::fmi2Status_fmi2OK
            );
            assert_eq!(do_step::<Bomb>(c, 0.0, 0.1, 0), c::fmi2Status_fmi2Discard);
            assert_eq!(terminate::<Bomb>(c), c::fmi2Status_fmi2OK);
            free_instance::<Bomb>(&CELL, c);
        }
    }

    #[test]
    fn failed_steps_roll_back_and_a_discard_is_logged_as_discard() {
        use fmi_core::instance::{Logger, VecSink};
        let meta = meta_for::<Bomb>(&CELL).unwrap();
        let sink = VecSink::default();
        let mut i = Instance::<Bomb>::new(
            meta,
            &FACE,
            "b",
            Logger::new(Box::new(sink.clone()), false),
            None,
        )
        .unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        assert_eq!(i.do_step(0.0, 0.1, false), Ok(Status::Ok));
        let good = i.values().real.clone();
        i.set_real(&[0], &[3.0]).unwrap();
        assert_eq!(i.do_step(0.1, 0.1, false), Err(Status::Error));
        let mut want = good.clone();
        want[0] = 3.0;
        assert_eq!(i.values().real, want, "the failed step's output stayed");
        // The internal count is the last good one too: its saved state says so.
        let a = i.get_fmu_state(0).unwrap();
        let n = i.serialized_size(a).unwrap();
        let mut blob = vec![0; n];
        i.serialize_into(a, &mut blob).unwrap();
        assert_eq!(blob[n - 40..n - 32], 1u64.to_le_bytes());
        // A discard: rolled back as well, logged with status Discard.
        i.reset().unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.set_real(&[0], &[1.0]).unwrap();
        i.exit_initialization_mode().unwrap();
        assert_eq!(i.do_step(0.0, 0.1, false), Ok(Status::Discard));
        let (status, _, msg) = sink.0.lock().unwrap().last().cloned().unwrap();
        assert_eq!(status, Status::Discard, "{msg}");
        assert!(msg.contains("asked to discard"), "{msg}");
    }
}
