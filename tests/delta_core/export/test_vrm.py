"""VRM 1.0 export: the ``VRMC_vrm`` extension against a JSON schema of VRM 1.0, its humanoid
bones on the right joints in VRM's hierarchy, the T-pose, the meta from the options."""

from __future__ import annotations

import json
import struct
from pathlib import Path

import jsonschema
import numpy as np
import pygltflib as gl
import pytest

from delta_core.export.avatar import ExportOptionError, export_avatar
from delta_core.export.vrm import REQUIRED_BONES, VRM_PUBLIC_LICENSE, VrmMeta, human_bones

pytestmark = pytest.mark.slow  # the built model and an export

SCHEMA = json.loads((Path(__file__).parent / "vrm_schema" /
                     "VRMC_vrm-1.0.schema.json").read_text())
#: VRM 1.0 humanoid.md: each bone's parent among the humanoid bones (the nearest mapped
#: ancestor; unmapped nodes may lie between), for the bones Delta maps.
VRM_PARENTS = {
    "spine": {"hips"}, "chest": {"spine"}, "upperChest": {"chest"},
    "neck": {"upperChest", "chest", "spine"}, "head": {"neck", "upperChest", "chest"},
    "leftUpperLeg": {"hips"}, "leftLowerLeg": {"leftUpperLeg"}, "leftFoot": {"leftLowerLeg"},
    "leftToes": {"leftFoot"}, "leftShoulder": {"upperChest", "chest"},
    "leftUpperArm": {"leftShoulder", "upperChest", "chest"}, "leftLowerArm": {"leftUpperArm"},
    "leftHand": {"leftLowerArm"}, "leftThumbMetacarpal": {"leftHand"},
    "leftMiddleProximal": {"leftHand"}}
VRM_PARENTS.update({k.replace("left", "right"): {v.replace("left", "right") for v in vs}
                    for k, vs in list(VRM_PARENTS.items()) if k.startswith("left")})


def vrm_json(data: bytes) -> dict:
    length, kind = struct.unpack_from("<I4s", data, 12)
    assert data[:4] == b"glTF" and kind == b"JSON"
    return json.loads(data[20:20 + length])


@pytest.fixture(scope="module")
def model(female_model):
    return female_model


@pytest.fixture(scope="module")
def vrm(model, tilted_walk) -> bytes:
    return export_avatar(model, tilted_walk(model), "vrm", lod=2, vrm_meta={
        "name": "Test subject", "authors": "Ada, Delta", "commercial_usage": "personalProfit",
        "avatar_permission": "everyone"})


def test_vrm_extension_is_valid_against_the_schema(vrm, gltf_validate):
    document = vrm_json(vrm)
    extension = document["extensions"]["VRMC_vrm"]
    jsonschema.validate(extension, SCHEMA, cls=jsonschema.Draft202012Validator)
    assert "VRMC_vrm" in document["extensionsUsed"]
    assert extension["specVersion"] == "1.0"
    assert extension["meta"] == {
        "name": "Test subject", "authors": ["Ada", "Delta"], "licenseUrl": VRM_PUBLIC_LICENSE,
        "avatarPermission": "everyone", "commercialUsage": "personalProfit",
        "creditNotation": "required", "allowRedistribution": False, "modification": "prohibited",
        "allowExcessivelyViolentUsage": False, "allowExcessivelySexualUsage": False,
        "allowPoliticalOrReligiousUsage": False, "allowAntisocialOrHateUsage": False}
    # the file stays a valid glTF (the validator does not know VRMC_vrm: an info)
    report = gltf_validate(vrm)
    assert report["issues"]["numErrors"] == 0, report["issues"]["messages"]


def test_schema_refuses_what_a_vrm_must_not_be(vrm):
    extension = vrm_json(vrm)["extensions"]["VRMC_vrm"]
    validator = jsonschema.Draft202012Validator(SCHEMA)
    assert validator.is_valid(extension)
    broken = json.loads(json.dumps(extension))
    del broken["humanoid"]["humanBones"]["leftFoot"]
    assert not validator.is_valid(broken)
    broken = json.loads(json.dumps(extension))
    broken["meta"]["authors"] = []
    assert not validator.is_valid(broken)
    broken = json.loads(json.dumps(extension))
    broken["humanoid"]["humanBones"]["leftMidleProximal"] = {"node": 3}
    assert not validator.is_valid(broken)


def test_humanoid_bones_follow_vrm_hierarchy_and_stand_in_the_t_pose(vrm, model):
    gltf = gl.GLTF2.load_from_bytes(vrm)
    bones = vrm_json(vrm)["extensions"]["VRMC_vrm"]["humanoid"]["humanBones"]
    assert set(REQUIRED_BONES) <= set(bones)
    # the hands map what the model has: a thumb and one finger chain, no other fingers
    fingers = {b for b in bones if any(f in b for f in ("Thumb", "Index", "Middle", "Ring",
                                                        "Little"))}
    assert fingers == {"leftThumbMetacarpal", "leftMiddleProximal", "rightThumbMetacarpal",
                       "rightMiddleProximal"}
    node_bone = {v["node"]: k for k, v in bones.items()}
    assert len(node_bone) == len(bones)  # one node per bone
    parent = {c: i for i, n in enumerate(gltf.nodes) for c in n.children}
    for bone, spec in bones.items():
        node = parent.get(spec["node"])
        while node is not None and node not in node_bone:
            node = parent.get(node)
        if bone == "hips":
            assert node is None
        else:
            assert node_bone.get(node) in VRM_PARENTS[bone], (bone, node_bone.get(node))
    # world positions of the joints (rest): T-pose arms along ±X, facing +Z, feet on y = 0
    world = {}

    def position(i):
        if i not in world:
            node = gltf.nodes[i]
            local = np.eye(4)
            x, y, z, w = node.rotation or (0, 0, 0, 1)
            local[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                             [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                             [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
            local[:3, 3] = node.translation or (0, 0, 0)
            world[i] = position(parent[i]) @ local if i in parent else local
        return world[i]

    at = {b: position(v["node"])[:3, 3] for b, v in bones.items()}
    for side, sign in (("left", 1.0), ("right", -1.0)):
        arm = at[f"{side}LowerArm"] - at[f"{side}UpperArm"]
        assert abs(arm[1]) < 0.05 * np.linalg.norm(arm), arm  # horizontal
        assert np.sign(arm[0]) == sign  # VRM: the model's left on +X, facing +Z
    assert at["head"][1] > at["hips"][1] > at["leftFoot"][1] >= 0.0


def test_default_meta_and_human_bones_of_the_delta_skeleton(model):
    meta = VrmMeta().document()
    assert meta["licenseUrl"] == VRM_PUBLIC_LICENSE and meta["authors"] == ["Delta"]
    bones = human_bones(model.joint_names)
    assert bones["hips"] == {"node": model.joint_names.index("Hips")}
    assert bones["leftMiddleProximal"] == {"node": model.joint_names.index("LeftHandFinger1")}


@pytest.mark.parametrize("options, message", [
    (dict(pose="a-pose"), "T-pose"), (dict(animation=True), "no animation"),
    (dict(vrm_meta={"authors": ""}), "at least one author"),
    (dict(vrm_meta={"commercial_usage": "free"}), "commercial_usage"),
    (dict(vrm_meta={"colour": "red"}), "unknown VRM meta"),
])
def test_bad_vrm_options_are_refused(model, tilted_walk, options, message):
    with pytest.raises(ExportOptionError, match=message):
        export_avatar(model, tilted_walk(model), "vrm", lod=2, **options)


def test_vrm_meta_is_refused_for_other_formats(model, tilted_walk):
    with pytest.raises(ExportOptionError, match="VRM files only"):
        export_avatar(model, tilted_walk(model), "glb", lod=2, vrm_meta={"name": "x"})
