"""Study files (TOML) and the cases they describe.

A study names the FMU instances, how they are coupled, the *factors* that vary from case to
case with their ranges, the design that samples them (``grid``, ``lhs`` for a Latin
hypercube, ``montecarlo``; ``morris`` and ``sobol``, the designs of a global sensitivity
analysis, sampled with SALib; all but the grid with a seed), how each case sets the FMUs' start
values and inputs from the factors, and the quantities extracted from each run.
A ``[population]`` table draws one person of a population (:mod:`sweeplib.population`) per
case, with the design's factors: their body height and mass are names the expressions can use.
``docs/sweep.md`` describes every key; :func:`load` checks them and names any bad one.
"""

from __future__ import annotations

import itertools
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from . import population as pop
from .expr import Expr, ExprError


class StudyError(ValueError):
    """A study file that cannot be run; the message names the key and what is allowed."""


DESIGNS = ("grid", "lhs", "montecarlo", "morris", "sobol")
#: Designs of a global sensitivity analysis (sampled by SALib; uniform factors only).
SENSITIVITY_DESIGNS = ("morris", "sobol")
#: Levels of the Morris grid (SALib's ``num_levels``); the step is levels / (2 (levels - 1)).
MORRIS_LEVELS = 4
DISTRIBUTIONS = ("uniform", "loguniform", "normal")
_TOP_KEYS = {
    "study",
    "fmus",
    "simulation",
    "factors",
    "set",
    "scale",
    "inputs",
    "connections",
    "signals",
    "outputs",
    "worst",
    "sensitivity",
    "population",
}
_STUDY_KEYS = {"name", "description", "design", "cases", "seed", "report", "plot"}
_SIM_KEYS = {"start_time", "stop_time", "step_size"}
_WORST_KEYS = {"by", "order", "keep"}
_SENSITIVITY_KEYS = {"outcomes"}
_FACTOR_KEYS = {"low", "high", "values", "levels", "distribution", "mean", "sd", "description", "unit"}


@dataclass
class Factor:
    """One dimension of the design."""

    name: str
    low: float | None = None
    high: float | None = None
    values: list[float] | None = None
    levels: int | None = None
    distribution: str = "uniform"
    mean: float | None = None
    sd: float | None = None
    description: str = ""
    unit: str = ""

    def grid_values(self) -> list[float]:
        """The factor's values in a grid design."""
        if self.values is not None:
            return list(self.values)
        assert self.levels is not None and self.low is not None and self.high is not None
        if self.distribution == "loguniform":
            return list(np.geomspace(self.low, self.high, self.levels))
        return list(np.linspace(self.low, self.high, self.levels))

    def from_unit(self, u: np.ndarray) -> np.ndarray:
        """Maps uniform samples in [0, 1) onto the factor (inverse CDF)."""
        if self.values is not None:
            idx = np.minimum((u * len(self.values)).astype(int), len(self.values) - 1)
            return np.asarray(self.values, dtype=float)[idx]
        if self.distribution == "normal":
            from scipy.stats import norm

            x = norm.ppf(u, loc=self.mean, scale=self.sd)
            lo = -np.inf if self.low is None else self.low
            hi = np.inf if self.high is None else self.high
            return np.clip(x, lo, hi)
        assert self.low is not None and self.high is not None
        if self.distribution == "loguniform":
            return np.exp(np.log(self.low) + u * (np.log(self.high) - np.log(self.low)))
        return self.low + u * (self.high - self.low)


@dataclass
class Study:
    """A checked study file."""

    name: str
    description: str
    design: str
    cases: int | None
    seed: int | None
    report: str | None
    fmus: dict[str, str]
    start_time: float
    stop_time: float
    step_size: float
    factors: list[Factor]
    set: dict[str, Any]
    scale: dict[str, str]
    inputs: dict[str, str]
    connections: dict[str, str]
    signals: dict[str, str]
    outputs: dict[str, str]
    worst: dict[str, Any] = field(default_factory=dict)
    sensitivity: dict[str, Any] = field(default_factory=dict)
    # The factors the report plots (one or two; default: the first two of the design).
    plot: list[str] = field(default_factory=list)
    source: Path | None = None
    raw: dict[str, Any] = field(default_factory=dict)
    population: pop.Spec | None = None

    def population_columns(self) -> tuple[str, ...]:
        """The case columns the study's ``[population]`` adds (none without one)."""
        return pop.COLUMNS if self.population is not None else ()

    def plotted(self) -> list[Factor]:
        """The factors a report plots: those ``plot`` names, else the first two of the design."""
        by_name = {f.name: f for f in self.factors}
        return [by_name[n] for n in self.plot] if self.plot else self.factors[:2]

    def spec(self, root: Path) -> dict[str, Any]:
        """The plain-data description a worker needs to run a case (picklable, no paths)."""
        return {
            "name": self.name,
            "instances": list(self.fmus),
            "start_time": self.start_time,
            "stop_time": self.stop_time,
            "step_size": self.step_size,
            "set": self.set,
            "scale": self.scale,
            "inputs": self.inputs,
            "connections": self.connections,
            "signals": self.signals,
            "outputs": self.outputs,
        }

    def fmu_paths(self, root: Path) -> dict[str, Path]:
        """Instance -> FMU file, relative paths taken from the repository root ``root``."""
        out = {}
        for inst, p in self.fmus.items():
            path = Path(p)
            if not path.is_absolute():
                path = root / path
            out[inst] = path
        return out

    def generate(self, cases: int | None = None, seed: int | None = None) -> list[dict[str, float]]:
        """The cases: a list of ``{factor: value}``, in case order.

        ``cases`` and ``seed`` override the file's. A grid with ``cases`` smaller than the full
        grid runs a seeded random subset of it (without repetition, in grid order).
        """
        n = self.cases if cases is None else cases
        s = self.seed if seed is None else seed
        names = [f.name for f in self.factors]
        if self.design == "grid":
            full = [
                dict(zip(names, map(float, combo), strict=True))
                for combo in itertools.product(*(f.grid_values() for f in self.factors))
            ]
            if n is None or n >= len(full):
                return full
            rng = np.random.default_rng(0 if s is None else s)
            keep = np.sort(rng.choice(len(full), size=n, replace=False))
            return [full[i] for i in keep]
        if n is None or n < 1:
            raise StudyError(f"study.cases: a {self.design} design needs cases >= 1 (got {n})")
        if s is None:
            raise StudyError(f"study.seed: a {self.design} design needs an integer seed")
        d = len(self.factors)
        k = len(pop.UNIT_NAMES) if self.population is not None else 0
        if self.design in SENSITIVITY_DESIGNS:
            x = sensitivity_sample(self, n, s)
            rows = [{names[j]: float(x[i, j]) for j in range(d)} for i in range(x.shape[0])]
            if k:
                # the person's uniform numbers are design factors here: kept as columns
                for i, row in enumerate(rows):
                    row.update({u: float(x[i, d + j]) for j, u in enumerate(pop.UNIT_NAMES)})
                return self._with_people(rows, x[:, d:])
            return rows
        if self.design == "lhs":
            from scipy.stats import qmc

            u = qmc.LatinHypercube(d=d + k, seed=np.random.default_rng(s)).random(n)
        else:
            u = np.random.default_rng(s).random((n, d + k))
        cols = [f.from_unit(u[:, j]) for j, f in enumerate(self.factors)]
        rows = [{names[j]: float(cols[j][i]) for j in range(d)} for i in range(n)]
        return self._with_people(rows, u[:, d:]) if k else rows

    def _with_people(self, rows: list[dict[str, float]], u: np.ndarray) -> list[dict[str, float]]:
        """Adds to each case the person of its uniform numbers ``u`` (:mod:`sweeplib.population`)."""
        assert self.population is not None
        people = self.population.sample(u)
        for i, row in enumerate(rows):
            row.update({c: float(people[c][i]) for c in pop.COLUMNS})
        return rows


def salib_problem(study: Study) -> dict[str, Any]:
    """The SALib problem of a sensitivity design: the factors' names and [low, high]; with a
    ``[population]``, then the person's uniform numbers (``population_*``) on [0, 1]."""
    extra = list(pop.UNIT_NAMES) if study.population is not None else []
    return {
        "num_vars": len(study.factors) + len(extra),
        "names": [f.name for f in study.factors] + extra,
        "bounds": [[f.low, f.high] for f in study.factors] + [[0.0, 1.0]] * len(extra),
    }


def sensitivity_sample(study: Study, n: int, seed: int) -> np.ndarray:
    """SALib's sample of a ``morris`` or ``sobol`` design (rows: cases, columns: factors)."""
    problem = salib_problem(study)
    if study.design == "morris":
        from SALib.sample import morris

        return morris.sample(problem, n, num_levels=MORRIS_LEVELS, seed=seed)
    from SALib.sample import sobol

    if n & (n - 1):
        raise StudyError(f"study.cases: a sobol design needs N a power of 2 (got {n})")
    return sobol.sample(problem, n, calc_second_order=False, seed=seed)


def _num(v: Any, where: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise StudyError(f"{where}: must be a finite number (got {v!r})")
    return float(v)


def _table(d: dict, key: str, where: str) -> dict:
    v = d.get(key, {})
    if not isinstance(v, dict):
        raise StudyError(f"{where}: must be a table (got {type(v).__name__})")
    return v


def _unknown(d: dict, allowed: set[str], where: str) -> None:
    bad = sorted(set(d) - allowed)
    if bad:
        raise StudyError(f"{where}: unknown key(s) {', '.join(bad)} (allowed: {', '.join(sorted(allowed))})")


def _factor(name: str, d: Any) -> Factor:
    where = f"factors.{name}"
    if not isinstance(d, dict):
        raise StudyError(f"{where}: must be a table with low/high or values")
    _unknown(d, _FACTOR_KEYS, where)
    f = Factor(name=name, description=str(d.get("description", "")), unit=str(d.get("unit", "")))
    f.distribution = d.get("distribution", "uniform")
    if f.distribution not in DISTRIBUTIONS:
        raise StudyError(f"{where}.distribution: {f.distribution!r} is not one of {', '.join(DISTRIBUTIONS)}")
    if "values" in d:
        vals = d["values"]
        if not isinstance(vals, list) or not vals:
            raise StudyError(f"{where}.values: must be a non-empty list of numbers")
        f.values = [_num(v, f"{where}.values[{i + 1}]") for i, v in enumerate(vals)]
        if any(k in d for k in ("low", "high", "levels", "mean", "sd")):
            raise StudyError(f"{where}: values excludes low, high, levels, mean and sd")
        return f
    if "low" in d:
        f.low = _num(d["low"], f"{where}.low")
    if "high" in d:
        f.high = _num(d["high"], f"{where}.high")
    if f.distribution == "normal":
        if "mean" not in d or "sd" not in d:
            raise StudyError(f"{where}: a normal factor needs mean and sd")
        f.mean = _num(d["mean"], f"{where}.mean")
        f.sd = _num(d["sd"], f"{where}.sd")
        if f.sd <= 0:
            raise StudyError(f"{where}.sd: must be > 0 (got {f.sd})")
    else:
        if f.low is None or f.high is None:
            raise StudyError(f"{where}: needs low and high (or values)")
    if f.low is not None and f.high is not None and not f.low <= f.high:
        raise StudyError(f"{where}: low ({f.low}) must not exceed high ({f.high})")
    if f.distribution == "loguniform" and not (f.low or 0) > 0:
        raise StudyError(f"{where}.low: a loguniform factor needs low > 0 (got {f.low})")
    if "levels" in d:
        lv = d["levels"]
        if isinstance(lv, bool) or not isinstance(lv, int) or lv < 1:
            raise StudyError(f"{where}.levels: must be an integer >= 1 (got {lv!r})")
        f.levels = lv
    return f


def _split_ref(key: str, instances: dict[str, str], where: str) -> str:
    inst, dot, var = key.partition(".")
    if not dot or not var:
        raise StudyError(f"{where}: {key!r} must be INSTANCE.VARIABLE")
    if inst not in instances:
        raise StudyError(f"{where}: instance {inst!r} of {key!r} is not in [fmus] ({', '.join(instances)})")
    return inst


def parse(data: dict[str, Any], source: Path | None = None) -> Study:
    """Checks a parsed study file and returns the :class:`Study`; the first key that does not
    fit raises :class:`StudyError` naming it (the tables are checked in this order: study, fmus,
    simulation, factors, population, set, scale, inputs, connections, signals, outputs,
    worst, sensitivity)."""
    _unknown(data, _TOP_KEYS, "study file")
    st = _table(data, "study", "study")
    name, design, cases, seed, report = _parse_study_table(st)
    fmus = _parse_fmus(data)
    inst_set = set(fmus)
    start, stop, h = _parse_simulation(data)
    factors = _parse_factors(data, design, inst_set)
    plot = _parse_plot(st, factors)
    _check_design(design, factors)
    fnames = {f.name for f in factors}
    people, fnames = _parse_population(data, design, fnames)
    sets, scale, inputs, conns = _parse_couplings(data, fmus, fnames)
    signals, outputs = _parse_signals_outputs(data, inst_set, fnames)
    worst = _parse_worst(data, outputs)
    sens = _parse_sensitivity(data, design, outputs)
    return Study(
        name=name,
        description=str(st.get("description", "")),
        design=design,
        cases=cases,
        seed=seed,
        report=report,
        plot=list(plot),
        fmus=dict(fmus),
        start_time=start,
        stop_time=stop,
        step_size=h,
        factors=factors,
        set=dict(sets),
        scale=dict(scale),
        inputs=dict(inputs),
        connections=dict(conns),
        signals=dict(signals),
        outputs=dict(outputs),
        worst=dict(worst),
        sensitivity=dict(sens),
        source=source,
        raw=data,
        population=people,
    )


def _parse_study_table(st: dict[str, Any]) -> tuple[str, str, int | None, int | None, str | None]:
    """``[study]``'s name, design, cases, seed and report, checked."""
    _unknown(st, _STUDY_KEYS, "study")
    name = st.get("name")
    if not isinstance(name, str) or not name.strip():
        raise StudyError("study.name: a non-empty string is required")
    design = st.get("design", "grid")
    if design not in DESIGNS:
        raise StudyError(f"study.design: {design!r} is not one of {', '.join(DESIGNS)}")
    cases = st.get("cases")
    if cases is not None and (isinstance(cases, bool) or not isinstance(cases, int) or cases < 1):
        raise StudyError(f"study.cases: must be an integer >= 1 (got {cases!r})")
    seed = st.get("seed")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int) or seed < 0):
        raise StudyError(f"study.seed: must be an integer >= 0 (got {seed!r})")
    report = st.get("report")
    if report is not None and not isinstance(report, str):
        raise StudyError("study.report: must be a string (a report of sweeplib.reports)")
    return name, design, cases, seed, report


def _parse_fmus(data: dict[str, Any]) -> dict[str, str]:
    """``[fmus]``: at least one instance, each an identifier naming a ``.fmu`` path."""
    fmus = _table(data, "fmus", "fmus")
    if not fmus:
        raise StudyError('fmus: at least one INSTANCE = "path/to/Model.fmu" is required')
    for inst, p in fmus.items():
        if not inst.isidentifier() or inst.startswith("_"):
            raise StudyError(f"fmus.{inst}: an instance name must be an identifier not starting with _")
        if not isinstance(p, str) or not p.endswith(".fmu"):
            raise StudyError(f"fmus.{inst}: must be the path of a .fmu file (got {p!r})")
    return fmus


def _parse_simulation(data: dict[str, Any]) -> tuple[float, float, float]:
    """``[simulation]``'s start time, stop time and step size (s): a positive step, stop after
    start, at most 1e7 steps."""
    sim = _table(data, "simulation", "simulation")
    _unknown(sim, _SIM_KEYS, "simulation")
    for k in ("stop_time", "step_size"):
        if k not in sim:
            raise StudyError(f"simulation.{k}: required")
    start = _num(sim.get("start_time", 0.0), "simulation.start_time")
    stop = _num(sim["stop_time"], "simulation.stop_time")
    h = _num(sim["step_size"], "simulation.step_size")
    if not h > 0:
        raise StudyError(f"simulation.step_size: must be > 0 (got {h})")
    if not stop > start:
        raise StudyError(f"simulation.stop_time: must be > start_time ({start}) (got {stop})")
    if (stop - start) / h > 1e7:
        raise StudyError("simulation.step_size: more than 1e7 steps per case")
    return start, stop, h


def _parse_factors(data: dict[str, Any], design: str, inst_set: set[str]) -> list[Factor]:
    """``[factors]`` (:func:`_factor` each), named by identifiers that are no instance and not t."""
    ftab = _table(data, "factors", "factors")
    factors = [_factor(n, d) for n, d in ftab.items()]
    for f in factors:
        if not f.name.isidentifier() or f.name.startswith("_"):
            raise StudyError(f"factors.{f.name}: a factor name must be an identifier not starting with _")
        if f.name in inst_set or f.name == "t":
            raise StudyError(f"factors.{f.name}: clashes with an instance name or the time t")
    return factors


def _parse_plot(st: dict[str, Any], factors: list[Factor]) -> list[str]:
    """``study.plot``: none, or one or two different factors."""
    plot = st.get("plot", [])
    names = [f.name for f in factors]
    if (not isinstance(plot, list) or not 1 <= len(plot) <= 2 or len(set(plot)) != len(plot)
            or any(p not in names for p in plot)) and plot != []:
        raise StudyError(f"study.plot: one or two different factors to plot, of {', '.join(names)} (got {plot!r})")
    return plot


def _check_design(design: str, factors: list[Factor]) -> None:
    """The factors the design takes: a sensitivity design two or more uniform factors with
    low < high; a grid values or levels, and no normal factor."""
    if design in SENSITIVITY_DESIGNS:
        if len(factors) < 2:
            raise StudyError(f"study.design: a {design} design needs at least two factors")
        for f in factors:
            if f.values is not None or f.distribution != "uniform" or f.low is None or not f.low < f.high:
                raise StudyError(
                    f"factors.{f.name}: a {design} design takes uniform factors with low < high only "
                    "(SALib samples the box [low, high])"
                )
    if design == "grid":
        for f in factors:
            if f.values is None and f.levels is None:
                raise StudyError(f"factors.{f.name}: a grid design needs values or levels")
            if f.distribution == "normal":
                raise StudyError(f"factors.{f.name}: a grid design takes no normal factor")


def _parse_population(data: dict[str, Any], design: str, fnames: set[str]) -> tuple[Any, set[str]]:
    """``[population]`` (None if absent) and the names the expressions may use: the factors,
    plus the population's columns when people are drawn (not on a grid, no factor named as a
    column)."""
    people = None
    if "population" in data:
        try:
            people = pop.parse(data["population"])
        except pop.PopulationError as e:
            raise StudyError(str(e)) from None
        if design == "grid":
            raise StudyError(
                "population: a grid design cannot draw people (use lhs, montecarlo, morris or sobol)"
            )
        taken = sorted(fnames & set(pop.COLUMNS + pop.UNIT_NAMES))
        if taken:
            raise StudyError(f"factors.{taken[0]}: is a column of the [population] (choose another name)")
        fnames = fnames | set(pop.COLUMNS)
    return people, fnames


def _parse_couplings(
    data: dict[str, Any], fmus: dict[str, str], fnames: set[str]
) -> tuple[dict[str, Any], dict[str, Any], dict[str, Any], dict[str, Any]]:
    """``[set]``, ``[scale]``, ``[inputs]`` and ``[connections]``: keys ``INSTANCE.VARIABLE``
    of a known instance, values of the right form naming only known names (a number in
    ``[scale]`` becomes its expression)."""
    sets = _table(data, "set", "set")
    for k, v in sets.items():
        where = f"set.{k}"
        _split_ref(k, fmus, where)
        _check_set_value(v, fnames, where, depth=0)
    scale = _table(data, "scale", "scale")
    for k, v in scale.items():
        where = f"scale.{k}"
        _split_ref(k, fmus, where)
        if "*" in k[:-1]:
            raise StudyError(f"{where}: '*' may only end the name (a prefix pattern)")
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            v = scale[k] = repr(float(v))
        if not isinstance(v, str):
            raise StudyError(f"{where}: must be a factor expression (the multiplier)")
        _check_names(Expr(v, where=where), fnames, where)
    inputs = _table(data, "inputs", "inputs")
    for k, v in inputs.items():
        where = f"inputs.{k}"
        _split_ref(k, fmus, where)
        if not isinstance(v, str):
            raise StudyError(f"{where}: must be an expression string of t and the factors")
        _check_names(Expr(v, where=where), fnames | {"t"}, where)
    conns = _table(data, "connections", "connections")
    for k, v in conns.items():
        where = f"connections.{k}"
        _split_ref(k, fmus, where)
        if not isinstance(v, str):
            raise StudyError(f'{where}: must be the source "INSTANCE.VARIABLE"')
        _split_ref(v, fmus, where)
        if k in inputs:
            raise StudyError(f"{where}: {k} is also driven by inputs.{k}")
    return sets, scale, inputs, conns


def _parse_signals_outputs(data: dict[str, Any], inst_set: set[str], fnames: set[str]) -> tuple[dict[str, str], dict[str, str]]:
    """``[signals]`` (each a new name, reading the factors, t and the signals before it) and
    ``[outputs]`` (at least one, reading those and every signal)."""
    signals = _table(data, "signals", "signals")
    known = fnames | {"t"}
    for k, v in signals.items():
        where = f"signals.{k}"
        if not k.isidentifier() or k in known or k in inst_set:
            raise StudyError(f"{where}: must be a new identifier (not a factor, instance or t)")
        if not isinstance(v, str):
            raise StudyError(f"{where}: must be an expression string")
        _check_names(Expr(v, where=where, instances=inst_set), known, where)
        known = known | {k}
    outputs = _table(data, "outputs", "outputs")
    if not outputs:
        raise StudyError("outputs: at least one quantity to extract is required")
    for k, v in outputs.items():
        where = f"outputs.{k}"
        if not k.isidentifier() or k in fnames or k in ("case", "status", "error"):
            raise StudyError(f"{where}: must be an identifier that is not a factor, case, status or error")
        if not isinstance(v, str):
            raise StudyError(f"{where}: must be an expression string")
        _check_names(Expr(v, where=where, instances=inst_set), known, where)
    return signals, outputs


def _parse_worst(data: dict[str, Any], outputs: dict[str, str]) -> dict[str, Any]:
    """``[worst]``: the output it ranks by, the order (default smallest) and how many cases it
    keeps (default 3); the defaults are written into the table."""
    worst = _table(data, "worst", "worst")
    _unknown(worst, _WORST_KEYS, "worst")
    if worst:
        by = worst.get("by")
        if not isinstance(by, str) or by.split("[")[0] not in outputs:
            raise StudyError(
                f"worst.by: must name an output (or an element name[i] of one) (got {by!r}; outputs: {', '.join(outputs)})"
            )
        order = worst.setdefault("order", "smallest")
        if order not in ("smallest", "largest"):
            raise StudyError(f"worst.order: {order!r} is not one of smallest, largest")
        keep = worst.setdefault("keep", 3)
        if isinstance(keep, bool) or not isinstance(keep, int) or keep < 0:
            raise StudyError(f"worst.keep: must be an integer >= 0 (got {keep!r})")
    return worst


def _parse_sensitivity(data: dict[str, Any], design: str, outputs: dict[str, str]) -> dict[str, Any]:
    """``[sensitivity]``: the outputs to analyse, with a sensitivity design (which needs it)."""
    sens = _table(data, "sensitivity", "sensitivity")
    _unknown(sens, _SENSITIVITY_KEYS, "sensitivity")
    if sens:
        oc = sens.get("outcomes")
        if not isinstance(oc, list) or not oc or not all(isinstance(o, str) for o in oc):
            raise StudyError("sensitivity.outcomes: must be a non-empty list of output names (or name[i])")
        for o in oc:
            if o.split("[")[0] not in outputs:
                raise StudyError(f"sensitivity.outcomes: {o!r} is not an output (outputs: {', '.join(outputs)})")
        if design not in SENSITIVITY_DESIGNS:
            raise StudyError(f"sensitivity: needs a design of {', '.join(SENSITIVITY_DESIGNS)} (got {design!r})")
    elif design in SENSITIVITY_DESIGNS:
        raise StudyError(f"sensitivity.outcomes: a {design} design names the outcomes to analyse")
    return sens


def _check_set_value(v: Any, fnames: set[str], where: str, depth: int) -> None:
    """A start value: number, boolean, expression of the factors, or a (nested) list of them."""
    if isinstance(v, str):
        _check_names(Expr(v, where=where), fnames, where)
    elif isinstance(v, list):
        if depth >= 2:
            raise StudyError(f"{where}: lists nest at most two deep (a matrix)")
        for i, x in enumerate(v):
            _check_set_value(x, fnames, f"{where}[{i + 1}]", depth + 1)
    elif isinstance(v, float) and not math.isfinite(v):
        raise StudyError(f"{where}: must be finite (got {v})")
    elif not isinstance(v, (int, float, bool)):
        raise StudyError(
            f"{where}: must be a number, boolean, expression string or list (got {type(v).__name__})"
        )


def _check_names(e: Expr, known: set[str], where: str) -> None:
    bad = [n for n in e.names if n not in known]
    if bad:
        raise StudyError(
            f"{where}: unknown name(s) {', '.join(bad)} in {e.text!r} "
            f"(known here: {', '.join(sorted(known)) or 'none'})"
        )


def load(path: Path | str) -> Study:
    """Reads and checks a study file."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise StudyError(f"study file {path} not found") from None
    except tomllib.TOMLDecodeError as e:
        raise StudyError(f"{path}: not valid TOML: {e}") from None
    try:
        return parse(data, source=path)
    except ExprError as e:
        raise StudyError(str(e)) from None
