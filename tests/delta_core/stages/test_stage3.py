"""Stage 3 through its work-folder driver, on a synthetic recording whose stage-2 result is
made from the ground truth with a wrong shape."""

from __future__ import annotations

from pathlib import Path

import jax.numpy as jnp
import numpy as np
import pygltflib
import pytest
import trimesh

from delta_core.errors import FitError
from delta_core.export.displaced import displaced_surface
from delta_core.geometry.uv_atlas import uv_atlas
from delta_core.io.work_folder import Stage2Result, Stage3Result, load_stats
from delta_core.model import rest_vertices
from delta_core.pipeline import export_avatar, run_stage
from delta_core.stages.displacement import normal_offsets
from delta_core.stages.stage3 import run_stage3
from tests.delta_core.conftest import truth_work_folder


@pytest.fixture(scope="module")
def static_recording(female_model, tmp_path_factory) -> Path:
    """Six A-pose frames, 45° apart, with sensor noise and personal surface detail."""
    from delta_core.synth.generate import SynthSpec, generate

    spec = SynthSpec(motion="static8", frames=6, sex="female", seed=11, color_size=(96, 54),
                     texture_size=256)
    return generate(tmp_path_factory.mktemp("stage3") / "rec", spec, female_model)


@pytest.mark.unit
def test_alignments_that_match_nothing_are_a_clear_error(female_model):
    with pytest.raises(FitError, match="do not match the recording"):
        run_stage3(female_model, np.zeros(20), np.zeros(20), None, np.zeros((10, 3)))


@pytest.mark.slow
def test_a_cloud_on_the_starting_surface_keeps_its_personal_detail(female_model):
    from delta_core.model import vertex_normals
    from delta_core.stages.stage3 import refine_shape

    fine = female_model.fine
    rng = np.random.default_rng(4)
    beta = rng.normal(0, 0.5, 20).astype(np.float32)
    head = np.zeros(20, np.float32)
    base = np.asarray(rest_vertices(fine, jnp.asarray(beta), jnp.asarray(head)))
    normals = np.asarray(vertex_normals(jnp.asarray(base), fine.faces))
    # stage 2's detail: ±3 mm ripples along the normals, a few centimetres across
    start = (0.003 * np.sin(40 * base[:, 1]) * np.cos(30 * base[:, 0]))[:, None] * normals
    surface = trimesh.Trimesh(base + start, np.asarray(fine.faces), process=False)
    cloud = np.asarray(trimesh.sample.sample_surface(surface, 200_000, seed=1)[0])
    got = refine_shape(fine, beta, head, start.astype(np.float32), cloud)
    change = np.linalg.norm(got.offsets - start, axis=1)
    assert np.sqrt(np.mean(change**2)) < 0.3e-3, np.sqrt(np.mean(change**2))
    np.testing.assert_allclose(got.beta, beta, atol=0.05)

    # a cloud 3 mm outside it: the body follows, the hands (no fitted pose) keep
    # their starting offsets
    from delta_core.model import shaped_share

    share = np.asarray(shaped_share(female_model))
    normals_c = np.asarray(vertex_normals(jnp.asarray(base + start), fine.faces))
    thicker = trimesh.Trimesh(base + start + 0.003 * normals_c, np.asarray(fine.faces),
                              process=False)
    cloud = np.asarray(trimesh.sample.sample_surface(thicker, 200_000, seed=2)[0])
    got = refine_shape(fine, beta, head, start.astype(np.float32), cloud, share=share)
    moved = np.linalg.norm(got.offsets - start, axis=1)
    assert np.abs(moved[share == 0]).max() < 1e-5
    assert np.median(moved[share == 1]) > 1.5e-3


@pytest.mark.slow
@pytest.mark.parametrize("hold_m", [0.001, 1.0])
def test_the_soles_no_camera_sees_stay_where_they_started(female_model, hold_m):
    """A cloud of feet 1 cm wider, with nothing under the soles (no camera above the floor
    sees them): the feet's sides follow it, the soles stay where they started (with the
    hold; 1 m: none, and the smoothness takes the soles down with the sides)."""
    from delta_core.model import vertex_normals
    from delta_core.stages.stage3 import Stage3Settings, refine_shape

    fine = female_model.fine
    beta, head = np.zeros(20, np.float32), np.zeros(20, np.float32)
    start = np.asarray(rest_vertices(fine, jnp.asarray(beta), jnp.asarray(head)))
    normals = np.asarray(vertex_normals(jnp.asarray(start), fine.faces))
    feet = start[:, 1] < 0.08
    wider = trimesh.Trimesh(start + 0.01 * feet[:, None] * normals, np.asarray(fine.faces),
                            process=False)
    points, tri = trimesh.sample.sample_surface(wider, 200_000, seed=5)
    seen = wider.face_normals[tri][:, 1] > -0.5
    got = refine_shape(fine, beta, head, None, np.asarray(points[seen]),
                       Stage3Settings(hold_m=hold_m))
    after = np.asarray(rest_vertices(fine, jnp.asarray(got.beta), jnp.asarray(got.beta_head),
                                     jnp.asarray(got.offsets)))
    move = np.einsum("vc,vc->v", after - start, normals)  # outwards
    soles = feet & (normals[:, 1] < -0.9)
    sides = feet & (np.abs(normals[:, 1]) < 0.3) & (start[:, 1] > 0.03)
    assert soles.sum() > 100 and sides.sum() > 100
    assert np.median(move[sides]) > 0.005
    if hold_m < 0.01:  # measured: 0.16 mm (those at the soles' rim are reached, and move)
        assert np.median(np.abs(move[soles])) < 0.0005
    else:  # measured: 2.3 mm
        assert np.median(move[soles]) > 0.0015


@pytest.mark.slow
def test_stage3_refines_the_shape_and_the_avatar_gets_a_normal_map(female_model,
                                                                  static_recording, tmp_path):
    work = tmp_path / "work"
    before = truth_work_folder(female_model, static_recording, work, beta_error=0.4)
    stats = run_stage("stage3", static_recording, work)

    after = Stage3Result.load(work)
    assert after.fused_preview.shape == (20_000, 3)
    for key in ("theta", "trans", "joints", "frames", "t_ms", "alignments"):
        assert np.array_equal(getattr(after, key), getattr(before, key))
    fine = female_model.fine
    assert after.offsets.shape == (fine.template.shape[0], 3)

    # the refined surface is nearer the true one (same frame: the reposed cloud is in it)
    scan = np.asarray(trimesh.load(static_recording / "ground_truth" / "scan.ply",
                                   process=False).vertices)

    def error_mm(a: Stage2Result, displacement: np.ndarray | None = None) -> float:
        rest = np.asarray(rest_vertices(fine, jnp.asarray(a.beta), jnp.asarray(a.beta_head),
                                        jnp.asarray(a.offsets)))
        faces = np.asarray(fine.faces)
        if displacement is not None:
            rest, faces, *_ = displaced_surface(rest, faces, np.asarray(female_model.uvs),
                                                np.asarray(female_model.uv_faces),
                                                displacement, 1)
        return float(normal_offsets(scan, rest, faces)[3].mean() * 1e3)

    assert error_mm(after) < 0.75 * error_mm(before), (error_mm(before), error_mm(after))

    d = after.displacement
    inside = uv_atlas(np.asarray(female_model.uvs), np.asarray(female_model.uv_faces),
                       512).covered
    assert d.shape == (512, 512) and d.dtype == np.float32
    assert np.isfinite(d[inside]).all() and np.isnan(d).any()
    assert np.abs(d[inside]).max() <= 0.01
    # applying D (baked into the mesh subdivided once) makes the surface no worse
    assert error_mm(after, d) <= error_mm(after) + 0.01, (error_mm(after), error_mm(after, d))

    assert stats["fused_points"] > 20_000 and stats["peak_memory_mb"] > 0
    assert stats["rounds"][-1]["median_distance_mm"] < stats["rounds"][0]["median_distance_mm"]
    assert load_stats(work, "stage3")["stage"] == "stage3"

    gltf = pygltflib.GLTF2.load_from_bytes(export_avatar(work, "glb"))
    assert gltf.materials[0].normalTexture is not None
