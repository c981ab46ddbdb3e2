"""The fit to the paper: the placeholders, within their plausible ranges,
fitted to the paper's outcomes with scipy.optimize; the result is the `paper_fit` parameter
set of Leg.fmu and Hand.fmu (Enumeration parameter `parameter_set`).

Outcomes (the paper's meaning; docs/paper_fit.md says how each is read):

- Leg, Fig. 8's steady state under 50 N.m on hip flexion (section IV-A):
  [0, 0, 47, -38, 0, -27, 0, 0] deg. The static balance tau = g(q) + k q of Leg.fmu (the
  minimum of its E_pot - tau . q with the walls off, gravity and springs as the FMU computes
  them; scripts/experiments/leg_extension.py takes g from the same gradient), joints 1 and 2
  held at 0 by the astronaut, the springs resting at 0, the band off. The only placeholder in
  it is the toe's stiffness `stiffness[8]`: the band routing does not enter (no band force
  while the device is off), and k1..k7 are the paper's inputs.
- Leg, walking resistance x2 / x2.5 / x3 at 40 / 50 / 60 N (section IV-A): the resistance
  factor of scripts/experiments/leg_walking.py (work per gait cycle the knee's loads take out
  of its motion, against device off), its run with the compliant walker. Placeholders: the
  band routing `sebs.waist_anchor`, `sebs.thigh_guide`, `sebs.shank_guide`, `sebs.foot_anchor`
  (their sagittal coordinates); `sebs.full_length` follows from the routing (the path length
  of the straight leg, as in leg.toml) and is set with it.
- Hand, Fig. 12 / section IV-B (scripts/experiments/hand_closing.py's run: the middle finger,
  the astronaut holding [0, 1.5, 1, 0.8] N.m, the tendon ramped at 20 N/s to 300 N): "for a
  tendon force of 180 N the hand is nearly completely closed" (closure of the middle finger
  at 180 N at least 0.9), "a further increase in the force does not lead to a further change
  of position" (no flexion joint moving by more than 1 deg from 180 to 300 N), "for the case
  of the PIP angle it will decrease" (PIP3 falling back by at least 1 deg after its peak).
  Placeholders: `tendon.bearing_height`, `tendon.tip_height`, `tendon.metacarpal_fraction`.

Residuals: model minus paper in deg for the angles; the resistance factor over the paper's
minus 1; for the hand the shortfall from the statement's reading, in deg of the finger's
flexion (0: reproduced). Plausible ranges: the register scripts/studies/placeholders.toml.
The optimizers: the toe, a bounded scalar minimization (scipy.optimize.minimize_scalar); the
walking resistance, scipy.optimize.least_squares (trust-region reflective, bounded) from the
corner of the ranges that resists most, with a budget of runs; the hand, a 3x3x3 grid over
the ranges, then Nelder-Mead (bounded) from the grid's best. Deterministic (fixed starts, no
random numbers). The leg part takes about 2-5 minutes, the hand part under one (2 cores).

Writes docs/paper_fit.json (values, ranges, every outcome's paper value, target, value and
residual with the anatomical defaults and with the fit, the number of runs and the time),
fmu-leg/paper_fit.toml and fmu-hand/paper_fit.toml (the sets the FMUs compile in), and
docs/paper_fit.md (generated from the JSON).

usage: .venv/bin/python scripts/paper_fit.py [--part leg|hand|all] [--dist DIR] [--docs-only]
       (run `cargo xtask dist` first; --docs-only rewrites docs/paper_fit.md from the JSON)
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

from stamas.fidelity import PAPER_LINE
from stamas.masters.fmpy_driver import Slave

REPO = Path(__file__).resolve().parents[1]

RESULT = REPO / "docs" / "paper_fit.json"
PAGE = REPO / "docs" / "paper_fit.md"
LEG_SET = REPO / "fmu-leg" / "paper_fit.toml"
HAND_SET = REPO / "fmu-hand" / "paper_fit.toml"
COMMAND = ".venv/bin/python scripts/paper_fit.py"

# --- The placeholders and their plausible ranges ------------------------------------------
# The variables fitted; their defaults and plausible ranges come from the register of values
# without a source, scripts/studies/placeholders.toml.
REGISTER = REPO / "scripts" / "studies" / "placeholders.toml"
LEG_ROUTING_VARS = ["sebs.waist_anchor[2]", "sebs.thigh_guide[1]", "sebs.thigh_guide[2]",
                    "sebs.shank_guide[1]", "sebs.shank_guide[2]", "sebs.foot_anchor[3]"]
LEG_TOE_VAR = "stiffness[8]"
HAND_VARS = ["tendon.bearing_height", "tendon.tip_height", "tendon.metacarpal_fraction"]


def register(variables: list[str]) -> list[tuple[str, float, float, float, str]]:
    """(variable, default, low, high, register id) of each variable, from the register (each
    must be an entry of its own that takes the sampled value)."""
    import tomllib

    entries = tomllib.loads(REGISTER.read_text())["value"]
    out = []
    for name in variables:
        e = [x for x in entries if x["variables"] == [name]]
        if len(e) != 1 or e[0]["applies"] != "value":
            raise SystemExit(f"{REGISTER.relative_to(REPO)}: no single 'value' entry for {name}")
        e = e[0]
        out.append((name, float(e["default"]), float(e["range"][0]), float(e["range"][1]), e["id"]))
    return out


LEG_ROUTING = register(LEG_ROUTING_VARS)
LEG_TOE = register([LEG_TOE_VAR])[0]
HAND = register(HAND_VARS)

PAPER_STEADY = [0, 0, 47, -38, 0, -27, 0, 0]  # deg
PAPER_FACTOR = [2.0, 2.5, 3.0]
CLOSURE_TARGET = 0.9
STILL_DEG = 1.0
PIP_FALL_DEG = 1.0


def names(table):
    return [x[0] for x in table]


# --- Leg: Fig. 8's steady state -------------------------------------------------------------


class StaticLeg:
    """Leg.fmu alone, for the static balance: with the walls off, ``E_pot`` at a pose is the
    gravity potential plus the joint springs' (and the EAP band's, slack at these poses), so
    its gradient is g(q) + k (q - rest) of the paper's equation (1) with the FMU's own
    stiffnesses (those set here, or a parameter set's)."""

    def __init__(self, dist: Path, params: dict[str, float | int]):
        self.slave = Slave(dist / "Leg.fmu", "static")
        self.md, self.fmu = self.slave.md, self.slave.fmu
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.md_start = {v.name: v.start for v in self.md.modelVariables}
        kind = {v.name: v.type for v in self.md.modelVariables}
        base = {"gravity[2]": -9.81, **{f"q_relaxed[{i}]": 0.0 for i in range(1, 9)}}
        base.update({f"stiffness[{i}]": k for i, k in enumerate(PAPER_STIFFNESS, start=1)})
        base.update(params)
        self.ints = {k: int(v) for k, v in base.items() if kind[k] in ("Integer", "Enumeration")}
        self.reals = {k: float(v) for k, v in base.items() if k not in self.ints}
        self.first = True

    def close(self) -> None:
        self.slave.close()

    def potential(self, q: np.ndarray) -> float:
        f = self.fmu
        if not self.first:
            f.reset()
        self.first = False
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        f.setBoolean([self.vr["limits_enabled"]], [False])
        if self.ints:
            f.setInteger([self.vr[n] for n in self.ints], list(self.ints.values()))
        vals = {**self.reals, **{f"q_start[{i}]": float(x) for i, x in enumerate(q, start=1)}}
        f.setReal([self.vr[n] for n in vals], list(vals.values()))
        f.exitInitializationMode()
        return float(f.getReal([self.vr["E_pot"]])[0])

    def gradient(self, q: np.ndarray, eps: float = 1e-6) -> np.ndarray:
        g = np.zeros(8)
        for i in range(8):
            d = np.zeros(8)
            d[i] = eps
            g[i] = (self.potential(q + d) - self.potential(q - d)) / (2 * eps)
        return g


PAPER_STIFFNESS = [15.0, 15.0, 15.0, 9.5, 11.0, 15.0, 15.0]  # section IV-A, joints 1..7
HIP_TORQUE = 50.0
FREE = [2, 3, 4, 5, 6, 7]  # joints 3..8; 1 and 2 are held at 0 by the astronaut


def steady_state(dist: Path, params: dict[str, float | int]) -> list[float]:
    """The equilibrium of the paper's first leg simulation before the device is turned on:
    tau = g(q) + k q (the gradient of Leg.fmu's E_pot) with tau = 50 N.m on hip flexion, the
    paper's stiffnesses on joints 1..7 (and `params` on top: the toe's, or a parameter set),
    springs resting at 0, joints 1 and 2 held at 0 (deg)."""
    from scipy.optimize import minimize

    tau = np.zeros(8)
    tau[2] = HIP_TORQUE
    leg = StaticLeg(dist, params)
    # (a margin inside the ranges for the gradient's differences)
    lo = [float(leg.md_start[f"q_lower[{i + 1}]"]) + 1e-4 for i in FREE]
    hi = [float(leg.md_start[f"q_upper[{i + 1}]"]) - 1e-4 for i in FREE]
    try:

        def full(x):
            q = np.zeros(8)
            q[FREE] = x
            return q

        # The stable equilibrium minimizes E_pot(q) - tau . q (walls off, within the ranges of
        # motion, where q_start may lie); its gradient is the balance tau = g(q) + k q.
        def work(x):
            q = full(x)
            return leg.potential(q) - float(tau @ q), (leg.gradient(q) - tau)[FREE]

        x0 = np.radians(np.array(PAPER_STEADY, float))[FREE]
        r = minimize(work, x0, jac=True, method="L-BFGS-B", bounds=list(zip(lo, hi)),
                     options={"gtol": 1e-10, "ftol": 1e-15, "maxiter": 200})
        q = full(r.x)
        rest = (leg.gradient(q) - tau)[FREE]
        if np.max(np.abs(rest)) > 1e-5:
            raise RuntimeError(f"no balance within the ranges of motion: {rest} N.m left ({r.message})")
    finally:
        leg.close()
    return [float(math.degrees(a)) for a in q]


def gravity_at_paper_pose(dist: Path) -> list[float]:
    """g(q*) at the paper's pose (N.m): the gradient with every spring off."""
    leg = StaticLeg(dist, {f"stiffness[{i}]": 0.0 for i in range(1, 9)})
    try:
        return [float(x) for x in leg.gradient(np.radians(np.array(PAPER_STEADY, float)))]
    finally:
        leg.close()


def steady_outcomes(q_deg: list[float]) -> list[dict]:
    out = []
    for i, (p, m) in enumerate(zip(PAPER_STEADY, q_deg, strict=True), start=1):
        out.append({"id": f"fig8-steady-q{i}", "paper": p, "unit": "deg", "value": m, "residual": m - p})
    return out


def fit_toe(dist: Path) -> dict:
    """The toe stiffness in its range that brings joint 8 nearest to the paper's 0 deg: a
    bounded scalar minimization, then the better of its result and the two bounds."""
    from scipy.optimize import minimize_scalar

    name, default, lo, hi, _ = LEG_TOE
    runs = {}

    def cost(k):
        k = float(k)
        if k not in runs:
            runs[k] = (steady_state(dist, {name: k})[7] - PAPER_STEADY[7]) ** 2
        return runs[k]

    r = minimize_scalar(cost, bounds=(lo, hi), method="bounded", options={"xatol": 1e-2, "maxiter": 12})
    k = min([float(r.x), lo, hi], key=cost)
    return {"value": k, "runs": len(runs)}


# --- Leg: walking resistance ----------------------------------------------------------------


def straight_path_length(dist: Path, routing: dict[str, float]) -> float:
    """Path length waist - thigh guide - shank guide - foot anchor of the straight leg (all
    joints at 0), from Leg.fmu's attachment-point outputs (as leg.toml's full_length)."""
    with Slave(dist / "Leg.fmu", "path") as leg:
        f = leg.fmu
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        sets = {**routing, **{f"q_start[{i}]": 0.0 for i in range(1, 9)}}
        f.setReal(leg.vrs(list(sets)), list(sets.values()))
        f.exitInitializationMode()
        pts = [np.array(leg.get_real([f"{g}[{k}]" for k in (1, 2, 3)]))
               for g in ("sebs_waist", "sebs_thigh", "sebs_shank", "sebs_foot")]
    return float(sum(np.linalg.norm(b - a) for a, b in zip(pts, pts[1:])))


def walking_factors(dist: Path, leg_params: dict[str, float], cycles: int) -> list[float]:
    """Resistance factors at 40 / 50 / 60 N of leg_walking.py's run with `leg_params` set on
    the Leg (parameters, or {"parameter_set": 2})."""
    from stamas.experiments import leg_cosim as lc
    from stamas.experiments import leg_walking as lw

    sc = lw.scenario(cycles=cycles, viewer=False)
    sc.params["leg"] = dict(leg_params)
    res = lc.run_fmpy(sc, dist)
    rows = lw.blocks(res, cycles)
    if rows[0]["safety_stop"] or rows[0]["broken"]:
        raise RuntimeError(f"walking run stopped or broke a joint with {leg_params}")
    return [float(r["resistance_factor"]) for r in rows[1:]]


def walking_outcomes(factors: list[float]) -> list[dict]:
    return [
        {"id": f"fig10-resistance-{f}N", "paper": p, "unit": "factor", "value": x, "residual": x / p - 1.0}
        for f, p, x in zip((40, 50, 60), PAPER_FACTOR, factors, strict=True)
    ]


def routing_params(dist: Path, x: np.ndarray) -> dict[str, float]:
    """The routing `x` (LEG_ROUTING's order) with the full length it implies."""
    p = {n: float(v) for n, v in zip(names(LEG_ROUTING), x, strict=True)}
    p["sebs.full_length"] = straight_path_length(dist, p)
    return p


def fit_walking(dist: Path, cycles: int, max_runs: int, fixed: dict[str, float]) -> dict:
    """The routing (least squares on the three factors' relative residuals), with `fixed` (the
    fitted toe stiffness) set too."""
    from scipy.optimize import least_squares

    lo = np.array([r[2] for r in LEG_ROUTING])
    hi = np.array([r[3] for r in LEG_ROUTING])
    # The start: the corner of the ranges with the longest path outside the knee (waist anchor
    # high) and the largest moment arm about it (guides far from the knee and far behind it),
    # where the resistance is largest; the foot anchor at its default.
    x0 = np.array([hi[0], lo[1], lo[2], hi[3], lo[4], LEG_ROUTING[5][1]])
    runs = []

    class Budget(Exception):
        pass

    def residuals(x):
        if len(runs) >= max_runs:
            raise Budget
        f = walking_factors(dist, {**fixed, **routing_params(dist, x)}, cycles)
        runs.append((x.tolist(), f))
        print(f"  run {len(runs)}: {np.round(x, 4).tolist()} -> factors {np.round(f, 3).tolist()}", flush=True)
        return np.array([o["residual"] for o in walking_outcomes(f)])

    # (least_squares does not count the Jacobian's runs in max_nfev: the budget counts all)
    try:
        status = least_squares(residuals, x0, bounds=(lo, hi), x_scale=hi - lo, diff_step=0.02,
                               xtol=1e-3, ftol=1e-3).message
    except Budget:
        status = f"stopped at the budget of {max_runs} runs"
    best = min(runs, key=lambda rf: sum((a / p - 1) ** 2 for a, p in zip(rf[1], PAPER_FACTOR)))
    f = np.array([rf[1] for rf in runs])
    reach = {f"fig10-resistance-{n}N": {"largest": float(f[:, k].max()), "at": runs[int(f[:, k].argmax())][0]}
             for k, n in enumerate((40, 50, 60))}
    # The best routing's neighbours among the runs (one coordinate moved: the finite
    # differences): do they all resist less at every level?
    bx, bf = np.array(best[0]), np.array(best[1])
    nb = [np.array(f) for x, f in runs if np.sum(np.abs(np.array(x) - bx) > 1e-12) == 1]
    lowers = bool(nb) and all(np.all(f < bf) for f in nb)
    return {"x": best[0], "runs": len(runs), "status": status, "reach": reach,
            "neighbours": len(nb), "neighbours_all_lower": lowers}


# --- Hand: Fig. 12 --------------------------------------------------------------------------


def hand_outcomes(dist: Path, extra: dict[str, float | int]) -> list[dict]:
    """The three statements of section IV-B / Fig. 12 from hand_closing.py's run with `extra`
    start values (placeholders, or {"parameter_set": 2})."""
    from stamas.experiments import hand_closing as hc

    hc.FMU = dist / "Hand.fmu"
    rec = ["tendon_force[3]", "q[11]", "q[12]", "q[13]"]
    r = run_hand(hc, extra, rec, [f"limit_active[{j}]" for j in (11, 12, 13)])
    from fmpy import read_model_description

    md = read_model_description(str(hc.FMU))
    start = {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.causality == "parameter"
             and v.type == "Real"}
    flex = hc.FLEX["middle"]
    rest = {f"q_relaxed[{j}]": start[f"q_relaxed[{j}]"] for j in flex}
    qmax = {f"q_upper[{j}]": start[f"q_upper[{j}]"] for j in flex}
    span_deg = math.degrees(sum(qmax[f"q_upper[{j}]"] - rest[f"q_relaxed[{j}]"] for j in flex))
    f = r["tendon_force[3]"]
    i180 = int(np.argmax(f >= 180.0))
    c180 = float(hc.closure(r, rest, qmax, flex)[i180])
    moves = {n: math.degrees(r[f"q[{j}]"][-1] - r[f"q[{j}]"][i180]) for j, n in zip(flex, ("MCP3.2", "PIP3", "DIP3"))}
    move = max(abs(x) for x in moves.values())
    at_limit = [n for j, n in zip(flex, ("MCP3.2", "PIP3", "DIP3")) if r[f"limit_active[{j}]"][-1]]
    fall = hc.pip_lock(f, r["q[12]"], qmax["q_upper[12]"])["fall_deg"]
    return [
        {"id": "nearly-closed-180N", "paper": f"closure >= {CLOSURE_TARGET}", "unit": "deg", "value": c180,
         "value_unit": "closure", "residual": max(0.0, CLOSURE_TARGET - c180) * span_deg},
        {"id": "no-change-above-180N", "paper": f"<= {STILL_DEG:g} deg", "unit": "deg", "value": move,
         "value_unit": "deg", "residual": max(0.0, move - STILL_DEG), "moves_deg": moves, "at_limit_300N": at_limit},
        {"id": "pip-falls-fig12", "paper": f">= {PIP_FALL_DEG:g} deg", "unit": "deg", "value": fall,
         "value_unit": "deg", "residual": max(0.0, PIP_FALL_DEG - fall)},
    ]


def run_hand(hc, extra, rec, rec_bool):
    """hand_closing.py's fmpy run with ``extra`` start values (the fmpy driver sets an Integer
    or Enumeration as an integer), the Reals set first."""
    from fmpy import read_model_description

    md = read_model_description(str(hc.FMU))
    kind = {v.name: v.type for v in md.modelVariables}
    ints = {k: v for k, v in extra.items() if kind[k] in ("Integer", "Enumeration")}
    reals = {k: v for k, v in extra.items() if k not in ints}
    return hc.run_fmpy(extra={**reals, **ints}, record=rec, record_bool=rec_bool)


def hand_cost(out: list[dict]) -> float:
    return float(sum(o["residual"] ** 2 for o in out))


def fit_hand(dist: Path, max_runs: int) -> dict:
    """The hand's fit: the 3x3x3 grid over the ranges of HAND_VARS, then Nelder-Mead (bounded, at
    most ``max_runs`` runs) from the grid's best; the best set, the runs made and what the sets
    tried reach, outcome by outcome."""
    from scipy.optimize import minimize

    lo = np.array([r[2] for r in HAND])
    hi = np.array([r[3] for r in HAND])
    runs = []

    def cost(x):
        x = np.clip(x, lo, hi)
        out = hand_outcomes(dist, {n: float(v) for n, v in zip(names(HAND), x, strict=True)})
        c = hand_cost(out)
        runs.append((x.tolist(), c, [o["value"] for o in out]))
        print(f"  run {len(runs)}: {np.round(x, 4).tolist()} -> cost {c:.3f}, values "
              f"{np.round([o['value'] for o in out], 3).tolist()}", flush=True)
        return c

    grid = [np.array([a, b, c]) for a in np.linspace(lo[0], hi[0], 3) for b in np.linspace(lo[1], hi[1], 3)
            for c in np.linspace(lo[2], hi[2], 3)]
    for g in grid:
        cost(g)
    x0 = np.array(min(runs, key=lambda r: r[1])[0])
    minimize(cost, x0, method="Nelder-Mead", bounds=list(zip(lo, hi)),
             options={"maxfev": max_runs, "xatol": 2e-4, "fatol": 1e-3,
                      "initial_simplex": [x0] + [np.clip(x0 + np.eye(3)[k] * (hi - lo) / 4 * (1 if x0[k] < hi[k] else -1), lo, hi)
                                                 for k in range(3)]})
    best = min(runs, key=lambda r: r[1])
    # What the explored sets reach, outcome by outcome (each on its own, at any cost to the
    # others): whether any set in the ranges reproduces it.
    v = np.array([r[2] for r in runs])
    reach = {
        "nearly-closed-180N": {"best": float(v[:, 0].max()), "at": runs[int(v[:, 0].argmax())][0]},
        "no-change-above-180N": {"best": float(v[:, 1].min()), "at": runs[int(v[:, 1].argmin())][0]},
        "pip-falls-fig12": {"best": float(v[:, 2].max()), "at": runs[int(v[:, 2].argmax())][0]},
    }
    return {"x": best[0], "runs": len(runs), "reach": reach}


# --- Output ---------------------------------------------------------------------------------


def fmt(x: float) -> str:
    return repr(round(float(x), 6))


def write_set_file(path: Path, model: str, values: dict[str, float]) -> None:
    """The parameter set in the parameter file's syntax; an array element is a quoted key
    (`"waist_anchor[2]" = ...`), so that the set covers exactly the fitted elements."""
    lines = [f"# The paper_fit parameter set of {model}.fmu (Enumeration parameter parameter_set = 2).",
             f"# Generated by `{COMMAND}`; do not edit. Source of every value: that fit",
             "# (docs/paper_fit.md: the outcomes, the plausible ranges, the residuals)."]
    top, tables = [], {}
    for name, v in values.items():
        if "." in name:
            t, key = name.split(".", 1)
            tables.setdefault(t, []).append((key, v))
        else:
            top.append((name, v))
    key = lambda k: f'"{k}"' if "[" in k else k  # noqa: E731
    lines += [f"{key(k)} = {fmt(v)}" for k, v in top]
    for t, kv in tables.items():
        lines += ["", f"[{t}]"] + [f"{key(k)} = {fmt(v)}" for k, v in kv]
    path.write_text("\n".join(lines) + "\n")


def start_values(dist: Path, model: str) -> dict[str, float]:
    """The FMU's shipped (anatomical) start values of its Real parameters."""
    from fmpy import read_model_description

    md = read_model_description(str(dist / f"{model}.fmu"))
    return {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter" and v.type == "Real"}


def leg_part(dist: Path, cycles: int, max_runs: int) -> dict:
    """The leg's part of docs/paper_fit.json: the toe's and the routing's fits, the outcomes with
    the anatomical values and with the fitted set (rounded as shipped), the ranges, the runs."""
    t0 = time.monotonic()
    print("leg: Fig. 8's steady state", flush=True)
    toe = fit_toe(dist)
    g = gravity_at_paper_pose(dist)
    q_anat = steady_state(dist, {})
    print("leg: walking resistance", flush=True)
    f_anat = walking_factors(dist, {}, cycles)
    toe_value = {LEG_TOE[0]: float(fmt(toe["value"]))}
    q_toe = steady_state(dist, toe_value)
    w = fit_walking(dist, cycles, max_runs, toe_value)
    # The shipped values (rounded as the set file writes them) and what they give; the
    # steady state with the whole set (the routing included: it does not enter).
    routing = {n: float(fmt(v)) for n, v in zip(names(LEG_ROUTING), w["x"], strict=True)}
    routing["sebs.full_length"] = float(fmt(straight_path_length(dist, routing)))
    values = {**toe_value, **routing}
    q_fit = steady_state(dist, values)
    f_fit = walking_factors(dist, values, cycles)
    ranges = {n: {"default": start_values(dist, "Leg")[n], "register_default": d, "low": lo, "high": hi, "register": i}
              for n, d, lo, hi, i in LEG_ROUTING + [LEG_TOE]}
    at_bound = [n for n, d in ranges.items() if n in values
                and (abs(values[n] - d["low"]) < 1e-9 or abs(values[n] - d["high"]) < 1e-9)]
    return {
        "values": values,
        "derived": {"sebs.full_length": "the straight leg's path length of the fitted routing"},
        "ranges": ranges,
        "at_bound": at_bound,
        "gravity_torques_at_paper_pose_Nm": g,
        "steady_toe_only_deg": q_toe,
        "walking_cycles_per_level": cycles,
        "outcomes": {
            "anatomical": steady_outcomes(q_anat) + walking_outcomes(f_anat),
            "paper_fit": steady_outcomes(q_fit) + walking_outcomes(f_fit),
        },
        "runs": {"toe": toe["runs"], "walking": w["runs"] + 2},
        "reach": w["reach"],
        "neighbours": {"runs": w["neighbours"], "all_lower": w["neighbours_all_lower"]},
        "optimizer": {"toe": "scipy.optimize.minimize_scalar (bounded)",
                      "walking": f"scipy.optimize.least_squares (trf, bounded): {w['status']}"},
        "seconds": round(time.monotonic() - t0, 1),
    }


def hand_part(dist: Path, max_runs: int) -> dict:
    """The hand's part of docs/paper_fit.json: the fitted set (rounded as shipped), the outcomes
    with the anatomical values and with it, the ranges, the runs."""
    t0 = time.monotonic()
    print("hand: Fig. 12", flush=True)
    anat = hand_outcomes(dist, {})
    h = fit_hand(dist, max_runs)
    values = {n: float(fmt(v)) for n, v in zip(names(HAND), h["x"], strict=True)}
    fit = hand_outcomes(dist, values)
    ranges = {n: {"default": start_values(dist, "Hand")[n], "register_default": d, "low": lo, "high": hi, "register": i}
              for n, d, lo, hi, i in HAND}
    at_bound = [n for n, d in ranges.items() if abs(values[n] - d["low"]) < 1e-9 or abs(values[n] - d["high"]) < 1e-9]
    return {
        "values": values,
        "ranges": ranges,
        "at_bound": at_bound,
        "outcomes": {"anatomical": anat, "paper_fit": fit},
        "runs": h["runs"] + 2,
        "reach": h["reach"],
        "optimizer": "3x3x3 grid over the ranges, then scipy.optimize.minimize (Nelder-Mead, bounded)",
        "seconds": round(time.monotonic() - t0, 1),
    }


STEADY_TOL_DEG = 0.5  # the paper's angles are whole degrees
FACTOR_TOL = 0.1  # leg_walking.py's row: within 10 % of the paper's factor


def reproduced(o: dict) -> bool:
    """Whether an outcome is reproduced: within STEADY_TOL_DEG for a steady-state angle, within
    FACTOR_TOL for a resistance factor, else a zero shortfall."""
    if o["id"].startswith("fig8-steady"):
        return abs(o["residual"]) <= STEADY_TOL_DEG
    if o["id"].startswith("fig10-resistance"):
        return abs(o["residual"]) <= FACTOR_TOL
    return o["residual"] == 0.0


def _intro_lines() -> list[str]:
    """docs/paper_fit.md's head: what the fit is, how to select the set, the command."""
    return [
        "# The fit to the paper: the `paper_fit` parameter set",
        "",
        PAPER_LINE,
        "",
        f"<!-- Generated by `{COMMAND}` from docs/paper_fit.json; do not edit. -->",
        "",
        "The paper gives no values for some of the model's inputs; the register of values without a source",
        "(`scripts/studies/placeholders.toml`, docs/placeholders.md) gives each a plausible range. This page fits",
        "those placeholders that decide the paper's outcomes to those outcomes, within their ranges, with",
        "scipy.optimize, and says for every outcome how close the best set inside the ranges comes. The fitted",
        "values ship as a second parameter set of Leg.fmu and Hand.fmu: the Enumeration parameter",
        "`parameter_set`, `anatomical` (1, the default: the shipped values, unchanged) or `paper_fit` (2).",
        "",
        "## Selecting it",
        "",
        "Set `parameter_set = 2` (`paper_fit`) before initialization, e.g. with fmpy",
        "`simulate_fmu(\"dist/Leg.fmu\", start_values={\"parameter_set\": 2})`; in libcosim, which lists no",
        "Enumerations, through the FMU's parameter file (`parameter_set = 2` in `resources/leg.toml` or",
        "`resources/hand.toml`). Each parameter the set covers then takes its fitted value **unless it was given a",
        "value other than its anatomical start value** (by the master or the instance's parameter file): the set",
        "replaces defaults, never a value the user chose, as a parameter record's values in Modelica give way to",
        "a modifier. (A value set equal to the anatomical start, bit for bit, counts as not changed.) The parameter",
        "variables keep reporting what was set; the fitted values in effect are listed in `parameter_set`'s",
        "description in modelDescription.xml and on the FMU's documentation page, and below. The set covers",
        "fixed parameters only (`fmi2::ParameterSet` refuses others), so it is applied once, where the model builds",
        "its physics. `anatomical` is bit-identical to the FMUs without the parameter (the golden runs,",
        "`tests/test_paper_fit.py`).",
        "",
        "## Command and time",
        "",
        "```sh",
        f"{COMMAND}            # both FMUs; --part leg | hand for one",
        "```",
        "",
        "It needs `dist/` (`cargo xtask dist`) and writes docs/paper_fit.json, this page, and the sets",
        "`fmu-leg/paper_fit.toml` and `fmu-hand/paper_fit.toml` that the FMUs compile in (so a new fit needs a",
        "rebuild, and `tests/test_paper_fit.py` then checks that the built FMUs reproduce the committed residuals).",
        "Deterministic: fixed starts, no random numbers.",
    ]


def _measured_lines(leg: dict, hand: dict | None) -> list[str]:
    """The time the recorded fit took, part by part."""
    return [f"Measured: the leg part took {leg['seconds']:.0f} s ({leg['runs']['toe']} steady-state balances, "
            f"{leg['runs']['walking']} walking runs of {4 * leg['walking_cycles_per_level']} gait cycles)"
            + (f", the hand part {hand['seconds']:.0f} s ({hand['runs']} closing runs)" if hand else "")
            + " on the project's 2-core machine, shared with other builds at the time."]


def _values_lines(leg: dict | None, hand: dict | None) -> list[str]:
    """"The fitted values": each FMU's fitted parameters against their anatomical values and ranges."""
    L = ["", "## The fitted values", "",
         "Source of every value: this fit. Ranges: the register (`scripts/studies/placeholders.toml`, by id).",
         "", "| FMU | parameter | anatomical | paper_fit | plausible range | register id | at a bound |",
         "|---|---|---|---|---|---|---|"]
    for model, part in (("Leg", leg), ("Hand", hand)):
        if not part:
            continue
        for n, v in part["values"].items():
            r = part["ranges"].get(n)
            if r:
                L.append(f"| {model} | `{n}` | {r['default']:g} | {v:g} | [{r['low']:g}, {r['high']:g}] | "
                         f"`{r['register']}` | {'yes' if n in part['at_bound'] else 'no'} |")
            else:
                L.append(f"| {model} | `{n}` | (follows) | {v:g} | derived: {part['derived'][n]} | | |")
    return L


def _outcomes_lines(leg: dict | None, hand: dict | None) -> list[str]:
    """"The outcomes and their residuals": every outcome with the anatomical set and with the fit."""
    L = ["", "## The outcomes and their residuals", "",
         "Residual: model minus paper in degrees for angles; for the walking resistance the factor over the",
         "paper's minus 1; for the hand the shortfall from the reading of the statement given (0: reproduced),",
         f"in degrees of the middle finger's flexion. Reproduced: within {STEADY_TOL_DEG:g} deg (the paper's angles",
         f"are whole degrees), within {FACTOR_TOL:.0%} of the factor (leg_walking.py's criterion), or a",
         "zero shortfall.", "",
         "| outcome | the paper | anatomical | residual | paper_fit | residual | reproduced with paper_fit |",
         "|---|---|---|---|---|---|---|"]
    for part in (leg, hand):
        if not part:
            continue
        for a, f in zip(part["outcomes"]["anatomical"], part["outcomes"]["paper_fit"], strict=True):
            L.append(f"| {f['id']} | {f['paper']}{' deg' if f['id'].startswith('fig8') else ''} | "
                     f"{a['value']:.3f} | {a['residual']:+.3f} | {f['value']:.3f} | {f['residual']:+.3f} | "
                     f"{'yes' if reproduced(f) else '**no**'} |")
    return L


def _steady_lines(leg: dict) -> list[str]:
    """"What the fit finds" on Fig. 8's steady state: the gravity torques and the stiffnesses the
    paper's pose would need; the toe, the one placeholder in the balance."""
    g = leg["gravity_torques_at_paper_pose_Nm"]
    q = {o["id"]: o["value"] for o in leg["outcomes"]["paper_fit"]}
    qa = {o["id"]: o["value"] for o in leg["outcomes"]["anatomical"]}
    k_req = [(HIP_TORQUE - g[2]) / math.radians(47), -g[3] / math.radians(-38), -g[5] / math.radians(-27)]
    routing_effect = max(abs(a - b) for a, b in zip(leg["steady_toe_only_deg"],
                                                     [q[f"fig8-steady-q{i}"] for i in range(1, 9)], strict=True))
    return ["", "## What the fit finds", "", "### Fig. 8's steady state: no placeholder moves the hip, knee or ankle", "",
            "Before the device is turned on the band pulls nothing (the SMA force is zero at zero command), so",
            "the steady state is the balance of equation (1) at rest, tau = g(q) + k q, with tau = 50 N.m on hip",
            "flexion, the paper's stiffnesses k = [15, 15, 15, 9.5, 11, 15, 15] N.m/rad (inputs, not",
            "placeholders), the springs at rest at 0 and g from Table II's masses and centres of gravity (Leg.fmu's",
            "gradient of `E_pot`). The band routing does not enter it: the whole set and the toe's value alone give",
            f"the same angles (largest difference {routing_effect:.1e} deg); anatomical / paper_fit: "
            + ", ".join(f"q{i} {qa[f'fig8-steady-q{i}']:.2f} / {q[f'fig8-steady-q{i}']:.2f}" for i in (3, 4, 6))
            + " deg. At the paper's pose the gravity torques are "
            f"g3 = {g[2]:.2f}, g4 = {g[3]:.2f}, g6 = {g[5]:.3f} N.m, so holding [47, -38, -27] deg would need",
            f"k3 = (50 - g3) / 47 deg = {k_req[0]:.1f}, k4 = -g4 / (-38 deg) = {k_req[1]:.2f} and",
            f"k6 = -g6 / (-27 deg) = {k_req[2]:.2f} N.m/rad, against the stated 15, 9.5 and 15. No value without a",
            "source stands between the paper's inputs and this outcome: the difference is between the paper's",
            "stated inputs (stiffnesses, Table II) and its stated result, a finding about the paper (or about an",
            "unstated detail of its run: spring rest angles, gravity direction). The one placeholder in the balance,",
            (f"the toe's stiffness, goes to {leg['values']['stiffness[8]']:g} N.m/rad and brings the toe from "
             f"{qa['fig8-steady-q8']:.2f} to {q['fig8-steady-q8']:.2f} deg (the paper: 0)."
             if leg["values"]["stiffness[8]"] != leg["ranges"]["stiffness[8]"]["default"] else
             f"the toe's stiffness, fits to {leg['values']['stiffness[8]']:g} N.m/rad, its anatomical value "
             f"already, which holds the toe at {q['fig8-steady-q8']:.2f} deg (the paper: 0).")]


def _walking_lines(leg: dict) -> list[str]:
    """"What the fit finds" on the walking resistance: the factors the routing reaches, and why
    the paper's proportional factors are out of reach."""
    reach = leg["reach"]
    return ["", "### Walking resistance x2 / x2.5 / x3 at 40 / 50 / 60 N", "",
            f"The fit moved the routing to the values above ({', '.join(f'`{n}`' for n in leg['at_bound'] if n != 'stiffness[8]') or 'none'} at a bound of "
            "the range). Over every routing the optimizer tried, the largest factors reached were "
            + ", ".join(f"x{reach[k]['largest']:.2f} at {k.split('-')[-1]}" for k in reach)
            + " (paper x2 / x2.5 / x3)"
            + (": every routing coordinate ends at the bound that lengthens the band's lever arm about the knee or"
               " its path outside the knee, and the optimizer's steps inward from there (" + str(leg["neighbours"]["runs"]) + " runs) lower all three factors,"
               " so within the ranges the routing cannot resist more. "
               if len([n for n in leg["at_bound"] if n.startswith("sebs.")]) == len(LEG_ROUTING)
               and leg.get("neighbours", {}).get("all_lower") else ". ")
            + "".join(f"{o['id'].split('-')[-1]}: x{o['value']:.2f} against x{o['paper']:g}, "
                      f"{'reproduced' if reproduced(o) else 'not reproduced'} ({o['residual']:+.0%}). "
                      for o in leg["outcomes"]["paper_fit"] if o["id"].startswith("fig10"))
            + "The band's knee torque is the commanded force times the band's extension times its moment arm",
            "about the knee; the guides' offsets behind the knee bound the arm, and the walker's own resistance",
            "(the joint's spring, damper and walls, device off) is what the factor divides by.",
            "The paper's factors are also proportional to the force (2 : 2.5 : 3 = 40 : 50 : 60), which a device",
            "whose part of the resistance grows in proportion to the force, added to the leg's own, cannot give: a",
            "factor 1 + c F that is 2 at 40 N is 2.25 at 50 N and 2.5 at 60 N; the least-squares fit balances the",
            "three (the fitted factors: "
            + " / ".join(f"x{o['value']:.2f}" for o in leg["outcomes"]["paper_fit"] if o["id"].startswith("fig10"))
            + ")."]


def _hand_lines(hand: dict) -> list[str]:
    """"What the fit finds" on the hand at 180 N: the best each reading reaches over the geometries
    tried, and the fitted set."""
    reach = hand["reach"]
    hv = hand["values"]
    still = [o for o in hand["outcomes"]["paper_fit"] if o["id"] == "no-change-above-180N"][0]
    fit_moves, fit_limits = still["moves_deg"], still["at_limit_300N"]
    return ["", "### The hand at 180 N (section IV-B, Fig. 12)", "",
            f"Read as: the middle finger's closure (the flexion of MCP3.2, PIP3, DIP3 from the relaxed pose over their",
            f"Table IV range) at 180 N at least {CLOSURE_TARGET:g} (\"nearly completely closed\"); no flexion joint moving",
            f"by more than {STILL_DEG:g} deg from 180 to 300 N (\"a further increase in the force does not lead to a",
            f"further change of position\"); PIP3 falling back by at least {PIP_FALL_DEG:g} deg after its peak (Fig. 12:",
            "\"for the case of the PIP angle it will decrease\"). Over every geometry the fit tried (a 3x3x3 grid of",
            f"the ranges and the Nelder-Mead runs, {hand['runs'] - 2} in all):",
            f"- the largest closure at 180 N is {reach['nearly-closed-180N']['best']:.3f} (at bearing height, tip height,",
            f"  metacarpal fraction {reach['nearly-closed-180N']['at']});",
            f"- the smallest movement from 180 to 300 N is {reach['no-change-above-180N']['best']:.2f} deg (at",
            f"  {reach['no-change-above-180N']['at']}); with the fitted set the joints move by "
            + ", ".join(f"{n} {x:+.2f}" for n, x in fit_moves.items())
            + f" deg from 180 to 300 N; at their Table IV limits at 300 N: {', '.join(fit_limits) or 'none'}. A joint",
            "  below its limit balances the tendon's torque against Table V's linear glove stiffness, so it keeps",
            "  flexing while the force rises: the finger stops only where its joints are held by their walls, and",
            "  none of the geometries tried gets there by 180 N;",
            f"- the largest fall of PIP3 after its peak is {reach['pip-falls-fig12']['best']:.2f} deg: with bearings at a",
            "  fixed height the tendon's torque on the PIP stays positive as the force rises (hand_closing.py's",
            "  summary: it ends positive at 300 N), so the PIP does not fall back; a fall would need a routing that",
            "  pulls the middle phalanx back across the blocked DIP, which the paper does not describe.",
            f"The fitted set (bearing height {hv['tendon.bearing_height'] * 1e3:g} mm, tip height "
            f"{hv['tendon.tip_height'] * 1e3:g} mm, metacarpal fraction {hv['tendon.metacarpal_fraction']:g}) "
            "is the one nearest to all three (the sum of squared residuals in deg^2)."]


def page(result: dict) -> str:
    """docs/paper_fit.md from the fit's result (its leg part, its hand part or both)."""
    leg, hand = result.get("leg"), result.get("hand")
    L = _intro_lines()
    if leg:
        L += _measured_lines(leg, hand)
    L += _values_lines(leg, hand) + _outcomes_lines(leg, hand)
    if leg:
        L += _steady_lines(leg) + _walking_lines(leg)
    if hand:
        L += _hand_lines(hand)
    L += ["", "Raw numbers: docs/paper_fit.json.", ""]
    return "\n".join(L)


def main() -> int:
    """The command line: fits the parts asked for and writes their set files, docs/paper_fit.json
    and the page (--docs-only: the page from the recorded JSON). 1 if dist/ lacks an FMU."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--part", choices=["leg", "hand", "all"], default="all")
    ap.add_argument("--dist", type=Path, default=REPO / "dist")
    ap.add_argument("--cycles", type=int, default=6, help="gait cycles per level of the walking run (default 6, as leg_walking.py)")
    ap.add_argument("--max-runs", type=int, default=48,
                    help="runs of the walking fit, and of the hand's Nelder-Mead after its grid (default 48)")
    ap.add_argument("--docs-only", action="store_true", help="rewrite docs/paper_fit.md from docs/paper_fit.json")
    a = ap.parse_args()
    if not a.docs_only:
        for m in ("Leg", "Hand", "LegCCU", "Astronaut"):
            if not (a.dist / f"{m}.fmu").is_file():
                print(f"{a.dist / (m + '.fmu')} not found: run `cargo xtask dist` first", file=sys.stderr)
                return 1
        result = json.loads(RESULT.read_text()) if RESULT.is_file() else {}
        result["command"] = COMMAND
        if a.part in ("leg", "all"):
            result["leg"] = leg_part(a.dist, a.cycles, a.max_runs)
            write_set_file(LEG_SET, "Leg", result["leg"]["values"])
        if a.part in ("hand", "all"):
            result["hand"] = hand_part(a.dist, a.max_runs)
            write_set_file(HAND_SET, "Hand", result["hand"]["values"])
        RESULT.write_text(json.dumps(result, indent=1) + "\n")
    PAGE.write_text(page(json.loads(RESULT.read_text())))
    print(f"wrote {RESULT.relative_to(REPO)}, {PAGE.relative_to(REPO)}"
          + ("" if a.docs_only else f", {LEG_SET.relative_to(REPO)}, {HAND_SET.relative_to(REPO)}"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
