"""A small ctypes master for FMI 2.0 Co-Simulation FMUs, built to misuse them.

It loads an FMU's shared library directly and can call every ``fmi2*`` function with any
arguments the C API lets a master pass: NULL components, NULL arrays with non-zero counts,
unknown value references, non-finite numbers, foreign state blobs. Nothing here depends on
fmpy, so a child process that imports only this module starts fast.

The logger callback records every message as a :class:`LogRecord` and checks the FMI
conventions on the way: the category is never NULL, and the message is a printf format
without arguments (``%`` is sent as ``%%``), because masters such as fmpy run it through
``vsnprintf``. Violations are collected in :attr:`Callbacks.violations`.

:func:`run_in_child` runs a module-level function in a fresh Python process, so that a
crash (segfault, abort) of the FMU fails the calling test instead of killing pytest.
"""

from __future__ import annotations

import ctypes
import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from ctypes import (
    CFUNCTYPE,
    POINTER,
    Structure,
    byref,
    c_char_p,
    c_double,
    c_int,
    c_size_t,
    c_uint,
    c_void_p,
)
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

# --- FMI 2.0 constants -----------------------------------------------------------------

OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAMES = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"]
MODEL_EXCHANGE, CO_SIMULATION = 0, 1
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED_KIND = range(4)

#: State names as the export layer spells them in its log lines.
STATES = [
    "Instantiated",
    "InitializationMode",
    "StepComplete",
    "StepFailed",
    "StepCanceled",
    "Terminated",
    "Error",
    "Fatal",
]

fmi2Component = c_void_p
fmi2Real = c_double
fmi2Integer = c_int
fmi2Boolean = c_int
fmi2ValueReference = c_uint

LoggerT = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p)
AllocateT = CFUNCTYPE(c_void_p, c_size_t, c_size_t)
FreeT = CFUNCTYPE(None, c_void_p)
StepFinishedT = CFUNCTYPE(None, c_void_p, c_int)


class CallbackFunctions(Structure):
    """``fmi2CallbackFunctions``."""

    _fields_ = [
        ("logger", LoggerT),
        ("allocateMemory", AllocateT),
        ("freeMemory", FreeT),
        ("stepFinished", StepFinishedT),
        ("componentEnvironment", c_void_p),
    ]


_libc = ctypes.CDLL(None)
_libc.calloc.argtypes = [c_size_t, c_size_t]
_libc.calloc.restype = c_void_p
_libc.free.argtypes = [c_void_p]
_libc.free.restype = None


@dataclass(frozen=True)
class LogRecord:
    """One message the FMU sent to the logger."""

    instance: str | None
    status: int
    category: str | None
    #: The raw message bytes as sent (a printf format: ``%%`` stands for ``%``).
    raw: bytes

    @property
    def message(self) -> str:
        """The message as a master prints it (``%%`` -> ``%``)."""
        return self.raw.replace(b"%%", b"%").decode("utf-8", "replace")

    def as_list(self) -> list:
        """JSON-friendly form."""
        return [self.instance, self.status, self.category, self.message]


_UNESCAPED_PERCENT = re.compile(rb"%(?!%)")


class Callbacks:
    """The callback struct handed to ``fmi2Instantiate``, with a recording logger.

    Keep the object alive as long as the instance: the FMU may keep the struct's address
    and calls the function pointers later.
    """

    def __init__(self, logger: bool = True, allocate: bool = True, free: bool = True):
        self.records: list[LogRecord] = []
        self.violations: list[str] = []
        self._logger = LoggerT(self._log) if logger else LoggerT()
        self._alloc = AllocateT(lambda n, s: _libc.calloc(n, s)) if allocate else AllocateT()
        self._free = FreeT(lambda p: _libc.free(p)) if free else FreeT()
        self.struct = CallbackFunctions(self._logger, self._alloc, self._free, StepFinishedT(), None)

    def _log(self, env, instance, status, category, message):  # noqa: ANN001 (C callback)
        raw = message if message is not None else b""
        if message is None:
            self.violations.append("logger called with a NULL message")
        if category is None:
            self.violations.append(f"NULL category for message {raw!r}")
        stripped = raw.replace(b"%%", b"")
        if b"%" in stripped:
            self.violations.append(f"unescaped '%' in message {raw!r}")
        self.records.append(
            LogRecord(
                instance.decode("utf-8", "replace") if instance is not None else None,
                int(status),
                category.decode("utf-8", "replace") if category is not None else None,
                raw,
            )
        )

    def messages(self) -> list[str]:
        """All messages so far, as printed."""
        return [r.message for r in self.records]

    def take(self) -> list[LogRecord]:
        """Returns and clears the records."""
        out, self.records = self.records, []
        return out

    def pointer(self):
        """``const fmi2CallbackFunctions*``."""
        return byref(self.struct)


# --- model description -------------------------------------------------------------------


@dataclass
class Variable:
    """One ScalarVariable of modelDescription.xml."""

    name: str
    type: str  # Real, Integer, Boolean, String, Enumeration
    vr: int
    causality: str
    variability: str
    initial: str | None
    start: str | None
    min: float | None
    max: float | None


@dataclass
class ModelDescription:
    """The parts of modelDescription.xml that the tests need."""

    guid: str
    model_name: str
    model_identifier: str
    variables: list[Variable]
    start_time: float
    stop_time: float
    step_size: float
    can_get_set_state: bool
    can_serialize_state: bool

    def var(self, name: str) -> Variable:
        """The variable named ``name``."""
        for v in self.variables:
            if v.name == name:
                return v
        raise KeyError(name)

    def of(self, type_: str, causality: str | None = None, variability: str | None = None) -> list[Variable]:
        """Variables of a type (``Enumeration`` counts as Integer), filtered."""
        out = []
        for v in self.variables:
            t = "Integer" if v.type == "Enumeration" else v.type
            if t != type_:
                continue
            if causality is not None and v.causality != causality:
                continue
            if variability is not None and v.variability != variability:
                continue
            out.append(v)
        return out

    def max_vr(self, type_: str) -> int:
        """The largest value reference of a base type, or -1."""
        return max((v.vr for v in self.of(type_)), default=-1)


def parse_model_description(xml: bytes | str | Path) -> ModelDescription:
    """Parses modelDescription.xml (bytes, text, or a path to the file)."""
    if isinstance(xml, Path):
        xml = xml.read_bytes()
    root = ET.fromstring(xml)
    cs = root.find("CoSimulation")
    if cs is None:
        raise ValueError("modelDescription.xml has no CoSimulation element")
    de = root.find("DefaultExperiment")
    de = de.attrib if de is not None else {}
    variables = []
    for sv in root.find("ModelVariables"):
        typ = next(iter(sv))
        fmin = typ.attrib.get("min")
        fmax = typ.attrib.get("max")
        variables.append(
            Variable(
                name=sv.attrib["name"],
                type=typ.tag,
                vr=int(sv.attrib["valueReference"]),
                causality=sv.attrib.get("causality", "local"),
                variability=sv.attrib.get("variability", "continuous"),
                initial=sv.attrib.get("initial"),
                start=typ.attrib.get("start"),
                min=float(fmin) if fmin is not None else None,
                max=float(fmax) if fmax is not None else None,
            )
        )
    return ModelDescription(
        guid=root.attrib["guid"],
        model_name=root.attrib["modelName"],
        model_identifier=cs.attrib["modelIdentifier"],
        variables=variables,
        start_time=float(de.get("startTime", 0.0)),
        stop_time=float(de.get("stopTime", 1.0)),
        step_size=float(de.get("stepSize", 1e-3)),
        can_get_set_state=cs.attrib.get("canGetAndSetFMUstate") == "true",
        can_serialize_state=cs.attrib.get("canSerializeFMUstate") == "true",
    )


def unpack(fmu: str | Path, dest: str | Path) -> Path:
    """Unzips an FMU into ``dest`` (created) and returns ``dest``."""
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(fmu) as z:
        z.extractall(dest)
    return dest


def resource_uri(path: str | Path) -> str:
    """``file:///...`` URI of a folder, percent-encoded as fmpy does (``Path.as_uri``)."""
    return Path(path).absolute().as_uri()


# --- the library ---------------------------------------------------------------------------

_P = c_void_p  # every pointer argument: None (NULL), a ctypes array, or byref(...)

_SIGNATURES: dict[str, tuple[Any, list[Any]]] = {
    "fmi2GetTypesPlatform": (c_char_p, []),
    "fmi2GetVersion": (c_char_p, []),
    "fmi2SetDebugLogging": (c_int, [fmi2Component, fmi2Boolean, c_size_t, _P]),
    "fmi2Instantiate": (fmi2Component, [c_char_p, c_int, c_char_p, c_char_p, _P, fmi2Boolean, fmi2Boolean]),
    "fmi2FreeInstance": (None, [fmi2Component]),
    "fmi2SetupExperiment": (c_int, [fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real]),
    "fmi2EnterInitializationMode": (c_int, [fmi2Component]),
    "fmi2ExitInitializationMode": (c_int, [fmi2Component]),
    "fmi2Terminate": (c_int, [fmi2Component]),
    "fmi2Reset": (c_int, [fmi2Component]),
    "fmi2GetReal": (c_int, [fmi2Component, _P, c_size_t, _P]),
    "fmi2GetInteger": (c_int, [fmi2Component, _P, c_size_t, _P]),
    "fmi2GetBoolean": (c_int, [fmi2Component, _P, c_size_t, _P]),
    "fmi2GetString": (c_int, [fmi2Component, _P, c_size_t, _P]),
    "fmi2SetReal": (c_int, [fmi2Component, _P, c_size_t, _P]),
    "fmi2SetInteger": (c_int, [fmi2Component, _P, c_size_t, _P]),
    "fmi2SetBoolean": (c_int, [fmi2Component, _P, c_size_t, _P]),
    "fmi2SetString": (c_int, [fmi2Component, _P, c_size_t, _P]),
    "fmi2GetFMUstate": (c_int, [fmi2Component, _P]),
    "fmi2SetFMUstate": (c_int, [fmi2Component, c_void_p]),
    "fmi2FreeFMUstate": (c_int, [fmi2Component, _P]),
    "fmi2SerializedFMUstateSize": (c_int, [fmi2Component, c_void_p, _P]),
    "fmi2SerializeFMUstate": (c_int, [fmi2Component, c_void_p, _P, c_size_t]),
    "fmi2DeSerializeFMUstate": (c_int, [fmi2Component, _P, c_size_t, _P]),
    "fmi2GetDirectionalDerivative": (c_int, [fmi2Component, _P, c_size_t, _P, c_size_t, _P, _P]),
    "fmi2SetRealInputDerivatives": (c_int, [fmi2Component, _P, c_size_t, _P, _P]),
    "fmi2GetRealOutputDerivatives": (c_int, [fmi2Component, _P, c_size_t, _P, _P]),
    "fmi2DoStep": (c_int, [fmi2Component, fmi2Real, fmi2Real, fmi2Boolean]),
    "fmi2CancelStep": (c_int, [fmi2Component]),
    "fmi2GetStatus": (c_int, [fmi2Component, c_int, _P]),
    "fmi2GetRealStatus": (c_int, [fmi2Component, c_int, _P]),
    "fmi2GetIntegerStatus": (c_int, [fmi2Component, c_int, _P]),
    "fmi2GetBooleanStatus": (c_int, [fmi2Component, c_int, _P]),
    "fmi2GetStringStatus": (c_int, [fmi2Component, c_int, _P]),
}

#: Every function of the FMI 2.0 Co-Simulation API.
FUNCTIONS = list(_SIGNATURES)
#: Those that take an fmi2Component as their first argument.
COMPONENT_FUNCTIONS = [f for f, (_, a) in _SIGNATURES.items() if a and a[0] is fmi2Component]


def null_args(name: str) -> list:
    """Arguments for ``name`` with a NULL component and harmless others (valid pointers to
    writable memory, zero counts), so that only the NULL component can be refused."""
    _, argtypes = _SIGNATURES[name]
    args: list = [None]
    for t in argtypes[1:]:
        if t is _P:
            args.append(ctypes.create_string_buffer(64))
        elif t is c_char_p:
            args.append(b"")
        elif t is fmi2Real:
            args.append(0.0)
        else:
            args.append(0)
    return args


class Fmi2Lib:
    """An FMU's shared library with every fmi2 function typed (pointers as ``c_void_p``)."""

    def __init__(self, so_path: str | Path):
        self.path = str(so_path)
        self.dll = ctypes.CDLL(self.path)
        for name, (restype, argtypes) in _SIGNATURES.items():
            f = getattr(self.dll, name)
            f.restype = restype
            f.argtypes = argtypes
            setattr(self, name, f)

    def __getitem__(self, name: str) -> Callable:
        return getattr(self, name)


def _vr_array(vrs):
    return (fmi2ValueReference * len(vrs))(*vrs)


class Instance:
    """One FMU instance: a thin, honest layer over the C calls that returns the status."""

    def __init__(
        self,
        unpacked: str | Path,
        name: str = "inst",
        *,
        guid: str | None = None,
        fmu_type: int = CO_SIMULATION,
        resource_location: str | None | bytes = "default",
        callbacks: Callbacks | None = None,
        logging_on: bool = True,
        md: ModelDescription | None = None,
        lib: Fmi2Lib | None = None,
    ):
        self.dir = Path(unpacked)
        self.md = md or parse_model_description(self.dir / "modelDescription.xml")
        self.lib = lib or Fmi2Lib(self.dir / "binaries" / "linux64" / f"{self.md.model_identifier}.so")
        self.cb = callbacks or Callbacks()
        if resource_location == "default":
            resource_location = resource_uri(self.dir / "resources")
        rl = resource_location.encode() if isinstance(resource_location, str) else resource_location
        g = (guid if guid is not None else self.md.guid).encode()
        self.c = self.lib.fmi2Instantiate(
            name.encode(), fmu_type, g, rl, self.cb.pointer(), 0, 1 if logging_on else 0
        )
        self.time = self.md.start_time

    @property
    def ok(self) -> bool:
        """Whether fmi2Instantiate returned an instance."""
        return bool(self.c)

    def free(self) -> None:
        """fmi2FreeInstance (idempotent on this wrapper)."""
        if self.c:
            self.lib.fmi2FreeInstance(self.c)
            self.c = None

    # life cycle
    def setup(self, start: float | None = None, stop: float | None = None, tol: float | None = None) -> int:
        start = self.md.start_time if start is None else start
        self.time = start
        return self.lib.fmi2SetupExperiment(
            self.c, tol is not None, tol or 0.0, start, stop is not None, stop if stop is not None else 0.0
        )

    def enter_init(self) -> int:
        return self.lib.fmi2EnterInitializationMode(self.c)

    def exit_init(self) -> int:
        return self.lib.fmi2ExitInitializationMode(self.c)

    def initialize(self) -> int:
        """SetupExperiment + Enter + ExitInitializationMode; the worst status."""
        return max(self.setup(), self.enter_init(), self.exit_init())

    def do_step(self, h: float | None = None, t: float | None = None, no_set_prior: bool = False) -> int:
        h = self.md.step_size if h is None else h
        t = self.time if t is None else t
        s = self.lib.fmi2DoStep(self.c, t, h, 1 if no_set_prior else 0)
        if s in (OK, WARNING):
            self.time = t + h
        return s

    def terminate(self) -> int:
        return self.lib.fmi2Terminate(self.c)

    def reset(self) -> int:
        s = self.lib.fmi2Reset(self.c)
        self.time = self.md.start_time
        return s

    # values
    def get_real(self, vrs) -> tuple[int, list[float]]:
        out = (fmi2Real * len(vrs))()
        s = self.lib.fmi2GetReal(self.c, _vr_array(vrs), len(vrs), out)
        return s, list(out)

    def set_real(self, vrs, values) -> int:
        return self.lib.fmi2SetReal(self.c, _vr_array(vrs), len(vrs), (fmi2Real * len(values))(*values))

    def get_integer(self, vrs) -> tuple[int, list[int]]:
        out = (fmi2Integer * len(vrs))()
        s = self.lib.fmi2GetInteger(self.c, _vr_array(vrs), len(vrs), out)
        return s, list(out)

    def set_integer(self, vrs, values) -> int:
        return self.lib.fmi2SetInteger(self.c, _vr_array(vrs), len(vrs), (fmi2Integer * len(values))(*values))

    def get_boolean(self, vrs) -> tuple[int, list[int]]:
        out = (fmi2Boolean * len(vrs))()
        s = self.lib.fmi2GetBoolean(self.c, _vr_array(vrs), len(vrs), out)
        return s, list(out)

    def set_boolean(self, vrs, values) -> int:
        return self.lib.fmi2SetBoolean(self.c, _vr_array(vrs), len(vrs), (fmi2Boolean * len(values))(*values))

    def get_string(self, vrs) -> tuple[int, list[str | None]]:
        out = (c_char_p * len(vrs))()
        s = self.lib.fmi2GetString(self.c, _vr_array(vrs), len(vrs), out)
        return s, [x.decode() if x is not None else None for x in out]

    def set_string(self, vrs, values) -> int:
        arr = (c_char_p * len(values))(*[v.encode() if isinstance(v, str) else v for v in values])
        return self.lib.fmi2SetString(self.c, _vr_array(vrs), len(vrs), arr)

    def get(self, type_: str, vrs):
        return getattr(self, f"get_{type_.lower()}")(vrs)

    def set(self, type_: str, vrs, values):
        return getattr(self, f"set_{type_.lower()}")(vrs, values)

    def snapshot(self) -> dict[str, list]:
        """Every variable's value (Real as exact bit patterns), keyed by base type."""
        snap = {}
        for t in ("Real", "Integer", "Boolean", "String"):
            n = self.md.max_vr(t) + 1
            if n == 0:
                snap[t] = []
                continue
            s, vals = self.get(t, list(range(n)))
            if s != OK:
                raise RuntimeError(f"fmi2Get{t} of all variables returned {STATUS_NAMES[s]}: {self.cb.messages()[-3:]}")
            snap[t] = [float(v).hex() for v in vals] if t == "Real" else vals
        return snap

    # FMU state
    def get_state(self) -> tuple[int, c_void_p]:
        st = c_void_p()
        s = self.lib.fmi2GetFMUstate(self.c, byref(st))
        return s, st

    def set_state(self, st: c_void_p) -> int:
        return self.lib.fmi2SetFMUstate(self.c, st)

    def free_state(self, st: c_void_p) -> int:
        return self.lib.fmi2FreeFMUstate(self.c, byref(st))

    def serialize(self, st: c_void_p) -> tuple[int, bytes]:
        size = c_size_t()
        s = self.lib.fmi2SerializedFMUstateSize(self.c, st, byref(size))
        if s != OK:
            return s, b""
        buf = ctypes.create_string_buffer(size.value)
        s = self.lib.fmi2SerializeFMUstate(self.c, st, buf, size.value)
        return s, buf.raw[: size.value]

    def deserialize(self, blob: bytes) -> tuple[int, c_void_p]:
        st = c_void_p()
        buf = ctypes.create_string_buffer(blob, len(blob)) if blob else None
        s = self.lib.fmi2DeSerializeFMUstate(self.c, buf, len(blob), byref(st))
        return s, st

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()


def bits(values) -> list[str]:
    """Exact, JSON-safe representation of floats (hex), for bitwise comparisons."""
    return [float(v).hex() for v in values]


# --- child processes -------------------------------------------------------------------------

_RESULT_MARK = "@@FMI2C_RESULT@@"
_BOOT = f"""
import importlib, json, sys
sys.path.insert(0, sys.argv[1])
fn = getattr(importlib.import_module(sys.argv[2]), sys.argv[3])
result = fn(*json.loads(sys.argv[4]))
sys.stdout.flush()
sys.stdout.write("\\n{_RESULT_MARK}" + json.dumps(result) + "\\n")
"""


class ChildFailed(AssertionError):
    """The child process crashed, hung, or raised."""


def run_in_child(fn: Callable, *args, timeout: float = 120.0):
    """Runs ``fn(*args)`` in a fresh Python process and returns its (JSON) result.

    ``fn`` must be a module-level function of a module in this folder, and ``args`` and
    the result JSON-serializable. A signal (segfault, abort), a non-zero exit, an exception
    or a hang past ``timeout`` raises :class:`ChildFailed` with the child's output.
    """
    here = str(Path(__file__).resolve().parent)
    module = fn.__module__
    if module == "__main__":
        raise ValueError("run_in_child needs a function importable from a module")
    cmd = [sys.executable, "-c", _BOOT, here, module, fn.__name__, json.dumps(list(args))]
    env = dict(os.environ)
    env.setdefault("PYTHONFAULTHANDLER", "1")
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)
    except subprocess.TimeoutExpired as e:
        raise ChildFailed(f"{module}.{fn.__name__}{tuple(args)} hung for {timeout} s\n{e.stdout}\n{e.stderr}") from None
    if p.returncode != 0:
        how = f"killed by signal {-p.returncode}" if p.returncode < 0 else f"exit code {p.returncode}"
        raise ChildFailed(
            f"child {module}.{fn.__name__}{tuple(args)} failed ({how})\n--- stdout\n{p.stdout[-4000:]}\n"
            f"--- stderr\n{p.stderr[-4000:]}"
        )
    out = p.stdout
    i = out.rfind(_RESULT_MARK)
    if i < 0:
        raise ChildFailed(f"child {fn.__name__} printed no result\n{out[-4000:]}\n{p.stderr[-4000:]}")
    return json.loads(out[i + len(_RESULT_MARK) :])


def find_fmus(dist: str | Path) -> list[Path]:
    """Every ``*.fmu`` in ``dist``, sorted."""
    return sorted(Path(dist).glob("*.fmu"))


@dataclass
class Unpacked:
    """An FMU unpacked in a folder, with its model description."""

    fmu: Path
    dir: Path
    md: ModelDescription = field(init=False)

    def __post_init__(self):
        self.md = parse_model_description(self.dir / "modelDescription.xml")

    @property
    def so(self) -> Path:
        return self.dir / "binaries" / "linux64" / f"{self.md.model_identifier}.so"
