"""Every script runs from a plain shell (issue 17, item 1).

Each script is started the way the docs show it, with an environment a new user's shell has:
no activated venv (``VIRTUAL_ENV``, ``PYTHON`` and ``PYTHONPATH`` unset, no ``.venv/bin`` on
``PATH``) and the system's ``python3`` (which has no fmpy, numpy or websockets) first on
``PATH``. Each must find the project's Python itself (``scripts/lib/venv-python``).
"""

from __future__ import annotations

import os
import socket
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
VENV = ROOT / ".venv"


def plain_env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHON", "PYTHONPATH", "PYTHONHOME")}
    venv_bins = {str(VENV / "bin"), str(VENV.resolve() / "bin"), str(Path(sys.prefix) / "bin")}
    rest = [d for d in env.get("PATH", "").split(os.pathsep) if d and d not in venv_bins]
    env["PATH"] = os.pathsep.join(["/usr/bin", "/bin", *rest])
    return env


def run(args, timeout=120, **kw) -> subprocess.CompletedProcess:
    return subprocess.run(
        [str(a) for a in args], cwd=ROOT, env=plain_env(), capture_output=True, text=True, timeout=timeout, **kw
    )


def test_the_plain_shell_has_no_project_packages():
    """The premise: the python3 a plain shell finds cannot run the scripts by itself."""
    r = run(["python3", "-c", "import fmpy"])
    if r.returncode == 0:
        pytest.skip("this machine's system python3 has fmpy: a plain shell cannot show the fault here")
    assert "No module named 'fmpy'" in r.stderr


@pytest.mark.parametrize(
    "script, expect",
    [
        ("scripts/view", "scripts/view"),
        ("scripts/bench-dynamics", "--pinocchio-only"),
        ("scripts/bench-leg", "--instructions"),
        ("scripts/bench-instantiate", "40 Leg doSteps"),
        ("scripts/bench-hand", "Usage: scripts/bench-hand"),
        ("scripts/sweep", "usage: scripts/sweep"),
        ("scripts/demo", "scripts/experiments"),
        ("scripts/test", "everything CI runs"),
        ("scripts/harden", "BUDGET_SECONDS"),
        ("viewer/examples/run_fmu.py", "--live PORT"),
        ("scripts/lib/venv-python", None),
    ],
)
def test_every_script_answers_help_from_a_plain_shell(script, expect):
    if expect is None:  # venv-python takes no options: it prints the interpreter
        r = run([ROOT / script])
        assert r.returncode == 0, r.stderr
        assert Path(r.stdout.strip()).parent.parent.resolve() == VENV.resolve(), r.stdout
        return
    r = run([ROOT / script, "--help"])
    assert r.returncode == 0, f"{script} --help: exit {r.returncode}\n{r.stdout}\n{r.stderr}"
    assert expect in r.stdout, r.stdout


def test_every_executable_script_is_in_the_list_above():
    listed = {"view", "bench-dynamics", "bench-leg", "bench-instantiate", "bench-hand", "sweep", "demo", "test", "harden"}
    executables = {p.name for p in (ROOT / "scripts").iterdir() if p.is_file() and os.access(p, os.X_OK)}
    assert executables == listed, f"new or removed scripts: {executables ^ listed}: add a --help test"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_view_live_runs_from_a_plain_shell():
    """`scripts/view --live PORT` as docs/viewer.md shows it (it needs websockets)."""
    port = free_port()
    r = run([ROOT / "scripts/view", "--live", port, "--duration", "1"], timeout=60)
    assert r.returncode == 0, r.stderr
    assert "websockets" not in r.stderr, r.stderr
    assert f"live viewer: http://127.0.0.1:{port}/" in r.stdout, r.stdout


@pytest.mark.parametrize("how", ["python3", "direct", "venv"])
def test_run_fmu_example_runs_from_a_plain_shell(how, fmu_path, tmp_path):
    """viewer/examples/run_fmu.py started with the system python3, as an executable, and with
    the venv's python (docs/viewer.md shows the last two): a short real run writes its CSV."""
    leg = fmu_path("Leg")
    out = tmp_path / "run.csv"
    cmd = {"python3": ["python3", "viewer/examples/run_fmu.py"], "direct": ["viewer/examples/run_fmu.py"],
           "venv": [".venv/bin/python", "viewer/examples/run_fmu.py"]}[how]
    r = run([*cmd, leg, "--csv", out, "--stop", "0.05", "--step", "0.01", "--input", "band_force_command=10"])
    assert r.returncode == 0, r.stderr
    assert f"wrote 6 rows to {out}" in r.stdout, r.stdout
    header = out.read_text().splitlines()[0].split(",")
    assert header[:2] == ["time", "band_force_command"] and "q[4]" in header


def test_bench_dynamics_pinocchio_half_runs_from_a_plain_shell():
    """The Pinocchio half of scripts/bench-dynamics (numpy, pin) with a plain shell's python3
    first on PATH: a short run (100 calls per sample) checks Pinocchio against limb and prints
    its table."""
    r = run([ROOT / "scripts/bench-dynamics", "--pinocchio-only", "--calls", "100"], timeout=600)
    assert r.returncode == 0, r.stderr
    assert "No module named" not in r.stderr, r.stderr
    assert "leg RNEA (pin.rnea)" in r.stdout and "hand poses + all Jacobians" in r.stdout, r.stdout


def test_venv_python_says_how_when_it_cannot_make_the_venv(tmp_path):
    """Without .venv and without a way to make it (a copy of the script beside no
    requirements file), the helper fails with a message naming what to do."""
    lib = tmp_path / "scripts" / "lib"
    lib.mkdir(parents=True)
    for f in ("venv-python", "setup.sh", "as_root.sh"):
        (lib / f).write_bytes((ROOT / "scripts" / "lib" / f).read_bytes())
    (lib / "venv-python").chmod(0o755)
    r = subprocess.run([str(lib / "venv-python")], env=plain_env(), capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert r.stdout == ""
    assert "run scripts/test or scripts/demo once" in r.stderr and "set PYTHON" in r.stderr, r.stderr
