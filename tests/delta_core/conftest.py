"""Meshes and work folders built by code for the core's tests."""

from __future__ import annotations

import json
from pathlib import Path

import jax
import numpy as np
import pytest

from delta_core.io.work_folder import Stage1Result, Stage2Result, save_stats
from delta_core.synth.truth import truth_stage_arrays


def uv_plane(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A flat 1 m square in z = 0 (normal +z) as an n x n vertex grid: vertices (n², 3),
    counter-clockwise faces (2(n-1)², 3) and UVs (n², 2) = (x, y)."""
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    vertices = np.stack([x.ravel(), y.ravel(), np.zeros(n * n)], axis=1)
    i = np.arange(n - 1)
    a = (i[None, :] + n * i[:, None]).ravel()
    faces = np.concatenate([np.stack([a, a + 1, a + n + 1], 1),
                            np.stack([a, a + n + 1, a + n], 1)])
    return vertices, faces, vertices[:, :2].copy()


def truth_work_folder(model, recording: Path, work: Path, beta_error: float,
                      stages: tuple[str, ...] = ("stage1", "stage2")) -> Stage2Result:
    """``stages``' files (stage1, stage2) of a `delta synth` recording from its true poses
    and a shape ``beta_error`` off (per component); returns the stage-2 result."""
    gt = recording / "ground_truth"
    subject = json.loads((gt / "subject.json").read_text())
    frames = json.loads((gt / "frames.json").read_text())
    wrong = np.asarray(subject["beta"]) + beta_error * np.random.default_rng(0).normal(size=20)
    arrays = truth_stage_arrays(model, {**subject, "beta": wrong.tolist()}, frames)
    truth = Stage2Result(**arrays)
    work.mkdir(parents=True)
    stats = {"sex": model.sex, "fps": 1.0, "frames": len(truth.frames)}
    for stage in stages:
        save_stats(work, stage, {"stage": stage, **stats})
    Stage1Result(**{k: v for k, v in arrays.items()
                    if k not in ("offsets", "alignments")}).save(work)
    if "stage2" in stages:
        truth.save(work)
    return truth


@pytest.fixture()
def x64():
    """Enable float64 for the test, restore afterwards."""
    previous = jax.config.jax_enable_x64
    jax.config.update("jax_enable_x64", True)
    yield
    jax.config.update("jax_enable_x64", previous)
