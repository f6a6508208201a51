"""The Delta model file: one ``.npz`` per sex with a JSON header, written deterministically.

Layout: ``header.json`` (format version, source wheel and hash, build figures) and one ``.npy``
member per array (``fine/template``, ``coarse/shape_dirs``, ``pose_prior/mean``, ...). Members
carry a fixed timestamp, so the same seed gives the same bytes.
"""

from __future__ import annotations

import io
import json
import zipfile
from dataclasses import fields
from importlib import resources
from pathlib import Path

import numpy as np

from delta_core.errors import AssetError

FORMAT_VERSION = 1
SEXES = ("female", "male")
POSE_PRIOR_FILE = "pose_prior_cmu.npz"
_EPOCH = (1980, 1, 1, 0, 0, 0)
_ARRAY_GROUPS = ("fine", "coarse", "pose_prior")


def model_path(models_dir: Path, sex: str) -> Path:
    """``<models_dir>/delta-<sex>-v<FORMAT_VERSION>.npz``."""
    return models_dir / f"delta-{sex}-v{FORMAT_VERSION}.npz"


def _arrays_of(model) -> dict[str, np.ndarray]:
    out = {}
    for f in fields(model):
        value = getattr(model, f.name)
        if f.name in _ARRAY_GROUPS:
            for g in fields(value):
                if not g.metadata.get("static") and getattr(value, g.name) is not None:
                    out[f"{f.name}/{g.name}"] = np.asarray(getattr(value, g.name))
        elif not f.metadata.get("static") and value is not None:
            out[f.name] = np.asarray(value)
    return out


def save_model(model, path: Path, source: dict) -> Path:
    """Write ``model`` (a :class:`~delta_core.model.DeltaModel`) to ``path``; ``source`` (wheel
    name, version, sha256) goes into the header. Same model -> same bytes."""
    header = {
        "format": "delta-model", "format_version": FORMAT_VERSION, "sex": model.sex,
        "joint_names": list(model.joint_names), "parents": list(model.fine.parents),
        "pose_prior_joint_index": list(model.pose_prior.joint_index),
        "source": source, "meta": dict(model.meta),
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".partial")
    with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        zf.writestr(zipfile.ZipInfo("header.json", _EPOCH),
                    json.dumps(header, indent=1, sort_keys=True), zipfile.ZIP_DEFLATED)
        for name, arr in sorted(_arrays_of(model).items()):
            buf = io.BytesIO()
            np.lib.format.write_array(buf, np.ascontiguousarray(arr), allow_pickle=False)
            zf.writestr(zipfile.ZipInfo(f"{name}.npy", _EPOCH), buf.getvalue(),
                        zipfile.ZIP_DEFLATED)
    tmp.replace(path)
    return path


def read_header(path: Path) -> dict:
    """The JSON header of a model file."""
    try:
        with zipfile.ZipFile(path) as zf:
            return json.loads(zf.read("header.json"))
    except (OSError, KeyError, zipfile.BadZipFile, json.JSONDecodeError) as exc:
        raise AssetError(f"model file {path} is unreadable ({exc}): rebuild it with "
                         "`delta model build`") from exc


def read_model_file(path: Path):
    """Load a model file into a :class:`~delta_core.model.DeltaModel` of ``jnp`` arrays."""
    import jax.numpy as jnp

    from delta_core.model.body import (
        BodyModel,
        DeltaModel,
        PosePrior,
        StaticDict,
        with_sparse_weights,
    )

    header = read_header(path)
    if header.get("format_version") != FORMAT_VERSION:
        raise AssetError(f"model file {path} has format {header.get('format_version')}, "
                         f"expected {FORMAT_VERSION}: run `delta model build --force`")
    with zipfile.ZipFile(path) as zf:
        arrays = {n[:-4]: np.lib.format.read_array(io.BytesIO(zf.read(n)), allow_pickle=False)
                  for n in zf.namelist() if n.endswith(".npy")}

    def take(prefix: str) -> dict:
        return {k.split("/", 1)[1]: jnp.asarray(v) for k, v in arrays.items()
                if k.startswith(prefix + "/")}

    parents = tuple(header["parents"])
    return DeltaModel(
        fine=with_sparse_weights(BodyModel(**take("fine"), parents=parents)),
        coarse=with_sparse_weights(BodyModel(**take("coarse"), parents=parents)),
        coarse_idx=jnp.asarray(arrays["coarse_idx"]),
        coarse_bary=jnp.asarray(arrays["coarse_bary"]),
        uvs=jnp.asarray(arrays["uvs"]), uv_faces=jnp.asarray(arrays["uv_faces"]),
        head_mask=jnp.asarray(arrays["head_mask"]),
        pose_prior=PosePrior(**take("pose_prior"),
                             joint_index=tuple(header["pose_prior_joint_index"])),
        sex=header["sex"], joint_names=tuple(header["joint_names"]),
        meta=StaticDict(header["meta"], source=header["source"],
                        format_version=header["format_version"]),
    )


def load_model(sex: str, models_dir: Path | None = None):
    """The built :class:`~delta_core.model.DeltaModel` of ``sex`` ("female" | "male")."""
    if sex not in SEXES:
        raise AssetError(f"unknown sex {sex!r}: expected one of {', '.join(SEXES)}")
    if models_dir is None:
        from delta_core.settings import CoreSettings

        models_dir = CoreSettings().models_dir
    path = model_path(models_dir, sex)
    if not path.is_file():
        raise AssetError(f"model file {path} not found: run `delta setup` (or `delta model build`)")
    return read_model_file(path)


def load_pose_prior(path: Path | None = None):
    """The committed CMU pose prior (``delta_core/data/pose_prior_cmu.npz``) as a PosePrior."""
    import jax.numpy as jnp

    from delta_core.model.body import PosePrior

    if path is None:
        path = Path(str(resources.files("delta_core") / "data" / POSE_PRIOR_FILE))
    if not path.is_file():
        raise AssetError(f"pose prior {path} missing: run scripts/build_pose_prior.py")
    with np.load(path, allow_pickle=False) as z:
        return PosePrior(mean=jnp.asarray(z["mean"]),
                         precision_cholesky=jnp.asarray(z["precision_cholesky"]),
                         lower=jnp.asarray(z["lower"]), upper=jnp.asarray(z["upper"]),
                         joint_index=tuple(int(i) for i in z["joint_index"]))


def build_model_files(assets_dir: Path, models_dir: Path, sexes=SEXES, config=None,
                      force: bool = False) -> list[Path]:
    """Build (unless present, or ``force``) the model file of each of ``sexes``."""
    from delta_core.io.assets import ANNY, mpfb2_dir
    from delta_core.io.makehuman import load_sources
    from delta_core.model.build import BuildConfig, build_model

    todo = [s for s in sexes if force or not model_path(models_dir, s).is_file()]
    if not todo:
        return []
    mpfb2 = mpfb2_dir(assets_dir)
    sources = load_sources(mpfb2, mpfb2.parent / "segmentation")
    prior = load_pose_prior()
    source = {"wheel": ANNY.name, "version": ANNY.version, "sha256": ANNY.sha256}
    out = []
    for sex in todo:
        model = build_model(sources, sex, prior, config or BuildConfig())
        out.append(save_model(model, model_path(models_dir, sex), source))
    return out


def setup_step(settings) -> str:  # settings: delta_core.settings.CoreSettings
    """``delta setup`` step: build both sexes' model files if missing (idempotent)."""
    built = build_model_files(settings.assets_dir, settings.models_dir)
    if not built:
        return f"model files present in {settings.models_dir}"
    return "built " + ", ".join(p.name for p in built) + f" in {settings.models_dir}"
