"""Scenarios of a hostile master, run in child processes by
``tests/test_hostile_master.py`` (see :func:`support.child.run_in_child`).

Each takes the unpacked FMU folder (a string) first and returns a JSON-able dict; the
asserting happens in the tests."""

from __future__ import annotations

import ctypes
import hashlib
import math
import struct
from ctypes import byref, c_char_p, c_double
from pathlib import Path

from stamas.masters import fmi2c
from support.child import run_in_child
from stamas.masters.fmi2c import LAST_SUCCESSFUL_TIME, OK, Callbacks, Instance
from support.fmi2_scenarios import result_of


# --- defect 2: a logger that calls back into the FMU --------------------------------------


def sc_reentrant_logger(d: str, logging_on: bool) -> dict:
    """A logger that timestamps every message with fmi2GetRealStatus(c,
    fmi2LastSuccessfulTime) on the instance that is logging, then a step at a wrong time
    (which logs one error). Before the fix every refused nested call was logged in turn, and
    the recursion overflowed the stack."""
    cb = Callbacks()
    state = {"c": None, "depth": 0, "max_depth": 0, "calls": 0, "statuses": []}
    holder: dict = {}

    def log(env, instance, status, category, message):  # noqa: ANN001 (C callback)
        state["calls"] += 1
        state["depth"] += 1
        state["max_depth"] = max(state["max_depth"], state["depth"])
        if state["c"] is not None and state["calls"] < 100_000:
            t = c_double()
            s = holder["lib"].fmi2GetRealStatus(state["c"], LAST_SUCCESSFUL_TIME, byref(t))
            state["statuses"].append(int(s))
        cb.record(env, instance, status, category, message)
        state["depth"] -= 1

    cb.set_logger(log)
    inst = Instance(d, callbacks=cb, logging_on=logging_on)
    holder["lib"] = inst.lib
    inst.initialize()
    state["c"] = inst.c
    s_step = inst.lib.fmi2DoStep(inst.c, 42.0, 0.01, 0)
    # Outside a callback the same call works (the instance is in Error now: refused, logged).
    state["c"] = None
    t = c_double()
    s_after = inst.lib.fmi2GetRealStatus(inst.c, LAST_SUCCESSFUL_TIME, byref(t))
    s_reset = inst.reset()
    s_init = inst.initialize()
    s_ok_step = inst.do_step()
    inst.free()
    return result_of(
        cb,
        s_step=s_step,
        s_after=s_after,
        s_reset=s_reset,
        s_init=s_init,
        s_ok_step=s_ok_step,
        logger_calls=state["calls"],
        max_depth=state["max_depth"],
        nested_statuses=state["statuses"],
    )


def sc_free_from_logger(d: str) -> dict:
    """A logger that frees the instance it is called for (inside fmi2DoStep): the instance
    is freed when the step returns, later calls on it are refused, nothing crashes."""
    cb = Callbacks()
    holder: dict = {}

    def log(env, instance, status, category, message):  # noqa: ANN001 (C callback)
        if holder.get("c"):
            holder["lib"].fmi2FreeInstance(holder["c"])
            holder["freed_in_logger"] = True
        cb.record(env, instance, status, category, message)

    cb.set_logger(log)
    inst = Instance(d, callbacks=cb)
    holder["lib"] = inst.lib
    inst.initialize()
    holder["c"] = inst.c
    s_step = inst.lib.fmi2DoStep(inst.c, 42.0, 0.01, 0)
    holder["c"] = None
    s_later = inst.lib.fmi2DoStep(inst.c, 0.0, 0.01, 0)
    return result_of(cb, s_step=s_step, s_later=s_later, freed=holder.get("freed_in_logger", False))


# --- defects 3 and 4: outputs at initialization --------------------------------------------


def sc_legccu_limit_before_init(d: str) -> dict:
    inst = Instance(d)
    md = inst.md
    inst.setup()
    inst.enter_init()
    s1 = inst.set_integer([md.var("exercise_level").vr], [2])
    s2 = inst.set_boolean([md.var("limit_active[3]").vr], [1])
    s_exit = inst.exit_init()
    _, force = inst.get_real([md.var("band_force_command").vr])
    _, stop = inst.get_boolean([md.var("safety_stop").vr])
    _, reason = inst.get_integer([md.var("stop_reason").vr, md.var("stop_joint").vr])
    s_step = inst.do_step()
    _, force1 = inst.get_real([md.var("band_force_command").vr])
    _, stop1 = inst.get_boolean([md.var("safety_stop").vr])
    inst.free()
    return result_of(
        inst, sets=[s1, s2], s_exit=s_exit, force=force[0], stop=stop[0], reason=reason,
        s_step=s_step, force1=force1[0], stop1=stop1[0],
    )


def sc_outputs_at_start(d: str, start: float, steps: int) -> dict:
    """Every output right after initialization at ``start``, and for comparison the outputs
    of an instance started at 0 and stepped ``steps`` times by start/steps."""
    out_vrs = [v.vr for v in fmi2c.parse_model_description(Path(d) / "modelDescription.xml").of("Real", "output")]
    a = Instance(d)
    a.setup(start=start)
    a.enter_init()
    s_a = a.exit_init()
    _, at_start = a.get_real(out_vrs)
    s_a_step = a.do_step()
    a.free()
    b = Instance(d)
    b.initialize()
    h = start / steps
    s_b = [b.do_step(h=h) for _ in range(steps)]
    _, stepped = b.get_real(out_vrs)
    b.free()
    names = {v.vr: v.name for v in a.md.of("Real", "output")}
    return {
        "names": [names[v] for v in out_vrs],
        "s_a": s_a,
        "s_a_step": s_a_step,
        "s_b": max(s_b),
        "at_start": at_start,
        "stepped": stepped,
    }


# --- defect 5: what stands where the parameter file should be ------------------------------


def sc_instantiate_with_resources(d: str, resources: str) -> dict:
    """fmi2Instantiate with ``resources`` as the resource folder (its parameter file is
    whatever the test put there)."""
    cb = Callbacks()
    inst = Instance(d, callbacks=cb, resource_location=fmi2c.resource_uri(resources))
    ok = inst.ok
    inst.free()
    return result_of(cb, ok=ok)


def sc_instantiate_uri_bytes(d: str, uri_hex: str, value_name: str) -> dict:
    """fmi2Instantiate with a resource URI given as raw bytes (it may not be UTF-8), then the
    start value of ``value_name`` (to show the file there was read)."""
    cb = Callbacks()
    inst = Instance(d, callbacks=cb, resource_location=bytes.fromhex(uri_hex))
    ok = inst.ok
    value = None
    if ok:
        inst.initialize()
        _, value = inst.get_real([inst.md.var(value_name).vr])
        value = value[0]
    inst.free()
    return result_of(cb, ok=ok, value=value)


# --- defect 6: time checks -----------------------------------------------------------------


def sc_time_gaps(d: str, t0: float, h: float) -> dict:
    """From a start time ``t0``: the right step, then a gap of h/2, a step back by h/2, a
    skipped step, each on a fresh instance; returns the statuses and the time the FMU
    reports after each."""

    def fresh():
        i = Instance(d)
        i.setup(start=t0)
        i.enter_init()
        i.exit_init()
        return i

    out = {}
    for label, second in {
        "contiguous": t0 + h,
        "gap_half_step": t0 + h + h / 2,
        "back_half_step": t0 + h - h / 2,
        "skipped_step": t0 + 2 * h,
    }.items():
        i = fresh()
        s1 = i.lib.fmi2DoStep(i.c, t0, h, 0)
        s2 = i.lib.fmi2DoStep(i.c, second, h, 0)
        out[label] = {"s1": s1, "s2": s2, "log": i.cb.messages()[-1:]}
        i.free()
    return out


def sc_step_that_cannot_advance(d: str, t0: float, h: float) -> dict:
    i = Instance(d)
    i.setup(start=t0)
    i.enter_init()
    i.exit_init()
    s = i.lib.fmi2DoStep(i.c, t0, h, 0)
    r = result_of(i, s=s)
    i.free()
    return r


# --- defect 7: a failed step ---------------------------------------------------------------


def sc_oscillator_failed_step(d: str) -> dict:
    """mass = 1e-6 (its declared minimum) and a stiff spring: the second step diverges."""
    inst = Instance(d)
    md = inst.md
    n = md.max_vr("Real") + 1
    inst.setup()
    inst.enter_init()
    inst.set_real([md.var("mass").vr], [1e-6])
    inst.set_real([md.var("stiffness").vr], [1e9])
    inst.exit_init()
    statuses = []
    good = None
    for _ in range(20):
        before = inst.snapshot()
        s = inst.do_step(h=1.0)
        statuses.append(s)
        if s != OK:
            good = before
            break
    after = {t: inst.get(t, list(range(inst.md.max_vr(t) + 1)))[1] for t in ("Real", "Integer", "Boolean")}
    after["Real"] = [float(x).hex() for x in after["Real"]]
    s_get, st = inst.get_state()
    s_ser, blob = inst.serialize(st)
    j = Instance(d)
    s_de, st2 = j.deserialize(blob)
    j.free()
    inst.free()
    return result_of(
        inst, statuses=statuses, good={k: good[k] for k in ("Real", "Integer", "Boolean")} if good else None,
        after=after, s_get=s_get, s_ser=s_ser, s_de=s_de, n=n,
    )


# --- defect 8: forged states ---------------------------------------------------------------


class Blob:
    """A serialized FMU state, in the documented format (fmi-core/src/snapshot.rs):

    "STAMAS2S", version (u64), GUID (u64 length + bytes), machine state (byte), time (f64),
    has_stop (byte), stop (f64), lastSuccessfulTime (f64), dirty (byte), reals (u64 count +
    f64s), integers (u64 count + u64s), booleans (u64 count + bytes), strings (u64 count +
    each u64 length + bytes), model state (u64 length + bytes), SHA-256 of all before."""

    def __init__(self, raw: bytes):
        self.b = bytearray(raw[:-32])
        o = 8 + 8
        (n,) = struct.unpack_from("<Q", self.b, o)
        o += 8 + n
        self.state = o
        self.time = o + 1
        self.has_stop = o + 9
        self.stop = o + 10
        self.last = o + 18
        self.dirty = o + 26
        o += 27
        (nr,) = struct.unpack_from("<Q", self.b, o)
        self.reals = o + 8
        self.n_reals = nr
        self.model_end = len(self.b)

    def real(self, vr: int) -> int:
        return self.reals + 8 * vr

    def model_start(self) -> int:
        """The offset of the model state (Model::save's bytes), past the integers, booleans
        and strings."""
        o = self.reals + 8 * self.n_reals
        (n,) = struct.unpack_from("<Q", self.b, o)
        o += 8 + 8 * n
        (n,) = struct.unpack_from("<Q", self.b, o)
        o += 8 + n
        (n,) = struct.unpack_from("<Q", self.b, o)
        o += 8
        for _ in range(n):
            (k,) = struct.unpack_from("<Q", self.b, o)
            o += 8 + k
        return o + 8

    def set_f64(self, off: int, x: float) -> None:
        struct.pack_into("<d", self.b, off, x)

    def f64(self, off: int) -> float:
        return struct.unpack_from("<d", self.b, off)[0]

    def bytes(self) -> bytes:
        """With the checksum recomputed, as a forger would."""
        return bytes(self.b) + hashlib.sha256(self.b).digest()


def sc_forged_blobs(d: str) -> dict:
    """Edits of a valid blob, each re-checksummed; returns the status of each deserialize and
    whether the unedited one (re-checksummed the same way) is accepted."""
    inst = Instance(d)
    inst.initialize()
    for _ in range(5):
        inst.do_step()
    s, st = inst.get_state()
    s, raw = inst.serialize(st)
    md = inst.md
    out_vr = md.of("Real", "output")[0].vr
    forged: dict[str, bytes] = {}
    b = Blob(raw)
    forged["unedited"] = b.bytes()
    b = Blob(raw)
    b.b[b.state] = fmi2c.STATES.index("StepCanceled")
    forged["machine state StepCanceled"] = b.bytes()
    b = Blob(raw)
    b.b[b.has_stop] = 1
    b.set_f64(b.stop, b.f64(b.time) - 1.0)
    forged["stopTime < time"] = b.bytes()
    b = Blob(raw)
    b.set_f64(b.last, b.f64(b.time) + 1.0)
    forged["lastSuccessfulTime > time"] = b.bytes()
    b = Blob(raw)
    b.set_f64(b.time, math.inf)
    forged["time = inf"] = b.bytes()
    b = Blob(raw)
    b.set_f64(b.real(out_vr), math.nan)
    forged["an output NaN"] = b.bytes()
    result = {}
    for label, blob in forged.items():
        j = Instance(d)
        s_de, st2 = j.deserialize(blob)
        s_set = j.set_state(st2) if s_de == OK else None
        result[label] = {"s_de": s_de, "s_set": s_set, "log": j.cb.messages()[-1:]}
        j.free()
    inst.free()
    return result


def sc_forged_content(d: str) -> dict:
    """Impossible content in a blob saved after five steps, each re-checksummed: 1e308 in the
    first word of the model state, and the machine state EventMode (one of Model Exchange);
    the status and last log line of each deserialize, and whether the unedited blob is
    accepted."""
    inst = Instance(d)
    inst.initialize()
    for _ in range(5):
        inst.do_step()
    s, st = inst.get_state()
    s, raw = inst.serialize(st)
    inst.free()
    blobs = {"unedited": Blob(raw).bytes()}
    b = Blob(raw)
    b.set_f64(b.model_start(), 1e308)
    blobs["model state word 1e308"] = b.bytes()
    b = Blob(raw)
    b.b[b.state] = fmi2c.STATES.index("EventMode")
    blobs["machine state EventMode"] = b.bytes()
    res = {}
    for label, blob in blobs.items():
        j = Instance(d)
        s_de, _ = j.deserialize(blob)
        res[label] = {"s_de": s_de, "log": j.cb.messages()[-1:]}
        j.free()
    return res


def sc_forged_oscillator(d: str) -> dict:
    """Oscillator-specific forgeries: the output x = 1e308 while the internal x is another
    number, and the internal x = NaN (the model state: x, v as f64, steps as u64)."""
    inst = Instance(d)
    inst.initialize()
    for _ in range(5):
        inst.do_step()
    s, st = inst.get_state()
    s, raw = inst.serialize(st)
    x_vr = inst.md.var("x").vr
    inst.free()
    res = {}
    b = Blob(raw)
    b.set_f64(b.real(x_vr), 1e308)
    blobs = {"output x = 1e308": b.bytes()}
    b = Blob(raw)
    b.set_f64(b.model_end - 24, math.nan)
    blobs["internal x = NaN"] = b.bytes()
    b = Blob(raw)
    b.set_f64(b.model_end - 24, 0.25)
    blobs["internal x edited"] = b.bytes()
    for label, blob in blobs.items():
        j = Instance(d)
        s_de, _ = j.deserialize(blob)
        res[label] = {"s_de": s_de, "log": j.cb.messages()[-1:]}
        j.free()
    return res


# --- defect 9: warnings with logging off ---------------------------------------------------


def sc_warnings_with_logging_off(d: str) -> dict:
    out = {}
    inst = Instance(d, logging_on=False)
    cats = (c_char_p * 1)(b"noSuchCategory")
    s = inst.lib.fmi2SetDebugLogging(inst.c, 0, 1, cats)
    out["unknown category"] = {"s": s, "records": [r.as_list() for r in inst.cb.take()]}
    inst.initialize()
    s, st = inst.get_state()
    inst.do_step(no_set_prior=True)
    inst.cb.take()
    s = inst.set_state(st)
    out["broken noSetFMUStatePriorToCurrentPoint"] = {"s": s, "records": [r.as_list() for r in inst.cb.take()]}
    inst.free()
    cb = Callbacks()
    inst = Instance(d, callbacks=cb, resource_location=None, logging_on=False)
    out["NULL fmuResourceLocation"] = {"ok": inst.ok, "records": [r.as_list() for r in cb.take()]}
    inst.free()
    return out


# --- recorded for judgement ---------------------------------------------------------------


def sc_judgement(d: str) -> dict:
    """A non-UTF-8 log category, and a serialize buffer of the wrong size: both refused (or
    warned) without making the instance unusable."""
    inst = Instance(d)
    inst.initialize()
    cats = (c_char_p * 1)(b"log\xe9vents")
    s_cat = inst.lib.fmi2SetDebugLogging(inst.c, 1, 1, cats)
    cat_log = [r.as_list() for r in inst.cb.take()]
    s_step1 = inst.do_step()
    s, st = inst.get_state()
    size = ctypes.c_size_t()
    inst.lib.fmi2SerializedFMUstateSize(inst.c, st, byref(size))
    buf = ctypes.create_string_buffer(size.value + 8)
    s_big = inst.lib.fmi2SerializeFMUstate(inst.c, st, buf, size.value + 8)
    s_step2 = inst.do_step()
    s_ser, blob = inst.serialize(st)
    inst.free()
    return result_of(inst, s_cat=s_cat, cat_log=cat_log, s_step1=s_step1, s_big=s_big, s_step2=s_step2, s_ser=s_ser)



def sc_forged_output(d: str, name: str, value: float) -> dict:
    """The Real output ``name`` edited to ``value`` in a blob saved after five steps, the
    checksum recomputed."""
    inst = Instance(d)
    inst.initialize()
    for _ in range(5):
        inst.do_step()
    s, st = inst.get_state()
    s, raw = inst.serialize(st)
    vr = inst.md.var(name).vr
    inst.free()
    b = Blob(raw)
    b.set_f64(b.real(vr), value)
    j = Instance(d)
    s_de, _ = j.deserialize(b.bytes())
    r = {"s_de": s_de, "log": j.cb.messages()[-1:]}
    j.free()
    return r
