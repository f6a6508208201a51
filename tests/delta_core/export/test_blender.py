"""The GLB in Blender's own glTF importer (the ``bpy`` module): bones along the rig, feet on
the floor through the animation. Skips where ``bpy`` is not installed (a 300 MB wheel, for
the Python of this project: bpy 4.5)."""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys

import pytest

from delta_core.export.avatar import export_avatar

pytestmark = pytest.mark.slow

#: Run in a child interpreter: bpy owns its process (its own numpy and atexit handlers).
CHECK = r'''
import json, sys
import bpy
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=sys.argv[1], bone_heuristic=sys.argv[2])
arm = next(o for o in bpy.data.objects if o.type == "ARMATURE")
mesh = next(o for o in bpy.data.objects if o.type == "MESH")
cosines, lengths = {}, {}
for bone in arm.data.bones:
    lengths[bone.name] = bone.length
    kids = [c for c in bone.children if (c.head_local - bone.head_local).length > 1e-4]
    if kids:
        d = (bone.tail_local - bone.head_local).normalized()
        cosines[bone.name] = max(d.dot((c.head_local - bone.head_local).normalized())
                                 for c in kids)
lowest = []
for frame in (0, 1, 2, 3):
    bpy.context.scene.frame_set(frame)
    evaluated = mesh.evaluated_get(bpy.context.evaluated_depsgraph_get())
    lowest.append(min((evaluated.matrix_world @ v.co).z for v in evaluated.data.vertices))
print("RESULT" + json.dumps({"cosines": cosines, "lengths": lengths, "lowest": lowest}))
'''


@pytest.fixture(scope="module")
def model(female_model):
    return female_model


@pytest.mark.skipif(importlib.util.find_spec("bpy") is None, reason="bpy is not installed")
@pytest.mark.parametrize("heuristic", ["BLENDER", "TEMPERANCE"])
def test_blender_imports_bones_along_the_rig_and_feet_on_the_floor(model, tmp_path, heuristic,
                                                                    tilted_walk):
    path = tmp_path / "avatar.glb"
    path.write_bytes(export_avatar(model, tilted_walk(model), animation=True, rig="mixamo",
                                   preset="web", lod=2))
    run = subprocess.run([sys.executable, "-c", CHECK, str(path), heuristic],
                         capture_output=True, text=True, timeout=300)
    line = next((x for x in run.stdout.splitlines() if x.startswith("RESULT")), None)
    assert line is not None, run.stderr[-2000:]
    found = json.loads(line[len("RESULT"):])
    assert len(found["lengths"]) == len(model.joint_names)
    assert min(found["lengths"].values()) > 0.01
    assert min(found["cosines"].values()) > 0.999, found["cosines"]
    assert "mixamorig:LeftUpLeg" in found["lengths"]
    for z in found["lowest"]:  # the coarse mesh's soles, a little above the fine mesh's
        assert z == pytest.approx(0.0, abs=0.005)
