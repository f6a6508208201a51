"""Coverage: which vertices of the posed body a depth image saw, and per-region shares, on the
built model posed in front of a pinhole camera with depth images rendered from it."""

from __future__ import annotations

import numpy as np
import pytest
from delta_recording import Intrinsics
from scipy.spatial.transform import Rotation

from delta_core.geometry.coverage import (
    REGIONS,
    CoverageSettings,
    accumulate,
    body_regions,
    frame_coverage,
    region_coverage,
    vertex_areas,
    vertex_normals_np,
)
from delta_core.objectives.surface import MODEL_TO_CAMERA

#: A small depth camera that sees the whole body at 2.5 m (pixels of 1.6 cm there).
INTR = Intrinsics(fx=160.0, fy=160.0, cx=79.5, cy=159.5)
SIZE = (320, 160)  # (H, W)


def render_depth(vertices: np.ndarray, faces: np.ndarray, size=SIZE,
                 intr: Intrinsics = INTR) -> np.ndarray:
    """Depth (H,W) metres (0: no hit) of the mesh seen by the pinhole camera at the origin."""
    import open3d as o3d

    h, w = size
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(np.ascontiguousarray(vertices, np.float32)),
                        o3d.core.Tensor(np.ascontiguousarray(faces, np.uint32)))
    u, v = np.meshgrid(np.arange(w), np.arange(h))
    rays = np.stack([(u - intr.cx) / intr.fx, (v - intr.cy) / intr.fy, np.ones_like(u, float)],
                    -1).reshape(-1, 3)
    t = scene.cast_rays(o3d.core.Tensor(np.concatenate(
        [np.zeros_like(rays), rays], 1).astype(np.float32)))["t_hit"].numpy()
    depth = np.where(np.isfinite(t), t, 0.0)  # rays have z = 1: t is the depth
    return depth.reshape(h, w)


@pytest.fixture(scope="module")
def body(female_model):
    """The mean female body: rest vertices (model frame), faces, regions and vertex areas."""
    rest = np.asarray(female_model.fine.template, np.float64)
    faces = np.asarray(female_model.fine.faces)
    regions = body_regions(np.asarray(female_model.fine.skin_weights),
                           female_model.joint_names, vertex_normals_np(rest, faces))
    return rest, faces, regions, vertex_areas(rest, faces)


def posed(rest: np.ndarray, turn_deg: float) -> np.ndarray:
    """The rest body turned ``turn_deg`` about the vertical (0: facing the camera), in the
    depth camera's frame 2.5 m away."""
    turned = rest @ Rotation.from_euler("y", turn_deg, degrees=True).as_matrix().T
    return turned @ MODEL_TO_CAMERA.T + np.array([0.0, 0.85, 2.5])


def test_regions_follow_the_skinning_and_the_normals(body):
    rest, _, regions, areas = body
    assert regions.names == REGIONS
    for name in REGIONS:
        assert regions.mask(name).any(), name
    centre = lambda name: rest[regions.mask(name)].mean(axis=0)  # noqa: E731
    assert centre("head")[1] > centre("torso_front")[1] > centre("left_leg")[1]
    assert centre("left_arm")[0] > 0.15 > -0.15 > centre("right_arm")[0]  # left at +x
    assert centre("torso_front")[2] > centre("torso_back")[2]
    assert centre("torso_left")[0] > centre("torso_right")[0]
    assert abs(areas.sum() - 1.6) < 0.4  # an adult's skin: about 1.6 m²


def test_a_front_view_covers_the_front_and_not_the_back(body):
    rest, faces, regions, areas = body
    verts = posed(rest, 0.0)
    frame = frame_coverage(verts, faces, render_depth(verts, faces), INTR)
    settings = CoverageSettings(min_frames=1)
    shares = region_coverage(accumulate([frame], len(rest), settings), regions, areas, settings)
    assert shares["torso_front"]["covered"] > 0.85
    assert shares["torso_back"]["seen"] == 0.0
    assert 0.1 < shares["head"]["covered"] < 0.5  # the face, not the back of the head
    for side in ("left_leg", "right_leg", "left_arm", "right_arm"):
        assert 0.2 < shares[side]["covered"] < 0.75, side  # the front half of a limb
    assert np.all(frame.incidence[frame.seen] >= CoverageSettings().min_cos)


def test_turning_round_covers_the_back_and_counts_frames(body):
    rest, faces, regions, areas = body
    frames = []
    for turn in np.arange(0.0, 360.0, 45.0):  # as `delta synth --motion static8`
        verts = posed(rest, turn)
        frames.append(frame_coverage(verts, faces, render_depth(verts, faces), INTR))
    cov = accumulate(frames, len(rest))
    shares = region_coverage(cov, regions, areas)
    for name in ("torso_front", "torso_back", "torso_left", "torso_right"):
        assert shares[name]["covered"] > 0.5, name
    assert cov.frames == 8 and cov.seen_count.max() <= 8
    # the back alone: turned away, the front is never seen
    back = accumulate(frames[4:5], len(rest), CoverageSettings(min_frames=1))
    shares = region_coverage(back, regions, areas, CoverageSettings(min_frames=1))
    assert shares["torso_back"]["covered"] > 0.85 and shares["torso_front"]["seen"] == 0.0


def test_what_stands_in_front_of_the_body_hides_it(body):
    rest, faces, regions, areas = body
    verts = posed(rest, 0.0)
    depth = render_depth(verts, faces)
    depth[:, :80] = np.where(depth[:, :80] > 0, 1.0, 0.0)  # a board 1 m away: image left half
    frame = frame_coverage(verts, faces, depth, INTR)
    left_of_image = verts[:, 0] < -0.05  # x right: the person's right side faces it
    assert not frame.seen[left_of_image].any()
    assert frame.seen[verts[:, 0] > 0.05].mean() > 0.3


def test_nothing_measured_means_nothing_seen(body):
    rest, faces, _, _ = body
    verts = posed(rest, 0.0)
    frame = frame_coverage(verts, faces, np.zeros(SIZE), INTR)
    assert not frame.seen.any() and not frame.incidence.any()
    shifted = frame_coverage(verts, faces, render_depth(verts + [0, 0, 0.2], faces), INTR)
    assert not shifted.seen.any()  # measured 20 cm behind the model: not this surface
