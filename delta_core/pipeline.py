"""The reconstruction pipeline as stages over a work folder: the drivers that connect the
recording reader, the fitting stages and the avatar export. Used in-process by
``delta reconstruct`` and, one stage per task, by the Celery workers.

Each stage reads the recording and the earlier stages' results and writes its own (the files
of :mod:`delta_core.io.work_folder`), so stages can run on different machines with the folder
synced through object storage.

Every stage reads the recording through :func:`_read_recording`, which refuses what cannot
give a trustworthy avatar before any fitting: implausible depth intrinsics
(:func:`~delta_core.geometry.sensor_checks.check_intrinsics`), then no person, several and none
clearly the subject, or a stature outside the supported adults
(:func:`~delta_core.geometry.person.find_subject`, run once over all frames). The clouds of
every stage are the subject's pixels of each frame, found against the background shot when it
passes its check, else by planes and clusters (then with no background points and no free
space). Stage 1 stores the subject's masks (``io.work_folder.SubjectFile``) and stages 2
and 3 read them, so all stages fit the same pixels. After stage 1 a quality gate
(:mod:`delta_core.fit_gate`) refuses a fit that does not explain the depth and warns about a
marginal one; the warnings go into ``avatar.json``.

A recording without colour (format 1.1) has no texture to blend: its stage 2 fits nothing and
hands stage 1's shape and poses on (``stage2.json`` says ``textured: false`` and why), stage 3
refines the shape as usual, and the avatar is untextured (``avatar.json``'s ``textured``).
"""

from __future__ import annotations

import io
import json
import resource
import time
import zipfile
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass, replace
from functools import cache
from pathlib import Path

import jax.numpy as jnp
import numpy as np
import trimesh

from delta_core.errors import DeltaError, FitError, RecordingError, SubjectError
from delta_core.export.avatar import FittedAvatar, measure_avatar
from delta_core.export.avatar import export_avatar as avatar_bytes
from delta_core.fit_gate import judge_stage1
from delta_core.geometry.background import (
    BackgroundModel,
    background_model,
    no_background_model,
)
from delta_core.geometry.camera import StereoRig
from delta_core.geometry.cloud import FrameCloud, frame_cloud
from delta_core.geometry.person import BY_BACKGROUND, SubjectMasks, find_subject
from delta_core.geometry.sensor_checks import SensorCheck, check_intrinsics
from delta_core.io.images import read_texture, write_color
from delta_core.io.model_file import load_model
from delta_core.io.quality import read_quality, write_quality
from delta_core.io.recording import Recording, open_recording
from delta_core.io.work_folder import (
    STAGES,
    Stage1Result,
    Stage2Part,
    Stage2Result,
    Stage2RoundState,
    Stage3Result,
    SubjectFile,
    completed_stages,
    latest_result,
    load_stats,
    remove_stage2_steps,
    save_stats,
)
from delta_core.model import DeltaModel, rest_vertices
from delta_core.objectives.surface import MODEL_TO_CAMERA
from delta_core.settings import CoreSettings
from delta_core.stages.correspondence import PinholeGrid
from delta_core.stages.keyframes import choose_keyframes, fit_quality, view_azimuths
from delta_core.stages.posed import camera_joints, posed_model
from delta_core.stages.stage1 import run_stage1
from delta_core.stages.stage2 import (
    Stage2Frame,
    Stage2Problem,
    Stage2Settings,
    Stage2Solvers,
    align_frames,
    begin_stage2,
    finish_stage2,
    make_stage2_problem,
    make_stage2_solvers,
    merge_aligned,
    next_round,
    run_stage2,
)
from delta_core.stages.stage3 import Stage3Settings, fuse_frame, run_stage3
from delta_core.stages.texture_map import TextureMap

Progress = Callable[[float, str], None]

#: Named joints of ``poses.json`` -> the model's cmu_mb joints (a joint is its bone's head).
NAMED_JOINTS = {
    "pelvis": "Hips", "spine": "Spine", "neck": "Neck", "head": "Head",
    "left_shoulder": "LeftArm", "right_shoulder": "RightArm",
    "left_elbow": "LeftForeArm", "right_elbow": "RightForeArm",
    "left_wrist": "LeftHand", "right_wrist": "RightHand",
    "left_hip": "LeftUpLeg", "right_hip": "RightUpLeg",
    "left_knee": "LeftLeg", "right_knee": "RightLeg",
    "left_ankle": "LeftFoot", "right_ankle": "RightFoot",
}


def run_stage(stage: str, recording_dir: Path, work_dir: Path, *, sex: str | None = None,
              progress: Progress | None = None, full_resolution: bool | None = None,
              keyframes: int | None = None) -> dict:
    """Run one stage on the recording (folder or archive); returns its JSON-able statistics.
    ``full_resolution``: stage 2's E_U also at the colour camera's full resolution (None:
    ``CoreSettings.stage2_full_resolution``); ``keyframes``: how many frames stage 2 fits
    (0: all; None: ``CoreSettings.stage2_keyframes``)."""
    if stage not in STAGES:
        raise DeltaError(f"unknown stage {stage!r} (stages: {', '.join(STAGES)})")
    done = completed_stages(work_dir)
    missing = [s for s in STAGES[: STAGES.index(stage)] if s not in done]
    if missing:
        raise FitError(f"{stage} needs the result of {missing[0]} in {work_dir}")
    work_dir.mkdir(parents=True, exist_ok=True)
    if stage == "stage2" and not load_stats(work_dir, "stage1").get("color", True):
        stats = _stage2_untextured(work_dir, keyframes)
    elif stage == "stage2":
        stats = _stage2(recording_dir, work_dir, progress, full_resolution, keyframes)
    else:
        stats = {"stage1": _stage1, "stage3": _stage3}[stage](recording_dir, work_dir, sex,
                                                              progress)
    write_quality(recording_dir, work_dir)  # quality.json, coverage.png of this stage
    return stats


def stage2_settings(full_resolution: bool | None = None) -> Stage2Settings:
    """Stage 2's settings: the defaults, or with ``full_resolution`` a fourth round with E_U
    at the colour camera's full resolution (None: ``CoreSettings.stage2_full_resolution``)."""
    settings = Stage2Settings()
    if _full_resolution(full_resolution):
        settings = replace(settings, rounds=4, image_scales=(0, 4, 2, 1))
    return settings


def _full_resolution(choice: bool | None) -> bool:
    """Stage 2's full-resolution choice: ``choice``, or ``CoreSettings``' when None."""
    return CoreSettings().stage2_full_resolution if choice is None else choice


def stage2_keyframes(stats: dict, stage1: Stage1Result, count: int | None = None) -> list[int]:
    """Stage 2's keyframes (sorted 0-based indices into stage 1's used frames) from stage 1's
    statistics and result: ``count`` frames (0: all; None: ``CoreSettings.stage2_keyframes``)
    by :func:`~delta_core.stages.keyframes.choose_keyframes` over the frames' view azimuths
    (the root joint's rotation and position) and stage 1's fit quality."""
    count = CoreSettings().stage2_keyframes if count is None else count
    fits = {int(f["index"]): f for f in stats.get("fits", [])}
    nan = {"inlier_ratio": np.nan, "residual_mm": np.nan}
    per_frame = [fits.get(int(i), nan) for i in stage1.frames]
    quality = fit_quality(np.array([f["inlier_ratio"] for f in per_frame]),
                          np.array([f["residual_mm"] for f in per_frame]))
    azimuths = view_azimuths(stage1.theta[:, 0], stage1.joints[:, 0])
    return choose_keyframes(azimuths, quality, count)


# --- reading the recording ----------------------------------------------------------------

@dataclass(frozen=True)
class _Frame:
    """One frame as the stages read it: ``k`` its place in the recording (its clouds' seed),
    the person's ``cloud`` (depth-camera frame, metres) and, when asked for, its ``depth_m
    (H,W)`` (metres) and ``color (Hc,Wc,3)`` (uint8) images."""

    k: int
    cloud: FrameCloud
    depth_m: np.ndarray | None = None
    color: np.ndarray | None = None


@dataclass(frozen=True)
class _Subject:
    """Where the subject is: ``masks`` (F, H, W) bool per frame in recording order,
    ``method`` how it was found (:data:`~delta_core.geometry.person.BY_BACKGROUND` or
    :data:`~delta_core.geometry.person.BY_PLANES`) and, when found here rather than read
    from the work folder, the whole :class:`~delta_core.geometry.person.SubjectMasks`."""

    masks: np.ndarray
    method: str
    found: SubjectMasks | None = None

    def save(self, work_dir: Path, frame_indices: list[int]) -> None:
        SubjectFile(self.masks, self.method, np.asarray(frame_indices)).save(work_dir)

    @classmethod
    def load(cls, work_dir: Path, frame_indices: list[int],
             size: tuple[int, int]) -> _Subject | None:
        """The stored masks, or None when absent or of another recording."""
        stored = SubjectFile.load(work_dir)
        if (stored is None or stored.masks.shape[1:] != size
                or stored.frames.tolist() != frame_indices):
            return None
        return cls(stored.masks, stored.method)


@dataclass(frozen=True)
class _OpenRecording:
    """An open recording with what every stage needs first: its cameras (``rig``), the depth
    camera's pixel ``grid``, the intrinsics' ``sensor`` check, the ``subject``'s masks and
    the ``background`` model behind the clouds' background points and free space (the shot's
    when the subject was found against it, else one of nothing measured)."""

    recording: Recording
    rig: StereoRig
    grid: PinholeGrid
    sensor: SensorCheck
    subject: _Subject
    background: BackgroundModel

    def frames(self, indices: Iterable[int] | None = None, *, images: bool = False,
               **cloud_options) -> Iterator[_Frame]:
        """The frames of manifest ``indices`` (all when None) in that order, read one at a
        time, their clouds the subject's pixels; ``cloud_options``:
        :func:`~delta_core.geometry.cloud.frame_cloud`'s (``max_points``,
        ``with_free_space``)."""
        rec = self.recording
        by_index = {f.index: k for k, f in enumerate(rec.manifest.frames)}
        places = range(len(rec)) if indices is None else [by_index[int(i)] for i in indices]
        for k in places:
            depth = rec.depth_m(k)
            cloud = frame_cloud(depth, None, self.background, self.rig, seed=k,
                                mask=self.subject.masks[k], **cloud_options)
            yield _Frame(k, cloud, depth, rec.color(k)) if images else _Frame(k, cloud)


def _find_subject(rec: Recording) -> _Subject:
    """:func:`~delta_core.geometry.person.find_subject` over all of a recording's frames
    (their depth images in memory at once: 0.9 MB per Kinect v2 frame); its refusal raised
    as a :class:`~delta_core.errors.SubjectError`."""
    depth = np.stack([d for _, d, _ in rec.frames(color=False)])
    found = find_subject(depth, rec.background_depth_m(), rec.manifest.depth.intrinsics)
    del depth
    if found.refusal:
        reason = found.refusal
        if not found.background.usable and not any(found.masks.reshape(len(found.masks),
                                                                       -1).any(axis=1)):
            reason += f" ({found.background.reason})"
        raise SubjectError(f"refused: {reason}")
    return _Subject(found.masks, found.method, found)


@contextmanager
def _read_recording(recording_dir: Path, work_dir: Path | None = None, *,
                    find: bool = False) -> Iterator[_OpenRecording]:
    """The recording (folder or archive) opened, with its cameras, depth grid, the subject's
    masks (from ``work_dir``'s :class:`SubjectFile` unless ``find`` or absent: then found afresh)
    and the background model; closed (an archive's unpacked files removed) on leaving.
    Implausible intrinsics raise a :class:`~delta_core.errors.RecordingError`, a subject that
    cannot be fitted a :class:`~delta_core.errors.SubjectError`."""
    with open_recording(Path(recording_dir)) as rec:
        rig, d = rec.manifest.rig, rec.manifest.depth
        intr = d.intrinsics
        sensor = check_intrinsics(d.width, d.height, intr.fx, intr.fy, intr.cx, intr.cy)
        if sensor.refusals:
            raise RecordingError("refused: the depth camera's intrinsics are implausible: "
                                 + "; ".join(sensor.refusals))
        grid = PinholeGrid.from_intrinsics(rig.depth.fx, rig.depth.fy, rig.depth.cx,
                                           rig.depth.cy, d.width, d.height)
        indices = [f.index for f in rec.manifest.frames]
        subject = None
        if work_dir is not None and not find:
            subject = _Subject.load(work_dir, indices, (d.height, d.width))
        if subject is None:
            subject = _find_subject(rec)
        background = (background_model(rec.background_depth_m(), rig.depth)
                      if subject.method == BY_BACKGROUND
                      else no_background_model(d.width, d.height, rig.depth))
        yield _OpenRecording(rec, rig, grid, sensor, subject, background)


def _person_stats(subject: _Subject, sensor: SensorCheck) -> dict:
    """Stage 1's ``person`` and ``sensor`` statistics."""
    found = subject.found
    person = {"method": subject.method}
    if found is not None:
        person.update(
            people=found.people,
            others=[{"depth_m": p.depth_m, "centre_px": list(p.centre_px), "top_m": p.top_m,
                     "width_m": p.width_m, "score": p.score} for p in found.others],
            cut_off=list(found.cut_off), warnings=list(found.warnings),
            stature_estimate_m=found.stature_estimate_m,
            background={"usable": found.background.usable,
                        "reason": found.background.reason})
    return {"person": person,
            "sensor": {"warnings": list(sensor.warnings), "fov_deg": sensor.fov_deg}}


def _fitted_stature_m(model: DeltaModel, beta: np.ndarray, beta_head: np.ndarray) -> float:
    """Standing height (m) of the fitted shape: the rest pose's vertical extent."""
    verts = np.asarray(rest_vertices(model.fine, jnp.asarray(beta), jnp.asarray(beta_head)))
    return float(verts[:, 1].max() - verts[:, 1].min())


# --- the stages ---------------------------------------------------------------------------

def _stage1(recording_dir: Path, work_dir: Path, sex: str | None,
            progress: Progress | None) -> dict:
    started = time.perf_counter()
    SubjectFile.remove(work_dir)
    with _read_recording(recording_dir, find=True) as rec:
        manifest, n = rec.recording.manifest, len(rec.recording)
        if progress:
            progress(0.02, f"person found by {rec.subject.method}")
        clouds = []
        for i, frame in enumerate(rec.frames(max_points=6000, with_free_space=True)):
            clouds.append(frame.cloud)
            if progress:
                progress(0.02 + 0.08 * (i + 1) / n, f"frame {i + 1}/{n} read")
        subject_stats = _person_stats(rec.subject, rec.sensor)
        subject = rec.subject
    load_s = time.perf_counter() - started
    chosen = sex or manifest.subject.sex
    sexes = [chosen] if chosen else ["female", "male"]  # unknown: fit both, keep the better
    frames = [f.index for f in manifest.frames]
    best = None
    for k, s in enumerate(sexes):
        def step(f: float, msg: str, k: int = k, s: str = s) -> None:
            if progress:
                progress(0.1 + 0.9 * (k + f) / len(sexes), f"{s}: {msg}")

        result = run_stage1(load_model(s), clouds, frames, rec.grid, progress=step)
        score = float(np.nanmean([f.residual_mm for f in result.fits]))
        if best is None or score < best[2]:
            best = (s, result, score)
    sex_used, result, _ = best
    stats = {
        "stage": "stage1", "sex": sex_used, "fps": manifest.fps, "frames": len(frames),
        "color": manifest.has_color, "background_shot": manifest.has_background,
        "frames_used": len(result.frames), "skipped_frames": list(result.skipped),
        "fits": [asdict(f) for f in result.fits],
        "timings": {"load_s": load_s, **result.timings,
                    "total_s": time.perf_counter() - started},
        "mean_residual_mm": float(np.nanmean([f.residual_mm for f in result.fits])),
        "mean_inlier_ratio": float(np.mean([f.inlier_ratio for f in result.fits])),
        "reinitialised_frames": [f.index for f in result.fits if f.reinitialised],
        "still": result.still, "frames_used_indices": [int(i) for i in result.frames],
        "joint_confidence": np.round(result.confidence, 3).tolist(),
        "fitted_stature_m": _fitted_stature_m(_model(sex_used), result.beta,
                                              result.beta_head),
        **subject_stats,
    }
    verdict = judge_stage1(stats)
    if verdict.refusal:
        raise FitError(f"refused: {verdict.refusal}")
    stats["warnings"] = [*subject_stats["sensor"]["warnings"],
                         *subject_stats["person"].get("warnings", []), *verdict.warnings]
    stats["fit_warnings"] = list(verdict.warnings)
    if not manifest.has_color:
        stats["warnings"].append(UNTEXTURED)
    t_ms = {f.index: f.t_ms for f in manifest.frames}
    subject.save(work_dir, frames)
    Stage1Result(beta=result.beta, beta_head=result.beta_head, theta=result.theta,
                 trans=result.trans, joints=result.joints, frames=np.asarray(result.frames),
                 t_ms=np.asarray([t_ms[i] for i in result.frames])).save(work_dir)
    save_stats(work_dir, "stage1", stats)
    return stats


def _stage2(recording_dir: Path, work_dir: Path, progress: Progress | None,
            full_resolution: bool | None, count: int | None = None) -> dict:
    """Per-frame alignments, personalised shape and texture on the keyframes
    (:func:`stage2_keyframes`) from stage 1's fit, in one process
    (:func:`begin_stage2_steps` and the functions after it run it in parts)."""
    started = time.perf_counter()
    keyframes = stage2_keyframes(load_stats(work_dir, "stage1"), Stage1Result.load(work_dir),
                                 count)
    inputs = _stage2_inputs(recording_dir, work_dir, keyframes, progress=progress)
    load_s = time.perf_counter() - started

    def step(f: float, msg: str) -> None:
        if progress:
            progress(0.05 + 0.95 * f, msg)

    s1, settings = inputs.stage1, stage2_settings(full_resolution)
    result = run_stage2(inputs.model, s1.beta, s1.beta_head, s1.theta[keyframes],
                        s1.trans[keyframes], inputs.frames, inputs.background_color,
                        inputs.rig, inputs.grid, settings, progress=step,
                        solvers=_stage2_solvers(inputs.stats["sex"], settings))
    return _write_stage2(work_dir, inputs, result, keyframes,
                         {"load_s": load_s, **result.timings,
                          "total_s": time.perf_counter() - started})


#: Why a recording without colour gives an untextured avatar (a warning of stage 1 and 2).
UNTEXTURED = ("the recording has no colour: the avatar is untextured (stage 2's texture and "
              "per-frame fit are skipped; stage 3 refines stage 1's shape)")


def _stage2_untextured(work_dir: Path, count: int | None = None) -> dict:
    """Stage 2 of a recording without colour: no texture to blend and no colour term, so
    stage 1's shape and poses go on unchanged (no personal offsets; the alignments the posed
    model), with stage 2's keyframes chosen as usual for stage 3 to fuse."""
    started = time.perf_counter()
    stage1, s1 = load_stats(work_dir, "stage1"), Stage1Result.load(work_dir)
    model = _model(stage1["sex"])
    keyframes = stage2_keyframes(stage1, s1, count)
    offsets = np.zeros((model.fine.template.shape[0], 3), np.float32)
    alignments = posed_model(model, s1.beta, s1.beta_head, offsets, s1.theta, s1.trans)
    Stage2Result(beta=s1.beta, beta_head=s1.beta_head, theta=s1.theta, trans=s1.trans,
                 joints=s1.joints, frames=s1.frames, t_ms=s1.t_ms, offsets=offsets,
                 alignments=np.asarray(alignments, np.float32)).save(work_dir)
    (work_dir / "texture.png").unlink(missing_ok=True)
    stats = {
        "stage": "stage2", "sex": stage1["sex"], "fps": stage1["fps"],
        "frames": stage1["frames"], "frames_used": len(s1.frames),
        "keyframes": [int(s1.frames[i]) for i in keyframes], "textured": False,
        "skipped": "the recording has no colour: no texture and no per-frame refinement",
        "fits": stage1.get("fits", []), "mean_residual_mm": stage1["mean_residual_mm"],
        "warnings": [UNTEXTURED], "timings": {"total_s": time.perf_counter() - started},
    }
    save_stats(work_dir, "stage2", stats)
    return stats


# --- stage 2 in parts ---------------------------------------------------------------------
#
# The service spreads stage 2's per-frame steps over workers: ``begin_stage2_steps`` once,
# then per round ``stage2_part`` for each part of the frames (any worker, any order) and
# ``stage2_merge`` when all are done. They meet in the work folder: round r's start
# (:class:`Stage2RoundState`) and part k's alignments and poses (:class:`Stage2Part`); after
# the last round the folder holds what ``run_stage("stage2")`` writes and the step files are
# removed.

def stage2_split(n_frames: int, frames_per_part: int) -> list[list[int]]:
    """The frames (0-based indices into stage 1's used frames) of each part: consecutive
    runs of ``frames_per_part``, the last run shorter."""
    if frames_per_part < 1:
        raise ValueError(f"frames_per_part must be >= 1, got {frames_per_part}")
    return [list(range(i, min(i + frames_per_part, n_frames)))
            for i in range(0, n_frames, frames_per_part)]


def begin_stage2_steps(recording_dir: Path, work_dir: Path,
                       full_resolution: bool | None = None, keyframes: int | None = None
                       ) -> dict:
    """Round 0's state (a :class:`Stage2RoundState`, with the settings' choices and the
    keyframes that the later steps follow) and stage 1's texture (``texture_stage1.png``);
    returns ``{"frames": T, "rounds": R}``, T the keyframes, which the parts' ``frame_ids``
    index. A recording without colour has no stage-2 fit: ``{"frames": 0, "rounds": 0}``,
    nothing written (``run_stage("stage2")`` hands stage 1's fit on)."""
    if "stage1" not in completed_stages(work_dir):
        raise FitError(f"stage2 needs the result of stage1 in {work_dir}")
    if not load_stats(work_dir, "stage1").get("color", True):
        return {"frames": 0, "rounds": 0}  # nothing to split: ``run_stage`` does it whole
    chosen = stage2_keyframes(load_stats(work_dir, "stage1"), Stage1Result.load(work_dir),
                              keyframes)
    inputs = _stage2_inputs(recording_dir, work_dir, chosen)
    full_resolution = _full_resolution(full_resolution)
    s1, p = inputs.stage1, inputs.problem(stage2_settings(full_resolution))
    state, initial = begin_stage2(p, s1.theta[chosen], s1.trans[chosen], inputs.frames)
    write_color(work_dir / "texture_stage1.png", initial.srgb)
    Stage2RoundState(state, (), full_resolution, tuple(chosen)).save(work_dir)
    return {"frames": len(inputs.frames), "rounds": p.settings.rounds}


def _round_keyframes(start: Stage2RoundState, work_dir: Path) -> list[int]:
    """The keyframes of a run of stage-2 steps (a state without them: all frames)."""
    return list(start.keyframes) or list(range(len(Stage1Result.load(work_dir).frames)))


def stage2_part(recording_dir: Path, work_dir: Path, rnd: int, part: int,
                frame_ids: list[int]) -> dict:
    """Round ``rnd``'s alignments and poses of ``frame_ids`` (indices into the run's
    keyframes) as the :class:`Stage2Part` ``part``; returns its seconds."""
    start = Stage2RoundState.load(work_dir, rnd)
    keyframes = _round_keyframes(start, work_dir)
    inputs = _stage2_inputs(recording_dir, work_dir, [keyframes[i] for i in frame_ids])
    settings = stage2_settings(start.full_resolution)
    aligned = align_frames(inputs.problem(settings),
                           _stage2_solvers(inputs.stats["sex"], settings), start.state,
                           frame_ids, inputs.frames)
    Stage2Part(rnd, part, tuple(frame_ids), aligned).save(work_dir)
    return aligned.seconds


def stage2_merge(recording_dir: Path, work_dir: Path, rnd: int, n_parts: int) -> dict | None:
    """Round ``rnd``'s step over all frames from its ``n_parts`` parts: the next round's state,
    or after the last round stage 2's outputs (returns their statistics; None before)."""
    started = time.perf_counter()
    start = Stage2RoundState.load(work_dir, rnd)
    parts = [Stage2Part.load(work_dir, rnd, k) for k in range(n_parts)]
    keyframes = _round_keyframes(start, work_dir)
    inputs = _stage2_inputs(recording_dir, work_dir, keyframes)
    if [i for part in parts for i in part.frame_ids] != list(range(len(inputs.frames))):
        raise FitError(f"stage2 round {rnd + 1}: its parts do not cover the frames in order")
    settings = stage2_settings(start.full_resolution)
    p, solvers = inputs.problem(settings), _stage2_solvers(inputs.stats["sex"], settings)
    state, stats = next_round(p, solvers, start.state,
                              merge_aligned([part.aligned for part in parts]), inputs.frames)
    rounds = (*start.rounds, stats)
    if state.rnd < p.settings.rounds:
        Stage2RoundState(state, rounds, start.full_resolution, tuple(keyframes)).save(work_dir)
        return None
    initial = read_texture(work_dir / "texture_stage1.png")  # only its colours are stored
    s1 = inputs.stage1
    result = finish_stage2(p, state, inputs.frames,
                           TextureMap(initial, np.ones(initial.shape[:2], np.float32)),
                           s1.theta[keyframes], s1.trans[keyframes], list(rounds))
    stats = _write_stage2(work_dir, inputs, result, keyframes,
                          {"merge_s": time.perf_counter() - started})
    remove_stage2_steps(work_dir)
    write_quality(recording_dir, work_dir)
    return stats


@dataclass(frozen=True)
class _Stage2Inputs:
    """Stage 2's inputs read from a recording and stage 1's files."""

    stats: dict
    stage1: Stage1Result
    model: DeltaModel
    frames: list[Stage2Frame]
    background_color: np.ndarray
    rig: StereoRig
    grid: PinholeGrid

    def problem(self, settings: Stage2Settings) -> Stage2Problem:
        return make_stage2_problem(self.model, self.stage1.beta, self.stage1.beta_head,
                                   self.rig, self.grid, self.background_color, settings)


def _stage2_inputs(recording_dir: Path, work_dir: Path, frame_ids: list[int] | None = None,
                   progress: Progress | None = None) -> _Stage2Inputs:
    """Stage 1's files and the recording's frames ``frame_ids`` (indices into stage 1's used
    frames; all when None)."""
    stats, s1 = load_stats(work_dir, "stage1"), Stage1Result.load(work_dir)
    chosen = range(len(s1.frames)) if frame_ids is None else frame_ids
    frames = []
    with _read_recording(recording_dir, work_dir) as rec:
        read = rec.frames([s1.frames[i] for i in chosen], images=True, max_points=8000)
        for n, frame in enumerate(read):
            frames.append(Stage2Frame(frame.cloud, frame.color, frame.depth_m))
            if progress:
                progress(0.05 * (n + 1) / len(chosen), f"frame {n + 1}/{len(chosen)} read")
        background_color = rec.recording.background_color()
    return _Stage2Inputs(stats, s1, _model(stats["sex"]), frames, background_color, rec.rig,
                         rec.grid)


def _write_stage2(work_dir: Path, inputs: _Stage2Inputs, result, keyframes: list[int],
                  timings: dict) -> dict:
    """Stage 2's outputs from its fit of the ``keyframes`` (a
    :class:`delta_core.stages.stage2.Stage2Result`): its :class:`Stage2Result` over all of
    stage 1's frames (the others keep stage 1's pose, their alignment the posed personalised
    model), its statistics, ``texture.png`` and ``texture_stage1.png``; returns the
    statistics."""
    s1, stage1 = inputs.stage1, inputs.stats
    theta, trans = s1.theta.astype(np.float32), s1.trans.astype(np.float32)
    theta[keyframes], trans[keyframes] = result.theta, result.trans
    args = (inputs.model, s1.beta, s1.beta_head, result.offsets, theta, trans)
    alignments = np.array(posed_model(*args), np.float32)  # writable copies
    joints = np.array(camera_joints(*args), np.float32)
    alignments[keyframes], joints[keyframes] = result.alignments, result.joints
    Stage2Result(beta=s1.beta, beta_head=s1.beta_head, theta=theta, trans=trans,
                 joints=joints, frames=s1.frames, t_ms=s1.t_ms, offsets=result.offsets,
                 alignments=alignments).save(work_dir)
    write_color(work_dir / "texture.png", result.texture.srgb)
    write_color(work_dir / "texture_stage1.png", result.initial_texture.srgb)
    stats = {
        "stage": "stage2", "sex": stage1["sex"], "fps": stage1["fps"],
        "frames": stage1["frames"], "frames_used": len(s1.frames),
        "keyframes": [int(s1.frames[i]) for i in keyframes],
        "texture_size": int(result.texture.srgb.shape[0]),
        "texture_seen_fraction": float((result.texture.weight > 0).mean()),
        **result.stats, "timings": timings,
        "mean_residual_mm": float(np.nanmean([f["residual_mm"] for f in result.stats["fits"]])),
    }
    save_stats(work_dir, "stage2", stats)
    return stats


@cache
def _model(sex: str) -> DeltaModel:
    return load_model(sex)


@cache
def _stage2_solvers(sex: str, settings: Stage2Settings) -> Stage2Solvers:
    """Stage 2's compiled solves for the model of ``sex`` (made once per process)."""
    return make_stage2_solvers(_model(sex), settings)


def _stage3(recording_dir: Path, work_dir: Path, sex: str | None,
            progress: Progress | None) -> dict:
    """P∪ from stage 2's alignments, the shape refined on it and the displacement map."""
    started = time.perf_counter()
    stage2, s2 = load_stats(work_dir, "stage2"), Stage2Result.load(work_dir)
    model = load_model(stage2["sex"])
    faces = np.asarray(model.fine.faces)
    settings = Stage3Settings()
    reference = np.asarray(rest_vertices(model.fine, jnp.asarray(s2.beta),
                                         jnp.asarray(s2.beta_head), jnp.asarray(s2.offsets)))
    chosen = _stage3_frames(stage2, s2)
    n_frames, fused = len(chosen), []
    with _read_recording(recording_dir, work_dir) as rec:
        for done, (n, frame) in enumerate(zip(chosen, rec.frames(s2.frames[chosen]),
                                              strict=True)):
            fused.append(fuse_frame(frame.cloud, s2.alignments[n], faces, reference, rec.grid,
                                    settings, n_frames=n_frames, seed=frame.k))
            if progress:
                progress(0.6 * (done + 1) / n_frames, f"frame {done + 1}/{n_frames} reposed")
    fused_points = np.concatenate(fused)
    even = np.concatenate([np.full(len(f), n % 2 == 0) for n, f in enumerate(fused)])
    del fused
    fuse_s = time.perf_counter() - started
    if progress:
        progress(0.6, f"P∪: {len(fused_points)} points; refining the shape")
    result = run_stage3(model, s2.beta, s2.beta_head, s2.offsets, fused_points, settings, even)
    preview = np.random.default_rng(0).choice(len(fused_points),
                                              min(len(fused_points), 20_000), replace=False)
    Stage3Result(beta=result.shape.beta, beta_head=result.shape.beta_head, theta=s2.theta,
                 trans=s2.trans, joints=s2.joints, frames=s2.frames, t_ms=s2.t_ms,
                 offsets=result.shape.offsets, alignments=s2.alignments,
                 displacement=result.displacement,
                 fused_preview=fused_points[preview]).save(work_dir)
    stats = {
        "stage": "stage3", "sex": stage2["sex"], "fps": stage2["fps"],
        "frames": stage2["frames"], "frames_used": len(s2.frames),
        "fused_frames": [int(s2.frames[n]) for n in chosen],
        **{k: v for k, v in result.stats.items() if k != "timings"},
        "mean_residual_mm": result.stats["rounds"][-1]["mean_distance_mm"],
        "peak_memory_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        "timings": {"fuse_s": fuse_s, **result.stats["timings"],
                    "total_s": time.perf_counter() - started},
    }
    save_stats(work_dir, "stage3", stats)
    return stats


def _stage3_frames(stage2: dict, s2: Stage2Result) -> list[int]:
    """The frames (indices into stage 2's) stage 3 fuses: by ``CoreSettings.stage3_frames``
    stage 2's keyframes (whose alignments it fitted) or all."""
    keyframes = stage2.get("keyframes")
    if CoreSettings().stage3_frames == "all" or keyframes is None:
        return list(range(len(s2.frames)))
    place = {int(i): n for n, i in enumerate(s2.frames)}
    return [place[int(i)] for i in keyframes]


# --- what a work folder gives ---------------------------------------------------------------

def load_fitted(work_dir: Path, stage: str | None = None
                ) -> tuple[DeltaModel, FittedAvatar, dict]:
    """The model and :class:`~delta_core.export.avatar.FittedAvatar` of a work folder's last
    completed stage (or of ``stage``), and that stage's statistics. The texture
    (``texture.png``) is stage 2's: an earlier stage's avatar in a folder where stage 2 ran
    since has none.

    Poses are converted to the model's y-up frame (translation ``MODEL_TO_CAMERAᵀ t``)."""
    result = latest_result(work_dir, stage)
    stats = load_stats(work_dir, result.stage)
    texture_path = work_dir / "texture.png"
    earlier = stage is not None and stage != latest_result(work_dir).stage
    textured = texture_path.is_file() and (isinstance(result, Stage2Result) or not earlier)
    avatar = FittedAvatar(
        beta=result.beta, beta_head=result.beta_head,
        offsets=result.offsets if isinstance(result, Stage2Result) else None,
        theta=result.theta, trans=result.trans @ MODEL_TO_CAMERA, fps=float(stats["fps"]),
        texture=read_texture(texture_path) if textured else None,
        displacement=result.displacement if isinstance(result, Stage3Result) else None)
    return load_model(stats["sex"]), avatar, stats


def export_avatar(work_dir: Path, fmt: str = "glb", *, stage: str | None = None,
                  **options) -> bytes:
    """The avatar of a work folder (its last completed stage, or ``stage``) as a file's bytes
    (options of :func:`delta_core.export.avatar.export_avatar`: lod, texture_size, pose,
    animation)."""
    model, avatar, _ = load_fitted(work_dir, stage)
    return avatar_bytes(model, avatar, fmt, **options)


def alignment_sequence(work_dir: Path) -> bytes:
    """Stage 2's per-frame alignments (the body with its per-frame soft-tissue motion) as a
    zip of binary PLY meshes ``frame_<index>.ply``, depth-camera frame, metres."""
    if not Stage2Result.path(work_dir).is_file():
        raise FitError(f"{work_dir} holds no stage-2 alignments (run stage 2 first)")
    stats, s2 = load_stats(work_dir, "stage2"), Stage2Result.load(work_dir)
    faces = np.asarray(load_model(stats["sex"]).fine.faces)
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as zf:
        for index, verts in zip(s2.frames, s2.alignments, strict=True):
            mesh = trimesh.Trimesh(verts, faces, process=False)
            zf.writestr(f"frame_{int(index):06d}.ply", mesh.export(file_type="ply"))
    return buf.getvalue()


def poses_document(work_dir: Path, stage: str | None = None) -> dict:
    """``poses.json`` (of the last completed stage, or ``stage``): per frame, named and all
    model joints in depth-camera coordinates (m), plus the pose parameters and each joint's
    confidence (stage 1's share of its limb's vertices seen)."""
    result = latest_result(work_dir, stage)
    stats = load_stats(work_dir, result.stage)
    names = list(load_model(stats["sex"]).joint_names)
    stage1 = load_stats(work_dir, "stage1")
    confidence = dict(zip(stage1["frames_used_indices"], stage1["joint_confidence"],
                          strict=True)) if "joint_confidence" in stage1 else {}
    frames = []
    for k, index in enumerate(result.frames):
        joints = result.joints[k]
        frames.append({
            "index": int(index), "t_ms": float(result.t_ms[k]),
            "joints": {n: joints[names.index(j)].round(5).tolist()
                       for n, j in NAMED_JOINTS.items()},
            "joints_m": joints.round(5).tolist(),
            "theta": result.theta[k].round(6).tolist(),
            "trans_m": result.trans[k].round(5).tolist(),
            **({"confidence": confidence[int(index)]} if int(index) in confidence else {}),
        })
    return {"frame": "depth camera (x right, y down, z forward), metres",
            "joint_names": names, "named_joints": NAMED_JOINTS, "fps": stats["fps"],
            "still": stage1.get("still", False), "frames": frames}


def avatar_warnings(stages: dict[str, dict]) -> list[str]:
    """What a person should know before trusting an avatar, from its stages' statistics
    (``{stage: stats}``): each stage's ``warnings`` (the sensor and person checks, the quality
    gate's marginal fit, an untextured avatar) once each, in stage order."""
    return list(dict.fromkeys(w for stats in stages.values()
                              for w in stats.get("warnings") or []))


def write_outputs(work_dir: Path, out_dir: Path, stage: str | None = None
                  ) -> dict[str, Path]:
    """``avatar.glb`` (rigged, A-pose), ``avatar.json`` and ``poses.json`` of the last
    completed stage (or of ``stage`` and the ones before it) into ``out_dir``."""
    model, avatar, stats = load_fitted(work_dir, stage)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = {"glb": out_dir / "avatar.glb", "json": out_dir / "avatar.json",
             "poses": out_dir / "poses.json"}
    paths["glb"].write_bytes(export_avatar(work_dir, "glb", stage=stage))
    everything = completed_stages(work_dir)
    done = everything if stage is None else everything[:everything.index(stage) + 1]
    stages = {s: load_stats(work_dir, s) for s in done}
    doc = {"sex": stats["sex"], "model_version": model.meta.get("version"),
           "beta": avatar.beta.tolist(),
           "beta_head": None if avatar.beta_head is None else avatar.beta_head.tolist(),
           "measurements_m": measure_avatar(model, avatar),
           "stages": {s: {k: v for k, v in st.items() if k not in ("fits", "joint_confidence")}
                      for s, st in stages.items()},
           "fits": {s: st.get("fits") for s, st in stages.items()},
           "quality": read_quality(work_dir) if done == everything else None}  # the latest's
    doc.update(textured=avatar.texture is not None, warnings=avatar_warnings(stages))
    paths["json"].write_text(json.dumps(doc, indent=1))
    paths["poses"].write_text(json.dumps(poses_document(work_dir, stage)))
    return paths
