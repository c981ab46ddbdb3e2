"""The project's Python is one installed package (pyproject.toml, docs/setup.md): imported by
name from this clone, with no import path set by hand, no module reaching into another's
private names, and the package never importing the tests."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "scripts"


def python_files() -> list[Path]:
    """Every tracked Python file, and the Python scripts without a .py suffix."""
    out = subprocess.run(["git", "ls-files", "*.py"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    files = [ROOT / f for f in out.split()]
    files += [p for p in (ROOT / "scripts").iterdir() if p.is_file() and p.read_bytes()[:40].startswith(b"#!/usr/bin/env python")]
    return files


def test_the_venv_imports_the_package_from_this_clone():
    r = subprocess.run(
        [sys.executable, "-c", "import stamas, stamas_viewer, stamas_live; print(stamas.__file__, stamas_viewer.__file__, stamas_live.__file__)"],
        cwd="/", capture_output=True, text=True, timeout=60,
    )
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == [str(PACKAGE / "__init__.py"), str(ROOT / "viewer" / "stamas_viewer.py"), str(ROOT / "viewer" / "stamas_live.py")]


def test_no_file_sets_the_import_path():
    edits = re.compile(r"\bsys\.path\s*(\.\s*(insert|append|extend|remove)\b|\[[^\]]*\]\s*=|\s*[+]?=)")
    found = [f"{p.relative_to(ROOT)}:{i}" for p in python_files() for i, line in enumerate(p.read_text().splitlines(), 1)
             if edits.search(line)]
    assert not found, f"import path set by hand (install the package instead, docs/setup.md): {found}"


def test_every_folder_of_the_package_is_declared():
    """A folder of scripts/ with Python modules is a package that pyproject.toml lists (else
    its modules are not installed); but scripts/lib, whose use_venv.py runs before the
    project's venv does (under a python3 without the package) and is loaded by its path."""
    declared = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    folders = {p.parent for p in PACKAGE.rglob("*.py")} - {PACKAGE / "lib"}
    need = {"stamas" + "".join(f".{part}" for part in d.relative_to(PACKAGE).parts) for d in folders}
    assert need == declared, f"pyproject.toml's packages: missing {need - declared}, extra {declared - need}"


def _imports(path: Path):
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            yield node.module or "", [a.name for a in node.names], node.level
        elif isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, [], 0


def test_the_package_never_imports_the_tests():
    bad = []
    for p in PACKAGE.rglob("*.py"):
        for module, _, level in _imports(p):
            if level == 0 and (module.split(".")[0] == "support" or module.startswith("test_") or module.startswith("tests")):
                bad.append(f"{p.relative_to(ROOT)}: {module}")
    assert not bad, bad


def test_no_module_imports_another_modules_private_names():
    bad = []
    for p in python_files():
        for module, names, level in _imports(p):
            if not (level > 0 or module.split(".")[0] in ("stamas", "support") or module.startswith("test_")):
                continue  # the standard library's and other packages' own business
            bad += [f"{p.relative_to(ROOT)}: from {module} import {n}" for n in names if n.startswith("_")]
    assert not bad, bad


def test_no_test_file_imports_another():
    """What test files share lives in tests/support/, not in a test file that others import."""
    bad = [f"{p.name}: {module}" for p in (ROOT / "tests").glob("test_*.py")
           for module, _, level in _imports(p) if level == 0 and module.split(".")[0].startswith("test_")]
    assert not bad, bad


def _module_aliases(tree: ast.AST) -> set[str]:
    """The names a file binds to modules of the package (``from stamas.sweeplib import
    native``, ``import stamas.masters.fmi2c as fmi2c``): a name imported from a package is a
    module when the package has a file or folder of that name."""
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.asname for a in node.names if a.name.startswith("stamas.") and a.asname}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").split(".")[0] == "stamas":
            folder = PACKAGE.joinpath(*node.module.split(".")[1:])
            names |= {a.asname or a.name for a in node.names
                      if (folder / f"{a.name}.py").is_file() or (folder / a.name).is_dir()}
    return names


def _private_uses(source: str) -> list[tuple[int, str]]:
    """(line, ``module._name``) of every use of a package module's private name in ``source``."""
    tree = ast.parse(source)
    modules = _module_aliases(tree)
    return sorted((n.lineno, f"{n.value.id}.{n.attr}") for n in ast.walk(tree)
            if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name) and n.value.id in modules
            and n.attr.startswith("_") and not n.attr.startswith("__"))


def test_no_test_reaches_into_a_modules_private_names():
    """A test checks a module through what the module offers (its public functions), not
    ``native._claimed_cpu``: what a test needs is part of the module's contract and public."""
    bad = [f"{p.relative_to(ROOT)}:{line}: {name}" for p in sorted((ROOT / "tests").rglob("*.py"))
           for line, name in _private_uses(p.read_text())]
    assert not bad, bad


def test_the_private_names_check_sees_one():
    source = "from stamas.sweeplib import native, population\nimport stamas.masters.fmi2c as c\n" \
             "native._claimed_cpu({0})\nc._UNESCAPED_PERCENT\nnative.pin_cpu({0})\nnative.__name__\n"
    assert _private_uses(source) == [(3, "native._claimed_cpu"), (4, "c._UNESCAPED_PERCENT")]
