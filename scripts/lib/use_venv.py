"""Makes a Python entry point run under the project's Python whatever `python3` started it.

A script that is run directly (`scripts/view`, shebang `#!/usr/bin/env python3`) or as
`/usr/bin/python3 viewer/examples/run_fmu.py` calls :func:`reexec` first, before importing anything
outside the standard library: unless it already runs under the interpreter that
`scripts/lib/venv-python` names (the repository's `.venv`, made when missing or incomplete, or
`$PYTHON`), it replaces itself with that interpreter running the same file with the same
arguments; so `.venv/bin/python FILE` of an incomplete `.venv` makes it and runs in the new one.
Standard library only.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
_GUARD = "STAMAS_FMU_REEXEC"


def _same_interpreter(py: str) -> bool:
    """Whether `py` is the running interpreter: the same prefix (a venv's interpreter is a symbolic
    link to the base interpreter, so the resolved executables would compare equal)."""
    try:
        return Path(py).parent.parent.resolve() == Path(sys.prefix).resolve()
    except OSError:
        return False


def _venv_id() -> tuple[int, int] | None:
    """Which venv this process runs in (its pyvenv.cfg's device and inode; None outside one):
    a venv made again in its place has another."""
    try:
        st = os.stat(Path(sys.prefix) / "pyvenv.cfg")
    except OSError:
        return None
    return st.st_dev, st.st_ino


def reexec(script: str) -> None:
    """Re-executes `script` under the project's Python unless it runs there already."""
    if os.environ.pop(_GUARD, None) == "1":
        return  # started by reexec below; children of this process decide for themselves
    before = _venv_id()
    try:
        py = subprocess.run(
            [str(ROOT / "scripts" / "lib" / "venv-python")], stdout=subprocess.PIPE, check=True, text=True
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError) as e:
        sys.exit(f"{Path(script).name}: no project Python ({e}); run scripts/test or scripts/demo once, or set PYTHON")
    py = shutil.which(py) or py
    # The same interpreter returns, unless venv-python has just made its venv again (it was
    # incomplete): this process's import paths were set up from the old one.
    if _same_interpreter(py) and _venv_id() == before:
        return
    os.environ[_GUARD] = "1"
    try:
        os.execv(py, [py, script, *sys.argv[1:]])
    except OSError as e:
        sys.exit(f"{Path(script).name}: cannot run {py}: {e}")
