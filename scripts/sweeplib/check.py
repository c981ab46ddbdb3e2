"""Checks a study against its FMUs' modelDescription.xml before any case runs.

:func:`check` refuses (:class:`sweeplib.study.StudyError`, every problem on its own line,
each naming the study's key) when

- a variable a key names does not exist in its FMU (with the similar names it has);
- a start value lies outside the variable's declared range (``min``/``max``, or the items of
  an Enumeration): constants once, factor expressions for every generated case, scaled values
  (the value ``[set]`` gave, else the start value, times the factor), and the ``[inputs]``
  expressions at every communication point of every case;
- a causality is wrong: ``[set]`` and ``[scale]`` on anything but a parameter or an input
  (e.g. an output), ``[inputs]`` on anything but an input or a tunable parameter, a
  connection whose target is not an input or whose source is an input or a parameter that
  no step changes;
- a connection joins variables of different types or counts;
- (libcosim master) a variable libcosim cannot see (an Enumeration) is connected, driven or
  recorded, or an Enumeration start value has no key in the FMU's parameter file.
"""

from __future__ import annotations

import difflib
from pathlib import Path
from typing import Any

import numpy as np

from .cosim import Recording, Vars, article, as_values, fmt, limits, range_text, recorded_refs, set_value, value_problem
from .expr import Expr
from .study import Study, StudyError

MAX_PROBLEMS = 12


class _Problems(list):
    def add(self, msg: str) -> None:
        if msg not in self:
            self.append(msg)


def _lookup(vs: Vars, inst: str, name: str, where: str, problems: _Problems):
    """The members of ``inst.name``, or None (and a problem naming the similar names)."""
    try:
        return vs.members(inst, name)[0]
    except KeyError:
        pool = sorted(set(vs.by_name) | set(vs.arrays))
        close = difflib.get_close_matches(name, pool, n=6, cutoff=0.6)
        if not close:
            head = name.split("[")[0].split(".")[0][:3]
            close = [n for n in pool if n.startswith(head)][:6]
        problems.add(
            f"{where}: {inst} has no variable {name!r}" + (f" (similar: {', '.join(close)})" if close else "")
        )
        return None


def _case_text(study: Study, index: int, factors: dict[str, float]) -> str:
    if not study.factors:
        return ""
    vals = ", ".join(f"{k} = {v:.6g}" for k, v in factors.items())
    return f" in case {index} ({vals})"


def check(study: Study, root: Path, master: str = "libcosim", cases: list[dict[str, float]] | None = None) -> None:
    """Refuses the study (StudyError) if any key does not fit the FMUs; see the module doc."""
    from fmpy import read_model_description

    problems = _Problems()
    mds = {}
    for inst, path in study.fmu_paths(root).items():
        if not path.is_file():
            raise StudyError(f"fmus.{inst}: {path} not found (build it with `cargo xtask dist`)")
        mds[inst] = read_model_description(str(path))
    vs = {inst: Vars(md) for inst, md in mds.items()}
    cases = study.generate() if cases is None else cases
    spec = study.spec(root)

    targets = _set_targets(study, vs, master, problems)
    _check_set_values(study, targets, cases, problems)
    _check_scale(study, vs, targets, cases, problems)
    _check_inputs(study, vs, cases, master, problems)
    _check_connections(study, vs, master, problems)
    _check_recorded(study, spec, vs, master, problems)
    # libcosim: Enumeration start values go into the FMU's parameter file; its keys must exist.
    if master == "libcosim" and not problems:
        _check_enumeration_keys(study, root, targets, problems)
    _refuse(study, problems)


def _set_targets(study: Study, vs: dict[str, Vars], master: str, problems: _Problems) -> dict[str, list]:
    """The variables of every ``[set]`` key that exists (key -> its variables), with a problem
    for each that cannot be set: not a parameter or an input, a constant, or (libcosim) an
    Enumeration input."""
    targets: dict[str, list] = {}
    for key, raw in study.set.items():
        where = f"set.{key}"
        inst, _, name = key.partition(".")
        members = _lookup(vs[inst], inst, name, where, problems)
        if members is None:
            continue
        targets[key] = members
        for m in members:
            if m.causality not in ("parameter", "input"):
                problems.add(
                    f"{where}: {inst}.{m.name} is {article(m.causality)}, not a parameter or an input: it cannot be set"
                )
            elif m.variability == "constant":
                problems.add(f"{where}: {inst}.{m.name} is a constant: it cannot be set")
            if master == "libcosim" and m.type == "Enumeration" and m.causality == "input":
                problems.add(f"{where}: {inst}.{m.name} is an Enumeration input, which libcosim cannot set (--master fmpy)")
    return targets


def _check_set_values(study: Study, targets: dict[str, list], cases: list[dict[str, float]], problems: _Problems) -> None:
    """Every ``[set]`` value in its variables' ranges: a constant once, an expression of the
    factors in every case (the first failing case of a key is reported)."""
    for key, members in targets.items():
        raw = study.set[key]
        depends = not isinstance(raw, (int, float, bool)) and _mentions_factors(raw)
        for ci, factors in enumerate(cases if depends else cases[:1]):
            where = f"set.{key}"
            try:
                val = set_value(raw, factors, where)
                if isinstance(val, list):
                    flat = list(np.asarray(val, dtype=object).ravel())
                    if len(flat) != len(members):
                        problems.add(f"{where}: {len(flat)} values for the {len(members)} variables of {key}")
                        break
                else:
                    flat = as_values(val, len(members), where)
            except Exception as e:  # noqa: BLE001 (an expression that cannot be evaluated)
                problems.add(f"{where}: {type(e).__name__}: {e}{_case_text(study, ci, factors) if depends else ''}")
                break
            bad = False
            for m, x in zip(members, flat, strict=True):
                why = value_problem(m, x)
                if why:
                    inst = key.partition(".")[0]
                    problems.add(f"{where}: {inst}.{m.name} = {why}" + (_case_text(study, ci, factors) if depends else ""))
                    bad = True
            if bad:
                break


def _check_scale(
    study: Study, vs: dict[str, Vars], targets: dict[str, list], cases: list[dict[str, float]], problems: _Problems
) -> None:
    """``[scale]`` keys on Real parameters or inputs only, and the scaled values (the value
    ``[set]`` gave, else the start value, times the factor) in range in every case."""
    for key, expr in study.scale.items():
        where = f"scale.{key}"
        inst, _, pat = key.partition(".")
        if pat.endswith("*"):
            members = [v for n, v in vs[inst].by_name.items() if n.startswith(pat[:-1])]
            if not members:
                problems.add(f"{where}: no variable of {inst} starts with {pat[:-1]!r}")
                continue
        else:
            members = _lookup(vs[inst], inst, pat, where, problems)
            if members is None:
                continue
        for m in members:
            if m.type != "Real":
                problems.add(f"{where}: {inst}.{m.name} is {m.type}: only Real variables scale")
            elif m.causality not in ("parameter", "input"):
                problems.add(f"{where}: {inst}.{m.name} is {article(m.causality)}, not a parameter or an input: it cannot be set")
        e = Expr(expr, where=where)
        for ci, factors in enumerate(cases):
            f = float(e.eval(factors))
            bad = False
            for m in members:
                if m.type != "Real":
                    continue
                cur = None
                for skey, smembers in targets.items():
                    if m in smembers and skey.partition(".")[0] == inst:
                        val = set_value(study.set[skey], factors, f"set.{skey}")
                        flat = (
                            list(np.asarray(val, dtype=object).ravel())
                            if isinstance(val, list)
                            else as_values(val, len(smembers), skey)
                        )
                        cur = float(flat[smembers.index(m)])
                if cur is None and m.start is not None:
                    cur = float(m.start)
                if cur is None:
                    continue
                why = value_problem(m, cur * f)
                if why:
                    problems.add(f"{where}: {inst}.{m.name} scaled by {f:g} = {why}{_case_text(study, ci, factors)}")
                    bad = True
            if bad:
                break


def _check_inputs(study: Study, vs: dict[str, Vars], cases: list[dict[str, float]], master: str, problems: _Problems) -> None:
    """``[inputs]`` on inputs or tunable parameters (no Enumeration on libcosim), their values
    in range at every communication point of every case."""
    from .native import input_table

    n = int(round((study.stop_time - study.start_time) / study.step_size))
    times = study.start_time + study.step_size * np.arange(max(n, 1))
    for key, expr in study.inputs.items():
        where = f"inputs.{key}"
        inst, _, name = key.partition(".")
        members = _lookup(vs[inst], inst, name, where, problems)
        if members is None:
            continue
        for m in members:
            if not (m.causality == "input" or (m.causality == "parameter" and m.variability == "tunable")):
                problems.add(f"{where}: {inst}.{m.name} is {article(m.causality)} ({m.variability}), not an input or a tunable parameter")
            if master == "libcosim" and m.type == "Enumeration":
                problems.add(f"{where}: {inst}.{m.name} is an Enumeration, which libcosim cannot see (--master fmpy)")
        e = Expr(expr, where=where)
        for ci, factors in enumerate(cases):
            table = input_table(e, factors, times, len(members), where)
            bad = False
            for j, m in enumerate(members):
                lo, hi = limits(m)
                col = table[:, j]
                out = np.flatnonzero(~np.isfinite(col) | (col < lo) | (col > hi))
                if out.size:
                    k = int(out[0])
                    problems.add(
                        f"{where}: {inst}.{m.name} = {fmt(float(col[k]))} at t = {times[k]:.6g} s is outside the "
                        f"allowed range {range_text(m)}{_case_text(study, ci, factors)}"
                    )
                    bad = True
            if bad:
                break


def _check_connections(study: Study, vs: dict[str, Vars], master: str, problems: _Problems) -> None:
    """Each ``[connections]`` target an input and its source not one; the same types and
    counts on both sides (no Enumeration on libcosim)."""
    for to, frm in study.connections.items():
        where = f"connections.{to}"
        ti, _, tv = to.partition(".")
        si, _, sv = frm.partition(".")
        tm = _lookup(vs[ti], ti, tv, where, problems)
        sm = _lookup(vs[si], si, sv, where + f" (source {frm})", problems)
        if tm is None or sm is None:
            continue
        if len(tm) != len(sm):
            problems.add(f"{where}: {len(sm)} source variables ({frm}) for {len(tm)} targets")
            continue
        for a, b in zip(tm, sm, strict=True):
            if a.causality != "input":
                problems.add(f"{where}: the target {ti}.{a.name} is {article(a.causality)}, not an input")
            if b.causality == "input":
                problems.add(f"{where}: the source {si}.{b.name} is an input, not an output")
            if a.type != b.type:
                problems.add(f"{where}: {ti}.{a.name} is {a.type}, {si}.{b.name} is {b.type}")
            if master == "libcosim" and "Enumeration" in (a.type, b.type):
                problems.add(f"{where}: {ti}.{a.name} / {si}.{b.name}: libcosim cannot connect Enumerations (--master fmpy)")


def _check_recorded(study: Study, spec: dict[str, Any], vs: dict[str, Vars], master: str, problems: _Problems) -> None:
    """Every variable the signals and outputs read exists and can be recorded (no String; no
    Enumeration on libcosim); with no problem so far, the record plan builds."""
    ok_refs = True
    for inst, var in recorded_refs(spec):
        where = _where_of(study, inst, var)
        members = _lookup(vs[inst], inst, var, where, problems)
        if members is None:
            ok_refs = False
            continue
        for m in members:
            if m.type == "String":
                problems.add(f"{where}: {inst}.{m.name} is a String: only numbers and booleans can be recorded")
            if master == "libcosim" and m.type == "Enumeration":
                problems.add(f"{where}: {inst}.{m.name} is an Enumeration, which libcosim cannot record (--master fmpy)")
    if ok_refs and not problems:
        Recording(spec, vs)  # the record plan builds


def _check_enumeration_keys(study: Study, root: Path, targets: dict[str, list], problems: _Problems) -> None:
    """libcosim: every Enumeration ``[set]`` sets has its key in the FMU's parameter file,
    where its value goes (libcosim sees no Enumerations)."""
    from ..parameter_file import enumeration_files

    for inst, path in study.fmu_paths(root).items():
        enums = {}
        for key, members in targets.items():
            if key.partition(".")[0] != inst:
                continue
            for m in members:
                if m.type == "Enumeration":
                    enums[m.name] = int(m.start or 0)
        if enums:
            try:
                enumeration_files(str(path), enums)
            except KeyError as e:
                problems.add(f"set: {inst}: {e.args[0]}; libcosim sees no Enumerations (--master fmpy)")


def _refuse(study: Study, problems: _Problems) -> None:
    """Raises StudyError listing the first :data:`MAX_PROBLEMS` problems, if there are any."""
    if problems:
        more = f"\n  ... and {len(problems) - MAX_PROBLEMS} more" if len(problems) > MAX_PROBLEMS else ""
        raise StudyError(
            f"{study.name}: refused before any case ran ({len(problems)} problem{'s' if len(problems) > 1 else ''}, "
            "checked against the FMUs' modelDescription.xml):\n  " + "\n  ".join(problems[:MAX_PROBLEMS]) + more
        )


def _mentions_factors(raw: Any) -> bool:
    if isinstance(raw, str):
        return True
    if isinstance(raw, list):
        return any(_mentions_factors(x) for x in raw)
    return False


def _where_of(study: Study, inst: str, var: str) -> str:
    """The first signal or output that reads ``inst.var``."""
    instances = set(study.fmus)
    for section, table in (("signals", study.signals), ("outputs", study.outputs)):
        for k, v in table.items():
            if (inst, var) in Expr(v, where=k, instances=instances).refs:
                return f"{section}.{k}"
    return f"{inst}.{var}"
