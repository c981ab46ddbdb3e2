"""One case of a study: an fmpy co-simulation of the study's FMU instances.

:func:`run_case` is what every Dask task runs (and what a serial run calls directly). It
takes only plain data: the study's ``spec`` (see :meth:`sweeplib.study.Study.spec`), the
case's factor values, and one :class:`FmuRef` per instance, which carries either the FMU's
bytes (uploaded with the task graph) or a path on a file system the worker shares. Each
worker process unzips every distinct FMU once (keyed by its SHA-256) into a private
temporary folder and reuses it for every later case.

The loop is the fixed-step Jacobi scheme fmpy and libcosim use: at each communication point
``t`` every connection copies the source's output (from the previous step) to its target,
every input expression is evaluated at ``t``, then every instance does ``doStep(t, h)``.
Recorded are the variables the study's signals and outputs read, at ``t0`` (after
initialization) and after every step. A case never raises: any failure (bad start value,
an FMU's error status, a non-finite result) comes back as ``status = "error"`` with the
message, including the FMU's own log lines.
"""

from __future__ import annotations

import atexit
import glob
import hashlib
import math
import os
import re
import shutil
import socket
import sys
import tempfile
import time
import types
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ..masters.fmpy_driver import Slave
from .expr import Expr


#: Where a worker gets an FMU: ``{"sha256": hex, "data": bytes}`` (uploaded) or
#: ``{"sha256": hex, "path": absolute path}`` (shared file system). Plain dicts, so that
#: they unpickle on a worker that has no copy of this package.
FmuRef = dict


def upload_ref(path: Path) -> FmuRef:
    """An uploaded FMU: its bytes travel with the tasks."""
    data = Path(path).read_bytes()
    return {"sha256": hashlib.sha256(data).hexdigest(), "data": data, "file": Path(path).name}


def shared_ref(path: Path) -> FmuRef:
    """A shared FMU: workers read it at this absolute path (checked against the hash)."""
    data = Path(path).read_bytes()
    return {
        "sha256": hashlib.sha256(data).hexdigest(),
        "path": str(Path(path).resolve()),
        "file": Path(path).name,
    }


def worker_cache() -> types.ModuleType:
    """A per-process cache that survives tasks whose code was pickled by value."""
    mod = sys.modules.get("_stamas_sweep_cache")
    if mod is None:
        mod = types.ModuleType("_stamas_sweep_cache")
        mod.dir = None
        mod.fmus = {}
        sys.modules["_stamas_sweep_cache"] = mod
    return mod


def _cleanup(d: str) -> None:
    shutil.rmtree(d, ignore_errors=True)


def remove_orphans() -> list[str]:
    """Removes the cache folders (``stamas-sweep-<pid>-*`` in the temporary folder) of
    processes that no longer run, and returns them; :func:`unpacked` calls it when a process
    makes its own. A Dask worker that its nanny terminates does not run ``atexit``, so its
    folder (the unpacked FMUs, some 9 MB) would stay."""
    gone = []
    for d in glob.glob(os.path.join(tempfile.gettempdir(), "stamas-sweep-*-*")):
        m = re.fullmatch(r"stamas-sweep-(\d+)-[^/]+", os.path.basename(d))
        if not m or not os.path.isdir(d):
            continue
        try:
            os.kill(int(m.group(1)), 0)
        except ProcessLookupError:
            shutil.rmtree(d, ignore_errors=True)
            gone.append(d)
        except (PermissionError, OverflowError):
            pass  # another user's process, alive
    return gone


def unpacked(ref: FmuRef) -> tuple[str, Any]:
    """(unzip directory, model description) of an FMU, unpacked once per process."""
    from fmpy import extract, read_model_description

    c = worker_cache()
    sha = ref["sha256"]
    hit = c.fmus.get(sha)
    if hit is not None:
        return hit
    if c.dir is None:
        remove_orphans()
        c.dir = tempfile.mkdtemp(prefix=f"stamas-sweep-{os.getpid()}-")
        atexit.register(_cleanup, c.dir)
    if ref.get("data") is not None:
        fmu_file = os.path.join(c.dir, sha + ".fmu")
        with open(fmu_file, "wb") as f:
            f.write(ref["data"])
    else:
        fmu_file = ref["path"]
        with open(fmu_file, "rb") as f:
            got = hashlib.sha256(f.read()).hexdigest()
        if got != sha:
            raise RuntimeError(
                f"{fmu_file}: the shared FMU on this worker differs from the client's "
                f"(sha256 {got[:12]} != {sha[:12]})"
            )
    unzip = extract(fmu_file, unzipdir=os.path.join(c.dir, sha))
    md = read_model_description(fmu_file)
    c.fmus[sha] = (unzip, md)
    return unzip, md


class Vars:
    """Name lookups of one model description."""

    def __init__(self, md):
        self.by_name = {v.name: v for v in md.modelVariables}
        self.arrays: dict[str, list[tuple[tuple[int, ...], Any]]] = {}
        for v in md.modelVariables:
            base, br, rest = v.name.partition("[")
            if br and rest.endswith("]"):
                try:
                    idx = tuple(int(x) for x in rest[:-1].split(","))
                except ValueError:
                    continue
                self.arrays.setdefault(base, []).append((idx, v))
        for lst in self.arrays.values():
            lst.sort(key=lambda e: e[0])

    def members(self, inst: str, name: str) -> tuple[list[Any], tuple[int, ...]]:
        """Variables of ``name`` (one, or an array's members in index order) and the shape."""
        if name in self.by_name:
            return [self.by_name[name]], ()
        if name in self.arrays:
            lst = self.arrays[name]
            dims = len(lst[0][0])
            shape = tuple(max(i[k] for i, _ in lst) for k in range(dims))
            return [v for _, v in lst], shape
        close = sorted(n for n in self.by_name if n.split("[")[0].startswith(name.split("[")[0][:3]))[:8]
        raise KeyError(
            f"{inst} has no variable {name!r}" + (f" (similar: {', '.join(close)})" if close else "")
        )


def _logger(sink: list[str]):
    from fmpy.fmi2 import fmi2CallbackLoggerTYPE

    def log(env, instance, status, category, message):
        try:
            msg = message.decode(errors="replace").replace("%%", "%")
            cat = category.decode(errors="replace") if category else ""
        except Exception:  # noqa: BLE001 (a logger must never raise into the FMU)
            return
        if status >= 2 or len(sink) < 200:
            sink.append(f"[{cat}] {msg}" if cat else msg)

    return fmi2CallbackLoggerTYPE(log)


def _traced(fmu, calls: list) -> None:
    """Records in ``calls`` every call that changes the instance ``fmu`` (fmpy's FMU2Slave)
    from here on, as ``(kind, numbers...)``: what ``fmu_driver replay`` makes again
    (scripts/harness/fmu_driver.c; the steps are recorded by :func:`_timed_loop`)."""

    def values(kind, name):
        orig = getattr(fmu, name)

        def call(vr, value):
            calls.append((kind, list(vr), [float(x) for x in value]))
            return orig(vr, value)

        setattr(fmu, name, call)

    values("r", "setReal")
    values("i", "setInteger")
    values("b", "setBoolean")

    def no_strings(vr, value):
        raise ValueError("the C replay of sweeplib.bench takes Real, Integer and Boolean values, not Strings")

    fmu.setString = no_strings
    setup, enter, exit_ = fmu.setupExperiment, fmu.enterInitializationMode, fmu.exitInitializationMode

    def setup_(tolerance=None, startTime=0.0, stopTime=None):
        calls.append(("setup", tolerance is not None, tolerance or 0.0, startTime, stopTime is not None, stopTime or 0.0))
        return setup(tolerance=tolerance, startTime=startTime, stopTime=stopTime)

    def enter_():
        calls.append(("enter",))
        return enter()

    def exit__():
        calls.append(("exit",))
        return exit_()

    fmu.setupExperiment, fmu.enterInitializationMode, fmu.exitInitializationMode = setup_, enter_, exit__


class _Instance(Slave):
    """A study's instance: the fmpy driver's slave over the FMU unpacked once per process,
    its log lines collected in ``log``, its calls recorded in ``trace`` when given."""

    def __init__(self, name: str, ref: FmuRef, log: list[str], trace: dict | None = None):
        from fmpy import calloc, free
        from fmpy.fmi2 import (
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
        )

        unzip, md = unpacked(ref)
        cb = fmi2CallbackFunctions()
        cb.logger = _logger(log)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self._callbacks = cb  # kept alive as long as the instance: the FMU calls them
        super().__init__(None, name, unzip_dir=unzip, md=md, callbacks=cb)
        self.vars = Vars(md)
        self._log = log
        if trace is not None:
            calls: list = []
            so = os.path.join(unzip, "binaries", "linux64", md.coSimulation.modelIdentifier + ".so")
            uri = Path(unzip, "resources").as_uri()  # as fmpy's instantiate passes it
            trace[name] = {"so": so, "guid": md.guid, "uri": uri, "calls": calls}
            _traced(self.fmu, calls)


def as_values(x: Any, n: int, where: str) -> list[Any]:
    arr = np.asarray(x, dtype=object).ravel() if not np.isscalar(x) else None
    if arr is None:
        return [x] * n
    if arr.size != n:
        raise ValueError(f"{where}: {arr.size} values for {n} variables")
    return list(arr)


def set_key(insts: dict[str, _Instance], key: str, value: Any, where: str) -> None:
    inst, _, var = key.partition(".")
    members, shape = insts[inst].vars.members(inst, var)
    if isinstance(value, list):
        flat = list(np.asarray(value, dtype=object).ravel())
        if len(flat) != len(members):
            raise ValueError(f"{where}: {len(flat)} values for the {len(members)} variables of {key}")
        vals = flat
    else:
        vals = as_values(value, len(members), where)
    for m, v in zip(members, vals, strict=True):
        try:
            insts[inst].set(m, v, where)
        except Exception as ex:  # noqa: BLE001 (names the key, the variable and the value)
            raise ValueError(f"{where}: {inst}.{m.name} = {_plain(v)!r} refused: {ex}") from None


def _scale_key(insts: dict[str, _Instance], key: str, factor: Any, where: str) -> None:
    """Multiplies the current value of every Real variable ``key`` names by ``factor``.

    ``key`` is ``inst.name`` (a variable or an array's base name) or ``inst.prefix*`` (every
    variable whose name starts with the prefix).
    """
    inst, _, pat = key.partition(".")
    it = insts[inst]
    if pat.endswith("*"):
        members = [v for n, v in it.vars.by_name.items() if n.startswith(pat[:-1])]
        if not members:
            raise KeyError(f"{where}: no variable of {inst} starts with {pat[:-1]!r}")
    else:
        members, _ = it.vars.members(inst, pat)
    bad = [m.name for m in members if m.type != "Real"]
    if bad:
        raise ValueError(f"{where}: only Real variables scale ({', '.join(bad[:5])} are not)")
    f = float(factor)
    vrs = [m.valueReference for m in members]
    old = it.fmu.getReal(vrs)
    try:
        it.fmu.setReal(vrs, [x * f for x in old])
    except Exception as ex:  # noqa: BLE001 (names the key and the factor)
        raise ValueError(f"{where}: scaling {len(vrs)} variables of {inst} by {f!r} refused: {ex}") from None


def limits(v) -> tuple[float, float]:
    def one(x, default):
        if x is None:
            return default
        try:
            return float(x)
        except (TypeError, ValueError):
            return default

    dt = getattr(v, "declaredType", None)
    lo = one(v.min if getattr(v, "min", None) is not None else getattr(dt, "min", None), -math.inf)
    hi = one(v.max if getattr(v, "max", None) is not None else getattr(dt, "max", None), math.inf)
    return lo, hi


def _enum_values(v) -> list[int]:
    dt = getattr(v, "declaredType", None)
    items = getattr(dt, "items", None) or []
    return [int(it.value) for it in items]


def article(word: str) -> str:
    return ("an " if word[:1] in "aeiou" else "a ") + word


def fmt(x: float) -> str:
    return f"{x:g}" if math.isfinite(x) else ("-inf" if x < 0 else "inf")


def range_text(v) -> str:
    if v.type == "Enumeration":
        return "one of " + ", ".join(str(x) for x in _enum_values(v))
    lo, hi = limits(v)
    unit = getattr(v, "unit", None) or getattr(getattr(v, "declaredType", None), "unit", None)
    return f"[{fmt(lo)}, {fmt(hi)}]" + (f" {unit}" if unit else "")


def value_problem(v, x: Any) -> str | None:
    """Why ``x`` cannot be ``v``'s value (None if it can)."""
    if v.type == "Boolean":
        if isinstance(x, (bool, np.bool_)) or (isinstance(x, (int, float)) and float(x) in (0.0, 1.0)):
            return None
        return f"{x!r} is not a Boolean"
    if v.type == "String":
        return None
    try:
        fx = float(x)
    except (TypeError, ValueError):
        return f"{x!r} is not a number"
    if not math.isfinite(fx):
        return f"{fx} is not finite"
    if v.type in ("Integer", "Enumeration") and fx != round(fx):
        return f"{fx!r} is not an integer ({v.name} is an {v.type})"
    if v.type == "Enumeration":
        allowed = _enum_values(v)
        if allowed and int(round(fx)) not in allowed:
            return f"{int(round(fx))} is not {range_text(v)}"
        return None
    lo, hi = limits(v)
    if not lo <= fx <= hi:
        return f"{fmt(fx)} is outside the allowed range {range_text(v)}"
    return None


def parsed(text: str, where: str, instances: frozenset[str] | None = None) -> Expr:
    """``Expr(text, where=where, instances=...)``, parsed once per process (evaluating does not
    change it). The cache lives in the per-process module of :func:`worker_cache` (not
    ``functools.lru_cache``, which cannot travel by value to a worker)."""
    exprs = worker_cache().__dict__.setdefault("exprs", {})
    key = (text, where, instances)
    e = exprs.get(key)
    if e is None:
        e = Expr(text, where=where) if instances is None else Expr(text, where=where, instances=set(instances))
        if len(exprs) < 100_000:
            exprs[key] = e
    return e


def set_value(v: Any, factors: dict[str, float], where: str) -> Any:
    if isinstance(v, str):
        return parsed(v, where).eval(factors)
    if isinstance(v, list):
        return [set_value(x, factors, f"{where}[{i + 1}]") for i, x in enumerate(v)]
    return v


def _plain(x: Any) -> Any:
    if isinstance(x, (np.bool_, bool)):
        return bool(x)
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (np.floating, float, int)):
        return float(x)
    return x


def _flatten(name: str, value: Any, row: dict[str, Any]) -> None:
    a = np.asarray(value)
    if a.ndim == 0:
        row[name] = _plain(a[()])
    elif a.ndim == 1:
        for i, x in enumerate(a, start=1):
            row[f"{name}[{i}]"] = _plain(x)
    elif a.ndim == 2:
        for i in range(a.shape[0]):
            for k in range(a.shape[1]):
                row[f"{name}[{i + 1},{k + 1}]"] = _plain(a[i, k])
    else:
        raise ValueError(
            f"outputs.{name}: evaluates to a {a.ndim}-d array; scalars, vectors or matrices only"
        )


def recorded_refs(spec: dict[str, Any]) -> list[tuple[str, str]]:
    """The ``(instance, variable)`` every signal and output of ``spec`` reads, first seen first."""
    instances = frozenset(spec["instances"])
    refs: list[tuple[str, str]] = []
    for k, v in [*spec["signals"].items(), *spec["outputs"].items()]:
        for r in parsed(v, k, instances).refs:
            if r not in refs:
                refs.append(r)
    return refs


def value_kind(var) -> str:
    """How a variable is read and recorded: ``Real``, ``Integer`` (also Enumerations) or ``Boolean``."""
    if var.type == "Boolean":
        return "Boolean"
    if var.type in ("Integer", "Enumeration"):
        return "Integer"
    if var.type == "String":
        raise ValueError(f"{var.name} is a String: only numbers and booleans can be recorded")
    return "Real"


class Recording:
    """What a case records: every variable its signals and outputs read (plus ``extra``), as
    one ``(steps + 1, m)`` array per (instance, kind); both masters fill the same layout."""

    def __init__(self, spec: dict[str, Any], vars_: dict[str, "Vars"], extra=None):
        self.refs = recorded_refs(spec)
        for r in extra or []:
            if r not in self.refs:
                self.refs.append(r)
        self.members: dict[tuple[str, str], list[Any]] = {}
        self.where: dict[tuple[str, str], tuple[list[tuple[str, int]], tuple[int, ...]]] = {}
        for inst, var in self.refs:
            members, shape = vars_[inst].members(inst, var)
            cols = []
            for m in members:
                try:
                    kind = value_kind(m)
                except ValueError as e:
                    raise ValueError(f"{inst}.{e}") from None
                lst = self.members.setdefault((inst, kind), [])
                vrs = [x.valueReference for x in lst]
                if m.valueReference not in vrs:
                    lst.append(m)
                    vrs.append(m.valueReference)
                cols.append((kind, vrs.index(m.valueReference)))
            self.where[(inst, var)] = (cols, shape)

    def arrays(self, n: int) -> dict[tuple[str, str], np.ndarray]:
        return {
            (inst, kind): np.empty((n + 1, len(lst)), dtype=bool if kind == "Boolean" else float)
            for (inst, kind), lst in self.members.items()
        }


def extract(
    spec: dict[str, Any],
    factors: dict[str, float],
    plan: Recording,
    rec: dict[tuple[str, str], np.ndarray],
    n: int,
    series: bool = False,
):
    """The row of one case from its recording: signals, then outputs (flattened). With
    ``series``, also ``{"time": t, "inst.var": samples, ...}`` of every recorded scalar."""
    instances = frozenset(spec["instances"])
    signals = {k: parsed(v, f"signals.{k}", instances) for k, v in spec["signals"].items()}
    outputs = {k: parsed(v, f"outputs.{k}", instances) for k, v in spec["outputs"].items()}
    t0, h = spec["start_time"], spec["step_size"]
    time_axis = t0 + h * np.arange(n + 1)

    def resolve(inst: str, var: str):
        cols, shape = plan.where[(inst, var)]
        cols_ = [rec[(inst, kind)][:, c] for kind, c in cols]
        if not shape:
            return cols_[0]
        return np.stack(cols_, axis=-1).reshape((n + 1, *shape))

    names: dict[str, Any] = dict(factors, t=time_axis)
    for k, e in signals.items():
        names[k] = e.eval(names, resolve)
    row: dict[str, Any] = {}
    for k, e in outputs.items():
        _flatten(k, e.eval(names, resolve), row)
    if not series:
        return row
    out: dict[str, np.ndarray] = {"time": time_axis}
    for (inst, kind), lst in plan.members.items():
        arr = rec[(inst, kind)]
        for j, m in enumerate(lst):
            out[f"{inst}.{m.name}"] = arr[:, j].astype(float)
    return row, out


def _timed_loop(insts, propagate, drive, sample, t0, h, n, timing, spec, factors, plan, rec, series, trace):
    """:func:`simulate`'s loop with every ``fmi2DoStep`` called through the C ABI and timed."""
    import ctypes

    perf = time.perf_counter_ns
    steps = []
    for it in insts.values():
        f = it.fmu.dll.fmi2DoStep
        f.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        f.restype = ctypes.c_int
        calls = trace[it.name]["calls"] if trace is not None else None
        steps.append((it.name, f, it.fmu.component, calls))
    acc = 0
    t = t0
    for k in range(n):
        propagate()
        drive(t)
        for name, f, comp, calls in steps:
            a = perf()
            status = f(comp, t, h, 1)
            b = perf()
            acc += b - a
            if calls is not None:
                calls.append(("step", t, h))
            if status > 1:
                raise RuntimeError(f"{name}: fmi2DoStep at t = {t:.6g} s returned {status}")
        t = t0 + (k + 1) * h
        sample(k + 1)
    if trace is not None:
        # What a replay must end with: every Real the case recorded, as read now.
        for it in insts.values():
            vrs = [m.valueReference for m in plan.members.get((it.name, "Real"), [])]
            trace[it.name]["get"] = (vrs, list(it.fmu.getReal(vrs)) if vrs else [])
    # The cost of the timing itself: the same pattern around a call that does nothing.
    it = next(iter(insts.values()))
    g = it.fmu.dll.fmi2GetTypesPlatform
    g.restype = ctypes.c_char_p
    g.argtypes = []
    probe = []
    for _ in range(5):
        tot = 0
        for _ in range(max(1000, n)):
            a = perf()
            g()
            b = perf()
            tot += b - a
        probe.append(tot / max(1000, n))
    timing.update(dostep_ns=acc, calls=n * len(steps), call_overhead_ns=float(np.median(probe)))
    return extract(spec, factors, plan, rec, n, series=series)


CLOSING = "\x00closing"


def simulate(
    spec: dict[str, Any],
    factors: dict[str, float],
    fmus: dict[str, FmuRef],
    log: list[str],
    extra_record: list[tuple[str, str]] | None = None,
    series: bool = False,
    timing: dict[str, Any] | None = None,
    trace: dict[str, Any] | None = None,
) -> dict[str, Any] | tuple[dict[str, Any], dict[str, np.ndarray]]:
    """Runs one case with fmpy's master loop and returns its extracted quantities (raises on
    failure); with ``series``, also the recorded time series (see :func:`extract`).

    With ``timing`` (a dict, filled in), the FMUs step through their C ABI directly
    (``fmi2DoStep`` called through ctypes, no fmpy wrapper) and every call is timed; the
    dict gets ``dostep_ns`` (their sum), ``calls``, and ``call_overhead_ns``: the median time of
    the same timed ctypes call pattern around ``fmi2GetTypesPlatform`` (which does nothing),
    measured right after, so ``dostep_ns - calls * call_overhead_ns`` is the FMUs' own time.
    With ``trace`` as well (a dict, filled in), each instance's entry ``{so, guid, uri, calls,
    get}`` holds its shared library, every call that changed it in order (sets, set-up,
    initialization, steps) and the Reals the case records with their values after the last
    step: what ``fmu_driver replay`` makes again from C (:func:`sweeplib.bench.c_dostep`).
    """
    if trace is not None and timing is None:
        raise ValueError("trace records the steps of the timed loop: give timing too")
    inputs = {k: parsed(v, f"inputs.{k}") for k, v in spec["inputs"].items()}
    t0, t1, h = spec["start_time"], spec["stop_time"], spec["step_size"]
    n = int(round((t1 - t0) / h))

    insts: dict[str, _Instance] = {}
    try:
        for name in spec["instances"]:
            insts[name] = _Instance(name, fmus[name], log, trace)
        _set_up(spec, factors, insts, t0, t1)
        propagate = _propagator(spec, insts)
        drive = _driver(inputs, insts, factors)
        _initialize(insts, propagate, drive, t0)
        plan = Recording(spec, {k: it.vars for k, it in insts.items()}, extra_record)
        rec = plan.arrays(n)
        sample = _sampler(plan, insts, rec)
        sample(0)
        if timing is not None:
            return _timed_loop(insts, propagate, drive, sample, t0, h, n, timing, spec, factors, plan, rec, series, trace)
        _loop(insts, propagate, drive, sample, t0, h, n)
        return extract(spec, factors, plan, rec, n, series=series)
    finally:
        # What the FMUs log while being terminated after an error is not the error.
        log.append(CLOSING)
        for it in insts.values():
            it.close()


def _set_up(spec: dict[str, Any], factors: dict[str, float], insts: dict[str, _Instance], t0: float, t1: float) -> None:
    """Sets every instance up for the run from ``t0`` to ``t1`` (s), gives it the ``[set]``
    values of the case ``factors``, enters initialization mode and applies ``[scale]``."""
    for it in insts.values():
        it.fmu.setupExperiment(startTime=t0, stopTime=t1)
    for key, v in spec["set"].items():
        set_key(insts, key, set_value(v, factors, f"set.{key}"), f"set.{key}")
    for it in insts.values():
        it.fmu.enterInitializationMode()
    # Scaling reads the current values: allowed from initialization mode on.
    for key, v in spec.get("scale", {}).items():
        _scale_key(insts, key, parsed(v, f"scale.{key}").eval(factors), f"scale.{key}")


def _propagator(spec: dict[str, Any], insts: dict[str, _Instance]) -> Callable[[], None]:
    """The function that copies every ``[connections]`` source's value to its target: one get
    and one set call per (source, target, type) group; connections of different counts or
    types are refused."""
    # Connections: (target instance, target var, source instance, source var), grouped.
    conns = []
    for to, frm in spec["connections"].items():
        ti, _, tv = to.partition(".")
        si, _, sv = frm.partition(".")
        tm, _ = insts[ti].vars.members(ti, tv)
        sm, _ = insts[si].vars.members(si, sv)
        if len(tm) != len(sm):
            raise ValueError(f"connections.{to}: {len(sm)} source variables for {len(tm)} targets")
        for a, b in zip(tm, sm, strict=True):
            if a.type != b.type:
                raise ValueError(
                    f"connections.{to}: {ti}.{a.name} is {a.type}, {si}.{b.name} is {b.type}"
                )
            conns.append((insts[ti], a, insts[si], b))

    groups: dict[tuple[str, str, str], tuple[Any, Any, list[int], list[int]]] = {}
    for ti_, a, si_, b in conns:
        kind = "Real" if a.type == "Real" else ("Boolean" if a.type == "Boolean" else "Integer")
        g = groups.setdefault((si_.name, ti_.name, kind), (si_, ti_, [], []))
        g[2].append(b.valueReference)
        g[3].append(a.valueReference)
    links = []
    for (_, _, kind), (si_, ti_, src, dst) in groups.items():
        f, g = si_.fmu, ti_.fmu
        get = {"Real": f.getReal, "Boolean": f.getBoolean, "Integer": f.getInteger}[kind]
        put = {"Real": g.setReal, "Boolean": g.setBoolean, "Integer": g.setInteger}[kind]
        links.append((get, put, src, dst))

    def propagate():
        for get, put, src, dst in links:
            put(dst, get(src))

    return propagate


def _driver(inputs: dict[str, Expr], insts: dict[str, _Instance], factors: dict[str, float]) -> Callable[[float], None]:
    """The function that sets every ``[inputs]`` expression's value at time ``t`` in the case
    ``factors`` (a value an FMU refuses raises, naming the input and the time); an input on a
    variable that is no input or parameter is refused."""
    drives = []
    for key, e in inputs.items():
        ii, _, iv = key.partition(".")
        members, _ = insts[ii].vars.members(ii, iv)
        if any(m.causality not in ("input", "parameter") for m in members):
            raise ValueError(f"inputs.{key}: {ii}.{iv} is not an input or tunable parameter")
        drives.append((key, e, insts[ii], members))

    def drive(t: float):
        names = dict(factors, t=t)
        for key, e, it, members in drives:
            where = f"inputs.{key}"
            for m, v in zip(members, as_values(e.eval(names), len(members), where), strict=True):
                try:
                    it.set(m, v, where)
                except Exception as ex:  # noqa: BLE001 (names the input and the time)
                    raise ValueError(
                        f"{where} = {_plain(v)!r} at t = {t:.6g} s refused by {it.name}: {ex}"
                    ) from None

    return drive


def _initialize(insts: dict[str, _Instance], propagate: Callable[[], None], drive: Callable[[float], None], t0: float) -> None:
    """Ends initialization: connected inputs get the sources' initial values, and inputs
    their values at ``t0``, first.

    One pass per instance (plus one): an output that depends on a connected input
    (recomputed when read back in initialization mode) reaches its targets along any chain
    of the coupling, so every instance starts from consistent inputs."""
    drive(t0)
    for _ in range(len(insts) + 1):
        propagate()
    for it in insts.values():
        it.fmu.exitInitializationMode()


def _sampler(plan: Recording, insts: dict[str, _Instance], rec: dict[tuple[str, str], np.ndarray]) -> Callable[[int], None]:
    """The function that reads every variable of ``plan`` into row ``k`` of ``rec``: one get
    call per (instance, kind)."""
    getters = []
    for (inst, kind), members in plan.members.items():
        f = insts[inst].fmu
        get = f.getReal if kind == "Real" else (f.getBoolean if kind == "Boolean" else f.getInteger)
        getters.append((rec[(inst, kind)], get, [m.valueReference for m in members]))

    def sample(k: int):
        for arr, get, vrs in getters:
            arr[k, :] = get(vrs)

    return sample


def _loop(insts, propagate, drive, sample, t0: float, h: float, n: int) -> None:
    """:func:`simulate`'s loop: ``n`` steps of ``h`` from ``t0``, each the connections, then
    the inputs, then every instance's ``doStep`` (a failure names the instance and the time),
    then the sample after it."""
    t = t0
    for k in range(n):
        propagate()
        drive(t)
        for it in insts.values():
            try:
                it.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            except Exception as e:  # noqa: BLE001 (re-raised with the time and instance)
                raise RuntimeError(f"{it.name}: doStep at t = {t:.6g} s failed: {e}") from None
        t = t0 + (k + 1) * h
        sample(k + 1)


def warm_up(fmus: dict[str, FmuRef]) -> str:
    """Imports fmpy and unpacks every FMU on this worker (once per process); returns its id."""
    import fmpy.fmi2  # noqa: F401

    for inst, ref in fmus.items():
        try:
            unpacked(ref)
        except Exception as e:  # noqa: BLE001 (names the instance and the file)
            raise RuntimeError(
                f"fmus.{inst}: cannot load {ref.get('file', '?')}: {type(e).__name__}: {e}"
            ) from None
    return f"{socket.gethostname()}:{os.getpid()}"


def run_case(
    spec: dict[str, Any],
    index: int,
    factors: dict[str, float],
    fmus: dict[str, FmuRef],
    series: bool = False,
    extra_record: list[tuple[str, str]] | None = None,
) -> tuple[dict[str, Any], dict[str, Any]]:
    """One case as a table row plus timing: ``({case, factors..., outputs..., status, error}, meta)``.

    Never raises: a failure is ``status = "error"`` and the message (with the FMUs' log lines).
    With ``series``, the meta also holds the recorded time series (plus ``extra_record``)
    under ``"series"``.
    """
    start = time.perf_counter()
    log: list[str] = []
    row: dict[str, Any] = {"case": index, **factors}
    try:
        res = simulate(spec, factors, fmus, log, extra_record=extra_record, series=series)
        if series:
            res, got = res
        row.update(res)
        row["status"] = "ok"
        row["error"] = ""
    except Exception as e:  # noqa: BLE001 (a failing case is recorded, not raised)
        msg = f"{type(e).__name__}: {e}"
        before = log[: log.index(CLOSING)] if CLOSING in log else log
        tail = [m for m in before if m][-5:]
        if tail:
            msg += " | FMU log: " + " / ".join(tail)
        row["status"] = "error"
        row["error"] = msg
    meta = {
        "case": index,
        "seconds": time.perf_counter() - start,
        "worker": f"{socket.gethostname()}:{os.getpid()}",
    }
    if series and row["status"] == "ok":
        meta["series"] = got
    return row, meta
