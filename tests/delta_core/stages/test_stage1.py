"""Stage 1 on recordings made by the project's own generator from the Delta model itself."""

from __future__ import annotations

import json

import numpy as np
import pytest

from delta_core.errors import FitError
from delta_core.geometry.cloud import FrameCloud
from delta_core.model import FROZEN_JOINTS
from delta_core.stages.correspondence import Correspondences, PinholeGrid
from delta_core.stages.stage1 import (
    Stage1Settings,
    _failed,
    _frozen_free,
    _LevelSolver,
    run_stage1,
)

GRID = PinholeGrid.from_intrinsics(365.5, 365.5, 255.5, 211.5, 512, 424)


def empty_cloud() -> FrameCloud:
    z = np.zeros((0, 3), np.float32)
    return FrameCloud(z, z, np.zeros((0, 3), np.uint8), np.zeros(0, bool),
                      np.zeros((0, 2), np.int32), z)




@pytest.mark.unit
def test_no_usable_frame_is_a_clear_error(male_model):
    with pytest.raises(FitError, match="no frame has at least"):
        run_stage1(male_model, [empty_cloud(), empty_cloud()], [0, 1], GRID)


@pytest.fixture(scope="module")
def clean_turn(male_model, tmp_path_factory):
    """A clean (noise-free, no extra detail) recording of an A-pose turned 45° more in each
    frame (the first 6 of 8 frames are used): no frame starts near the previous one's pose, so
    each first-interval frame's facing must be found on its own."""
    from delta_core.synth.generate import SynthSpec, generate

    spec = SynthSpec(motion="static8", frames=8, sex="male", seed=3, color_size=(160, 90),
                     texture_size=256, clean=True)
    return generate(tmp_path_factory.mktemp("stage1") / "clean", spec, male_model)


@pytest.mark.slow
def test_recovers_shape_and_pose_of_a_clean_model_recording(male_model, clean_turn):
    from delta_core.geometry.background import background_model
    from delta_core.geometry.cloud import frame_cloud
    from delta_core.io.recording import open_recording
    from delta_core.model import rest_vertices

    with open_recording(clean_turn) as rec:
        rig = rec.manifest.rig
        bg = background_model(rec.background_depth_m(), rig.depth)
        clouds = [frame_cloud(rec.depth_m(i), None, bg, rig, max_points=6000, seed=i,
                              with_free_space=True)
                  for i in range(6)]
    clouds.insert(3, empty_cloud())  # a frame where the person vanished: skipped, reported
    indices = [0, 1, 2, 99, 3, 4, 5]
    result = run_stage1(male_model, clouds, indices, GRID)
    assert result.skipped == (99,)
    assert result.frames == (0, 1, 2, 3, 4, 5)

    truth = json.loads((clean_turn / "ground_truth" / "subject.json").read_text())
    frames = json.loads((clean_turn / "ground_truth" / "frames.json").read_text())
    names = list(male_model.joint_names)
    order = [frames["joints"].index(n) for n in names]
    errors = np.stack([np.linalg.norm(result.joints[k] - np.asarray(f["joints_m"])[order], axis=1)
                       for k, f in enumerate(frames["frames"][:6])])
    body = [k for k, n in enumerate(names) if n not in FROZEN_JOINTS]  # hands, fingers, toes
    per_frame = errors[:, body].mean(axis=1)
    assert per_frame.max() < JOINT_MEAN_M and errors[:, body].max() < JOINT_MAX_M, per_frame

    fine = male_model.fine
    true_rest = np.asarray(rest_vertices(fine, np.asarray(truth["beta"], np.float32),
                                         np.asarray(truth["beta_head"], np.float32)))
    fit_rest = np.asarray(rest_vertices(fine, result.beta, result.beta_head))
    shape_error = np.linalg.norm(true_rest - fit_rest, axis=1).mean()
    assert shape_error < SHAPE_MEAN_M
    assert all(f.inlier_ratio > 0.9 for f in result.fits)
    assert np.isfinite(result.theta).all()

    # the subject stands still and turns: recognised, one body pose for all frames
    assert result.still
    free = [k for k, n in enumerate(names) if n not in FROZEN_JOINTS and k]
    assert np.allclose(result.theta[:, free], result.theta[:1, free])
    assert result.confidence.shape == (6, len(names))
    assert ((result.confidence >= 0) & (result.confidence <= 1)).all()
    # the stature of the known body (its rest surface's height)
    stature_error = np.ptp(fit_rest[:, 1]) - np.ptp(true_rest[:, 1])
    assert abs(stature_error) < STATURE_M, stature_error


# Measured on this recording: per-frame body-joint means 5-9 mm, worst joint 20 mm, mean
# rest-shape vertex error 18 mm (before each frame's facing was screened on its own: worst
# joint 329 mm, a far leg crossed over the near one). The bounds guard against regressions.
JOINT_MEAN_M, JOINT_MAX_M, SHAPE_MEAN_M = 0.02, 0.06, 0.03
STATURE_M = 0.008


def _matches(distances_m: np.ndarray) -> Correspondences:
    n = len(distances_m)
    return Correspondences(np.zeros((n, 3), np.int32), np.full((n, 3), 1 / 3, np.float32),
                           np.zeros((n, 3), np.float32), np.ones(n, np.float32),
                           distances_m.astype(np.float32), np.zeros((n, 3), np.float32))


@pytest.mark.unit
def test_free_space_matches_the_head_only(male_model):
    settings = Stage1Settings()
    solver = _LevelSolver(male_model, settings.fine, settings,
                          _frozen_free(male_model, FROZEN_JOINTS))
    on_head = np.asarray(male_model.fine.skin_weights)[:, male_model.joint_names.index("Head")]
    assert (solver.free_space_vertices == (on_head > 0.5)).all()
    assert solver.free_space_vertices.sum() > 2000
    assert not solver.free_space_vertices[~np.asarray(male_model.head_mask)].any()


@pytest.mark.unit
def test_a_residual_jump_or_lost_points_mark_an_interval_as_failed():
    s = Stage1Settings()
    rng = np.random.default_rng(0)
    good = [_matches(rng.uniform(0, 0.007, 1000)) for _ in range(3)]  # mean 3.5 mm
    recent = [0.0035] * 5
    assert not _failed(good, 1000, s, recent)
    assert not _failed(good, 1000, s, recent[:2])  # too little history to judge a jump
    # a limb lost inside the body: 5 % of the points 10 cm off doubles the mean distance
    limb = _matches(np.concatenate([rng.uniform(0, 0.007, 950), np.full(50, 0.1)]))
    assert _failed([good[0], limb, good[2]], 1000, s, recent)  # in any frame of the interval
    lost = _matches(rng.uniform(0, 0.007, 1000))
    lost.weights[:600] = 0  # most points unexplained by the model
    assert _failed(good[:2] + [lost], 1000, s, [])


@pytest.mark.slow
@pytest.mark.parametrize("level", ["coarse", "fine"])
def test_the_interval_jacobian_matches_autodiff(male_model, level):
    """The chain-rule Jacobian the solver uses equals forward-mode autodiff of its residuals
    (data terms of three frames, priors, velocities) at a random pose and shape."""
    import jax
    import jax.numpy as jnp
    from jax.flatten_util import ravel_pytree

    from delta_core.stages.stage1 import _frozen_free, _LevelSolver

    settings = Stage1Settings()
    free = _frozen_free(male_model, settings.frozen_joints)
    solver = _LevelSolver(male_model, getattr(settings, level), settings, free)
    rng = np.random.default_rng(0)
    lv = solver.level
    params = {"beta": jnp.asarray(rng.normal(0, 0.5, lv.n_shape), jnp.float32),
              "beta_head": jnp.asarray(rng.normal(0, 0.5, lv.n_head), jnp.float32),
              "theta": jnp.asarray(rng.normal(0, 0.2, (3, len(free), 3)), jnp.float32),
              "trans": jnp.asarray([[0.0, 0.1, 2.0 + 0.02 * t] for t in range(3)], jnp.float32)}
    verts = np.asarray(solver.posed(params))
    faces = solver.faces
    matches = []
    for t in range(3):
        tri = faces[rng.integers(0, len(faces), 200)]
        bary = rng.dirichlet(np.ones(3), 200).astype(np.float32)
        surface = np.einsum("nk,nkc->nc", bary, verts[t][tri])
        normals = rng.normal(size=(200, 3)).astype(np.float32)
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        matches.append(Correspondences(
            tri.astype(np.int32), bary, (surface + rng.normal(0, 0.02, (200, 3))).astype(
                np.float32), np.ones(200, np.float32), np.zeros(200, np.float32), normals))
    data = solver.interval_data(matches)
    flat, unravel = ravel_pytree(params)
    expect = jax.jacfwd(lambda f: solver.residuals(unravel(f), data))(flat)
    got = solver.jacobian(params, data)
    assert got.shape == expect.shape
    scale = float(jnp.abs(expect).max())
    assert float(jnp.abs(got - expect).max()) < 1e-4 * scale
    # the solver's normal equations, assembled from the per-frame blocks, are JᵀJ and Jᵀr
    r = solver.residuals(params, data)
    cost, jtj, jtr = solver.normal_equations(params, data)
    np.testing.assert_allclose(float(cost), 0.5 * float(jnp.sum(r * r)), rtol=1e-4)
    for got, want in ((jtj, expect.T @ expect), (jtr, expect.T @ r)):
        want = np.asarray(want)
        assert float(np.abs(np.asarray(got) - want).max()) < 1e-4 * float(np.abs(want).max())


@pytest.mark.unit
def test_intervals_a_step_apart_cover_every_frame_and_end_at_the_last():
    from delta_core.stages.stage1 import _interval_starts

    assert _interval_starts(6, 3, 1) == [0, 1, 2, 3]
    assert _interval_starts(7, 3, 2) == [0, 2, 4]
    assert _interval_starts(8, 3, 2) == [0, 2, 4, 5]   # the last moved to end at frame 7
    assert _interval_starts(2, 2, 2) == [0]
    for n, step in ((30, 2), (31, 2), (10, 3)):
        starts = _interval_starts(n, 3, step)
        covered = {s + k for s in starts for k in range(3)}
        assert covered == set(range(n)) and starts[-1] == n - 3
    with pytest.raises(ValueError, match="interval_step"):
        _interval_starts(6, 3, 0)


@pytest.mark.unit
def test_the_next_interval_starts_from_the_kept_frames_and_extrapolates_the_new_ones():
    import jax.numpy as jnp

    from delta_core.stages.stage1 import _shift

    theta = jnp.zeros((3, 2, 3)).at[:, 0, 1].set(jnp.asarray([0.0, 0.1, 0.2]))
    trans = jnp.asarray([[0.0, 0.0, 2.0], [0.1, 0.0, 2.0], [0.2, 0.0, 2.0]])
    one = _shift({"theta": theta, "trans": trans}, 3)
    two = _shift({"theta": theta, "trans": trans}, 3, 2)
    np.testing.assert_allclose(one["trans"][:, 0], [0.1, 0.2, 0.3], atol=1e-6)
    np.testing.assert_allclose(two["trans"][:, 0], [0.2, 0.3, 0.4], atol=1e-6)
    np.testing.assert_allclose(two["theta"][:, 0, 1], [0.2, 0.3, 0.4], atol=1e-6)
