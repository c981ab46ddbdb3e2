"""Cases on libcosim, the native co-simulation master (the default of ``scripts/sweep``).

:func:`run_batch` runs a batch of cases in one libcosim execution (libcosimc 0.11.2, the C
library that libcosimpy 0.0.6 ships, called through ctypes): every case's instances are slaves of the
execution, coupled only among themselves, so the batch is a set of independent
co-simulations that share the unpacked FMUs (libcosim's SSP loader imports each FMU file once
and instantiates it once per case). libcosim's fixed-step algorithm is the same Jacobi scheme
as fmpy's loop in :mod:`sweeplib.cosim`: at every communication point each connection copies
the source's value from the previous step to its target, then every slave steps.

- ``[set]`` and ``[scale]`` become libcosim initial values (a scaled variable: the value
  ``[set]`` gave it, else its start value in modelDescription.xml, times the factor);
  Enumerations, which libcosim does not list, are written into the FMU's own parameter file
  (a copy of the FMU whose ``resources/*.toml`` sets them, made once per worker and value).
- ``[inputs]`` are evaluated for every communication point before the run (one numpy
  evaluation over the time axis) and applied through libcosim's override manipulator before
  each step, as fmpy's loop sets them.
- The execution is stepped from Python one step at a time, and after every step Reals,
  Integers and Booleans are read from libcosim's last-value observer; the initial state
  from its time-series observer (Reals, Integers) and file observer (Booleans, CSV 0/1).
  :attr:`Options.bulk` instead runs a batch without inputs in one ``cosim_execution_step`` call and
  reads every sample back from those two observers afterwards (same table, slower).

Two measures keep libcosim's own work per step small (docs/sweep.md, "Speed"); neither
changes a number (tests/test_sweep_native.py::test_the_view_and_the_pinned_cpu_change_no_number):
:attr:`Options.view` loads each FMU with a model description that lists only the variables the study
uses (:func:`study_view`), and :attr:`Options.pin` runs the execution on one CPU.

A batch whose execution fails is rerun case by case; a case that fails alone is rerun on
fmpy's loop (:func:`sweeplib.cosim.run_case`) for its error row, which then carries the FMU's
own log lines (libcosim keeps them in its log).
"""

from __future__ import annotations

import ctypes as C
import glob
import os
import shutil
import socket
import tempfile
import time
import zipfile
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from .cosim import (
    FmuRef,
    Recording,
    as_values,
    worker_cache,
    set_value,
    unpacked,
    Vars,
    extract,
    parsed,
    run_case,
    value_problem,
    warm_up,
)
from ..parameter_file import enumeration_files
from .expr import Expr

_REAL, _INTEGER, _STRING, _BOOLEAN = 0, 1, 2, 3

@dataclass(frozen=True)
class Options:
    """How :func:`run_batch` runs a batch on libcosim: for speed only, every choice gives the
    same rows bit for bit (tests/test_sweep_native.py). The defaults are the fastest measured
    (docs/sweep.md, "Speed"); ``stamas.sweeplib.bench`` measures the others."""

    #: Step a batch without inputs in one libcosim call and read its recording back in bulk
    #: (libcosim's time-series observer holding every sample, Booleans from its file
    #: observer). The same table, bit for bit, but measured slower than stepping from Python:
    #: the time-series observer's per-sample bookkeeping (storing, reading back, freeing)
    #: costs more than the Python loop it saves. Hence off by default; a batch with inputs
    #: always steps from Python (the inputs are set before every step).
    bulk: bool = False

    #: libcosim loads a copy of each FMU whose model description lists only the variables the
    #: study uses (:func:`study_view`), so that its observers do not read the others after
    #: every step.
    view: bool = True

    #: The thread that runs a libcosim execution is pinned to one CPU for the execution's
    #: lifetime (and with it the worker thread libcosim's fixed-step algorithm starts, which
    #: inherits the mask). libcosim 0.11 sizes that algorithm's thread pool as
    #: ``hardware_concurrency() - 1`` (libcosimc has no parameter for it: one thread on 2
    #: cores) and hands every step's slaves to it, waiting on a condition variable: on an idle
    #: machine each hand-over to the other core costs tens of microseconds (libcosim alone
    #: stepping scripts/ssp/leg_coupling.ssd 4,000 steps: about 360 ms as is, 110 ms pinned;
    #: docs/sweep.md, "Speed"). On one CPU the hand-over is a context switch on that CPU.
    #: Which CPU: :func:`pin_cpu` (workers on one machine get different CPUs).
    pin: bool = True


#: What the studies run with.
DEFAULT = Options()


def _current_cpu() -> int:
    """The CPU the calling thread last ran on (field 39 of /proc/thread-self/stat)."""
    with open("/proc/thread-self/stat") as fh:
        stat = fh.read()
    return int(stat.rpartition(")")[2].split()[36])


def _claimed_cpu(allowed: set[int]) -> int | None:
    """A CPU of ``allowed`` that no other thread on this machine has claimed, claimed for
    the calling thread for as long as its process lives (an exclusive ``flock`` on a file per
    CPU in the temporary folder; the kernel drops it when the process ends); None when all
    are taken."""
    import fcntl
    import threading

    claims = worker_cache().__dict__.setdefault("cpu_claims", {})
    me = threading.get_ident()
    held = claims.get(me)
    if held is not None and held[0] in allowed:
        return held[0]
    for cpu in sorted(allowed):
        fh = open(os.path.join(tempfile.gettempdir(), f"stamas-sweep-cpu{cpu}.lock"), "a")
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            fh.close()
            continue
        if held is not None:
            held[1].close()
        claims[me] = (cpu, fh)
        return cpu
    return None


def pin_cpu(allowed: set[int]) -> int:
    """The CPU a libcosim execution of this thread is pinned to (see :attr:`Options.pin`): in a
    single-threaded Dask worker whose name is a number (a ``LocalCluster``'s: 0, 1, ...), the
    allowed CPU of that number; in another Dask worker (``dask worker``'s are named by their
    address), a CPU no other worker thread on the machine has claimed; else (a serial run, or
    every CPU claimed) the CPU the thread runs on."""
    cpus = sorted(allowed)
    try:
        from distributed import get_worker

        worker = get_worker()
    except (ImportError, ValueError):
        worker = None
    if worker is not None:
        if isinstance(worker.name, int) and getattr(worker, "nthreads", 1) == 1:
            return cpus[worker.name % len(cpus)]
        cpu = _claimed_cpu(allowed)
        if cpu is not None:
            return cpu
    cpu = _current_cpu()
    return cpu if cpu in allowed else cpus[0]


class OneCpu:
    """Pins the calling thread to one CPU while open, if ``pin`` (:attr:`Options.pin`);
    restores its mask after."""

    def __init__(self, pin: bool = True):
        self.pin = pin

    def __enter__(self):
        self.before = None
        if self.pin and hasattr(os, "sched_setaffinity"):
            allowed = os.sched_getaffinity(0)
            if len(allowed) > 1:
                self.before = allowed
                os.sched_setaffinity(0, {pin_cpu(allowed)})
        return self

    def __exit__(self, *exc):
        if self.before is not None:
            os.sched_setaffinity(0, self.before)
        return False


class BatchError(RuntimeError):
    """libcosim refused or failed a batch (the message is libcosim's last error)."""


def libcosimc() -> Any:
    """libcosimc's functions (a namespace of ctypes functions), bound once per process."""
    c = worker_cache()
    lib = getattr(c, "cosim", None)
    if lib is not None:
        return lib
    import types

    from libcosimpy._internal import libcosimc

    L = libcosimc()

    def f(name, res, args):
        fn = getattr(L, name)
        fn.restype = res
        fn.argtypes = args
        return fn

    P, I64, SZ, U32 = C.c_void_p, C.c_int64, C.c_size_t, C.c_uint32
    lib = types.SimpleNamespace(
        log_level=f("cosim_log_set_output_level", C.c_int, [C.c_int]),
        ssp=f("cosim_ssp_fixed_step_execution_create", P, [C.c_char_p, C.c_bool, I64, I64]),
        destroy=f("cosim_execution_destroy", C.c_int, [P]),
        num_slaves=f("cosim_execution_get_num_slaves", C.c_int, [P]),
        infos=f("cosim_execution_get_slave_infos", C.c_int, [P, P, SZ]),
        step=f("cosim_execution_step", C.c_int, [P, SZ]),
        init_real=f("cosim_execution_set_real_initial_value", C.c_int, [P, C.c_int, U32, C.c_double]),
        init_int=f("cosim_execution_set_integer_initial_value", C.c_int, [P, C.c_int, U32, C.c_int]),
        init_bool=f("cosim_execution_set_boolean_initial_value", C.c_int, [P, C.c_int, U32, C.c_bool]),
        init_str=f("cosim_execution_set_string_initial_value", C.c_int, [P, C.c_int, U32, C.c_char_p]),
        conn_real=f("cosim_execution_connect_real_variables", C.c_int, [P, C.c_int, U32, C.c_int, U32]),
        conn_int=f("cosim_execution_connect_integer_variables", C.c_int, [P, C.c_int, U32, C.c_int, U32]),
        conn_bool=f("cosim_execution_connect_boolean_variables", C.c_int, [P, C.c_int, U32, C.c_int, U32]),
        override=f("cosim_override_manipulator_create", P, []),
        add_manipulator=f("cosim_execution_add_manipulator", C.c_int, [P, P]),
        manipulator_destroy=f("cosim_manipulator_destroy", C.c_int, [P]),
        set_real=f("cosim_manipulator_slave_set_real", C.c_int, [P, C.c_int, P, SZ, P]),
        set_int=f("cosim_manipulator_slave_set_integer", C.c_int, [P, C.c_int, P, SZ, P]),
        set_bool=f("cosim_manipulator_slave_set_boolean", C.c_int, [P, C.c_int, P, SZ, P]),
        series=f("cosim_buffered_time_series_observer_create", P, [SZ]),
        files=f("cosim_file_observer_create_from_cfg", P, [C.c_char_p, C.c_char_p]),
        add_observer=f("cosim_execution_add_observer", C.c_int, [P, P]),
        observer_destroy=f("cosim_observer_destroy", C.c_int, [P]),
        observe=f("cosim_observer_start_observing", C.c_int, [P, C.c_int, C.c_int, U32]),
        real_samples=f("cosim_observer_slave_get_real_samples", I64, [P, C.c_int, U32, I64, SZ, P, P, P]),
        int_samples=f("cosim_observer_slave_get_integer_samples", I64, [P, C.c_int, U32, I64, SZ, P, P, P]),
        unobserve=f("cosim_observer_stop_observing", C.c_int, [P, C.c_int, C.c_int, U32]),
        last_value=f("cosim_last_value_observer_create", P, []),
        get_real=f("cosim_observer_slave_get_real", C.c_int, [P, C.c_int, P, SZ, P]),
        get_int=f("cosim_observer_slave_get_integer", C.c_int, [P, C.c_int, P, SZ, P]),
        get_bool=f("cosim_observer_slave_get_boolean", C.c_int, [P, C.c_int, P, SZ, P]),
        error=f("cosim_last_error_message", C.c_char_p, []),
    )
    # libcosimc's cosim_slave_info (made here: a ctypes class does not travel by value to a worker)
    lib.SlaveInfo = type("SlaveInfo", (C.Structure,), {"_fields_": [("name", C.c_char * 1024), ("index", C.c_int)]})
    lib.log_level(5)  # fatal only: a failed batch is rerun, and fmpy's rerun reports the FMU's log
    c.cosim = lib
    return lib


def batch_error(lib, what: str) -> BatchError:
    msg = lib.error()
    return BatchError(f"libcosim: {what}" + (f": {msg.decode(errors='replace')}" if msg else ""))


def warm_up_native(fmus: dict[str, FmuRef]) -> str:
    """:func:`sweeplib.cosim.warm_up` plus libcosim's library, bound once per process."""
    who = warm_up(fmus)
    libcosimc()
    return who


def study_view(xml: bytes, keep: frozenset[str]) -> bytes:
    """``modelDescription.xml`` reduced to the variables named in ``keep``: what libcosim
    sees of an FMU in a study.

    libcosim's last-value observer reads every variable a model description lists after
    every step of every slave (``fmi2GetReal`` and a copy per variable: Leg lists 421), while
    a study reads the few it sets, connects and records. The FMU's binary is unchanged and its
    value references stay valid (they are attributes of the kept variables); ``ModelStructure``
    is re-indexed to the kept variables (an output's ``dependencies`` are dropped, which FMI
    2.0 reads as "depends on every known"), and ``<ModelExchange>`` with its ``Derivatives``
    is dropped (the view is for Co-Simulation only, and states may not be kept).
    """
    import xml.etree.ElementTree as ET

    root = ET.fromstring(xml)
    mv = root.find("ModelVariables")
    if mv is None:
        raise ValueError("modelDescription.xml has no ModelVariables")
    new_index: dict[int, int] = {}
    kept = 0
    for old, sv in enumerate(list(mv), start=1):
        if sv.get("name") in keep:
            kept += 1
            new_index[old] = kept
            for child in sv:
                child.attrib.pop("derivative", None)
        else:
            mv.remove(sv)
    missing = keep - {sv.get("name") for sv in mv}
    if missing:
        raise KeyError(f"not in modelDescription.xml: {', '.join(sorted(missing))}")
    me = root.find("ModelExchange")
    if me is not None:
        root.remove(me)
    root.attrib.pop("numberOfEventIndicators", None)
    ms = root.find("ModelStructure")
    if ms is not None:
        for part in list(ms):
            if part.tag == "Derivatives":
                ms.remove(part)
                continue
            for u in list(part):
                i = int(u.get("index"))
                if i in new_index:
                    u.set("index", str(new_index[i]))
                    u.attrib.pop("dependencies", None)
                    u.attrib.pop("dependenciesKind", None)
                else:
                    part.remove(u)
            if len(part) == 0:
                ms.remove(part)
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="utf-8", xml_declaration=False)


def _slim(ref: FmuRef, enums: tuple[tuple[str, int], ...], keep: frozenset[str] | None = None) -> str:
    """A copy of the FMU for libcosim: this platform's binary, the model description and the
    resources, stored uncompressed (libcosim unpacks every FMU it imports), with ``enums``
    written into the parameter file and, with ``keep``, the model description reduced to
    those variables (:func:`study_view`). Made once per worker process and (FMU, values,
    variables)."""
    c = worker_cache()
    slims = c.__dict__.setdefault("slim", {})
    key = (ref["sha256"], enums, keep)
    hit = slims.get(key)
    if hit is not None:
        return hit
    unpacked(ref)  # makes c.dir and checks a shared FMU's hash
    src = ref["path"] if ref.get("path") else os.path.join(c.dir, ref["sha256"] + ".fmu")
    tomls = enumeration_files(src, dict(enums)) if enums else {}
    dst = os.path.join(c.dir, f"{ref['sha256']}-{len(slims)}.fmu")
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_STORED) as zout:
        for item in zin.infolist():
            n = item.filename
            if n.startswith("binaries/") and not n.startswith("binaries/linux64/"):
                continue
            if n.startswith(("documentation/", "sources/")):
                continue
            data = tomls[n].encode() if n in tomls else zin.read(n)
            if n == "modelDescription.xml" and keep is not None:
                data = study_view(data, keep)
            zout.writestr(n, data)
    slims[key] = dst
    return dst


def _assignments(vars_: Vars, inst: str, key_var: str, value: Any, where: str) -> list[tuple[Any, Any]]:
    """(variable, value) pairs of one ``[set]`` key, as :func:`sweeplib.cosim.set_key` sets them."""
    members, _ = vars_.members(inst, key_var)
    if isinstance(value, list):
        flat = list(np.asarray(value, dtype=object).ravel())
        if len(flat) != len(members):
            raise ValueError(f"{where}: {len(flat)} values for the {len(members)} variables of {inst}.{key_var}")
        return list(zip(members, flat, strict=True))
    return list(zip(members, as_values(value, len(members), where), strict=True))


def input_table(e: Expr, factors: dict[str, float], t: np.ndarray, m: int, where: str) -> np.ndarray:
    """``(steps, m)`` values of an input expression at every communication point ``t``: one
    numpy evaluation over the time axis when the expression broadcasts over it (checked
    against its value at the first point), else one evaluation per point."""
    first = np.asarray(e.eval(dict(factors, t=float(t[0]))), dtype=float) if len(t) else np.zeros(())
    try:
        v = np.asarray(e.eval(dict(factors, t=t)), dtype=float)
    except Exception:  # noqa: BLE001 (not vectorisable, e.g. `a if t < 1 else b`: per point)
        v = None
    if v is not None and first.ndim <= 1:
        if v.shape == first.shape:  # does not depend on t
            v = np.broadcast_to(v, (len(t), *first.shape))
        if v.shape == (len(t), *first.shape) and np.array_equal(v[0], first):
            if v.ndim == 1:
                v = v[:, None]
            if v.shape[1] in (1, m):
                return np.ascontiguousarray(np.broadcast_to(v, (len(t), m)), dtype=float)
    out = np.empty((len(t), m))
    for k, tk in enumerate(t):
        out[k, :] = [float(x) for x in as_values(e.eval(dict(factors, t=float(tk))), m, where)]
    return out


def _read_booleans(path: str, members: list[Any], arr: np.ndarray, last: int, where: str) -> None:
    """Rows 0 to ``last`` of ``arr`` (Booleans) from libcosim's file observer CSV ``path``:
    a header (``Time``, ``StepCount``, then the variables' names), then one row per logged step."""
    with open(path) as fh:
        header = [x.strip() for x in fh.readline().split(",")]
        rows = [line.split(",") for line in fh.read().splitlines()[: last + 1]]
    if len(rows) != last + 1 or any(len(r) != len(header) for r in rows):
        raise BatchError(f"libcosim's file observer wrote {len(rows)} rows for {where}, not the {last + 1} of steps 0 to {last}")
    got = np.array([r[1] for r in rows], dtype=float)
    if not np.array_equal(got, np.arange(last + 1)):
        raise BatchError(f"libcosim's file observer logged steps other than 0 to {last} for {where}")
    for col, m in enumerate(members):
        k = header.index(m.name)
        arr[: last + 1, col] = [float(r[k]) != 0 for r in rows]


class _Grid(NamedTuple):
    """The batch's communication points: ``n`` steps of ``h`` from ``t0`` to ``t1`` (s), the
    same in libcosim's integer nanoseconds, and ``times``, the ``n`` points a step starts at."""

    t0: float
    t1: float
    h: float
    n: int
    t0_ns: int
    h_ns: int
    times: np.ndarray


def _grid(spec: dict[str, Any]) -> _Grid:
    """The communication points of ``spec``'s ``[simulation]``; a step below libcosim's
    resolution of 1 ns is refused."""
    t0, t1, h = spec["start_time"], spec["stop_time"], spec["step_size"]
    n = int(round((t1 - t0) / h))
    h_ns = int(round(h * 1e9))
    t0_ns = int(round(t0 * 1e9))
    if h_ns <= 0:
        raise BatchError(f"simulation.step_size: {h} s is below libcosim's 1 ns resolution")
    return _Grid(t0, t1, h, n, t0_ns, h_ns, t0 + h * np.arange(n))


#: Initial values of one instance: (type, value reference) -> (variable, value).
_Assigned = dict[tuple[str, int], tuple[Any, Any]]


class _Case(NamedTuple):
    """What one case gives libcosim: per instance its initial values (``assigned``, the inputs'
    first values included) and its Enumerations (``enums``, written into a parameter file),
    and the input tables of the ``[inputs]`` (``drives``: (instance, variables, ``(n, m)``
    table))."""

    index: int
    factors: dict[str, float]
    assigned: dict[str, _Assigned]
    enums: dict[str, tuple[tuple[str, int], ...]]
    drives: list[tuple[str, list[Any], np.ndarray]]


def _set_values(spec: dict[str, Any], md_vars: dict[str, Vars], factors: dict[str, float]) -> dict[str, _Assigned]:
    """The initial values the ``[set]`` keys give each instance in the case ``factors``."""
    assigned: dict[str, _Assigned] = {i: {} for i in spec["instances"]}
    for key, v in spec["set"].items():
        inst, _, var = key.partition(".")
        val = set_value(v, factors, f"set.{key}")
        for m, x in _assignments(md_vars[inst], inst, var, val, f"set.{key}"):
            assigned[inst][(m.type, m.valueReference)] = (m, x)
    return assigned


def _scale_values(
    spec: dict[str, Any], md_vars: dict[str, Vars], factors: dict[str, float], assigned: dict[str, _Assigned]
) -> None:
    """Applies the ``[scale]`` keys to ``assigned``: each scaled Real becomes the value
    ``[set]`` gave it, else its start value, times the key's factor in the case ``factors``
    (a pattern ending in ``*`` scales every variable whose name starts with the rest)."""
    for key, v in spec.get("scale", {}).items():
        inst, _, pat = key.partition(".")
        f = float(parsed(v, f"scale.{key}").eval(factors))
        vs = md_vars[inst]
        if pat.endswith("*"):
            members = [x for nm, x in vs.by_name.items() if nm.startswith(pat[:-1])]
            if not members:
                raise KeyError(f"scale.{key}: no variable of {inst} starts with {pat[:-1]!r}")
        else:
            members, _ = vs.members(inst, pat)
        for m in members:
            if m.type != "Real":
                raise ValueError(f"scale.{key}: only Real variables scale ({m.name} is not)")
            if (m.type, m.valueReference) in assigned[inst]:
                cur = float(assigned[inst][(m.type, m.valueReference)][1])
            elif m.start is not None:
                cur = float(m.start)
            else:
                raise ValueError(f"scale.{key}: {inst}.{m.name} has no start value to scale")
            assigned[inst][(m.type, m.valueReference)] = (m, cur * f)


def _check_ranges(index: int, assigned: dict[str, _Assigned]) -> None:
    """Refuses a case with a value outside its variable's declared range.

    libcosimc 0.11.2 aborts the process (an uncaught exception) when an FMU refuses a value
    during initialization: such values never reach it (the batch fails here, and fmpy's rerun
    of the case reports the FMU's refusal)."""
    for inst, a in assigned.items():
        for m, x in a.values():
            why = value_problem(m, x)
            if why:
                raise BatchError(f"case {index}: {inst}.{m.name} = {why}")


def _drives(
    inputs: dict[str, Expr], md_vars: dict[str, Vars], factors: dict[str, float], grid: _Grid, assigned: dict[str, _Assigned]
) -> list[tuple[str, list[Any], np.ndarray]]:
    """The input tables of the case ``factors`` (one per ``[inputs]`` key: its instance, its
    variables and their values at every communication point); each input's first value
    becomes its initial value in ``assigned``."""
    drives = []
    for key, e in inputs.items():
        inst, _, var = key.partition(".")
        members, _ = md_vars[inst].members(inst, var)
        table = input_table(e, factors, grid.times, len(members), f"inputs.{key}")
        drives.append((inst, members, table))
        for j, m in enumerate(members):
            assigned[inst][(m.type, m.valueReference)] = (m, table[0, j] if grid.n else 0.0)
    return drives


def _case(
    spec: dict[str, Any], md_vars: dict[str, Vars], inputs: dict[str, Expr], grid: _Grid, index: int, factors: dict[str, float]
) -> _Case:
    """Case ``index`` (its ``factors``) as libcosim is given it: ``[set]``, then ``[scale]``,
    checked against the declared ranges, then the ``[inputs]`` tables."""
    assigned = _set_values(spec, md_vars, factors)
    _scale_values(spec, md_vars, factors, assigned)
    _check_ranges(index, assigned)
    enums = {
        i: tuple(sorted((m.name, int(x)) for m, x in a.values() if m.type == "Enumeration"))
        for i, a in assigned.items()
    }
    drives = _drives(inputs, md_vars, factors, grid, assigned)
    return _Case(index, factors, assigned, enums, drives)


class _Link(NamedTuple):
    """One element of a ``[connections]`` key: target instance ``ti``'s variable ``a`` takes
    source instance ``si``'s variable ``b`` through libcosim's function ``conn``."""

    to: str
    conn: Any
    si: str
    b: Any
    ti: str
    a: Any


def _links(spec: dict[str, Any], md_vars: dict[str, Vars], lib: Any) -> list[_Link]:
    """The study's connections (target = source), element by element, checked for equal
    lengths and types and for a type libcosim connects."""
    links = []
    for to, frm in spec["connections"].items():
        ti, _, tv = to.partition(".")
        si, _, sv = frm.partition(".")
        tm, _ = md_vars[ti].members(ti, tv)
        sm, _ = md_vars[si].members(si, sv)
        if len(tm) != len(sm):
            raise ValueError(f"connections.{to}: {len(sm)} source variables for {len(tm)} targets")
        for a, b in zip(tm, sm, strict=True):
            if a.type != b.type:
                raise ValueError(f"connections.{to}: {ti}.{a.name} is {a.type}, {si}.{b.name} is {b.type}")
            conn = {"Real": lib.conn_real, "Integer": lib.conn_int, "Boolean": lib.conn_bool}.get(a.type)
            if conn is None:
                raise BatchError(f"connections.{to}: libcosim cannot connect {a.type} variables")
            links.append(_Link(to, conn, si, b, ti, a))
    return links


def _views(
    insts: list[str], cases: list[_Case], links: list[_Link], plan: Recording, view: bool
) -> dict[str, frozenset[str] | None]:
    """What libcosim sees of each FMU (:func:`study_view`; None with ``view`` off): the
    variables the study sets, drives, connects and records. Enumerations are left out: they
    go through the parameter file."""
    keep: dict[str, set[str]] = {i: set() for i in insts}
    for case in cases:
        for inst, a in case.assigned.items():
            keep[inst].update(m.name for m, _ in a.values() if m.type != "Enumeration")
    for link in links:
        keep[link.si].add(link.b.name)
        keep[link.ti].add(link.a.name)
    for (inst, _), members in plan.members.items():
        keep[inst].update(m.name for m in members)
    return {i: frozenset(k) if view else None for i, k in keep.items()}


def _write_ssd(
    tmp: str, insts: list[str], cases: list[_Case], fmus: dict[str, FmuRef], views: dict[str, frozenset[str] | None]
) -> str:
    """Writes the batch as an SSP system structure into ``tmp`` and returns its path: one
    component ``c<j>_<instance>`` per case ``j`` and instance, no connection, each a link to
    its slim copy of the FMU (:func:`_slim`; one file per distinct copy)."""
    sources: dict[str, str] = {}
    comps = []
    for j, case in enumerate(cases):
        for inst in insts:
            slim = _slim(fmus[inst], case.enums[inst], views[inst])
            if slim not in sources:
                sources[slim] = f"m{len(sources)}.fmu"
                os.symlink(slim, os.path.join(tmp, sources[slim]))
            comps.append(
                f'<ssd:Component name="c{j}_{inst}" type="application/x-fmu-sharedlibrary" '
                f'source="{sources[slim]}"/>'
            )
    ssd = os.path.join(tmp, "SystemStructure.ssd")
    with open(ssd, "w") as fh:
        fh.write(
            '<?xml version="1.0" encoding="UTF-8"?>\n<ssd:SystemStructureDescription '
            'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
            'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="batch">'
            '<ssd:System name="batch"><ssd:Elements>' + "".join(comps) + "</ssd:Elements></ssd:System>"
            "</ssd:SystemStructureDescription>\n"
        )
    return ssd


class _Execution:
    """One libcosim execution and what is attached to it (its observers: last value ``lv``,
    time series ``ts``, file ``fo``; its override manipulator ``man``); :meth:`close` frees
    them all. ``idx`` maps a component's name to its slave index."""

    def __init__(self, lib: Any):
        self.lib = lib
        self.ex = self.lv = self.ts = self.fo = self.man = None
        self.idx: dict[str, int] = {}

    def load(self, ssd: str, grid: _Grid) -> None:
        """Creates the fixed-step execution of the system structure ``ssd`` on ``grid``."""
        lib = self.lib
        self.ex = lib.ssp(ssd.encode(), True, grid.t0_ns, grid.h_ns)
        if not self.ex:
            raise batch_error(lib, "cannot load the batch")
        ns = lib.num_slaves(self.ex)
        infos = (lib.SlaveInfo * ns)()
        lib.infos(self.ex, infos, ns)
        self.idx = {s.name.decode(): s.index for s in infos}

    def slave(self, j: int, inst: str) -> int:
        """The slave index of instance ``inst`` of case ``j``."""
        return self.idx[f"c{j}_{inst}"]

    def close(self) -> None:
        """Destroys the execution, then its observers and manipulator."""
        lib = self.lib
        if self.ex:
            lib.destroy(self.ex)
        for o in (self.lv, self.ts, self.fo):
            if o:
                lib.observer_destroy(o)
        if self.man:
            lib.manipulator_destroy(self.man)


def _set_initial_values(run: _Execution, insts: list[str], cases: list[_Case]) -> None:
    """Gives every slave its case's initial values (an Integer must be a whole number;
    Enumerations are in the slim copy's parameter file)."""
    lib, ex = run.lib, run.ex
    for j, case in enumerate(cases):
        for inst in insts:
            s = run.slave(j, inst)
            for (_, vr), (m, x) in case.assigned[inst].items():
                if m.type == "Real":
                    rc = lib.init_real(ex, s, vr, float(x))
                elif m.type == "Integer":
                    fx = float(x)
                    if fx != round(fx):
                        raise BatchError(f"{inst}.{m.name} is an Integer, got {x!r}")
                    rc = lib.init_int(ex, s, vr, int(round(fx)))
                elif m.type == "Boolean":
                    rc = lib.init_bool(ex, s, vr, bool(x))
                elif m.type == "String":
                    rc = lib.init_str(ex, s, vr, str(x).encode())
                else:
                    continue  # Enumeration: in the parameter file of the slim copy
                if rc != 0:
                    raise batch_error(lib, f"initial value {inst}.{m.name} = {x!r}")


def _connect(run: _Execution, links: list[_Link], cases: int) -> None:
    """Makes every connection within each of the ``cases`` co-simulations."""
    for link in links:
        for j in range(cases):
            src, dst = run.slave(j, link.si), run.slave(j, link.ti)
            if link.conn(run.ex, src, link.b.valueReference, dst, link.a.valueReference) != 0:
                raise batch_error(run.lib, f"connections.{link.to}")


class _Record(NamedTuple):
    """Where a batch's samples go and how they are read.

    ``recs``: per case, :meth:`Recording.arrays` (rows 0 to n), filled in place; ``ints``: per
    case, int32 arrays for the Integers (libcosim's type), copied into ``recs`` at the end;
    ``reads``: per (case, instance, kind), a last-value read (function, slave, value
    references, count, target array); ``first``: per recorded Real or Integer, its time-series
    read (kind, slave, libcosim type, variable, target array, column); ``bool_cfg``: the file
    observer's ``<simulator>`` entries (Booleans); ``logdir``: where it writes."""

    recs: list[dict[tuple[str, str], np.ndarray]]
    ints: list[dict[tuple[str, str], np.ndarray]]
    reads: list[tuple[Any, int, np.ndarray, int, np.ndarray]]
    first: list[tuple[str, int, int, Any, np.ndarray, int]]
    bool_cfg: list[str]
    logdir: str


def _record(run: _Execution, plan: Recording, cases: int, n: int, bulk: bool, tmp: str) -> _Record:
    """Attaches the observers that record ``plan`` for each of the ``cases``.

    Bulk (a batch without inputs, see :attr:`Options.bulk`): all ``n`` steps in one libcosim
    call; Reals and Integers in a time-series observer that holds all n + 1 samples, Booleans
    (which it does not record) in the file observer's CSV, one row per step; both read back
    after the run. Per step (a batch with inputs, set before every step): libcosim's
    last-value observer, read straight into the row of the case's arrays after every step;
    the initial state (sample 0), which no call can read between libcosim's initialization
    and its first step, from a time-series observer (read after the first step, then
    stopped) and, for Booleans, from a file observer that logs only the initial state."""
    lib, ex = run.lib, run.ex
    if not bulk:
        run.lv = lib.last_value()
    run.ts = lib.series(n + 1 if bulk else 2)
    for o in (run.ts,) if bulk else (run.lv, run.ts):
        if not o or lib.add_observer(ex, o) != 0:
            raise batch_error(lib, "observer")
    recs = [plan.arrays(n) for _ in range(cases)]
    ints = [{key: np.empty(a.shape, dtype=np.int32) for key, a in r.items() if key[1] == "Integer"} for r in recs]
    reads, first, bool_cfg = [], [], []
    for j in range(cases):
        for (inst, kind), members in plan.members.items():
            s = run.slave(j, inst)
            vrs = np.array([m.valueReference for m in members], dtype=np.uint32)
            arr = ints[j][(inst, kind)] if kind == "Integer" else recs[j][(inst, kind)]
            get = {"Real": lib.get_real, "Integer": lib.get_int, "Boolean": lib.get_bool}[kind]
            reads.append((get, s, vrs, len(members), arr))
            if kind == "Boolean":
                vs = "".join(f'<variable name="{m.name}"/>' for m in members)
                every = 1 if bulk else n + 1
                bool_cfg.append(f'<simulator name="c{j}_{inst}" decimationFactor="{every}">{vs}</simulator>')
            else:
                typ = _REAL if kind == "Real" else _INTEGER
                for col, m in enumerate(members):
                    if lib.observe(run.ts, s, typ, m.valueReference) != 0:
                        raise batch_error(lib, f"recording {inst}.{m.name}")
                    first.append((kind, s, typ, m, arr, col))
    logdir = os.path.join(tmp, "log")
    if bool_cfg:
        os.mkdir(logdir)
        cfg = os.path.join(tmp, "LogConfig.xml")
        with open(cfg, "w") as fh:
            fh.write("<simulators>" + "".join(bool_cfg) + "</simulators>\n")
        run.fo = lib.files(logdir.encode(), cfg.encode())
        if not run.fo or lib.add_observer(ex, run.fo) != 0:
            raise batch_error(lib, "file observer")
    return _Record(recs, ints, reads, first, bool_cfg, logdir)


def _step_bulk(run: _Execution, rec: _Record, grid: _Grid) -> None:
    """All ``n`` steps in one libcosim call, then every Real and Integer sample read back from
    the time-series observer (all n + 1 of them, or the batch fails)."""
    lib, n = run.lib, grid.n
    if lib.step(run.ex, n) != 0:
        raise batch_error(lib, f"stepping from t = {grid.t0:.6g} s to t = {grid.t1:.6g} s")
    buf = {"Real": np.empty(n + 1), "Integer": np.empty(n + 1, dtype=np.int32)}
    steps, tpts = np.empty(n + 1, dtype=np.int64), np.empty(n + 1, dtype=np.int64)
    want = np.arange(n + 1)
    for kind, s, _typ, m, arr, col in rec.first:
        b = buf[kind]
        get = lib.real_samples if kind == "Real" else lib.int_samples
        got = get(run.ts, s, m.valueReference, 0, n + 1, b.ctypes.data, steps.ctypes.data, tpts.ctypes.data)
        if got != n + 1 or not np.array_equal(steps, want):
            raise BatchError(
                f"libcosim's time-series observer returned {got} samples of {m.name} "
                f"(steps {steps[0] if got > 0 else '-'} to {steps[got - 1] if got > 0 else '-'}), "
                f"not the {n + 1} of steps 0 to {n}"
            )
        arr[:, col] = b


def _input_pokes(run: _Execution, cases: list[_Case]) -> tuple[list[tuple], list[tuple[np.ndarray, np.ndarray]]]:
    """The override calls that set the inputs: one per (case, instance, kind) and step, as
    (setter, slave, value references' address, count, first row's address, row stride);
    with the arrays those addresses point into, which the caller keeps alive while stepping.
    Enumerations are set as Integers."""
    lib = run.lib
    pokes = []
    keep = []
    for j, case in enumerate(cases):
        for inst, members, table in case.drives:
            s = run.slave(j, inst)
            for kind, setter, dtype in (
                ("Real", lib.set_real, np.float64),
                ("Integer", lib.set_int, np.int32),
                ("Boolean", lib.set_bool, np.bool_),
            ):
                cols = [k for k, m in enumerate(members) if {"Enumeration": "Integer"}.get(m.type, m.type) == kind]
                if not cols:
                    continue
                vrs = np.array([members[k].valueReference for k in cols], dtype=np.uint32)
                vals = np.ascontiguousarray(table[:, cols].astype(dtype))
                keep.append((vrs, vals))
                pokes.append((setter, s, vrs.ctypes.data, len(cols), vals.ctypes.data, vals.strides[0]))
    return pokes, keep


def _read_initial_samples(run: _Execution, rec: _Record) -> None:
    """Row 0 (the initial state) of every recorded Real and Integer, from the time-series
    observer after the first step; then stops it observing them."""
    lib = run.lib
    one = C.c_double()
    sbuf, tbuf = C.c_int64(), C.c_int64()
    ione = C.c_int()
    for kind, s, typ, m, arr, col in rec.first:
        if kind == "Real":
            got = lib.real_samples(run.ts, s, m.valueReference, 0, 1, C.byref(one), C.byref(sbuf), C.byref(tbuf))
            arr[0, col] = one.value
        else:
            got = lib.int_samples(run.ts, s, m.valueReference, 0, 1, C.byref(ione), C.byref(sbuf), C.byref(tbuf))
            arr[0, col] = ione.value
        if got != 1 or sbuf.value != 0:
            raise BatchError(f"libcosim has no initial sample of {m.name}")
        lib.unobserve(run.ts, s, typ, m.valueReference)


def _step_per_step(run: _Execution, rec: _Record, cases: list[_Case], grid: _Grid) -> None:
    """The ``n`` steps one at a time: before each, the inputs through the override
    manipulator; after each, every recorded variable from the last-value observer into row
    k + 1 (row 0 after the first step, :func:`_read_initial_samples`)."""
    lib, ex, times = run.lib, run.ex, grid.times
    pokes, keep = _input_pokes(run, cases)
    if pokes:
        run.man = lib.override()
        if not run.man or lib.add_manipulator(ex, run.man) != 0:
            raise batch_error(lib, "override manipulator")
    man, lv = run.man, run.lv
    calls = [(get, s, vrs.ctypes.data, m, arr.ctypes.data, arr.strides[0]) for get, s, vrs, m, arr in rec.reads]
    step = lib.step
    for k in range(grid.n):
        for setter, s, pv, m, base, stride in pokes:
            if setter(man, s, pv, m, base + k * stride) != 0:
                raise batch_error(lib, f"input at t = {times[k]:.6g} s")
        if step(ex, 1) != 0:
            raise batch_error(lib, f"step at t = {times[k]:.6g} s")
        if k == 0:
            _read_initial_samples(run, rec)
        for get, s, pv, m, base, stride in calls:
            if get(lv, s, pv, m, base + (k + 1) * stride) != 0:
                raise batch_error(lib, f"reading {m} variables after the step at t = {times[k]:.6g} s")
    del keep


def _read_boolean_logs(rec: _Record, plan: Recording, cases: int, last: int) -> None:
    """Rows 0 to ``last`` of every case's Booleans from the file observer's CSV files (one per
    component; read once the execution is destroyed, which closes them)."""
    for j in range(cases):
        for (inst, kind), members in plan.members.items():
            if kind != "Boolean":
                continue
            files = glob.glob(os.path.join(rec.logdir, f"c{j}_{inst}_*.csv"))
            if len(files) != 1:
                raise BatchError(f"libcosim's file observer wrote {len(files)} files for c{j}_{inst}")
            arr = rec.recs[j][(inst, kind)]
            _read_booleans(files[0], members, arr, last, f"c{j}_{inst}")


def _simulate_batch(
    spec: dict[str, Any], items: list[tuple[int, dict[str, float]]], fmus: dict[str, FmuRef], options: Options
):
    """The cases ``items`` in one libcosim execution: returns how it was stepped ("bulk" or
    "per step") and per case (index, factors, plan, recording, n), as
    :func:`sweeplib.cosim.extract` takes them. Raises on anything libcosim or the study
    refuses (:func:`run_batch` then reruns the cases one by one)."""
    lib = libcosimc()
    c = worker_cache()
    insts = spec["instances"]
    md_vars = {i: Vars(unpacked(fmus[i])[1]) for i in insts}
    grid = _grid(spec)
    plan = Recording(spec, md_vars)
    inputs = {k: parsed(v, f"inputs.{k}") for k, v in spec["inputs"].items()}
    cases = [_case(spec, md_vars, inputs, grid, index, factors) for index, factors in items]
    links = _links(spec, md_vars, lib)
    views = _views(insts, cases, links, plan, options.view)
    bulk = options.bulk and grid.n > 0 and not any(case.drives for case in cases)

    tmp = tempfile.mkdtemp(prefix="batch-", dir=c.dir)
    try:
        run = _Execution(lib)
        try:
            run.load(_write_ssd(tmp, insts, cases, fmus, views), grid)
            _set_initial_values(run, insts, cases)
            _connect(run, links, len(cases))
            rec = _record(run, plan, len(cases), grid.n, bulk, tmp)
            if bulk:
                _step_bulk(run, rec, grid)
            else:
                _step_per_step(run, rec, cases, grid)
            for j, r in enumerate(rec.recs):
                for key, a in rec.ints[j].items():
                    r[key][:] = a
        finally:
            run.close()
        if rec.bool_cfg:
            _read_boolean_logs(rec, plan, len(cases), grid.n if bulk else 0)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    stepping = "bulk" if bulk else "per step"
    return stepping, [(case.index, case.factors, plan, r, grid.n) for case, r in zip(cases, rec.recs, strict=True)]


def run_batch(
    spec: dict[str, Any],
    items: list[tuple[int, dict[str, float]]],
    fmus: dict[str, FmuRef],
    series: bool = False,
    options: Options = DEFAULT,
) -> list[tuple[dict[str, Any], dict[str, Any]]]:
    """Rows and timings (as :func:`sweeplib.cosim.run_case`'s) of a batch of ``(index,
    factors)`` cases, run in one libcosim execution as ``options`` say. Never raises. A
    case's ``seconds`` is the batch's seconds over its number of cases. With ``series``, each
    meta also holds the recorded time series under ``"series"``.
    """
    start = time.perf_counter()
    worker = f"{socket.gethostname()}:{os.getpid()}"
    try:
        with OneCpu(options.pin):
            stepping, done = _simulate_batch(spec, items, fmus, options)
    except Exception as e:  # noqa: BLE001 (a failed batch is rerun case by case)
        if len(items) > 1:
            out = []
            for it in items:
                out += run_batch(spec, [it], fmus, series, options)
            return out
        index, factors = items[0]
        row, meta = run_case(spec, index, factors, fmus, series=series)
        if row["status"] == "ok":
            # fmpy's loop ran what libcosim could not: a limitation of this master, not of the case.
            row = {"case": index, **factors, "status": "error", "error": f"{type(e).__name__}: {e} (fmpy's master runs this case: --master fmpy)"}
        meta["master"] = "libcosim, error row from fmpy"
        return [(row, meta)]
    seconds = (time.perf_counter() - start) / len(items)
    out = []
    for index, factors, plan, rec, n in done:
        row: dict[str, Any] = {"case": index, **factors}
        meta: dict[str, Any] = {"case": index, "seconds": seconds, "worker": worker, "stepping": stepping}
        try:
            res = extract(spec, factors, plan, rec, n, series=series)
            if series:
                res, meta["series"] = res
            row.update(res)
            row["status"], row["error"] = "ok", ""
        except Exception as e:  # noqa: BLE001 (an output that cannot be evaluated is this case's error)
            row["status"], row["error"] = "error", f"{type(e).__name__}: {e}"
        out.append((row, meta))
    return out
