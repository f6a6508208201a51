"""The GLB and VRM files in Blender's own glTF importer (the ``bpy`` module): bones along the
rig, VRM bone names, the T-pose, feet on the floor through the animation, and the ``web``
preset's meshopt refused (Blender 4.5's importer has no meshopt or KTX2 decoder).

bpy 4.5 needs numpy < 2, so it lives in its own environment: ``DELTA_BLENDER_PYTHON``, else
``.venv-blender/bin/python`` (``bash deploy/setup.sh test`` makes it from
deploy/requirements-blender.lock), else this interpreter when it has bpy; the tests skip
without one."""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from delta_core.export.avatar import export_avatar

pytestmark = pytest.mark.slow

REPO = Path(__file__).resolve().parents[3]


def blender_python() -> str | None:
    """An interpreter with bpy, or None."""
    given = os.environ.get("DELTA_BLENDER_PYTHON")
    if given:
        return given
    local = REPO / ".venv-blender" / "bin" / "python"
    if local.is_file():
        return str(local)
    return sys.executable if importlib.util.find_spec("bpy") is not None else None


BLENDER = blender_python()
needs_bpy = pytest.mark.skipif(BLENDER is None, reason="no Python with bpy (bash deploy/setup.sh "
                               "test installs .venv-blender)")

#: Run in a child interpreter: bpy owns its process (its own numpy and atexit handlers).
CHECK = r'''
import json, sys
import bpy
bpy.ops.wm.read_factory_settings(use_empty=True)
try:
    bpy.ops.import_scene.gltf(filepath=sys.argv[1], bone_heuristic=sys.argv[2])
except RuntimeError as exc:
    print("RESULT" + json.dumps({"error": str(exc)}))
    sys.exit(0)
arm = next(o for o in bpy.data.objects if o.type == "ARMATURE")
mesh = next(o for o in bpy.data.objects if o.type == "MESH" and o.data.vertices)
cosines, lengths, heads, tails = {}, {}, {}, {}
for bone in arm.data.bones:
    lengths[bone.name] = bone.length
    heads[bone.name] = list(arm.matrix_world @ bone.head_local)
    tails[bone.name] = list(arm.matrix_world @ bone.tail_local)
    kids = [c for c in bone.children if (c.head_local - bone.head_local).length > 1e-4]
    if kids:
        d = (bone.tail_local - bone.head_local).normalized()
        cosines[bone.name] = max(d.dot((c.head_local - bone.head_local).normalized())
                                 for c in kids)
lowest = []
frames = (0, 1, 2, 3) if bpy.data.actions else (0,)
for frame in frames:
    bpy.context.scene.frame_set(frame)
    evaluated = mesh.evaluated_get(bpy.context.evaluated_depsgraph_get())
    lowest.append(min((evaluated.matrix_world @ v.co).z for v in evaluated.data.vertices))
print("RESULT" + json.dumps({"cosines": cosines, "lengths": lengths, "lowest": lowest,
                             "heads": heads, "tails": tails}))
'''


def blender_import(path: Path, heuristic: str = "TEMPERANCE") -> dict:
    run = subprocess.run([BLENDER, "-c", CHECK, str(path), heuristic],
                         capture_output=True, text=True, timeout=300)
    line = next((x for x in run.stdout.splitlines() if x.startswith("RESULT")), None)
    assert line is not None, run.stderr[-2000:]
    return json.loads(line[len("RESULT"):])


@pytest.fixture(scope="module")
def model(female_model):
    return female_model


@needs_bpy
@pytest.mark.parametrize("heuristic", ["BLENDER", "TEMPERANCE"])
def test_blender_imports_bones_along_the_rig_and_feet_on_the_floor(model, tmp_path, heuristic,
                                                                    tilted_walk):
    path = tmp_path / "avatar.glb"
    path.write_bytes(export_avatar(model, tilted_walk(model), animation=True, rig="mixamo",
                                   compression="quantize", texture_format="webp", lod=2))
    found = blender_import(path, heuristic)
    assert len(found["lengths"]) == len(model.joint_names)
    assert min(found["lengths"].values()) > 0.01
    assert min(found["cosines"].values()) > 0.999, found["cosines"]
    assert "mixamorig:LeftUpLeg" in found["lengths"]
    for z in found["lowest"]:  # the coarse mesh's soles, a little above the fine mesh's
        assert z == pytest.approx(0.0, abs=0.005)


@needs_bpy
def test_blender_imports_the_default_glb_with_delta_bone_names(model, tmp_path, tilted_walk):
    path = tmp_path / "avatar.glb"
    path.write_bytes(export_avatar(model, tilted_walk(model), lod=2))
    found = blender_import(path)
    assert set(found["lengths"]) == set(model.joint_names)
    assert min(found["cosines"].values()) > 0.999, found["cosines"]
    assert found["lowest"][0] == pytest.approx(0.0, abs=0.005)
    # glTF +Y up, facing +Z is Blender's +Z up, facing -Y: the head above the hips, the
    # left arm on the subject's left (+X)
    heads = found["heads"]
    assert heads["Head"][2] > heads["Hips"][2] + 0.4
    assert heads["LeftHand"][0] > heads["Hips"][0] + 0.2 > heads["RightHand"][0] + 0.4


@needs_bpy
@pytest.mark.parametrize("suffix", [".vrm", ".glb"])
def test_blender_imports_vrm_names_in_the_t_pose(model, tmp_path, tilted_walk, suffix):
    path = tmp_path / f"avatar{suffix}"
    data = (export_avatar(model, tilted_walk(model), "vrm", lod=2) if suffix == ".vrm"
            else export_avatar(model, tilted_walk(model), rig="vrm", pose="t-pose", lod=2))
    path.write_bytes(data)
    found = blender_import(path)
    assert {"hips", "spine", "leftUpperLeg", "leftThumbMetacarpal",
            "rightMiddleProximal"} <= set(found["lengths"])
    assert min(found["cosines"].values()) > 0.999, found["cosines"]
    heads = found["heads"]
    for side, sign in (("left", 1), ("right", -1)):  # T-pose: upper arms level, outwards
        arm = [a - b for a, b in zip(heads[f"{side}LowerArm"], heads[f"{side}UpperArm"],
                                     strict=True)]
        assert abs(arm[2]) < 0.05 * (arm[0] ** 2 + arm[1] ** 2 + arm[2] ** 2) ** 0.5, arm
        assert arm[0] * sign > 0.2


@needs_bpy
def test_blender_cannot_read_the_web_preset_and_says_why(model, tmp_path, tilted_walk):
    path = tmp_path / "web.glb"
    path.write_bytes(export_avatar(model, tilted_walk(model), preset="web", lod=2))
    found = blender_import(path)
    assert "EXT_meshopt_compression" in found.get("error", ""), found
