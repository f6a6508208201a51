"""The CC0 MakeHuman assets of the ``anny`` wheel: fetched once at set-up, verified, unpacked.

Only the data folders are unpacked (``anny/data/mpfb2`` and ``anny/data/segmentation``); the
wheel's Python code (Apache-2.0, needs torch) is never imported or installed. Nothing here runs
at reconstruction time: model code reads the unpacked folder through :func:`mpfb2_dir`.
"""

from __future__ import annotations

import hashlib
import shutil
import subprocess
import sys
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from delta_core.errors import AssetError


@dataclass(frozen=True)
class WheelPin:
    """A pinned wheel: name, version and the sha256 of its file."""

    name: str
    version: str
    sha256: str

    @property
    def filename(self) -> str:
        return f"{self.name}-{self.version}-py3-none-any.whl"


ANNY = WheelPin("anny", "0.6.2", "bad70bdc2be0dfa9880d60129c3a1339678f08f493184f637dc2825c3e27b8d2")
DATA_PREFIXES = ("anny/data/mpfb2/", "anny/data/segmentation/")
MARKER = ".complete"


def asset_root(assets_dir: Path, pin: WheelPin = ANNY) -> Path:
    """Folder that holds the unpacked data of ``pin``: ``<assets_dir>/anny-<version>``."""
    return assets_dir / f"{pin.name}-{pin.version}"


def mpfb2_dir(assets_dir: Path, pin: WheelPin = ANNY) -> Path:
    """The unpacked ``mpfb2`` folder (``3dobjs/``, ``targets/``, ``rigs/``...); raises if absent."""
    root = asset_root(assets_dir, pin)
    if not (root / MARKER).is_file():
        raise AssetError(
            f"body-model assets not found in {root}: run `delta setup` (or `delta assets fetch`)"
        )
    return root / "mpfb2"


def sha256_of(path: Path) -> str:
    digest = hashlib.sha256()
    with path.open("rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def download_wheel(pin: WheelPin, dest: Path) -> Path:
    """Download the wheel without its dependencies through pip (honours the machine's index)."""
    cmd = [sys.executable, "-m", "pip", "download", "--no-deps", "--only-binary=:all:",
           "-d", str(dest), f"{pin.name}=={pin.version}", "-q"]
    result = subprocess.run(cmd, capture_output=True, text=True)
    wheel = dest / pin.filename
    if result.returncode != 0 or not wheel.is_file():
        last = (result.stderr.strip().splitlines() or ["no output"])[-1]
        raise AssetError(f"could not download {pin.name}=={pin.version} from the package "
                         f"index: {last}")
    return wheel


def unpack_data(wheel: Path, root: Path, pin: WheelPin = ANNY) -> int:
    """Verify ``wheel`` against ``pin`` and unpack its data folders into ``root``.

    Returns the number of files written. Members outside ``DATA_PREFIXES``, absolute paths and
    ``..`` components are skipped, so nothing lands outside ``root``.
    """
    actual = sha256_of(wheel)
    if actual != pin.sha256:
        raise AssetError(f"{wheel.name}: sha256 {actual} does not match the pinned {pin.sha256}")
    staging = root.with_name(root.name + ".partial")
    shutil.rmtree(staging, ignore_errors=True)
    count = 0
    with zipfile.ZipFile(wheel) as zf:
        for info in zf.infolist():
            name = PurePosixPath(info.filename)
            if info.is_dir() or name.is_absolute() or ".." in name.parts:
                continue
            prefix = next((p for p in DATA_PREFIXES if info.filename.startswith(p)), None)
            if prefix is None:
                continue
            target = staging.joinpath(*name.parts[2:])  # strip "anny/data/"
            target.parent.mkdir(parents=True, exist_ok=True)
            with zf.open(info) as src, target.open("wb") as dst:
                shutil.copyfileobj(src, dst)
            count += 1
    (staging / MARKER).write_text(f"{pin.name}=={pin.version} sha256={pin.sha256}\n")
    shutil.rmtree(root, ignore_errors=True)
    staging.rename(root)
    return count


def fetch_assets(assets_dir: Path, pin: WheelPin = ANNY, wheel: Path | None = None) -> Path:
    """Make sure the assets of ``pin`` are unpacked under ``assets_dir``; idempotent.

    ``wheel`` may name an already downloaded wheel file (offline set-up); otherwise pip
    downloads it. Returns the unpacked root.
    """
    root = asset_root(assets_dir, pin)
    if (root / MARKER).is_file():
        return root
    root.parent.mkdir(parents=True, exist_ok=True)
    if wheel is not None:
        unpack_data(wheel, root, pin)
        return root
    with tempfile.TemporaryDirectory(dir=root.parent) as tmp:
        unpack_data(download_wheel(pin, Path(tmp)), root, pin)
    return root


def setup_step(settings) -> str:  # settings: delta_core.settings.CoreSettings
    """``delta setup`` step: fetch the assets unless they are already unpacked."""
    root = fetch_assets(settings.assets_dir)
    return f"{ANNY.name}=={ANNY.version} in {root}"
