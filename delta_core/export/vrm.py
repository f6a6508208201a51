"""A GLB as a VRM 1.0 avatar (``.vrm``): the ``VRMC_vrm`` extension with its humanoid bone map
and its meta (name, authors, licence, allowed uses).

The humanoid maps the Delta skeleton's joints to VRM's bones through the ``vrm`` retarget
preset (:mod:`delta_core.export.retarget`); the joints it has no bone for (``LHipJoint``,
``Neck1``, the palm bones) stay in the hierarchy between mapped bones, as VRM allows. The
hands map what the model has: the thumb (``leftThumbMetacarpal``) and one chain for the four
fingers (``leftMiddleProximal``); VRM's other finger bones are absent (all optional). A VRM's
rest pose is the T-pose, facing +Z with +Y up, in metres: the mesh must be baked in it.

Only the extension is added: materials stay glTF PBR (VRM loaders show them as they are, no
MToon), and there are no expressions, look-at or first-person settings (all optional).
"""

from __future__ import annotations

import json
import struct
from dataclasses import asdict, dataclass, field

from delta_core.export.retarget import retarget_map

EXTENSION = "VRMC_vrm"
SPEC_VERSION = "1.0"
#: The VRM Public License 1.0, the licence VRM's own tools default to.
VRM_PUBLIC_LICENSE = "https://vrm.dev/licenses/1.0/"
AVATAR_PERMISSIONS = ("onlyAuthor", "onlySeparatelyLicensedPerson", "everyone")
COMMERCIAL_USAGES = ("personalNonProfit", "personalProfit", "corporation")
CREDIT_NOTATIONS = ("required", "unnecessary")
MODIFICATIONS = ("prohibited", "allowModification", "allowModificationRedistribution")
#: The humanoid bones every VRM 1.0 model must have.
REQUIRED_BONES = ("hips", "spine", "head", "leftUpperLeg", "leftLowerLeg", "leftFoot",
                  "rightUpperLeg", "rightLowerLeg", "rightFoot", "leftUpperArm",
                  "leftLowerArm", "leftHand", "rightUpperArm", "rightLowerArm", "rightHand")


@dataclass(frozen=True)
class VrmMeta:
    """``VRMC_vrm.meta``: who made the avatar and what others may do with it. The defaults are
    the schema's (the most restrictive uses) but for ``name`` and ``authors``, which it
    requires without defaults."""

    name: str = "Delta avatar"
    authors: tuple[str, ...] = ("Delta",)
    license_url: str = VRM_PUBLIC_LICENSE
    version: str | None = None
    copyright_information: str | None = None
    contact_information: str | None = None
    avatar_permission: str = "onlyAuthor"
    commercial_usage: str = "personalNonProfit"
    credit_notation: str = "required"
    allow_redistribution: bool = False
    modification: str = "prohibited"
    allow_excessively_violent_usage: bool = False
    allow_excessively_sexual_usage: bool = False
    allow_political_or_religious_usage: bool = False
    allow_antisocial_or_hate_usage: bool = False
    other_license_url: str | None = None
    references: tuple[str, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        if not self.name.strip():
            raise ValueError("the VRM meta's name must not be empty")
        if not self.authors or not all(a.strip() for a in self.authors):
            raise ValueError("the VRM meta needs at least one author, none empty")
        for what, value, allowed in (
                ("avatar_permission", self.avatar_permission, AVATAR_PERMISSIONS),
                ("commercial_usage", self.commercial_usage, COMMERCIAL_USAGES),
                ("credit_notation", self.credit_notation, CREDIT_NOTATIONS),
                ("modification", self.modification, MODIFICATIONS)):
            if value not in allowed:
                raise ValueError(f"unknown VRM {what} {value!r}: use one of "
                                 f"{', '.join(allowed)}")

    def document(self) -> dict:
        """The meta object, in the extension's camelCase names (absent values left out)."""
        out = {}
        for key, value in asdict(self).items():
            if value is None or value == ():
                continue
            head, *rest = key.split("_")
            out[head + "".join(w.capitalize() for w in rest)] = (
                list(value) if isinstance(value, tuple) else value)
        return out


def human_bones(joint_names: tuple[str, ...]) -> dict[str, dict[str, int]]:
    """``humanoid.humanBones``: VRM bone -> ``{"node": index}`` of the joints (joint ``j`` is
    node ``j`` in :func:`~delta_core.export.gltf.write_glb`'s files), the mapped ones only."""
    table = retarget_map("vrm")
    bones = {table[name]: {"node": j} for j, name in enumerate(joint_names)
             if table.get(name) is not None}
    missing = [b for b in REQUIRED_BONES if b not in bones]
    if missing:
        raise ValueError(f"the skeleton has no joint for VRM's required bones {missing}")
    return bones


def vrm_extension(joint_names: tuple[str, ...], meta: VrmMeta) -> dict:
    """The ``VRMC_vrm`` extension object of a skeleton with ``joint_names``."""
    return {"specVersion": SPEC_VERSION, "meta": meta.document(),
            "humanoid": {"humanBones": human_bones(joint_names)}}


def glb_to_vrm(glb: bytes, joint_names: tuple[str, ...], meta: VrmMeta) -> bytes:
    """The GLB ``glb`` (as :func:`~delta_core.export.gltf.write_glb` writes it, baked in the
    T-pose) with the ``VRMC_vrm`` extension added: a ``.vrm`` file. Its binary chunk is kept
    byte for byte."""
    magic, version, _ = struct.unpack_from("<4sII", glb, 0)
    json_length, json_type = struct.unpack_from("<I4s", glb, 12)
    if magic != b"glTF" or version != 2 or json_type != b"JSON":
        raise ValueError("not a glTF 2.0 binary file")
    document = json.loads(glb[20:20 + json_length])
    pose = document.get("asset", {}).get("extras", {}).get("pose")
    if pose != "t-pose":
        raise ValueError(f"a VRM's rest pose is the T-pose; the mesh is baked in {pose!r}")
    document.setdefault("extensions", {})[EXTENSION] = vrm_extension(joint_names, meta)
    document["extensionsUsed"] = sorted({*document.get("extensionsUsed", []), EXTENSION})
    chunk = json.dumps(document, separators=(",", ":")).encode("utf-8")
    chunk += b" " * (-len(chunk) % 4)
    rest = glb[20 + json_length:]
    return b"".join([b"glTF", struct.pack("<II", 2, 12 + 8 + len(chunk) + len(rest)),
                     struct.pack("<I", len(chunk)), b"JSON", chunk, rest])
