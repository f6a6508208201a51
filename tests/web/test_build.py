"""The committed dashboard build (``services/api/dashboard/``) is what ``web/`` builds now."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from services.api.routes.dashboard import DASHBOARD_DIR

pytestmark = pytest.mark.unit

WEB = Path(__file__).resolve().parents[2] / "web"


def test_committed_build_matches_the_sources(tmp_path):
    node = shutil.which("node")
    if node is None:
        pytest.skip("node is not installed: the dashboard cannot be built")
    if not (WEB / "node_modules" / "esbuild").is_dir():
        pytest.fail(f"the dashboard's build tools are not installed: run `npm ci` in {WEB} "
                    "(`bash deploy/setup.sh test` does)")
    subprocess.run([node, str(WEB / "build.mjs"), str(tmp_path)], check=True, timeout=120)
    built = sorted(p.name for p in tmp_path.iterdir())
    assert built == sorted(p.name for p in DASHBOARD_DIR.iterdir())
    stale = [n for n in built if (tmp_path / n).read_bytes() != (DASHBOARD_DIR / n).read_bytes()]
    assert not stale, f"rebuild the dashboard (`npm run build` in web/): {stale} differ"
    assert b"https://" not in (tmp_path / "index.html").read_bytes()  # nothing from a CDN
