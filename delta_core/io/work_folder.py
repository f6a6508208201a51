"""The work folder's files, as typed values: each stage's result and statistics, and the step
files of stage 2 run in parts.

Per completed stage ``<stage>.npz`` (:class:`Stage1Result`, :class:`Stage2Result`,
:class:`Stage3Result`: each holds the whole avatar so far) and ``<stage>.json`` (its
statistics); while stage 2 runs in parts also ``stage2/state_<r>.npz``
(:class:`Stage2RoundState`) and ``stage2/part_<r>_<k>.npz`` (:class:`Stage2Part`). A file is
written whole or not at all (a temporary file beside it, renamed into place), so a folder
synced through object storage never holds half of one; a missing or unreadable file is a
:class:`~delta_core.errors.FitError` that names it.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
import zipfile
from collections.abc import Callable
from dataclasses import dataclass, fields
from pathlib import Path
from typing import IO, ClassVar, Self

import numpy as np

from delta_core.errors import FitError
from delta_core.stages.stage2 import AlignedFrames, Stage2State
from delta_core.stages.texture_map import TextureMap

STAGES = ("stage1", "stage2", "stage3")
_STEPS = "stage2"  # the folder of stage 2's step files


def write_atomic(path: Path, write: Callable[[IO[bytes]], None]) -> None:
    """``write`` a file into a temporary file beside ``path``, then rename it to ``path``; on
    failure nothing is left (and an earlier ``path`` is kept)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _save_arrays(path: Path, arrays: dict[str, np.ndarray | str | int | bool]) -> None:
    write_atomic(path, lambda f: np.savez(f, **arrays))


def _load_arrays(path: Path, keys: list[str], missing: str) -> dict[str, np.ndarray]:
    """The arrays of ``path``, which must hold ``keys``; ``missing``: the error when the file
    is absent."""
    if not path.is_file():
        raise FitError(missing)
    try:
        with np.load(path) as z:
            absent = [k for k in keys if k not in z.files]
            if absent:
                raise FitError(f"{path}: corrupt work-folder file (no {', '.join(absent)})")
            return {k: z[k] for k in z.files}
    except (OSError, EOFError, ValueError, zipfile.BadZipFile) as exc:
        raise FitError(f"{path}: unreadable work-folder file ({exc})") from exc


@dataclass(frozen=True)
class Stage1Result:
    """``stage1.npz``: shape ``beta (B,)`` and ``beta_head (Bh,)``; per used frame ``theta
    (T,J,3)`` (axis-angle, radians), depth-camera frame ``trans (T,3)`` and ``joints (T,J,3)``
    (metres); ``frames (T,)`` the used frames' manifest indices, ``t_ms (T,)`` their times."""

    stage: ClassVar[str] = "stage1"

    beta: np.ndarray
    beta_head: np.ndarray
    theta: np.ndarray
    trans: np.ndarray
    joints: np.ndarray
    frames: np.ndarray
    t_ms: np.ndarray

    @classmethod
    def path(cls, work_dir: Path) -> Path:
        return work_dir / f"{cls.stage}.npz"

    def save(self, work_dir: Path) -> None:
        _save_arrays(self.path(work_dir), {f.name: getattr(self, f.name) for f in fields(self)})

    @classmethod
    def load(cls, work_dir: Path) -> Self:
        """The result in ``work_dir`` (a :class:`FitError` when absent or unreadable)."""
        path, keys = cls.path(work_dir), [f.name for f in fields(cls)]
        z = _load_arrays(path, keys, f"{work_dir} holds no {cls.stage} result ({path.name})")
        return cls(**{k: z[k] for k in keys})


@dataclass(frozen=True)
class Stage2Result(Stage1Result):
    """``stage2.npz``: stage 1's shape and frames with stage 2's poses and joints, the
    personalised ``offsets (V,3)`` (rest pose, model frame, metres) and per frame the
    ``alignments (T,V,3)`` (depth-camera frame, metres). The texture is ``texture.png``."""

    stage: ClassVar[str] = "stage2"

    offsets: np.ndarray
    alignments: np.ndarray


@dataclass(frozen=True)
class Stage3Result(Stage2Result):
    """``stage3.npz``: stage 2's result with the refined shape (``beta``, ``beta_head``,
    ``offsets``), the ``displacement (H,W)`` map (metres along the normal, NaN outside the UV
    charts) and ``fused_preview (P,3)`` a random sample of P∪ (rest pose, model frame, m)."""

    stage: ClassVar[str] = "stage3"

    displacement: np.ndarray
    fused_preview: np.ndarray


RESULTS: dict[str, type[Stage1Result]] = {
    "stage1": Stage1Result, "stage2": Stage2Result, "stage3": Stage3Result}


def stats_path(work_dir: Path, stage: str) -> Path:
    return work_dir / f"{stage}.json"


def save_stats(work_dir: Path, stage: str, stats: dict) -> None:
    """``<stage>.json``: a stage's statistics (its completion mark)."""
    text = json.dumps(stats, indent=1)
    write_atomic(stats_path(work_dir, stage), lambda f: f.write(text.encode()))


def load_stats(work_dir: Path, stage: str) -> dict:
    path = stats_path(work_dir, stage)
    if not path.is_file():
        raise FitError(f"{work_dir} holds no {stage} result ({path.name})")
    try:
        return json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise FitError(f"{path}: unreadable work-folder file ({exc})") from exc


def completed_stages(work_dir: Path) -> list[str]:
    """The stages whose statistics ``work_dir`` holds, in order."""
    return [s for s in STAGES if stats_path(work_dir, s).is_file()]


def latest_result(work_dir: Path, stage: str | None = None
                  ) -> Stage1Result | Stage2Result | Stage3Result:
    """The result of the last completed stage that wrote one; with ``stage``, that stage's
    (``FitError`` when it is not completed)."""
    done = [s for s in completed_stages(work_dir) if RESULTS[s].path(work_dir).is_file()]
    if stage is not None:
        if stage not in done:
            raise FitError(f"{work_dir} holds no {stage} result (completed: "
                           f"{', '.join(done) or 'none'})")
        return RESULTS[stage].load(work_dir)
    if not done:
        raise FitError(f"{work_dir} holds no stage result (stage1.npz, stage1.json)")
    return RESULTS[done[-1]].load(work_dir)


@dataclass(frozen=True)
class Stage2RoundState:
    """``stage2/state_<r>.npz``: the fit at the start of round ``state.rnd``, the ``rounds``'
    statistics before it, whether the run has the full-resolution round and the
    ``keyframes`` it fits (0-based indices into stage 1's used frames; the state's frames, and
    the parts' ``frame_ids`` index them)."""

    state: Stage2State
    rounds: tuple[dict, ...]
    full_resolution: bool
    keyframes: tuple[int, ...] = ()

    @staticmethod
    def path(work_dir: Path, rnd: int) -> Path:
        return work_dir / _STEPS / f"state_{rnd}.npz"

    def save(self, work_dir: Path) -> None:
        s = self.state
        texture = {} if s.texture is None else {"texture_srgb": s.texture.srgb,
                                                "texture_weight": s.texture.weight}
        _save_arrays(self.path(work_dir, s.rnd), {
            "rnd": s.rnd, "offsets": s.offsets, "theta": s.theta, "trans": s.trans,
            "alignments": s.alignments, "window": np.asarray(s.window or (), np.int64),
            "rounds": json.dumps(list(self.rounds)), "full_resolution": self.full_resolution,
            "keyframes": np.asarray(self.keyframes, np.int64), **texture})

    @classmethod
    def load(cls, work_dir: Path, rnd: int) -> Stage2RoundState:
        path = cls.path(work_dir, rnd)
        z = _load_arrays(path, ["rnd", "offsets", "theta", "trans", "alignments", "window",
                                "rounds", "full_resolution"],
                         f"stage2 round {rnd + 1} has no starting state ({path.name})")
        texture = (TextureMap(z["texture_srgb"], z["texture_weight"])
                   if "texture_srgb" in z else None)
        window = tuple(int(x) for x in z["window"]) or None
        state = Stage2State(int(z["rnd"]), z["offsets"], z["theta"], z["trans"],
                            z["alignments"], texture, window)
        keyframes = tuple(int(i) for i in z["keyframes"]) if "keyframes" in z else ()
        return cls(state, tuple(json.loads(str(z["rounds"]))), bool(z["full_resolution"]),
                   keyframes)


@dataclass(frozen=True)
class Stage2Part:
    """``stage2/part_<rnd>_<part>.npz``: round ``rnd``'s per-frame step of the frames
    ``frame_ids`` (0-based indices into the round state's keyframes); its ``solve_seconds`` are not
    kept (the step over all frames does not read them)."""

    rnd: int
    part: int
    frame_ids: tuple[int, ...]
    aligned: AlignedFrames

    @staticmethod
    def path(work_dir: Path, rnd: int, part: int) -> Path:
        return work_dir / _STEPS / f"part_{rnd}_{part}.npz"

    def save(self, work_dir: Path) -> None:
        a = self.aligned
        _save_arrays(self.path(work_dir, self.rnd, self.part), {
            "frame_ids": np.asarray(self.frame_ids), "alignments": a.alignments,
            "theta": a.theta, "trans": a.trans, "seen": a.seen,
            "seconds": json.dumps(a.seconds)})

    @classmethod
    def load(cls, work_dir: Path, rnd: int, part: int) -> Stage2Part:
        path = cls.path(work_dir, rnd, part)
        z = _load_arrays(path, ["frame_ids", "alignments", "theta", "trans", "seen", "seconds"],
                         f"stage2 round {rnd + 1}: part {part + 1} is missing ({path.name})")
        return cls(rnd, part, tuple(int(i) for i in z["frame_ids"]),
                   AlignedFrames(z["alignments"], z["theta"], z["trans"], z["seen"],
                                 json.loads(str(z["seconds"]))))


@dataclass(frozen=True)
class SubjectFile:
    """``subject.npz``: where stage 1 found the subject, for the later stages — ``masks``
    (F, H, W) bool per frame in recording order, ``method`` how they were found, ``frames``
    (F,) the recording's frame indices they belong to."""

    masks: np.ndarray
    method: str
    frames: np.ndarray

    @staticmethod
    def path(work_dir: Path) -> Path:
        return work_dir / "subject.npz"

    def save(self, work_dir: Path) -> None:
        f, h, w = self.masks.shape
        write_atomic(self.path(work_dir), lambda out: np.savez_compressed(
            out, masks=np.packbits(self.masks.reshape(f, h * w), axis=1),
            shape=np.asarray([f, h, w]), method=self.method, frames=np.asarray(self.frames)))

    @classmethod
    def load(cls, work_dir: Path) -> SubjectFile | None:
        """The stored masks, or None when stage 1 stored none."""
        path = cls.path(work_dir)
        if not path.is_file():
            return None
        z = _load_arrays(path, ["masks", "shape", "method", "frames"], "")
        f, h, w = (int(v) for v in z["shape"])
        masks = np.unpackbits(z["masks"], axis=1, count=h * w).reshape(f, h, w)
        return cls(masks.astype(bool), str(z["method"]), z["frames"])

    @classmethod
    def remove(cls, work_dir: Path) -> None:
        cls.path(work_dir).unlink(missing_ok=True)


def remove_stage2_steps(work_dir: Path) -> None:
    """Remove stage 2's step files (once its result is written)."""
    shutil.rmtree(work_dir / _STEPS)
