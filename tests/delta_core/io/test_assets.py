import hashlib
import zipfile
from dataclasses import replace

import pytest

from delta_core.errors import AssetError
from delta_core.io.assets import ANNY, MARKER, fetch_assets, mpfb2_dir, unpack_data

pytestmark = pytest.mark.unit


def make_wheel(path):
    with zipfile.ZipFile(path, "w") as zf:
        zf.writestr("anny/__init__.py", "import torch\n")
        zf.writestr("anny/data/mpfb2/3dobjs/base.obj", "v 0 0 0\n")
        zf.writestr("anny/data/segmentation/uv_layout.png", b"png")
        zf.writestr("anny/data/mpfb2/../../../escape.txt", "x")
    return path, hashlib.sha256(path.read_bytes()).hexdigest()


def test_unpacks_only_data_and_never_escapes(tmp_path):
    wheel, digest = make_wheel(tmp_path / "anny.whl")
    pin = replace(ANNY, sha256=digest)
    root = fetch_assets(tmp_path / "assets", pin, wheel=wheel)
    assert (root / "mpfb2/3dobjs/base.obj").read_text() == "v 0 0 0\n"
    assert (root / "segmentation/uv_layout.png").is_file()
    assert (root / MARKER).is_file()
    assert not (root / "__init__.py").exists()
    assert not list(tmp_path.rglob("escape.txt"))
    assert mpfb2_dir(tmp_path / "assets", pin) == root / "mpfb2"


def test_refuses_wrong_hash_and_leaves_nothing(tmp_path):
    wheel, _ = make_wheel(tmp_path / "anny.whl")
    with pytest.raises(AssetError, match="does not match the pinned"):
        unpack_data(wheel, tmp_path / "assets" / "anny", ANNY)
    with pytest.raises(AssetError, match="delta setup"):
        mpfb2_dir(tmp_path / "assets")
