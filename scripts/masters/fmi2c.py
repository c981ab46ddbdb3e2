"""A small ctypes master for FMI 2.0 Co-Simulation FMUs, built to misuse them.

It loads an FMU's shared library directly and can call every ``fmi2*`` function with any
arguments the C API lets a master pass: NULL components, NULL arrays with non-zero counts,
unknown value references, non-finite numbers, foreign state blobs. Nothing here depends on
fmpy, so a child process that imports only this module starts fast.

The logger callback records every message as a :class:`LogRecord` and checks the FMI
conventions on the way: the category is never NULL, and the message is a printf format
without arguments (``%`` is sent as ``%%``), because masters such as fmpy run it through
``vsnprintf``. Violations are collected in :attr:`Callbacks.violations`.

The tests run their scenarios on it in child processes (``tests/support/child.py``), and the
hardening runs (:mod:`stamas.harness.hardening`) drive it too.
"""

from __future__ import annotations

import ctypes
import re
import xml.etree.ElementTree as ET
import zipfile
from ctypes import (
    CFUNCTYPE,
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
    "EventMode",
    "ContinuousTimeMode",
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
        self._logger = LoggerT(self.record) if logger else LoggerT()
        self._alloc = AllocateT(lambda n, s: _libc.calloc(n, s)) if allocate else AllocateT()
        self._free = FreeT(lambda p: _libc.free(p)) if free else FreeT()
        self.struct = CallbackFunctions(self._logger, self._alloc, self._free, StepFinishedT(), None)

    def record(self, env, instance, status, category, message):  # noqa: ANN001 (C callback)
        """The recording logger: checks the message (a NULL message or category, an unescaped
        '%' are violations) and appends it to ``records``. A logger of a test's own
        (``set_logger``) calls it to keep the record."""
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

    def set_logger(self, log) -> None:  # noqa: ANN001 (Python callable with the C signature)
        """Installs ``log(env, instance, status, category, message)`` as the struct's logger
        (kept alive here as long as this object)."""
        self._logger = LoggerT(log)
        self.struct.logger = self._logger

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
    log_categories: list[str]
    #: Whether the FMU offers Model Exchange (a ``<ModelExchange>`` element).
    model_exchange: bool = False
    #: ``numberOfEventIndicators``.
    event_indicators: int = 0
    #: The continuous states as ``(state, derivative)`` Real variables, in the order of
    #: ``ModelStructure/Derivatives`` (the Model Exchange state vector).
    states: list[tuple[Variable, Variable]] = field(default_factory=list)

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
    derivative_of: list[int | None] = []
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
        d = typ.attrib.get("derivative")
        derivative_of.append(int(d) if d is not None else None)
    ders = root.find("ModelStructure/Derivatives")
    states = []
    for u in ders if ders is not None else []:
        der = int(u.attrib["index"])
        states.append((variables[derivative_of[der - 1] - 1], variables[der - 1]))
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
        log_categories=[c.attrib["name"] for c in root.iter("Category")],
        model_exchange=root.find("ModelExchange") is not None,
        event_indicators=int(root.attrib.get("numberOfEventIndicators", "0")),
        states=states,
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

PTR = c_void_p  # every pointer argument: None (NULL), a ctypes array, or byref(...)

_SIGNATURES: dict[str, tuple[Any, list[Any]]] = {
    "fmi2GetTypesPlatform": (c_char_p, []),
    "fmi2GetVersion": (c_char_p, []),
    "fmi2SetDebugLogging": (c_int, [fmi2Component, fmi2Boolean, c_size_t, PTR]),
    "fmi2Instantiate": (fmi2Component, [c_char_p, c_int, c_char_p, c_char_p, PTR, fmi2Boolean, fmi2Boolean]),
    "fmi2FreeInstance": (None, [fmi2Component]),
    "fmi2SetupExperiment": (c_int, [fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real]),
    "fmi2EnterInitializationMode": (c_int, [fmi2Component]),
    "fmi2ExitInitializationMode": (c_int, [fmi2Component]),
    "fmi2Terminate": (c_int, [fmi2Component]),
    "fmi2Reset": (c_int, [fmi2Component]),
    "fmi2GetReal": (c_int, [fmi2Component, PTR, c_size_t, PTR]),
    "fmi2GetInteger": (c_int, [fmi2Component, PTR, c_size_t, PTR]),
    "fmi2GetBoolean": (c_int, [fmi2Component, PTR, c_size_t, PTR]),
    "fmi2GetString": (c_int, [fmi2Component, PTR, c_size_t, PTR]),
    "fmi2SetReal": (c_int, [fmi2Component, PTR, c_size_t, PTR]),
    "fmi2SetInteger": (c_int, [fmi2Component, PTR, c_size_t, PTR]),
    "fmi2SetBoolean": (c_int, [fmi2Component, PTR, c_size_t, PTR]),
    "fmi2SetString": (c_int, [fmi2Component, PTR, c_size_t, PTR]),
    "fmi2GetFMUstate": (c_int, [fmi2Component, PTR]),
    "fmi2SetFMUstate": (c_int, [fmi2Component, c_void_p]),
    "fmi2FreeFMUstate": (c_int, [fmi2Component, PTR]),
    "fmi2SerializedFMUstateSize": (c_int, [fmi2Component, c_void_p, PTR]),
    "fmi2SerializeFMUstate": (c_int, [fmi2Component, c_void_p, PTR, c_size_t]),
    "fmi2DeSerializeFMUstate": (c_int, [fmi2Component, PTR, c_size_t, PTR]),
    "fmi2GetDirectionalDerivative": (c_int, [fmi2Component, PTR, c_size_t, PTR, c_size_t, PTR, PTR]),
    "fmi2SetRealInputDerivatives": (c_int, [fmi2Component, PTR, c_size_t, PTR, PTR]),
    "fmi2GetRealOutputDerivatives": (c_int, [fmi2Component, PTR, c_size_t, PTR, PTR]),
    "fmi2DoStep": (c_int, [fmi2Component, fmi2Real, fmi2Real, fmi2Boolean]),
    "fmi2CancelStep": (c_int, [fmi2Component]),
    "fmi2GetStatus": (c_int, [fmi2Component, c_int, PTR]),
    "fmi2GetRealStatus": (c_int, [fmi2Component, c_int, PTR]),
    "fmi2GetIntegerStatus": (c_int, [fmi2Component, c_int, PTR]),
    "fmi2GetBooleanStatus": (c_int, [fmi2Component, c_int, PTR]),
    "fmi2GetStringStatus": (c_int, [fmi2Component, c_int, PTR]),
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
        if t is PTR:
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


def vr_array(vrs):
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
        s = self.lib.fmi2GetReal(self.c, vr_array(vrs), len(vrs), out)
        return s, list(out)

    def set_real(self, vrs, values) -> int:
        return self.lib.fmi2SetReal(self.c, vr_array(vrs), len(vrs), (fmi2Real * len(values))(*values))

    def get_integer(self, vrs) -> tuple[int, list[int]]:
        out = (fmi2Integer * len(vrs))()
        s = self.lib.fmi2GetInteger(self.c, vr_array(vrs), len(vrs), out)
        return s, list(out)

    def set_integer(self, vrs, values) -> int:
        return self.lib.fmi2SetInteger(self.c, vr_array(vrs), len(vrs), (fmi2Integer * len(values))(*values))

    def get_boolean(self, vrs) -> tuple[int, list[int]]:
        out = (fmi2Boolean * len(vrs))()
        s = self.lib.fmi2GetBoolean(self.c, vr_array(vrs), len(vrs), out)
        return s, list(out)

    def set_boolean(self, vrs, values) -> int:
        return self.lib.fmi2SetBoolean(self.c, vr_array(vrs), len(vrs), (fmi2Boolean * len(values))(*values))

    def get_string(self, vrs) -> tuple[int, list[str | None]]:
        out = (c_char_p * len(vrs))()
        s = self.lib.fmi2GetString(self.c, vr_array(vrs), len(vrs), out)
        return s, [x.decode() if x is not None else None for x in out]

    def set_string(self, vrs, values) -> int:
        arr = (c_char_p * len(values))(*[v.encode() if isinstance(v, str) else v for v in values])
        return self.lib.fmi2SetString(self.c, vr_array(vrs), len(vrs), arr)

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
                raise RuntimeError(
                    f"fmi2Get{t} of all variables returned {STATUS_NAMES[s]}: {self.cb.messages()[-3:]}"
                )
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


# --- scenarios ------------------------------------------------------------------------------
#
# The functions below are what the tests run in child processes (see run_in_child). Each
# takes JSON-able arguments (the unpacked FMU folder as a string first) and returns a
# JSON-able dict; the asserting happens in the tests. A scenario only uses the model
# description to choose its variables, so it works for every FMU.
