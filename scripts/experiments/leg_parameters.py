"""The leg model's parameters beside the paper's Tables I and II and section IV-A.

No simulation: reads the start values of the shipped ``dist/Leg.fmu`` (its modelDescription,
which the FMU's parameter file ``resources/leg.toml`` generates) and compares them, number by
number, with the paper. Every row is an input (the paper's numbers typed in: listed in
docs/fidelity.md, never counted as agreement). Writes out/leg_parameters/fidelity.json and
summary.md.
"""

from __future__ import annotations

import math
from collections.abc import Callable


from stamas import fidelity
from stamas.experiments import leg_cosim as lc
from stamas.leg_tables import TABLE_I

OUT = lc.REPO / "out" / "leg_parameters"
# What this experiment writes, relative to out/ (a folder: many files; tests/test_readme_outputs.py
# checks it against this source, docs/setup.md and, for those the tests run, the files written).
WRITES = (
    "leg_parameters/fidelity.json",
    "leg_parameters/summary.md",
)

# Table II.
LENGTHS = {"thigh": 0.389, "lower leg": 0.305, "ankle": 0.139, "foot": 0.270}
MASSES = {"thigh": (3, 10.34), "lower leg": (4, 4.04), "foot": (7, 1.01)}
# Table II's inertia rows (X, Y, Z), kg.m2; its "Hip" row is the thigh.
INERTIA = {
    "thigh": (3, (0.16898, 0.17809, 0.04646)),
    "lower leg": (4, (0.06181, 0.06271, 0.00720)),
    "foot": (7, (0.00087, 0.00471, 0.00488)),
}
COG = {"thigh": (3, 0.1815), "lower leg": (4, 0.1675), "foot": (7, 0.070)}
# Table II ranges of motion (deg): joint, name, (side of positive q, side of negative q).
RANGES = [
    (1, "hip adduction / abduction", 45, 30),
    (2, "hip rotation", 35, 45),
    (3, "hip flexion / extension", 120, 20),
    (4, "knee extension / flexion", 2, 140),
    (5, "ankle adduction / abduction", 15, 10),
    (6, "ankle dorsiflexion (flexion) / plantarflexion (extension)", 20, 35),
    (7, "ankle rotation", 10, 10),
]

#: A start value of Leg.fmu as a float, by the variable's name.
Number = Callable[[str], float]


def start_values() -> dict[str, str]:
    from fmpy import read_model_description

    md = read_model_description(str(lc.DIST / "Leg.fmu"))
    return {v.name: v.start for v in md.modelVariables if v.start is not None}


def _number(sv: dict[str, str]) -> Number:
    """The start value of a variable as a float, by name."""
    return lambda name: float(sv[name])


def _table1_rows(f: Number) -> list[dict]:
    """Table I, row by row: the DH parameters (alpha, a, theta, d) against the FMU's."""
    out = []
    for i, (al, a, th, d) in enumerate(TABLE_I, start=1):
        m = (math.degrees(f(f"dh_alpha[{i}]")), f(f"dh_a[{i}]"), math.degrees(f(f"dh_theta[{i}]")), f(f"dh_d[{i}]"))
        ok = all(abs(x - y) < 1e-9 for x, y in zip(m, (al, a, th, d)))
        out.append(
            fidelity.row(
                f"table1-row{i}",
                f"Table I (DH parameters of the leg), row {i}: alpha, a, theta, d",
                f"{al} deg, {a} m, {th} deg, {d} m",
                f"{m[0]:g} deg, {m[1]:g} m, {m[2]:g} deg, {m[3]:g} m",
                ok,
                "Read as Craig's modified DH (the paper's reference [5]); fmu-leg/README.md, Frames.",
                kind="input",
            )
        )
    return out


def _length_rows(f: Number) -> list[dict]:
    """Table II's segment lengths against Table I's DH lengths (the ankle's has none)."""
    out = []
    a4, a5, a8 = f("dh_a[4]"), f("dh_a[5]"), abs(f("dh_a[8]"))
    for name, dh, what in (("thigh", a4, "a of row 4"), ("lower leg", a5, "a of row 5"), ("foot", a8, "|a| of row 8")):
        p = LENGTHS[name]
        out.append(
            fidelity.row(
                f"table2-length-{name.replace(' ', '-')}",
                f"Table II length, {name}",
                f"{p} m",
                f"{dh} m (Table I's {what}, the kinematics)",
                abs(p - dh) < 1e-9,
                f"Table II's lengths (NASA-STD-3000) and Table I's DH lengths differ by {1000 * (dh - p):+.0f} mm; "
                "the paper's kinematics are Table I, so the model takes those; Table II's lengths enter "
                "nothing.",
                kind="input",
            )
        )
    out.append(
        fidelity.row(
            "table2-length-ankle",
            "Table II length, ankle",
            f"{LENGTHS['ankle']} m",
            "no DH length (Table I's ankle joints 5-7 are concurrent: a = d = 0)",
            False,
            "The 0.139 m ankle height has no place in Table I's chain; the foot anchor of the band "
            "sits 0.06 m below the ankle (fmu-leg/README.md, The device).",
            kind="input",
        )
    )
    return out


def _mass_rows(f: Number) -> list[dict]:
    """Table II's segment masses against the links' masses."""
    out = []
    for name, (link, p) in MASSES.items():
        m = f(f"mass[{link}]")
        out.append(
            fidelity.row(
                f"table2-mass-{name.replace(' ', '-')}",
                f"Table II mass, {name}",
                f"{p} kg",
                f"{m:g} kg (link {link})",
                abs(m - p) < 1e-9,
                "",
                kind="input",
            )
        )
    return out


def _inertia_rows(f: Number) -> list[dict]:
    """Table II's moments of inertia against the links', on Table II's axes."""
    out = []
    for name, (link, (x, y, z)) in INERTIA.items():
        m = [f(f"inertia[{link},{k}]") for k in (1, 2, 3)]
        # Thigh and lower leg: Table II's (X, Y, Z) are the link's (y, z, x); the foot's (x, y, z).
        mapped = (m[1], m[2], m[0]) if name != "foot" else tuple(m)
        out.append(
            fidelity.row(
                f"table2-inertia-{name.replace(' ', '-')}",
                f"Table II moments of inertia, {name} (X, Y, Z)",
                f"{x}, {y}, {z} kg.m2",
                f"{mapped[0]:g}, {mapped[1]:g}, {mapped[2]:g} kg.m2 about the centre of gravity",
                all(abs(u - v) < 1e-12 for u, v in zip(mapped, (x, y, z))),
                "Table II's unit 'kg.m^-2' read as kg.m2 and the axes mapped so that the smallest "
                "moment lies along the segment (fmu-leg/README.md).",
                kind="input",
            )
        )
    return out


def _cog_rows(f: Number) -> list[dict]:
    """Table II's centres of gravity (distance from the proximal joint) against the links'."""
    out = []
    for name, (link, p) in COG.items():
        c = [f(f"com[{link},{k}]") for k in (1, 2, 3)]
        dist = math.sqrt(sum(x * x for x in c))
        out.append(
            fidelity.row(
                f"table2-cog-{name.replace(' ', '-')}",
                f"Table II centre of gravity, {name} (from the proximal joint)",
                f"{p} m",
                f"{dist:g} m (link {link}: {c[0]:g}, {c[1]:g}, {c[2]:g})",
                abs(dist - p) < 1e-9,
                "",
                kind="input",
            )
        )
    return out


def _range_rows(f: Number) -> list[dict]:
    """Table II's ranges of motion against the joints' walls (the toe's: no paper value)."""
    out = []
    for j, name, pos, neg in RANGES:
        lo, hi = math.degrees(f(f"q_lower[{j}]")), math.degrees(f(f"q_upper[{j}]"))
        ok = abs(hi - pos) < 1e-6 and abs(lo + neg) < 1e-6
        why = ""
        if j == 7 and not ok:
            why = ("Widened externally to -20 deg: the paper's relaxed pose puts -18 deg on joint 7, "
                   "outside its own +-10 deg (a wall at -10 deg would be in contact at rest).")
        elif j == 6:
            why = ("Table II's 'flexion 20 / extension 35' read as dorsiflexion 20, plantarflexion 35 deg, "
                   "dorsiflexion positive (the paper's steady state has -27 deg on this joint); limb::leg's "
                   "RANGE_DEG has the same -35 / +20 deg.")
        out.append(
            fidelity.row(
                f"table2-range-q{j}",
                f"Table II range of motion, {name}",
                f"+{pos} / -{neg} deg",
                f"walls at {hi:+.0f} / {lo:+.0f} deg (q_upper / q_lower of joint {j})",
                ok,
                why,
                kind="input",
            )
        )
    out.append(
        fidelity.row(
            "table2-range-q8",
            "Table II range of motion, toes",
            "not given",
            f"walls at {math.degrees(f('q_upper[8]')):+.0f} / {math.degrees(f('q_lower[8]')):+.0f} deg",
            None,
            "Placeholder; Table II has no toe range.",
            kind="input",
        )
    )
    return out


def rows(sv: dict[str, str]) -> list[dict]:
    """Every row of docs/fidelity.md from Leg.fmu's start values ``sv``: all inputs, in the
    order of the paper's Table I, then Table II's lengths, masses, inertias, centres, ranges."""
    f = _number(sv)
    return _table1_rows(f) + _length_rows(f) + _mass_rows(f) + _inertia_rows(f) + _cog_rows(f) + _range_rows(f)


def main() -> None:
    sv = start_values()
    r = rows(sv)
    fidelity.write(OUT, "leg_parameters", None, r)
    n_yes = sum(x["agrees"] is True for x in r)
    n_no = sum(x["agrees"] is False for x in r)
    lines = [
        "# Leg parameters beside the paper's Tables I and II",
        "",
        f"{len(r)} numbers of `dist/Leg.fmu`'s start values compared: {n_yes} as the paper, {n_no} different "
        "(each with its reason), the rest without a paper value. These are inputs (the paper's tables typed "
        "in), not agreement with its results.",
        "",
        "| id | paper | model | agrees |",
        "|---|---|---|---|",
    ] + [f"| {x['id']} | {x['paper']} | {x['model']} | {x['agrees']} |" for x in r] + [
        "",
        "Explanations: `fidelity.json` (folded into docs/fidelity.md).",
    ]
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "summary.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
