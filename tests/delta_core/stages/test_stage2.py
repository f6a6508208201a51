"""Stage 2 on a recording made by the project's own generator, started from a perturbed
version of the true pose (stage 1's job is tested elsewhere)."""

from __future__ import annotations

import json

import jax.numpy as jnp
import numpy as np
import pytest

from delta_core.model import shaped_share
from delta_core.stages.correspondence import PinholeGrid
from delta_core.stages.posed import posed_model
from delta_core.stages.stage2 import Stage2Settings, solve_offsets
from delta_core.stages.texture_map import TextureSettings
from delta_core.synth.truth import stage_poses

GRID = PinholeGrid.from_intrinsics(365.5, 365.5, 255.5, 211.5, 512, 424)


@pytest.mark.unit
def test_offsets_are_recovered_from_alignments_in_known_poses(female_model):
    from delta_core.model import rest_vertices, vertex_normals
    from delta_core.objectives.coupling import mesh_edges

    body = female_model.fine
    rng = np.random.default_rng(0)
    beta, head = jnp.asarray(rng.normal(0, 1, 20), jnp.float32), jnp.zeros(20)
    rest = np.asarray(rest_vertices(body, beta, head))
    normals = np.asarray(vertex_normals(jnp.asarray(rest), body.faces))
    truth = (0.004 * np.sin(12 * rest[:, 1])[:, None] * normals).astype(np.float32)
    n_j = len(female_model.joint_names)
    theta = jnp.asarray(rng.normal(0, 0.15, (3, n_j, 3)), jnp.float32)
    trans = jnp.asarray([[0.0, 0.9, 2.2], [0.1, 0.8, 2.0], [-0.1, 0.9, 2.4]], jnp.float32)
    aligned = posed_model(female_model, beta, head, truth, theta, trans)
    edges = jnp.asarray(mesh_edges(np.asarray(body.faces)))
    conf = jnp.ones(aligned.shape[:2])
    everywhere = jnp.ones(rest.shape[0])
    got = np.asarray(solve_offsets(female_model, beta, head, theta, trans, aligned, conf, edges,
                                   1e-3, 300, everywhere))
    assert np.linalg.norm(got - truth, axis=1).mean() < 1e-4
    # smoothing pulls an unseen vertex towards its neighbours' offsets
    unseen = conf.at[:, 100].set(0.0)
    got = np.asarray(solve_offsets(female_model, beta, head, theta, trans, aligned, unseen,
                                   edges, 1e-2, 300, everywhere))
    assert np.linalg.norm(got[100] - truth[100]) < 1e-3
    # confined by the shaped share: none on the hands and fingers, whatever the
    # alignments say there; offsets the share allows are recovered
    share = np.asarray(shaped_share(female_model))
    allowed = truth * share[:, None]
    aligned = posed_model(female_model, beta, head, allowed, theta, trans)
    aligned = aligned.at[:, share == 0].add(0.01)
    got = np.asarray(solve_offsets(female_model, beta, head, theta, trans, aligned, conf, edges,
                                   1e-3, 300, jnp.asarray(share)))
    assert np.abs(got[share == 0]).max() == 0.0 and (share == 0).sum() > 500
    body = share == 1
    assert np.linalg.norm(got[body] - allowed[body], axis=1).mean() < 2e-4


@pytest.mark.unit
def test_the_pose_refit_keeps_a_hidden_limb_where_it_was(female_model):
    """An arm the camera does not see stays in its last pose: without the unseen vertices in
    the fit, the prior alone would move it."""
    from dataclasses import replace

    from delta_core.model import FROZEN_JOINTS
    from delta_core.stages.posed import camera_joints
    from delta_core.stages.stage2 import make_pose_solver, refit_poses

    names = female_model.joint_names
    theta = np.zeros((1, len(names), 3), np.float32)
    theta[0, names.index("LeftArm")] = [0.0, 0.0, 0.6]
    theta[0, names.index("LeftForeArm")] = [0.0, 1.0, 0.0]
    trans = np.array([[0.0, 0.2, 2.2]], np.float32)
    beta, head = jnp.zeros(20), jnp.zeros(20)
    offsets = np.zeros((len(female_model.fine.template), 3), np.float32)
    aligned = np.asarray(posed_model(female_model, beta, head, offsets, theta, trans))
    arm = [names.index(n) for n in ("LeftArm", "LeftForeArm", "LeftHand", "LThumb",
                                    "LeftFingerBase", "LeftHandFinger1")]
    seen = (np.asarray(female_model.fine.skin_weights)[:, arm].sum(1) <= 0.1)[None]
    free = np.array([j for j, n in enumerate(names) if n not in FROZEN_JOINTS], np.int32)
    before = camera_joints(female_model, beta, head, offsets, theta, trans)[0]
    moved = {}
    for hidden_points in (0, 1000):
        s = replace(Stage2Settings(), pose_hidden_points=hidden_points)
        th, tr = refit_poses(female_model, make_pose_solver(female_model, free, s), free, beta,
                             head, offsets, theta, trans, aligned, seen, s,
                             [np.random.default_rng(0)])
        after = camera_joints(female_model, beta, head, offsets, th, tr)[0]
        moved[hidden_points] = np.linalg.norm(after - before, axis=1)
    hand = names.index("LeftHand")
    assert moved[0][hand] > 0.05                    # the prior takes the unseen arm away
    assert moved[1000][hand] < 0.005 and moved[1000].max() < 0.005


@pytest.mark.unit
def test_the_alignment_preconditioner_is_the_diagonal_of_the_geometric_gauss_newton_matrix(x64):
    import jax

    from delta_core.objectives.coupling import mesh_edges
    from delta_core.stages.stage2 import (
        AlignmentData,
        SharedData,
        alignment_jtj_diagonal,
        alignment_residuals,
    )

    rng = np.random.default_rng(3)
    # a 6 x 6 vertex grid of triangles, the alignment a noisy copy of the "model"
    u, v = np.meshgrid(np.arange(6.0), np.arange(6.0))
    model = np.stack([0.02 * u.ravel(), 0.02 * v.ravel(), np.full(36, 2.0)], 1)
    quads = np.array([[i * 6 + j, i * 6 + j + 1, i * 6 + j + 7, i * 6 + j + 6]
                      for i in range(5) for j in range(5)])
    faces = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    edges = mesh_edges(faces)
    vertices = model + rng.normal(0, 0.003, model.shape)
    n = 40
    normals = rng.normal(size=(n, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    bary = rng.dirichlet(np.ones(3), n)
    s = Stage2Settings()
    data = AlignmentData(
        model=jnp.asarray(model), vertex_ids=jnp.asarray(faces[rng.integers(0, len(faces), n)]),
        bary=jnp.asarray(bary), normals=jnp.asarray(normals),
        targets=jnp.asarray(model[rng.integers(0, 36, n)] + rng.normal(0, 0.01, (n, 3))),
        weights=jnp.asarray(rng.uniform(0, 1, n)),
        edge_scale=jnp.asarray(rng.choice([1 / s.coupling_m, 1 / s.hidden_coupling_m],
                                          len(edges))),
        colour=None, photometric_scale=jnp.ones(()))
    shared = SharedData(jnp.eye(3), jnp.zeros(3), jnp.zeros((4, 4, 3)))
    jac = jax.jacfwd(lambda x: alignment_residuals(
        x.reshape(-1, 3), data, shared, jnp.asarray(edges), jnp.asarray(faces), None, s))(
        jnp.asarray(vertices).reshape(-1))
    expect = np.sum(np.asarray(jac) ** 2, axis=0)
    got = np.asarray(alignment_jtj_diagonal(jnp.asarray(vertices), data, jnp.asarray(edges), s))
    np.testing.assert_allclose(got, expect, rtol=1e-6)


@pytest.fixture(scope="module")
def detailed_static(female_model, tmp_path_factory):
    """Four frames of a body with personal detail beyond the PCA space, turning."""
    from delta_core.synth.generate import SynthSpec, generate

    spec = SynthSpec(motion="static8", frames=4, sex="female", seed=5, color_size=(480, 270),
                     texture_size=512)
    return generate(tmp_path_factory.mktemp("stage2") / "rec", spec, female_model)


@pytest.mark.slow
def test_alignments_fit_the_data_better_and_the_texture_gets_consistent(female_model,
                                                                         detailed_static):
    from delta_core.geometry.background import background_model
    from delta_core.geometry.cloud import frame_cloud
    from delta_core.io.recording import open_recording
    from delta_core.stages.correspondence import match
    from delta_core.stages.stage2 import Stage2Frame, run_stage2

    truth = json.loads((detailed_static / "ground_truth" / "subject.json").read_text())
    with open_recording(detailed_static) as rec:
        rig = rec.manifest.rig
        bg = background_model(rec.background_depth_m(), rig.depth)
        frames = [Stage2Frame(frame_cloud(rec.depth_m(i), None, bg, rig, max_points=4000,
                                          seed=i), rec.color(i), rec.depth_m(i))
                  for i in range(4)]
        background_color = rec.background_color()
    theta, trans = stage_poses(female_model, truth)
    # check the conversion: the true posed model lies on the data
    beta = np.asarray(truth["beta"], np.float32)
    beta_head = np.asarray(truth["beta_head"], np.float32)
    faces = np.asarray(female_model.fine.faces)
    true_verts = np.asarray(posed_model(female_model, beta, beta_head, np.zeros((len(
        female_model.fine.template), 3), np.float32), theta, trans))
    d = match(frames[0].cloud.points, true_verts[0], faces, GRID).distances
    assert np.median(d) < 0.004
    # start 1.5 cm off and with the mean shape's first components only
    trans_off = trans + np.array([0.015, -0.01, 0.0], np.float32)
    beta_off = beta.copy()
    beta_off[5:] = 0.0
    settings = Stage2Settings(rounds=2, image_scales=(0, 2), n_points=3000,
                              correspondence_rounds=2, pose_points=1500,
                              texture=TextureSettings(size=512))
    result = run_stage2(female_model, beta_off, beta_head, theta, trans_off, frames,
                        background_color, rig, GRID, settings)
    start = [np.median(match(f.cloud.points, v, faces, GRID).distances)
             for f, v in zip(frames, np.asarray(posed_model(
                 female_model, beta_off, beta_head, np.zeros_like(result.offsets), theta,
                 trans_off)), strict=True)]
    end = [fit["residual_mm"] / 1000 for fit in result.stats["fits"]]
    assert max(end) < 0.5 * min(start), (start, end)
    # the posed, personalised model comes closer to the true surface (same topology: vertex
    # to vertex)
    fitted = np.asarray(posed_model(female_model, beta_off, beta_head, result.offsets,
                                    result.theta, result.trans))
    started = np.asarray(posed_model(female_model, beta_off, beta_head,
                                     np.zeros_like(result.offsets), theta, trans_off))
    error_end = np.linalg.norm(fitted - true_verts, axis=-1).mean()
    error_start = np.linalg.norm(started - true_verts, axis=-1).mean()
    assert error_end < 0.8 * error_start, (error_start, error_end)
    pe = result.stats["photometric_error"]
    assert pe["alignments_final_texture"] < pe["stage1_model_stage1_texture"]
    assert np.isfinite(result.offsets).all() and np.abs(result.offsets).max() < 0.05
