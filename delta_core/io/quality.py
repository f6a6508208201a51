"""``quality.json`` and ``coverage.png`` in a work folder: the quality estimate of its latest
stage (:mod:`delta_core.quality`) from the recording's depth frames and the stage's fit.

Per used frame, the stage's posed body (stage 1: the fitted model in each frame's pose; stages
2 and 3: the per-frame alignments) is checked against that frame's depth image
(:func:`~delta_core.geometry.coverage.frame_coverage`); the counts over all frames give the
regions' coverage and the UV map. Written after every stage by :mod:`delta_core.pipeline`.
"""

from __future__ import annotations

import io
import json
from functools import cache
from pathlib import Path

import jax.numpy as jnp
import numpy as np
from PIL import Image

from delta_core.geometry.coverage import (
    DEFAULT_COVERAGE,
    Coverage,
    CoverageSettings,
    accumulate,
    body_regions,
    frame_coverage,
    region_coverage,
    vertex_areas,
    vertex_normals_np,
)
from delta_core.geometry.uv_atlas import UvAtlas, uv_atlas
from delta_core.io.model_file import load_model
from delta_core.io.recording import open_recording
from delta_core.io.work_folder import (
    Stage2Result,
    completed_stages,
    latest_result,
    load_stats,
    write_atomic,
)
from delta_core.model import DeltaModel, rest_vertices
from delta_core.quality import arm_abduction_deg, coverage_map, estimate_quality, vertex_confidence
from delta_core.stages.posed import posed_model

QUALITY_FILE = "quality.json"
COVERAGE_FILE = "coverage.png"
#: Side (texels) of ``coverage.png``.
MAP_SIZE = 256


@cache
def _model(sex: str) -> DeltaModel:
    return load_model(sex)


@cache
def _atlas(sex: str, size: int) -> UvAtlas:
    model = _model(sex)
    return uv_atlas(np.asarray(model.uvs), np.asarray(model.uv_faces), size)


def recording_coverage(recording_dir: Path, work_dir: Path,
                       settings: CoverageSettings = DEFAULT_COVERAGE
                       ) -> tuple[DeltaModel, Coverage, dict]:
    """The model, the :class:`~delta_core.geometry.coverage.Coverage` of the work folder's
    latest stage over the recording's used frames, and the stage's statistics."""
    result = latest_result(work_dir)
    stats = load_stats(work_dir, result.stage)
    model = _model(stats["sex"])
    faces = np.asarray(model.fine.faces)
    if isinstance(result, Stage2Result):
        posed = np.asarray(result.alignments)
    else:
        posed = np.asarray(posed_model(model, result.beta, result.beta_head, None,
                                       result.theta, result.trans))
    frames = []
    with open_recording(Path(recording_dir)) as rec:
        place = {f.index: k for k, f in enumerate(rec.manifest.frames)}
        intr = rec.manifest.rig.depth
        for verts, index in zip(posed, result.frames, strict=True):
            frames.append(frame_coverage(verts, faces, rec.depth_m(place[int(index)]), intr,
                                         settings))
    return model, accumulate(frames, posed.shape[1], settings), stats


def quality_document(recording_dir: Path, work_dir: Path,
                     settings: CoverageSettings = DEFAULT_COVERAGE
                     ) -> tuple[dict, np.ndarray]:
    """The ``quality`` document of the work folder's latest stage and its coverage map
    ``(MAP_SIZE, MAP_SIZE, 4)`` uint8 RGBA."""
    model, coverage, stats = recording_coverage(recording_dir, work_dir, settings)
    result = latest_result(work_dir)
    faces = np.asarray(model.fine.faces)
    template = np.asarray(model.fine.template, np.float64)
    regions = body_regions(np.asarray(model.fine.skin_weights), model.joint_names,
                           vertex_normals_np(template, faces))
    shaped = np.asarray(rest_vertices(model.fine, jnp.asarray(result.beta),
                                      jnp.asarray(result.beta_head)))
    shares = region_coverage(coverage, regions, vertex_areas(shaped, faces), settings)
    stage_stats = {s: load_stats(work_dir, s) for s in completed_stages(work_dir)}
    doc = estimate_quality(result.stage, shares, stage_stats,
                           arm_abduction_deg(result.joints, model.joint_names))
    doc["frames_checked"] = coverage.frames
    image = coverage_map(_atlas(stats["sex"], MAP_SIZE), faces,
                         vertex_confidence(coverage, settings))
    return doc, image


def write_quality(recording_dir: Path, work_dir: Path) -> dict:
    """Write ``quality.json`` and ``coverage.png`` of the work folder's latest stage; returns
    the document."""
    doc, image = quality_document(recording_dir, work_dir)
    png = io.BytesIO()
    Image.fromarray(image, "RGBA").save(png, format="PNG")
    write_atomic(Path(work_dir) / COVERAGE_FILE, lambda f: f.write(png.getvalue()))
    write_atomic(Path(work_dir) / QUALITY_FILE,
                 lambda f: f.write(json.dumps(doc, indent=1).encode()))
    return doc


def read_quality(work_dir: Path) -> dict | None:
    """``quality.json`` of a work folder, or None when it has none."""
    path = Path(work_dir) / QUALITY_FILE
    return json.loads(path.read_text()) if path.is_file() else None
