"""Retarget presets: the Delta skeleton's joints (MakeHuman's ``cmu_mb`` rig) by the names of
the skeletons that animation tools retarget between.

Each preset maps a Delta joint to the target's bone; joints the target has no bone for map to
None (they stay in the file under their Delta name, between mapped bones, which Unity's
Humanoid, VRM and the Unreal IK retargeter accept). The hands are honest about the model: each
has a thumb (``LThumb``/``RThumb``, mapped to the thumb's first bone), a palm bone
(``LeftFingerBase``, unmapped) and *one* chain standing for the four fingers together
(``LeftHandFinger1``, mapped to the middle finger's proximal bone); there are no index, ring
or little fingers and no finger joints beyond the first.

- ``mixamo``: Mixamo's ``mixamorig:`` bone names;
- ``unity``: Unity's ``HumanBodyBones`` names (Humanoid avatar);
- ``unreal``: the Unreal Engine 4 mannequin's bones (UE5's Manny has ``spine_01..05``,
  ``neck_01..02``; its IK retargeter maps these chains);
- ``vrm``: VRM 1.0 humanoid bone names (``VRMC_vrm.humanoid.humanBones`` keys).
"""

from __future__ import annotations

import json
from types import MappingProxyType
from typing import Any

#: Delta joint -> (Mixamo, Unity HumanBodyBones, Unreal UE4 mannequin, VRM 1.0 humanoid).
_TABLE: dict[str, tuple[str | None, str | None, str | None, str | None]] = {
    "Hips": ("Hips", "Hips", "pelvis", "hips"),
    "LHipJoint": (None, None, None, None),
    "RHipJoint": (None, None, None, None),
    "LowerBack": ("Spine", "Spine", "spine_01", "spine"),
    "Spine": ("Spine1", "Chest", "spine_02", "chest"),
    "Spine1": ("Spine2", "UpperChest", "spine_03", "upperChest"),
    "Neck": ("Neck", "Neck", "neck_01", "neck"),
    "Neck1": (None, None, None, None),
    "Head": ("Head", "Head", "head", "head"),
    "LeftShoulder": ("LeftShoulder", "LeftShoulder", "clavicle_l", "leftShoulder"),
    "LeftArm": ("LeftArm", "LeftUpperArm", "upperarm_l", "leftUpperArm"),
    "LeftForeArm": ("LeftForeArm", "LeftLowerArm", "lowerarm_l", "leftLowerArm"),
    "LeftHand": ("LeftHand", "LeftHand", "hand_l", "leftHand"),
    "LThumb": ("LeftHandThumb1", "LeftThumbProximal", "thumb_01_l", "leftThumbMetacarpal"),
    "LeftFingerBase": (None, None, None, None),
    "LeftHandFinger1": ("LeftHandMiddle1", "LeftMiddleProximal", "middle_01_l",
                        "leftMiddleProximal"),
    "RightShoulder": ("RightShoulder", "RightShoulder", "clavicle_r", "rightShoulder"),
    "RightArm": ("RightArm", "RightUpperArm", "upperarm_r", "rightUpperArm"),
    "RightForeArm": ("RightForeArm", "RightLowerArm", "lowerarm_r", "rightLowerArm"),
    "RightHand": ("RightHand", "RightHand", "hand_r", "rightHand"),
    "RThumb": ("RightHandThumb1", "RightThumbProximal", "thumb_01_r", "rightThumbMetacarpal"),
    "RightFingerBase": (None, None, None, None),
    "RightHandFinger1": ("RightHandMiddle1", "RightMiddleProximal", "middle_01_r",
                         "rightMiddleProximal"),
    "LeftUpLeg": ("LeftUpLeg", "LeftUpperLeg", "thigh_l", "leftUpperLeg"),
    "LeftLeg": ("LeftLeg", "LeftLowerLeg", "calf_l", "leftLowerLeg"),
    "LeftFoot": ("LeftFoot", "LeftFoot", "foot_l", "leftFoot"),
    "LeftToeBase": ("LeftToeBase", "LeftToes", "ball_l", "leftToes"),
    "RightUpLeg": ("RightUpLeg", "RightUpperLeg", "thigh_r", "rightUpperLeg"),
    "RightLeg": ("RightLeg", "RightLowerLeg", "calf_r", "rightLowerLeg"),
    "RightFoot": ("RightFoot", "RightFoot", "foot_r", "rightFoot"),
    "RightToeBase": ("RightToeBase", "RightToes", "ball_r", "rightToes"),
}

#: The presets, in the order of :data:`_TABLE`'s columns.
PRESETS: tuple[str, ...] = ("mixamo", "unity", "unreal", "vrm")
#: Prefix of Mixamo's bone names.
MIXAMO_PREFIX = "mixamorig:"


def _column(k: int, prefix: str = "") -> MappingProxyType:
    return MappingProxyType({joint: None if names[k] is None else prefix + names[k]
                             for joint, names in _TABLE.items()})


#: Preset name -> {Delta joint -> target bone or None}.
RETARGET_MAPS: MappingProxyType = MappingProxyType({
    "mixamo": _column(0, MIXAMO_PREFIX), "unity": _column(1), "unreal": _column(2),
    "vrm": _column(3)})


def retarget_map(preset: str) -> dict[str, str | None]:
    """{Delta joint -> bone name} of ``preset`` (one of :data:`PRESETS`)."""
    if preset not in RETARGET_MAPS:
        raise ValueError(f"unknown retarget preset {preset!r}: use one of {', '.join(PRESETS)}")
    return dict(RETARGET_MAPS[preset])


def joint_extras(joint: str) -> dict[str, Any]:
    """The bone names of ``joint`` in every preset (the mapped ones), for a node's extras."""
    return {preset: RETARGET_MAPS[preset][joint] for preset in PRESETS
            if RETARGET_MAPS[preset].get(joint) is not None}


def retarget_json(preset: str) -> str:
    """The preset as a JSON document: ``{"preset", "source": "delta cmu_mb", "bones"}``."""
    return json.dumps({"preset": preset, "source": "delta (MakeHuman cmu_mb rig)",
                       "bones": retarget_map(preset)}, indent=1)
