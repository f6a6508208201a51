"""The direction of imports (``[tool.importlinter]`` in pyproject.toml) holds, and the check
would catch a forbidden import."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
LINT = Path(sys.executable).with_name("lint-imports")

pytestmark = pytest.mark.unit


def _lint(cwd: Path, pythonpath: Path | None = None) -> subprocess.CompletedProcess:
    env = None if pythonpath is None else {**os.environ, "PYTHONPATH": str(pythonpath)}
    return subprocess.run([str(LINT), "--no-logo", "--no-cache"], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=300)


def _packages() -> dict[str, Path]:
    """Each root package of the contracts -> its folder in this tree."""
    roots = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["importlinter"][
        "root_packages"]
    found = {}
    for name in roots:
        hits = [p for p in REPO.glob(f"**/{name}/__init__.py") if ".venv" not in p.parts
                and "node_modules" not in p.parts]
        assert len(hits) == 1, (name, hits)
        found[name] = hits[0].parent
    return found


def test_the_import_contracts_hold():
    out = _lint(REPO)
    assert out.returncode == 0, out.stdout[-4000:] + out.stderr[-2000:]
    assert "broken" not in out.stdout.lower().replace("0 broken", "")


@pytest.mark.parametrize(("module", "line", "contract"), [
    ("delta_core/__init__.py", "import services.jobs", "the recording format at the bottom"),
    ("services/api/app.py", "import services.worker.tasks", "gateway does not import"),
    ("delta_client/__init__.py", "import jax", "stay light"),
])
def test_a_forbidden_import_breaks_a_contract(tmp_path, module, line, contract):
    """Copy the sources (Python files only), add one forbidden import, and the check fails
    naming the contract."""
    for name, folder in _packages().items():
        shutil.copytree(folder, tmp_path / name, ignore=shutil.ignore_patterns(
            "__pycache__", "data", "dashboard", "*.npz", "*.png"))
    shutil.copy(REPO / "pyproject.toml", tmp_path / "pyproject.toml")
    assert _lint(tmp_path, tmp_path).returncode == 0, "the copy must pass before the change"
    target = tmp_path / module
    target.write_text(target.read_text() + f"\n{line}  # noqa\n")
    out = _lint(tmp_path, tmp_path)
    assert out.returncode != 0
    assert contract in " ".join(out.stdout.split()), out.stdout[-3000:]
