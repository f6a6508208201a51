"""The ``web`` preset and the VRM in three.js: examples/three-web-preset/ loads a GLB with
meshopt geometry and KTX2 textures (GLTFLoader, MeshoptDecoder, KTX2Loader) and a ``.vrm``
(three-vrm's VRMLoaderPlugin), from web/node_modules, in headless chromium. Skips without
chromium, playwright or ``npm ci`` in web/."""

from __future__ import annotations

import functools
import threading
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import numpy as np
import pytest

from delta_core.export.avatar import export_avatar
from delta_core.export.vrm import human_bones

pytestmark = pytest.mark.slow

REPO = Path(__file__).resolve().parents[3]
CHROMIUM = Path("/usr/bin/chromium")
THREE = REPO / "web" / "node_modules" / "three"
PAGE = "examples/three-web-preset/index.html"


class _Handler(SimpleHTTPRequestHandler):
    """The repository's files, and ``/avatar.glb`` from the test's folder."""

    def __init__(self, *args, glb: Path, **kwargs):
        self.glb = glb
        super().__init__(*args, directory=str(REPO), **kwargs)

    def translate_path(self, path: str) -> str:
        return str(self.glb) if path.split("?")[0] == "/avatar.glb" else super().translate_path(
            path)

    def log_message(self, *args) -> None:  # quiet
        pass


def load_in_three(path: Path) -> tuple[dict, list[str]]:
    """``window.avatarLoaded`` of the example page showing ``path``, and the page's errors."""
    playwright = pytest.importorskip("playwright.sync_api")
    server = ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_Handler, glb=path))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    errors: list[str] = []
    try:
        with playwright.sync_playwright() as p:
            browser = p.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=[
                "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"])
            page = browser.new_page()
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(f"http://127.0.0.1:{server.server_port}/{PAGE}?src=/avatar.glb")
            page.wait_for_function("window.avatarLoaded !== undefined", timeout=60_000)
            loaded = page.evaluate("window.avatarLoaded")
            browser.close()
    finally:
        server.shutdown()
        server.server_close()
    return loaded, errors


needs_three = pytest.mark.skipif(not (CHROMIUM.is_file() and THREE.is_dir()),
                                 reason="chromium, or three (npm ci in web/), is missing")


@needs_three
def test_three_loads_the_web_preset_with_its_animation(female_model, tilted_walk, tmp_path):
    avatar = tilted_walk(female_model)
    rng = np.random.default_rng(3)
    avatar = type(avatar)(**{**avatar.__dict__,
                             "texture": rng.integers(0, 256, (256, 256, 3), dtype=np.uint8)})
    glb = tmp_path / "avatar.glb"
    glb.write_bytes(export_avatar(female_model, avatar, preset="web", animation=True, lod=2))
    loaded, errors = load_in_three(glb)
    assert "error" not in loaded, loaded
    assert not errors, errors
    assert loaded["bones"] == len(female_model.joint_names)
    assert loaded["textures"] == 1 and loaded["animations"] == 1
    assert loaded["vertices"] > 1000
    assert loaded["minY"] == pytest.approx(0.0, abs=0.02) and 1.2 < loaded["maxY"] < 2.2
    assert "vrm" not in loaded


@needs_three
@pytest.mark.skipif(not (THREE.parent / "@pixiv" / "three-vrm").is_dir(),
                    reason="three-vrm is not installed: npm ci in web/")
def test_three_vrm_reads_the_vrm_humanoid_and_meta(female_model, tilted_walk, tmp_path):
    vrm = tmp_path / "avatar.vrm"
    vrm.write_bytes(export_avatar(female_model, tilted_walk(female_model), "vrm", lod=2,
                                  vrm_meta={"name": "Ada", "authors": "Ada L, Delta"}))
    loaded, errors = load_in_three(vrm)
    assert "error" not in loaded and not errors, (loaded, errors)
    assert loaded["vrm"]["metaVersion"] == "1"
    assert (loaded["vrm"]["name"], loaded["vrm"]["authors"]) == ("Ada", ["Ada L", "Delta"])
    assert set(loaded["vrm"]["humanBones"]) == set(human_bones(female_model.joint_names))
    assert loaded["minY"] == pytest.approx(0.0, abs=0.02)
