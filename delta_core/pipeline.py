"""The reconstruction pipeline as stages over a work folder: the drivers that connect the
recording reader, the fitting stages and the avatar export. Used in-process by
``delta reconstruct`` and, one stage per task, by the Celery workers.

Work folder: ``stage1.npz`` + ``stage1.json`` after stage 1 (shape, per-frame poses and fit
statistics). Each stage reads the recording and the earlier stages' files and writes its own,
so stages can run on different machines with the folder synced through object storage.
"""

from __future__ import annotations

import json
import shutil
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from delta_core.errors import DeltaError, FitError

if TYPE_CHECKING:  # the stages are imported where they run: the CLI starts without JAX
    from delta_core.geometry.camera import StereoRig
    from delta_core.model import DeltaModel
    from delta_core.stages.correspondence import PinholeGrid
    from delta_core.stages.stage2 import Stage2Frame

STAGES = ("stage1", "stage2", "stage3")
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
              progress: Progress | None = None, full_resolution: bool | None = None) -> dict:
    """Run one stage on the recording (folder or archive); returns its JSON-able statistics.
    ``full_resolution``: stage 2's E_U also at the colour camera's full resolution (None:
    ``CoreSettings.stage2_full_resolution``)."""
    if stage not in STAGES:
        raise DeltaError(f"unknown stage {stage!r} (stages: {', '.join(STAGES)})")
    earlier = STAGES[: STAGES.index(stage)]
    missing = [s for s in earlier if not (work_dir / f"{s}.json").is_file()]
    if missing:
        raise FitError(f"{stage} needs the result of {missing[0]} in {work_dir}")
    work_dir.mkdir(parents=True, exist_ok=True)
    if stage == "stage2":
        return _stage2(recording_dir, work_dir, progress, full_resolution)
    return {"stage1": _stage1, "stage3": _stage3}[stage](recording_dir, work_dir, sex, progress)


def stage2_settings(full_resolution: bool | None = None):
    """Stage 2's settings: the defaults, or with ``full_resolution`` a fourth round with E_U
    at the colour camera's full resolution (None: ``CoreSettings.stage2_full_resolution``)."""
    from delta_core.stages.stage2 import Stage2Settings

    settings = Stage2Settings()
    if _full_resolution(full_resolution):
        settings = replace(settings, rounds=4, image_scales=(0, 4, 2, 1))
    return settings


def _full_resolution(choice: bool | None) -> bool:
    """Stage 2's full-resolution choice: ``choice``, or ``CoreSettings``' when None."""
    from delta_core.settings import CoreSettings

    return CoreSettings().stage2_full_resolution if choice is None else choice


def _stage1(recording_dir: Path, work_dir: Path, sex: str | None,
            progress: Progress | None) -> dict:
    from delta_core.geometry.background import background_model
    from delta_core.geometry.cloud import frame_cloud
    from delta_core.io.model_file import load_model
    from delta_core.io.recording import open_recording
    from delta_core.stages.correspondence import PinholeGrid
    from delta_core.stages.stage1 import run_stage1

    started = time.perf_counter()
    with open_recording(Path(recording_dir)) as rec:
        manifest = rec.manifest
        rig = manifest.rig
        chosen = sex or manifest.subject.sex
        sexes = [chosen] if chosen else ["female", "male"]  # unknown: fit both, keep the better
        bg = background_model(rec.background_depth_m(), rig.depth)
        clouds = []
        for i in range(len(rec)):
            clouds.append(frame_cloud(rec.depth_m(i), None, bg, rig, max_points=6000, seed=i,
                                      with_free_space=True))
            if progress:
                progress(0.1 * (i + 1) / len(rec), f"frame {i + 1}/{len(rec)} read")
        frames = [f.index for f in manifest.frames]
        t_ms = [f.t_ms for f in manifest.frames]
        fps = manifest.fps
    load_s = time.perf_counter() - started
    intr = rig.depth
    d = manifest.depth
    grid = PinholeGrid.from_intrinsics(intr.fx, intr.fy, intr.cx, intr.cy, d.width, d.height)
    best = None
    for k, s in enumerate(sexes):
        def step(f: float, msg: str, k: int = k, s: str = s) -> None:
            if progress:
                progress(0.1 + 0.9 * (k + f) / len(sexes), f"{s}: {msg}")

        result = run_stage1(load_model(s), clouds, frames, grid, progress=step)
        score = float(np.nanmean([f.residual_mm for f in result.fits]))
        if best is None or score < best[2]:
            best = (s, result, score)
    sex_used, result, _ = best
    t_by_index = dict(zip(frames, t_ms, strict=True))
    np.savez(work_dir / "stage1.npz", beta=result.beta, beta_head=result.beta_head,
             theta=result.theta, trans=result.trans, joints=result.joints,
             frames=np.asarray(result.frames), t_ms=np.asarray([t_by_index[i]
                                                                for i in result.frames]))
    stats = {
        "stage": "stage1", "sex": sex_used, "fps": fps, "frames": len(frames),
        "frames_used": len(result.frames), "skipped_frames": list(result.skipped),
        "fits": [asdict(f) for f in result.fits],
        "timings": {"load_s": load_s, **result.timings,
                    "total_s": time.perf_counter() - started},
        "mean_residual_mm": float(np.nanmean([f.residual_mm for f in result.fits])),
        "mean_inlier_ratio": float(np.mean([f.inlier_ratio for f in result.fits])),
        "reinitialised_frames": [f.index for f in result.fits if f.reinitialised],
    }
    (work_dir / "stage1.json").write_text(json.dumps(stats, indent=1))
    return stats


def _stage2(recording_dir: Path, work_dir: Path, progress: Progress | None,
            full_resolution: bool | None) -> dict:
    """Per-frame alignments, personalised shape and texture from stage 1's fit, in one
    process (:func:`begin_stage2_steps` and the functions after it run it in parts)."""
    from delta_core.stages.stage2 import run_stage2

    started = time.perf_counter()
    inputs = _stage2_inputs(recording_dir, work_dir, progress=progress)
    load_s = time.perf_counter() - started

    def step(f: float, msg: str) -> None:
        if progress:
            progress(0.05 + 0.95 * f, msg)

    s1, settings = inputs.stage1, stage2_settings(full_resolution)
    result = run_stage2(inputs.model, s1["beta"], s1["beta_head"], s1["theta"], s1["trans"],
                        inputs.frames, inputs.background_color, inputs.rig, inputs.grid,
                        settings, progress=step,
                        solvers=_stage2_solvers(inputs.stats["sex"], settings))
    return _write_stage2(work_dir, inputs, result,
                         {"load_s": load_s, **result.timings,
                          "total_s": time.perf_counter() - started})


# --- stage 2 in parts ---------------------------------------------------------------------
#
# The service spreads stage 2's per-frame steps over workers: ``begin_stage2_steps`` once,
# then per round ``stage2_part`` for each part of the frames (any worker, any order) and
# ``stage2_merge`` when all are done. They meet in the work folder: ``stage2/state_<r>.npz``
# (round r's start), ``stage2/part_<r>_<k>.npz`` (part k's alignments and poses); after the
# last round the folder holds what ``run_stage("stage2")`` writes and ``stage2/`` is removed.

def stage2_split(n_frames: int, frames_per_part: int) -> list[list[int]]:
    """The frames (0-based indices into stage 1's used frames) of each part: consecutive
    runs of ``frames_per_part``, the last run shorter."""
    if frames_per_part < 1:
        raise ValueError(f"frames_per_part must be >= 1, got {frames_per_part}")
    return [list(range(i, min(i + frames_per_part, n_frames)))
            for i in range(0, n_frames, frames_per_part)]


def begin_stage2_steps(recording_dir: Path, work_dir: Path,
                       full_resolution: bool | None = None) -> dict:
    """Round 0's state (``stage2/state_0.npz``, with the settings' choice that the later
    steps follow) and stage 1's texture (``texture_stage1.png``); returns
    ``{"frames": T, "rounds": R}``."""
    from delta_core.io.images import write_color
    from delta_core.stages.stage2 import begin_stage2

    if not (work_dir / "stage1.json").is_file():
        raise FitError(f"stage2 needs the result of stage1 in {work_dir}")
    inputs = _stage2_inputs(recording_dir, work_dir)
    full_resolution = _full_resolution(full_resolution)
    s1, p = inputs.stage1, inputs.problem(stage2_settings(full_resolution))
    state, initial = begin_stage2(p, s1["theta"], s1["trans"], inputs.frames)
    write_color(work_dir / "texture_stage1.png", initial.srgb)
    save_stage2_state(work_dir, state, rounds=[], full_resolution=full_resolution)
    return {"frames": len(inputs.frames), "rounds": p.settings.rounds}


def stage2_part(recording_dir: Path, work_dir: Path, rnd: int, part: int,
                frame_ids: list[int]) -> dict:
    """Round ``rnd``'s alignments and poses of ``frame_ids`` into
    ``stage2/part_<rnd>_<part>.npz``; returns its seconds."""
    from delta_core.stages.stage2 import align_frames

    inputs = _stage2_inputs(recording_dir, work_dir, frame_ids)
    state, _, full_resolution = load_stage2_state(work_dir, rnd)
    settings = stage2_settings(full_resolution)
    aligned = align_frames(inputs.problem(settings),
                           _stage2_solvers(inputs.stats["sex"], settings), state, frame_ids,
                           inputs.frames)
    np.savez(work_dir / "stage2" / f"part_{rnd}_{part}.npz", frame_ids=np.asarray(frame_ids),
             alignments=aligned.alignments, theta=aligned.theta, trans=aligned.trans,
             seen=aligned.seen, seconds=json.dumps(aligned.seconds))
    return aligned.seconds


def stage2_merge(recording_dir: Path, work_dir: Path, rnd: int, n_parts: int) -> dict | None:
    """Round ``rnd``'s step over all frames from its ``n_parts`` parts: the next round's state,
    or after the last round stage 2's outputs (returns their statistics; None before)."""
    from delta_core.io.images import read_texture
    from delta_core.stages.stage2 import AlignedFrames, finish_stage2, merge_aligned, next_round
    from delta_core.stages.texture_map import TextureMap

    started = time.perf_counter()
    inputs = _stage2_inputs(recording_dir, work_dir)
    state, rounds, full_resolution = load_stage2_state(work_dir, rnd)
    settings = stage2_settings(full_resolution)
    p, solvers = inputs.problem(settings), _stage2_solvers(inputs.stats["sex"], settings)
    parts = []
    for k in range(n_parts):
        path = work_dir / "stage2" / f"part_{rnd}_{k}.npz"
        if not path.is_file():
            raise FitError(f"stage2 round {rnd + 1}: part {k + 1} of {n_parts} is missing")
        with np.load(path) as z:
            parts.append((z["frame_ids"].tolist(), AlignedFrames(
                z["alignments"], z["theta"], z["trans"], z["seen"],
                json.loads(str(z["seconds"])))))
    order = [i for ids, _ in parts for i in ids]
    if order != list(range(len(inputs.frames))):
        raise FitError(f"stage2 round {rnd + 1}: its parts do not cover the frames in order")
    state, stats = next_round(p, solvers, state, merge_aligned([a for _, a in parts]),
                              inputs.frames)
    rounds = [*rounds, stats]
    if state.rnd < p.settings.rounds:
        save_stage2_state(work_dir, state, rounds, full_resolution)
        return None
    initial = read_texture(work_dir / "texture_stage1.png")  # only its colours are stored
    s1 = inputs.stage1
    result = finish_stage2(p, state, inputs.frames,
                           TextureMap(initial, np.ones(initial.shape[:2], np.float32)),
                           s1["theta"], s1["trans"], rounds)
    stats = _write_stage2(work_dir, inputs, result,
                          {"merge_s": time.perf_counter() - started})
    shutil.rmtree(work_dir / "stage2")
    return stats


@dataclass(frozen=True)
class _Stage2Inputs:
    """Stage 2's inputs read from a recording and stage 1's files."""

    stats: dict
    stage1: dict
    model: DeltaModel
    frames: list[Stage2Frame]
    background_color: np.ndarray
    rig: StereoRig
    grid: PinholeGrid

    def problem(self, settings):
        from delta_core.stages.stage2 import make_stage2_problem

        return make_stage2_problem(self.model, self.stage1["beta"], self.stage1["beta_head"],
                                   self.rig, self.grid, self.background_color, settings)


def _stage2_inputs(recording_dir: Path, work_dir: Path, frame_ids: list[int] | None = None,
                   progress: Progress | None = None) -> _Stage2Inputs:
    """Stage 1's files and the recording's frames ``frame_ids`` (indices into stage 1's used
    frames; all when None)."""
    from delta_core.geometry.background import background_model
    from delta_core.geometry.cloud import frame_cloud
    from delta_core.io.recording import open_recording
    from delta_core.stages.correspondence import PinholeGrid
    from delta_core.stages.stage2 import Stage2Frame

    stats = json.loads((work_dir / "stage1.json").read_text())
    with np.load(work_dir / "stage1.npz") as z:
        s1 = {k: z[k] for k in z.files}
    used = [int(i) for i in s1["frames"]]
    chosen = range(len(used)) if frame_ids is None else frame_ids
    with open_recording(Path(recording_dir)) as rec:
        manifest = rec.manifest
        rig = manifest.rig
        bg = background_model(rec.background_depth_m(), rig.depth)
        by_index = {f.index: k for k, f in enumerate(manifest.frames)}
        frames = []
        for n, i in enumerate(chosen):
            k = by_index[used[i]]
            depth = rec.depth_m(k)
            frames.append(Stage2Frame(frame_cloud(depth, None, bg, rig, max_points=8000, seed=k),
                                      rec.color(k), depth))
            if progress:
                progress(0.05 * (n + 1) / len(chosen), f"frame {n + 1}/{len(chosen)} read")
        background_color = rec.background_color()
    d, intr = manifest.depth, rig.depth
    grid = PinholeGrid.from_intrinsics(intr.fx, intr.fy, intr.cx, intr.cy, d.width, d.height)
    return _Stage2Inputs(stats, s1, _model(stats["sex"]), frames, background_color, rig, grid)


def _write_stage2(work_dir: Path, inputs: _Stage2Inputs, result, timings: dict) -> dict:
    """Stage 2's outputs: ``stage2.npz``, ``stage2.json``, ``texture.png``,
    ``texture_stage1.png``; returns the statistics."""
    from delta_core.io.images import write_color

    s1, stage1 = inputs.stage1, inputs.stats
    np.savez(work_dir / "stage2.npz", beta=s1["beta"], beta_head=s1["beta_head"],
             offsets=result.offsets, theta=result.theta, trans=result.trans,
             joints=result.joints, frames=s1["frames"], t_ms=s1["t_ms"],
             alignments=result.alignments)
    write_color(work_dir / "texture.png", result.texture.srgb)
    write_color(work_dir / "texture_stage1.png", result.initial_texture.srgb)
    stats = {
        "stage": "stage2", "sex": stage1["sex"], "fps": stage1["fps"],
        "frames": stage1["frames"], "frames_used": len(s1["frames"]),
        "texture_size": int(result.texture.srgb.shape[0]),
        "texture_seen_fraction": float((result.texture.weight > 0).mean()),
        **result.stats, "timings": timings,
        "mean_residual_mm": float(np.nanmean([f["residual_mm"] for f in result.stats["fits"]])),
    }
    (work_dir / "stage2.json").write_text(json.dumps(stats, indent=1))
    return stats


def save_stage2_state(work_dir: Path, state, rounds: list[dict], full_resolution: bool) -> None:
    """``stage2/state_<round>.npz``: a :class:`~delta_core.stages.stage2.Stage2State`, the
    figures of the rounds before it and whether the run has the full-resolution round."""
    (work_dir / "stage2").mkdir(exist_ok=True)
    texture = {} if state.texture is None else {"texture_srgb": state.texture.srgb,
                                                "texture_weight": state.texture.weight}
    np.savez(work_dir / "stage2" / f"state_{state.rnd}.npz", rnd=state.rnd,
             offsets=state.offsets, theta=state.theta, trans=state.trans,
             alignments=state.alignments, window=np.asarray(state.window or (), np.int64),
             rounds=json.dumps(rounds), full_resolution=full_resolution, **texture)


def load_stage2_state(work_dir: Path, rnd: int):
    """Round ``rnd``'s state, the figures of the rounds before it and whether the run has the
    full-resolution round (:func:`stage2_settings`)."""
    from delta_core.stages.stage2 import Stage2State
    from delta_core.stages.texture_map import TextureMap

    path = work_dir / "stage2" / f"state_{rnd}.npz"
    if not path.is_file():
        raise FitError(f"stage2 round {rnd + 1} has no starting state ({path.name})")
    with np.load(path) as z:
        texture = (TextureMap(z["texture_srgb"], z["texture_weight"])
                   if "texture_srgb" in z.files else None)
        window = tuple(int(x) for x in z["window"]) or None
        state = Stage2State(int(z["rnd"]), z["offsets"], z["theta"], z["trans"],
                            z["alignments"], texture, window)
        return state, json.loads(str(z["rounds"])), bool(z["full_resolution"])


@cache
def _model(sex: str):
    from delta_core.io.model_file import load_model

    return load_model(sex)


@cache
def _stage2_solvers(sex: str, settings):
    """Stage 2's compiled solves for the model of ``sex`` (made once per process)."""
    from delta_core.stages.stage2 import make_stage2_solvers

    return make_stage2_solvers(_model(sex), settings)


def _stage3(recording_dir: Path, work_dir: Path, sex: str | None,
            progress: Progress | None) -> dict:
    """P∪ from stage 2's alignments, the shape refined on it and the displacement map."""
    import resource

    import jax.numpy as jnp

    from delta_core.geometry.background import background_model
    from delta_core.geometry.cloud import frame_cloud
    from delta_core.io.model_file import load_model
    from delta_core.io.recording import open_recording
    from delta_core.model import rest_vertices
    from delta_core.stages.correspondence import PinholeGrid
    from delta_core.stages.stage3 import Stage3Settings, fuse_frame, run_stage3

    started = time.perf_counter()
    stage2 = json.loads((work_dir / "stage2.json").read_text())
    with np.load(work_dir / "stage2.npz") as z:
        s2 = {k: z[k] for k in z.files}
    model = load_model(stage2["sex"])
    faces = np.asarray(model.fine.faces)
    settings = Stage3Settings()
    reference = np.asarray(rest_vertices(model.fine, jnp.asarray(s2["beta"]),
                                         jnp.asarray(s2["beta_head"]),
                                         jnp.asarray(s2["offsets"])))
    fused = []
    with open_recording(Path(recording_dir)) as rec:
        manifest = rec.manifest
        rig = manifest.rig
        bg = background_model(rec.background_depth_m(), rig.depth)
        d, intr = manifest.depth, rig.depth
        grid = PinholeGrid.from_intrinsics(intr.fx, intr.fy, intr.cx, intr.cy, d.width, d.height)
        by_index = {f.index: k for k, f in enumerate(manifest.frames)}
        for n, i in enumerate(s2["frames"]):
            k = by_index[int(i)]
            cloud = frame_cloud(rec.depth_m(k), None, bg, rig, seed=k)
            fused.append(fuse_frame(cloud, s2["alignments"][n], faces, reference, grid,
                                    settings, n_frames=len(s2["frames"]), seed=k))
            if progress:
                progress(0.6 * (n + 1) / len(s2["frames"]), f"frame {n + 1} reposed")
    fused_points = np.concatenate(fused)
    even = np.concatenate([np.full(len(f), n % 2 == 0) for n, f in enumerate(fused)])
    del fused
    fuse_s = time.perf_counter() - started
    if progress:
        progress(0.6, f"P∪: {len(fused_points)} points; refining the shape")
    result = run_stage3(model, s2["beta"], s2["beta_head"], s2["offsets"], fused_points,
                        settings, even)
    preview = np.random.default_rng(0).choice(len(fused_points),
                                              min(len(fused_points), 20_000), replace=False)
    np.savez(work_dir / "stage3.npz", **{**s2, "beta": result.shape.beta,
                                         "beta_head": result.shape.beta_head,
                                         "offsets": result.shape.offsets,
                                         "displacement": result.displacement,
                                         "fused_preview": fused_points[preview]})
    stats = {
        "stage": "stage3", "sex": stage2["sex"], "fps": stage2["fps"],
        "frames": stage2["frames"], "frames_used": len(s2["frames"]),
        **{k: v for k, v in result.stats.items() if k != "timings"},
        "mean_residual_mm": result.stats["rounds"][-1]["mean_distance_mm"],
        "peak_memory_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        "timings": {"fuse_s": fuse_s, **result.stats["timings"],
                    "total_s": time.perf_counter() - started},
    }
    (work_dir / "stage3.json").write_text(json.dumps(stats, indent=1))
    return stats


def completed_stages(work_dir: Path) -> list[str]:
    return [s for s in STAGES if (work_dir / f"{s}.json").is_file()]


def latest_result(work_dir: Path) -> tuple[str, dict, dict[str, np.ndarray]]:
    """The last completed stage of a work folder: its name, statistics and arrays.

    Every stage's ``<stage>.npz`` holds the whole avatar so far: ``beta``, ``beta_head``,
    per used frame ``theta (T,J,3)``, camera-frame ``trans (T,3)`` and ``joints (T,J,3)``,
    ``frames``, ``t_ms``; from stage 2 on also ``offsets (V,3)`` (rest pose, metres) and
    from stage 3 ``displacement (H,W)`` (metres along the normal, NaN outside the UV charts).
    The texture is ``texture.png`` beside them (from stage 2 on)."""
    done = [s for s in completed_stages(work_dir) if (work_dir / f"{s}.npz").is_file()]
    if not done:
        raise FitError(f"{work_dir} holds no stage result (stage1.npz, stage1.json)")
    stage = done[-1]
    stats = json.loads((work_dir / f"{stage}.json").read_text())
    with np.load(work_dir / f"{stage}.npz") as z:
        arrays = {k: z[k] for k in z.files}
    return stage, stats, arrays


def load_fitted(work_dir: Path):
    """The model and :class:`~delta_core.export.avatar.FittedAvatar` of a work folder's last
    completed stage, and that stage's statistics.

    Poses are converted to the model's y-up frame (translation ``MODEL_TO_CAMERAᵀ t``)."""
    from delta_core.export.avatar import FittedAvatar
    from delta_core.io.images import read_texture
    from delta_core.io.model_file import load_model
    from delta_core.objectives.surface import MODEL_TO_CAMERA

    _, stats, z = latest_result(work_dir)
    texture_path = work_dir / "texture.png"
    avatar = FittedAvatar(beta=z["beta"], beta_head=z["beta_head"], offsets=z.get("offsets"),
                          theta=z["theta"], trans=z["trans"] @ MODEL_TO_CAMERA,
                          fps=float(stats["fps"]),
                          texture=read_texture(texture_path) if texture_path.is_file() else None,
                          displacement=z.get("displacement"))
    return load_model(stats["sex"]), avatar, stats


def export_avatar(work_dir: Path, fmt: str = "glb", **options) -> bytes:
    """The avatar of a work folder as a file's bytes (options of
    :func:`delta_core.export.avatar.export_avatar`: lod, texture_size, pose, animation)."""
    from delta_core.export.avatar import export_avatar as export

    model, avatar, _ = load_fitted(work_dir)
    return export(model, avatar, fmt, **options)


def alignment_sequence(work_dir: Path) -> bytes:
    """Stage 2's per-frame alignments (the body with its per-frame soft-tissue motion) as a
    zip of binary PLY meshes ``frame_<index>.ply``, depth-camera frame, metres."""
    import io
    import zipfile

    import trimesh

    from delta_core.io.model_file import load_model

    if not (work_dir / "stage2.npz").is_file():
        raise FitError(f"{work_dir} holds no stage-2 alignments (run stage 2 first)")
    stats = json.loads((work_dir / "stage2.json").read_text())
    faces = np.asarray(load_model(stats["sex"]).fine.faces)
    buf = io.BytesIO()
    with np.load(work_dir / "stage2.npz") as z, zipfile.ZipFile(buf, "w") as zf:
        for index, verts in zip(z["frames"], z["alignments"], strict=True):
            mesh = trimesh.Trimesh(verts, faces, process=False)
            zf.writestr(f"frame_{int(index):06d}.ply", mesh.export(file_type="ply"))
    return buf.getvalue()


def poses_document(work_dir: Path) -> dict:
    """``poses.json``: per frame, named and all model joints in depth-camera coordinates (m),
    plus the pose parameters."""
    from delta_core.io.model_file import load_model

    _, stats, z = latest_result(work_dir)
    names = list(load_model(stats["sex"]).joint_names)
    frames = []
    for k, index in enumerate(z["frames"]):
        joints = z["joints"][k]
        frames.append({
            "index": int(index), "t_ms": float(z["t_ms"][k]),
            "joints": {n: joints[names.index(j)].round(5).tolist()
                       for n, j in NAMED_JOINTS.items()},
            "joints_m": joints.round(5).tolist(),
            "theta": z["theta"][k].round(6).tolist(), "trans_m": z["trans"][k].round(5).tolist(),
        })
    return {"frame": "depth camera (x right, y down, z forward), metres",
            "joint_names": names, "named_joints": NAMED_JOINTS, "fps": stats["fps"],
            "frames": frames}


def write_outputs(work_dir: Path, out_dir: Path) -> dict[str, Path]:
    """``avatar.glb`` (rigged, A-pose), ``avatar.json`` and ``poses.json`` into ``out_dir``."""
    from delta_core.export.avatar import measure_avatar

    model, avatar, stats = load_fitted(work_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = {"glb": out_dir / "avatar.glb", "json": out_dir / "avatar.json",
             "poses": out_dir / "poses.json"}
    paths["glb"].write_bytes(export_avatar(work_dir, "glb"))
    stages = {s: json.loads((work_dir / f"{s}.json").read_text())
              for s in completed_stages(work_dir)}
    doc = {"sex": stats["sex"], "model_version": model.meta.get("version"),
           "beta": avatar.beta.tolist(),
           "beta_head": None if avatar.beta_head is None else avatar.beta_head.tolist(),
           "measurements_m": measure_avatar(model, avatar),
           "stages": {s: {k: v for k, v in st.items() if k != "fits"} for s, st in stages.items()},
           "fits": {s: st.get("fits") for s, st in stages.items()}}
    paths["json"].write_text(json.dumps(doc, indent=1))
    paths["poses"].write_text(json.dumps(poses_document(work_dir)))
    return paths
