"""Which parts of the body the depth camera saw: per frame, per vertex, accumulated over a
recording, and summed over body regions.

A vertex of the posed model (depth-camera frame: x right, y down, z forward, metres) is *seen*
in a frame when

- its normal faces the camera: ``cos`` of the angle between the normal and the ray to the
  camera (its *incidence*) is at least ``min_cos``;
- it projects inside the depth image; and
- the depth measured at that pixel agrees with the vertex's depth within
  ``depth_tolerance_m``. A vertex hidden behind another part of the body (an arm in front of
  the trunk) or behind something else has a nearer measured depth there, and one outside the
  person's silhouette a farther one (or none), so this one test also handles occlusion.

Over frames each vertex keeps how often it was seen, how often at a *good* incidence
(``cos >= good_cos``) and its best incidence. A body *region* (:data:`REGIONS`) is the set of
vertices whose dominant skinning joint belongs to it; the trunk is split into front, back, left
and right by the rest-pose normal. A region's coverage is the share of its surface area
(vertex areas: a third of each adjacent triangle) seen at good incidence in at least
``min_frames`` frames.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from delta_core.geometry.camera import Intrinsics, project

#: Body regions, in the order of :attr:`BodyRegions.names`. "left" is the person's left.
REGIONS = ("head", "torso_front", "torso_back", "torso_left", "torso_right", "left_arm",
           "right_arm", "left_hand", "right_hand", "left_leg", "right_leg", "left_foot",
           "right_foot")

#: Dominant skinning joint (``cmu_mb`` bone names) -> region; trunk joints map to "torso"
#: (split by the rest-pose normal).
JOINT_REGIONS = {
    "Head": "head", "Neck": "head", "Neck1": "head",
    "Hips": "torso", "LowerBack": "torso", "Spine": "torso", "Spine1": "torso",
    "LHipJoint": "torso", "RHipJoint": "torso", "LeftShoulder": "torso",
    "RightShoulder": "torso",
    "LeftArm": "left_arm", "LeftForeArm": "left_arm",
    "RightArm": "right_arm", "RightForeArm": "right_arm",
    "LeftHand": "left_hand", "LThumb": "left_hand", "LeftFingerBase": "left_hand",
    "LeftHandFinger1": "left_hand",
    "RightHand": "right_hand", "RThumb": "right_hand", "RightFingerBase": "right_hand",
    "RightHandFinger1": "right_hand",
    "LeftUpLeg": "left_leg", "LeftLeg": "left_leg",
    "RightUpLeg": "right_leg", "RightLeg": "right_leg",
    "LeftFoot": "left_foot", "LeftToeBase": "left_foot",
    "RightFoot": "right_foot", "RightToeBase": "right_foot",
}


@dataclass(frozen=True)
class CoverageSettings:
    """``min_cos``: the least incidence of a seen vertex; ``good_cos``: a good incidence;
    ``depth_tolerance_m``: measured and model depth agree within this; ``min_frames``: a
    vertex counts as covered when seen at good incidence in at least this many frames."""

    min_cos: float = 0.2
    good_cos: float = 0.5
    depth_tolerance_m: float = 0.04
    min_frames: int = 2


#: The default settings.
DEFAULT_COVERAGE = CoverageSettings()


@dataclass(frozen=True)
class FrameCoverage:
    """One frame: ``seen (V,)`` bool and ``incidence (V,)`` float32, the cos between normal
    and the ray to the camera (0 where not seen)."""

    seen: np.ndarray
    incidence: np.ndarray


@dataclass(frozen=True)
class Coverage:
    """Accumulated over ``frames`` frames: per vertex ``seen_count (V,)`` frames seen,
    ``good_count (V,)`` frames seen at good incidence, ``best_incidence (V,)`` the largest
    incidence seen (0: never seen)."""

    frames: int
    seen_count: np.ndarray
    good_count: np.ndarray
    best_incidence: np.ndarray


@dataclass(frozen=True)
class BodyRegions:
    """``label (V,)`` int: each vertex's index into ``names`` (:data:`REGIONS`)."""

    names: tuple[str, ...]
    label: np.ndarray

    def mask(self, name: str) -> np.ndarray:
        """(V,) bool: the vertices of region ``name``."""
        return self.label == self.names.index(name)


def vertex_normals_np(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Unit, area-weighted vertex normals (V,3) of ``vertices (V,3)`` with ``faces (F,3)``
    (counter-clockwise = outward); isolated vertices get a zero normal."""
    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces)
    face_n = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    acc = np.zeros_like(v)
    for k in range(3):
        np.add.at(acc, f[:, k], face_n)
    norm = np.linalg.norm(acc, axis=1, keepdims=True)
    return np.where(norm > 1e-15, acc / np.maximum(norm, 1e-15), 0.0)


def vertex_areas(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(V,) surface area (m²) per vertex: a third of each adjacent triangle's."""
    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces)
    area = 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]),
                                axis=1)
    out = np.zeros(len(v))
    for k in range(3):
        np.add.at(out, f[:, k], area / 3.0)
    return out


def frame_coverage(vertices: np.ndarray, faces: np.ndarray, depth_m: np.ndarray,
                   intr: Intrinsics, settings: CoverageSettings = CoverageSettings()
                   ) -> FrameCoverage:
    """Which of the posed ``vertices (V,3)`` (depth-camera frame, metres; ``faces (F,3)``)
    the depth image ``depth_m (H,W)`` (metres, 0 = no return) with intrinsics ``intr`` saw."""
    v = np.asarray(vertices, np.float64)
    normals = vertex_normals_np(v, faces)
    dist = np.linalg.norm(v, axis=1)
    cos = -np.einsum("vc,vc->v", normals, v) / np.maximum(dist, 1e-9)
    facing = (cos >= settings.min_cos) & (v[:, 2] > 0)
    uv = np.rint(project(v, intr))
    h, w = depth_m.shape
    ok = facing & np.isfinite(uv).all(axis=1)
    u = np.where(ok, uv[:, 0], -1).astype(np.int64)
    r = np.where(ok, uv[:, 1], -1).astype(np.int64)
    ok &= (u >= 0) & (u < w) & (r >= 0) & (r < h)
    measured = np.zeros(len(v))
    measured[ok] = depth_m[r[ok], u[ok]]
    seen = ok & (measured > 0) & (np.abs(measured - v[:, 2]) <= settings.depth_tolerance_m)
    return FrameCoverage(seen, np.where(seen, cos, 0.0).astype(np.float32))


def accumulate(frames: Iterable[FrameCoverage], n_vertices: int,
               settings: CoverageSettings = CoverageSettings()) -> Coverage:
    """The per-vertex counts and best incidence over ``frames``."""
    seen = np.zeros(n_vertices, np.int32)
    good = np.zeros(n_vertices, np.int32)
    best = np.zeros(n_vertices, np.float32)
    count = 0
    for frame in frames:
        count += 1
        seen += frame.seen
        good += frame.seen & (frame.incidence >= settings.good_cos)
        best = np.maximum(best, frame.incidence)
    return Coverage(count, seen, good, best)


def body_regions(skin_weights: np.ndarray, joint_names: tuple[str, ...] | list[str],
                 rest_normals: np.ndarray) -> BodyRegions:
    """Regions of the vertices from ``skin_weights (V,J)`` (each vertex's dominant joint by
    :data:`JOINT_REGIONS`; joints not listed count as trunk) and, for the trunk, the
    ``rest_normals (V,3)`` in the model's frame (+Y up, facing +Z, the person's left at +X):
    front where the normal points more forward than sideways, back more backward, else the
    side it points to."""
    dominant = np.asarray(skin_weights).argmax(axis=1)
    names = list(joint_names)
    coarse = np.array([JOINT_REGIONS.get(names[j], "torso") for j in dominant], dtype=object)
    n = np.asarray(rest_normals, np.float64)
    torso = np.where(n[:, 2] >= np.abs(n[:, 0]), "torso_front",
                     np.where(-n[:, 2] >= np.abs(n[:, 0]), "torso_back",
                              np.where(n[:, 0] > 0, "torso_left", "torso_right")))
    region = np.where(coarse == "torso", torso, coarse)
    index = {name: k for k, name in enumerate(REGIONS)}
    return BodyRegions(REGIONS, np.array([index[r] for r in region], np.int32))


def covered(coverage: Coverage, settings: CoverageSettings = CoverageSettings()) -> np.ndarray:
    """(V,) bool: vertices seen at good incidence in at least ``min_frames`` frames."""
    return coverage.good_count >= settings.min_frames


def region_coverage(coverage: Coverage, regions: BodyRegions, areas: np.ndarray,
                    settings: CoverageSettings = CoverageSettings()) -> dict[str, dict]:
    """Per region: ``covered`` the share of its area seen at good incidence in at least
    ``min_frames`` frames, ``seen`` the share seen at all, ``mean_frames`` the area-weighted
    mean number of frames a point was seen in and ``area_m2``."""
    good = covered(coverage, settings)
    out = {}
    for k, name in enumerate(regions.names):
        m = regions.label == k
        a = areas[m]
        total = float(a.sum())
        if total <= 0:
            out[name] = {"covered": 0.0, "seen": 0.0, "mean_frames": 0.0, "area_m2": 0.0}
            continue
        out[name] = {"covered": float(a[good[m]].sum() / total),
                     "seen": float(a[coverage.seen_count[m] > 0].sum() / total),
                     "mean_frames": float((a * coverage.seen_count[m]).sum() / total),
                     "area_m2": total}
    return out
