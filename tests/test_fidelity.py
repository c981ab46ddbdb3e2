"""scripts/fidelity.py: docs/fidelity.md from out/*/fidelity.json and docs/fidelity/*.md.

A fixture folder (tests/fixtures/fidelity) holds two experiments' fidelity.json, a folder
without one, and a parameter table; the generator's output is checked against them, and every
kind of malformed input must stop it with a message naming the file and the field, writing
nothing. The ledger's counts come from the rows: editing a verdict changes the headline,
inputs and computations never count, and an outcome's verdict must follow from its values.
The experiments compute their verdicts (no verdict typed as a literal in their source).
"""

from __future__ import annotations

import ast
import copy
import json
import re
import shutil
import sys
from pathlib import Path

import pytest

from stamas import fidelity

REPO = Path(__file__).resolve().parents[1]

FIXTURE = Path(__file__).resolve().parent / "fixtures" / "fidelity"


@pytest.fixture
def tree(tmp_path):
    shutil.copytree(FIXTURE, tmp_path / "f")
    return tmp_path / "f"


def run(tree: Path) -> tuple[int, Path]:
    target = tree / "fidelity.md"
    rc = fidelity.main(["--out", str(tree / "out"), "--docs", str(tree / "docs"), "--target", str(target)])
    return rc, target


def test_generator_writes_every_row_and_table(tree):
    rc, target = run(tree)
    assert rc == 0
    text = target.read_text()
    assert "scripts/demo" in text.splitlines()[2] and fidelity.COMMAND in text.splitlines()[2]
    for d in ("demo_a", "demo_b"):
        doc = json.loads((tree / "out" / d / "fidelity.json").read_text())
        assert f"## {d}" in text
        for r in doc["rows"]:
            line = next(ln for ln in text.splitlines() if ln.startswith(f"| {r['id']} |"))
            assert r["model"].replace("|", "\\|") in line
    # The headline counts outcomes only; pipes escaped, the parameter table folded in.
    assert "**Outcomes reproduced: 2 of 3**" in text
    assert "1 not reproduced, and 1 more not judged" in text
    assert "1 inputs (1 used as printed, 0 not as printed, 0 not given by the paper); 1 computations" in text
    assert "![Every outcome" in text and (tree / "fidelity.png").stat().st_size > 10_000
    assert "Actuators cool down \\| slowly" in text
    assert "| knee break torque | not given | 199.8 N.m | PMC10823066 |" in text
    assert "(from `docs/fidelity/leg.md`)" in text


def test_coverage_lists_what_covers_each_paper_item_and_what_nothing_covers(tree):
    rc, target = run(tree)
    assert rc == 0
    rows = {ln.split(" | ")[0][2:]: ln for ln in target.read_text().splitlines() if ln.startswith("| ")}
    assert "[demo_a](#demo_a): fig8-steady-state (**no**)" in rows["Fig. 8 steady state"]
    assert "[demo_a](#demo_a): fig7-half-force (yes)" in rows["Fig. 7"]
    assert "[demo_b](#demo_b): hand-180N (yes)" in rows["180 N"]
    assert "[demo_a](#demo_a): setup-stiffness (as printed)" in rows["IV-A stiffness"]
    assert "leg.md" in rows["Table II"]
    assert "**not covered**" in rows["Table V"]
    assert "**not covered**" in rows["Fig. 13"]
    assert len([k for k, _t, _p in fidelity.CATALOG]) == len({k for k, _t, _p in fidelity.CATALOG})


def test_output_is_deterministic(tree):
    _, target = run(tree)
    first = target.read_text()
    _, target = run(tree)
    assert target.read_text() == first


def _mutations():
    good = json.loads((FIXTURE / "out" / "demo_a" / "fidelity.json").read_text())

    def m(f):
        d = copy.deepcopy(good)
        f(d)
        return d

    return [
        ("missing-experiment", m(lambda d: d.pop("experiment")), "missing field 'experiment'"),
        ("missing-figure", m(lambda d: d.pop("figure")), "missing field 'figure'"),
        ("figure-number", m(lambda d: d.update(figure=8)), "'figure'"),
        ("extra-field", m(lambda d: d.update(notes="x")), "unknown field"),
        ("rows-empty", m(lambda d: d.update(rows=[])), "'rows' must be a non-empty list"),
        ("row-not-object", m(lambda d: d["rows"].append("x")), "rows[4] must be an object"),
        ("row-missing-model", m(lambda d: d["rows"][1].pop("model")), "rows[1]: missing field 'model'"),
        ("row-missing-agrees", m(lambda d: d["rows"][0].pop("agrees")), "rows[0]: missing field 'agrees'"),
        ("agrees-text", m(lambda d: d["rows"][0].update(agrees="no")), "'agrees' must be true, false or null"),
        ("paper-number", m(lambda d: d["rows"][0].update(paper=47)), "'paper' must be a string"),
        ("empty-statement", m(lambda d: d["rows"][2].update(statement=" ")), "rows[2]: 'statement' is empty"),
        ("duplicate-id", m(lambda d: d["rows"][1].update(id="fig8-steady-state")), "duplicate id"),
        ("bad-id", m(lambda d: d["rows"][1].update(id="two words")), "must be a short id"),
        ("no-explanation", m(lambda d: d["rows"][0].update(explanation="")), "needs an explanation"),
        ("not-object", [good], "must be a JSON object"),
        ("missing-kind", m(lambda d: d["rows"][0].pop("kind")), "rows[0]: missing field 'kind'"),
        ("bad-kind", m(lambda d: d["rows"][0].update(kind="result")), "'kind' must be one of"),
        ("outcome-no-reading", m(lambda d: d["rows"][1].pop("reading")), "rows[1]: missing field 'reading'"),
        ("outcome-empty-reading", m(lambda d: d["rows"][1].update(reading=" ")), "'reading' is empty"),
        ("input-with-values", m(lambda d: d["rows"][3].update(values=[])), "belong to outcome rows only"),
        ("computation-judged", m(lambda d: d["rows"][3].update(kind="computation")), "a computation is not judged"),
        ("value-fields", m(lambda d: d["rows"][0]["values"][0].pop("lo")), "values[0] must be an object"),
        ("value-text", m(lambda d: d["rows"][0]["values"][0].update(model="54")), "'model' must be a number"),
        ("value-no-band", m(lambda d: d["rows"][0]["values"][0].update(lo=None, hi=None)), "needs 'lo' or 'hi'"),
        ("typed-verdict", m(lambda d: d["rows"][0].update(agrees=True)),
         "'agrees' is true but its values say not reproduced (hip flexion outside the band)"),
        ("typed-verdict-yes", m(lambda d: d["rows"][1].update(agrees=False, explanation="typed")),
         "'agrees' is false but its values say reproduced"),
        ("not-judged-unexplained", m(lambda d: d["rows"][2].update(explanation="")),
         "an outcome that is not judged needs an explanation"),
    ]


@pytest.mark.parametrize("name,doc,message", _mutations(), ids=[x[0] for x in _mutations()])
def test_malformed_fidelity_json_fails_naming_the_field(tree, capsys, name, doc, message):
    (tree / "out" / "demo_a" / "fidelity.json").write_text(json.dumps(doc))
    rc, target = run(tree)
    assert rc == 1
    err = capsys.readouterr().err
    assert "demo_a/fidelity.json" in err and message in err, err
    assert not target.exists()


def test_invalid_json_and_bad_parameter_table_fail(tree, capsys):
    (tree / "out" / "demo_b" / "fidelity.json").write_text('{"experiment": "demo_b",')
    rc, target = run(tree)
    assert rc == 1 and "demo_b/fidelity.json: not valid JSON" in capsys.readouterr().err
    assert not target.exists()
    shutil.copy(FIXTURE / "out" / "demo_b" / "fidelity.json", tree / "out" / "demo_b" / "fidelity.json")
    (tree / "docs" / "bad.md").write_text("# Bad\n\n| a | b |\n|---|---|\n| 1 | 2 |\n")
    rc, target = run(tree)
    assert rc == 1 and "bad.md: no table with the header" in capsys.readouterr().err
    (tree / "docs" / "bad.md").write_text(
        "| quantity | paper | ours | source / reason |\n|---|---|---|---|\n| a | b | c |\n"
    )
    rc, target = run(tree)
    assert rc == 1 and "bad.md: line 3 has 3 cells" in capsys.readouterr().err
    assert not target.exists()


def test_write_validates_before_writing(tmp_path):
    with pytest.raises(fidelity.FidelityError, match="'agrees' must be true, false or null"):
        bad = fidelity.row("x", "s", "p", "m", True, "", kind="input")
        bad["agrees"] = "yes"
        fidelity.write(tmp_path, "exp", None, [bad])
    assert not (tmp_path / "fidelity.json").exists()
    p = fidelity.write(tmp_path, "exp", "Fig. 1", [fidelity.row("x", "s", "p", "m", None, "", kind="input")])
    assert json.loads(p.read_text())["rows"][0]["agrees"] is None
    vals = [fidelity.value("knee", "deg", -38, -31.1, -40, -36)]
    with pytest.raises(fidelity.FidelityError, match="its values say not reproduced"):
        fidelity.write(tmp_path / "o", "exp", None,
                       [fidelity.row("y", "s", "p", "m", True, "e", kind="outcome", reading="r", values=vals)])
    assert fidelity.within(vals) is False and fidelity.within([fidelity.value("k", "", 1, 1.05, 0.9, 1.1)]) is True
    assert fidelity.within([fidelity.value("k", "N", 180, None, 162, 198)]) is False  # not reached


def headline_of(text: str) -> str:
    return re.search(r"\*\*Outcomes reproduced: (\d+) of (\d+)\*\*", text).group(0)


def test_editing_a_verdict_changes_the_count(tree):
    """The headline is derived from the rows: make the steady-state outcome reproduced (its value
    inside its band, its verdict with it) and the count goes from 2 to 3 of 3; make the hand's not
    reproduced and it drops to 1; mark the cooling judged and the denominator grows."""
    path = tree / "out" / "demo_a" / "fidelity.json"
    doc = json.loads(path.read_text())
    _, target = run(tree)
    assert headline_of(target.read_text()) == "**Outcomes reproduced: 2 of 3**"
    doc["rows"][0]["values"][0]["model"] = 47.4
    doc["rows"][0]["agrees"] = True
    path.write_text(json.dumps(doc))
    assert run(tree)[0] == 0
    assert headline_of(target.read_text()) == "**Outcomes reproduced: 3 of 3**"
    b = tree / "out" / "demo_b" / "fidelity.json"
    db = json.loads(b.read_text())
    db["rows"][0]["values"][0]["model"] = 288.0
    db["rows"][0]["agrees"] = False
    b.write_text(json.dumps(db))
    assert run(tree)[0] == 0
    assert headline_of(target.read_text()) == "**Outcomes reproduced: 2 of 3**"
    doc["rows"][2]["agrees"] = False
    path.write_text(json.dumps(doc))
    assert run(tree)[0] == 0
    assert headline_of(target.read_text()) == "**Outcomes reproduced: 2 of 4**"


def test_inputs_and_computations_are_not_counted(tree):
    """Twenty more inputs used as printed and five computations leave the headline alone; they
    are listed apart."""
    path = tree / "out" / "demo_a" / "fidelity.json"
    doc = json.loads(path.read_text())
    for k in range(20):
        doc["rows"].append(fidelity.row(f"table1-row{k}", f"Table I row {k}", "0", "0", True, "", kind="input"))
    for k in range(5):
        doc["rows"].append(fidelity.row(f"calc-{k}", "a computation", "-", "1", None, "why", kind="computation"))
    path.write_text(json.dumps(doc))
    rc, target = run(tree)
    assert rc == 0
    text = target.read_text()
    assert headline_of(text) == "**Outcomes reproduced: 2 of 3**"
    assert "21 inputs (21 used as printed" in text and "6 computations" in text
    outcomes = text.split("## Outcomes")[1].split("\n## ")[0]
    assert "table1-row3" not in outcomes and "calc-1" not in outcomes
    assert "| table1-row3 | input |" in text and "| calc-1 | computation |" in text


EXPERIMENTS = sorted((REPO / "scripts" / "experiments").glob("*.py")) + [REPO / "scripts" / "sma_cooling.py"]


@pytest.mark.parametrize("path", EXPERIMENTS, ids=[p.stem for p in EXPERIMENTS])
def test_no_experiment_types_a_verdict(path):
    """An outcome's verdict is computed from the experiment's numbers: no outcome row built with
    fidelity.row gets True or False as a literal, no call passes agrees=True/False, no row is a
    dict literal (bypassing fidelity.row and its checks), and every row names its kind. (An
    input's "used as printed" may be a fact of the model's structure, e.g. Table II's ankle
    length, which has no place in Table I's chain.)"""
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        name = node.func.attr if isinstance(node.func, ast.Attribute) else getattr(node.func, "id", "")
        for kw in node.keywords:
            if kw.arg == "agrees":
                assert not (isinstance(kw.value, ast.Constant) and isinstance(kw.value.value, bool)), (
                    f"{path.name}:{node.lineno}: a typed verdict agrees={kw.value.value}"
                )
        if name == "row" and isinstance(node.func, ast.Attribute):
            kind = next((kw.value for kw in node.keywords if kw.arg == "kind"), None)
            assert kind is not None, f"{path.name}:{node.lineno}: no kind"
            if len(node.args) >= 5 and not (isinstance(kind, ast.Constant) and kind.value == "input"):
                a = node.args[4]
                assert not (isinstance(a, ast.Constant) and isinstance(a.value, bool)), (
                    f"{path.name}:{node.lineno}: a typed verdict {a.value}"
                )
        # Rows built as dict literals would bypass fidelity.row: none may carry "agrees".
        if isinstance(node, ast.Call) and name == "dict":
            assert not any(kw.arg == "agrees" for kw in node.keywords), f"{path.name}:{node.lineno}"
    for node in ast.walk(tree):
        if isinstance(node, ast.Dict):
            keys = [k.value for k in node.keys if isinstance(k, ast.Constant)]
            assert "agrees" not in keys, f"{path.name}:{node.lineno}: a row as a dict literal (use fidelity.row)"


def test_hand_closing_verdicts_follow_its_numbers():
    """hand_closing's outcome verdicts come from its measurements: the same call with the middle
    finger closing further and the five fingers alike turns those outcomes reproduced."""
    from stamas.experiments import hand_closing as hc

    par = {f"glove_stiffness[{j}]": k for j, k in zip(hc.MIDDLE, [6.4, 5.2, 3.2, 2.8])}
    par |= {f"q_relaxed[{j}]": x for j, x in zip(hc.MIDDLE, [0.0, 0.2443, 0.3491, 0.3491])}
    par |= {"q_upper[11]": 1.483, "q_upper[12]": 2.017, "tendon.bearing_height": 0.012}
    lock = {"lock_force": 185.0, "pip_max_deg": 116.3, "before_limit": False, "fall_deg": 0.0}
    bearings = [{"bearing_height_mm": 12.0, "pip3_max_deg": 116.3, "pip3_lock_force_N": 185.0,
                 "pip3_locks_before_limit": False}]
    frac = {"MCP3.2": 0.67, "PIP3": 0.98, "DIP3": 0.80}
    change = {"MCP3.2": 14.9, "PIP3": 2.9, "DIP3": 8.3}
    passive = {"thumb": 175.0, "index": 291.0, "middle": 392.0, "ring": 336.0, "little": 586.0}

    def verdicts(**kw):
        args = dict(closure_180=0.80, closure_end=0.95, force_90=288.0, frac=frac, change=change, lock=lock,
                    bearings=bearings, passive=passive, par=par, first_limit={"PIP3": 189.0}) | kw
        rows = hc.fidelity_rows(**args)
        fidelity.validate({"experiment": "hand_closing", "figure": None, "rows": rows}, "hand_closing")
        return {r["id"]: r["agrees"] for r in rows if r["kind"] == "outcome"}

    before = verdicts()
    assert before == {"nearly-closed-180N": False, "no-change-above-180N": False, "pip-falls-fig12": False,
                      "bearing-distance-locks-pip": False, "fingers-similar": False}
    after = verdicts(
        closure_180=0.9, force_90=175.0, change={"MCP3.2": 1.0, "PIP3": -1.0, "DIP3": 0.5},
        lock=lock | {"pip_max_deg": 110.0, "before_limit": True, "fall_deg": 2.0},
        passive={k: 180.0 + 10 * i for i, k in enumerate(passive)},
    )
    assert all(after.values()), after


def test_checked_in_fidelity_md_counts_its_own_rows():
    """The committed page's headline is the count of its outcome table's verdicts, and its figure is
    committed beside it."""
    text = (REPO / "docs" / "fidelity.md").read_text()
    outcomes = text.split("\n## Outcomes\n")[1].split("\n## ")[0]
    verdicts = [ln.split(" | ")[6] for ln in outcomes.splitlines() if ln.startswith("| ") and " | " in ln][1:]
    n_yes, n_no = verdicts.count("yes"), verdicts.count("**no**")
    assert n_yes + n_no >= 10, verdicts
    assert f"**Outcomes reproduced: {n_yes} of {n_yes + n_no}**" in text
    assert "(fidelity.png)" in text and (REPO / "docs" / "fidelity.png").stat().st_size > 10_000


def test_checked_in_fidelity_md_names_its_command():
    text = (REPO / "docs" / "fidelity.md").read_text()
    assert fidelity.COMMAND in text.splitlines()[2]
    assert text.startswith("# Fidelity")


def test_checked_in_fidelity_md_opens_with_the_picture_of_all_outcomes():
    text = (REPO / "docs" / "fidelity.md").read_text()
    first = text[text.index("!["):].split(")")[0]
    assert first.endswith("(fidelity.png"), first
    assert text.index("![") < text.index("\n## ")


def test_a_figures_verdict_is_the_ledgers():
    """A figure's title says "agrees" or "differs" as the row's verdict does, with the size of
    the difference of the values that decide it, computed from the row's values."""
    paper_pose = [fidelity.value("knee", "deg", -38, -31.1, -40, -36), fidelity.value("hip", "deg", 47, 47.5, 45, 49)]
    rows = [
        fidelity.row("pose", "s", "p", "m", fidelity.within(paper_pose), "e", kind="outcome", values=paper_pose),
        fidelity.row("slow", "s", "p", "m", True, "e", kind="outcome",
                     values=[fidelity.value("time to half", "s", None, 4.57, 0.5, None)]),
        fidelity.row("setup", "s", "p", "m", True, "e", kind="input"),
    ]
    text = fidelity.verdict(rows, ["pose", "slow"])
    assert text.splitlines()[0] == "pose differs: knee +6.9 deg (+18 %)"
    assert "hip" not in text  # inside its band: not what the verdict rests on
    assert text.splitlines()[1] == "slow agrees: time to half 4.57 s (band >= 0.5 s)"
    assert fidelity.outcome_value(rows, "pose", "hip")["paper"] == 47
    with pytest.raises(KeyError, match="setup"):
        fidelity.verdict(rows, ["setup"])
    rows[0]["values"][0]["model"] = -38.5
    rows[0]["agrees"] = fidelity.within(rows[0]["values"])
    assert fidelity.verdict(rows, ["pose"]) == "pose agrees: knee -0.5 deg (-1 %); hip +0.5 deg (+1 %)"


def test_a_figure_whose_texts_collide_is_refused(tmp_path):
    """save_figure refuses labels drawn over each other (say "40 N" over "knee ramp"), and
    writes the titles into the PNG, where the experiments' tests read their verdicts."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1], label="a line")
    ax.annotate("40 N", (0.5, 0.5))
    ax.annotate("knee ramp", (0.51, 0.5))
    with pytest.raises(ValueError, match="'40 N' and 'knee ramp' overlap"):
        fidelity.save_figure(fig, tmp_path / "x.png")
    assert not (tmp_path / "x.png").exists()
    ax.texts[1].set_position((0.5, 0.1))
    ax.legend(loc="upper left")
    ax.set_title("fig differs: knee +6.9 deg")
    fidelity.save_figure(fig, tmp_path / "x.png")
    assert fidelity.figure_title(tmp_path / "x.png") == "fig differs: knee +6.9 deg"
    ax.legend(loc="center")  # the legend over a label is a collision too
    with pytest.raises(ValueError, match="legend: a line"):
        fidelity.save_figure(fig, tmp_path / "y.png")
    plt.close(fig)
