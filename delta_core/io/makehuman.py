"""Readers for the CC0 MakeHuman (mpfb2) assets: base mesh, targets, rig, weights, UV segmentation.

Everything is returned as plain numpy arrays in the *model frame*: metres, +Y up, facing +Z
(MakeHuman's OBJ frame scaled from decimetres). Indices refer to the full 19,158-vertex base
mesh unless a name says otherwise; :func:`load_sources` selects the ``body`` skin surface.
"""

from __future__ import annotations

import gzip
import json
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from delta_core.errors import AssetError

DM_TO_M = 0.1
#: Rig JSON positions are Blender coordinates (Z up, -Y forward) in metres.
BLENDER_TO_MODEL = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
#: UV segmentation labels that make up the head region.
HEAD_LABELS = ("head", "eye_cavity.L", "eye_cavity.R", "mouth_cavity", "tongue",
               "eye_front.L", "eye_front.R", "eye_back.L", "eye_back.R")


@dataclass(frozen=True)
class ObjMesh:
    """A parsed OBJ: ``vertices (N,3)`` metres, ``uvs (T,2)`` (v up), and per named group the
    polygons as ``(P,4)`` vertex and uv indices (triangles repeat their last corner)."""

    vertices: np.ndarray
    uvs: np.ndarray
    group_faces: dict[str, np.ndarray]
    group_uv_faces: dict[str, np.ndarray]


@dataclass(frozen=True)
class Target:
    """A sparse MakeHuman target: ``offsets (n,3)`` metres on base-mesh vertices ``index (n,)``."""

    index: np.ndarray
    offsets: np.ndarray


def _check_file(path: Path) -> Path:
    if not path.is_file():
        raise AssetError(f"MakeHuman asset missing: {path} (run `delta assets fetch`)")
    return path


def read_obj(path: Path) -> ObjMesh:
    """Parse a MakeHuman OBJ (quads and triangles, ``v/vt`` corners) into :class:`ObjMesh`."""
    verts: list[str] = []
    uvs: list[str] = []
    faces: dict[str, list[list[int]]] = {}
    uv_faces: dict[str, list[list[int]]] = {}
    group = "default"
    with _check_file(path).open() as f:
        for line in f:
            tag = line[:2]
            if tag == "v ":
                verts.append(line[2:])
            elif tag == "vt":
                uvs.append(line[3:])
            elif tag == "f ":
                corners = [c.split("/") for c in line[2:].split()]
                vi = [int(c[0]) - 1 for c in corners]
                ti = [int(c[1]) - 1 if len(c) > 1 and c[1] else -1 for c in corners]
                if len(vi) == 3:
                    vi.append(vi[2])
                    ti.append(ti[2])
                faces.setdefault(group, []).append(vi[:4])
                uv_faces.setdefault(group, []).append(ti[:4])
            elif tag == "g ":
                group = line[2:].strip()
    vertices = np.array(" ".join(verts).split(), dtype=np.float64).reshape(-1, 3) * DM_TO_M
    uv = np.array(" ".join(uvs).split(), dtype=np.float64).reshape(-1, 2)
    return ObjMesh(vertices, uv,
                   {g: np.array(v, dtype=np.int64) for g, v in faces.items()},
                   {g: np.array(v, dtype=np.int64) for g, v in uv_faces.items()})


def read_target(path: Path) -> Target:
    """Parse a ``.target.gz`` (lines ``index dx dy dz`` in decimetres) into a :class:`Target`."""
    with gzip.open(_check_file(path), "rt") as f:
        rows = [line for line in f if line.strip() and not line.startswith("#")]
    if not rows:
        return Target(np.zeros(0, np.int64), np.zeros((0, 3)))
    data = np.array(" ".join(rows).split(), dtype=np.float64).reshape(-1, 4)
    return Target(data[:, 0].astype(np.int64), data[:, 1:] * DM_TO_M)


def read_json(path: Path) -> dict:
    """A JSON asset (rig, weights, vertex groups, target catalogue), plain or gzipped."""
    path = _check_file(path)
    opener = gzip.open if path.suffix == ".gz" else open
    with opener(path, "rt") as f:
        return json.load(f)


def read_rig(path: Path) -> dict[str, dict]:
    """``rig.*.json``: bone name -> definition; positions converted to the model frame."""
    rig = read_json(path)
    for bone in rig.values():
        for end in ("head", "tail"):
            pos = np.asarray(bone[end]["default_position"], dtype=np.float64)
            bone[end]["default_position"] = BLENDER_TO_MODEL @ pos
    return rig


def read_weights(path: Path) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """``weights.*.json``: bone name -> (vertex indices, weights) on the base mesh."""
    raw = read_json(path)["weights"]
    out = {}
    for bone, pairs in raw.items():
        arr = np.asarray(pairs, dtype=np.float64).reshape(-1, 2)
        out[bone] = (arr[:, 0].astype(np.int64), arr[:, 1])
    return out


def read_vertex_groups(path: Path) -> dict[str, np.ndarray]:
    """``basemesh_vertex_groups.json``: group name -> sorted base-mesh vertex indices."""
    groups = read_json(path)
    return {name: np.concatenate([np.arange(a, b + 1) for a, b in ranges]).astype(np.int64)
            for name, ranges in groups.items()}


def read_segmentation(folder: Path) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """The UV-space body-part map: ``(image (H,W,3) uint8, label -> rgb (3,))``.

    Row 0 of the image is the top (v = 1)."""
    import OpenImageIO as oiio

    png = _check_file(folder / "body_parts_segmentation.png")
    buf = oiio.ImageBuf(str(png))
    if buf.has_error:
        raise AssetError(f"cannot read {png}: {buf.geterror()}")
    image = np.asarray(buf.get_pixels(oiio.UINT8))[..., :3]
    colors = {}
    text = _check_file(folder / "body_parts_segmentation.yaml").read_text()
    for m in re.finditer(r"^\s+([\w.]+):\s*\[(\d+),\s*(\d+),\s*(\d+)\]", text, re.M):
        colors[m.group(1)] = np.array([int(m.group(i)) for i in (2, 3, 4)], dtype=np.uint8)
    if "head" not in colors:
        raise AssetError(f"{folder}/body_parts_segmentation.yaml has no `head` colour")
    return image, colors


def uv_labels(uvs: np.ndarray, image: np.ndarray, colors: dict[str, np.ndarray]) -> list[str]:
    """Segmentation label under each ``uvs (T,2)`` point (nearest palette colour)."""
    h, w = image.shape[:2]
    col = np.clip((uvs[:, 0] * w).astype(int), 0, w - 1)
    row = np.clip(((1.0 - uvs[:, 1]) * h).astype(int), 0, h - 1)
    rgb = image[row, col].astype(np.float64)
    names = list(colors)
    palette = np.stack([colors[n] for n in names]).astype(np.float64)
    nearest = np.argmin(((rgb[:, None, :] - palette[None]) ** 2).sum(-1), axis=1)
    return [names[i] for i in nearest]


@dataclass(frozen=True)
class MakeHumanSources:
    """Everything the model builder needs, read from one mpfb2 folder.

    ``base (N,3)`` metres for all 19,158 vertices; ``body_index (V,)`` the skin vertices kept;
    ``faces (F,3)`` / ``uv_faces (F,3)`` triangles over body vertices / ``uvs (T,2)``;
    ``targets`` name (path under ``targets/`` without ``.target.gz``) -> :class:`Target`;
    ``rig`` / ``weights`` of the ``cmu_mb`` rig; ``groups`` vertex groups;
    ``head_uv (T,)`` bool, uv points in the head region; ``catalogue`` the local-target list.
    """

    base: np.ndarray
    body_index: np.ndarray
    faces: np.ndarray
    uvs: np.ndarray
    uv_faces: np.ndarray
    targets: dict[str, Target]
    rig: dict[str, dict]
    weights: dict[str, tuple[np.ndarray, np.ndarray]]
    groups: dict[str, np.ndarray]
    head_uv: np.ndarray
    catalogue: dict[str, dict]


def _triangulate(quads: np.ndarray, uv_quads: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(P,4)`` polygons (triangles repeat a corner) -> ``(F,3)`` triangles, vertex and uv."""
    split = ([0, 1, 2], [0, 2, 3])
    tri = np.stack([quads[:, c] for c in split], axis=1).reshape(-1, 3)
    uv_tri = np.stack([uv_quads[:, c] for c in split], axis=1).reshape(-1, 3)
    keep = (tri[:, 0] != tri[:, 1]) & (tri[:, 1] != tri[:, 2]) & (tri[:, 0] != tri[:, 2])
    return tri[keep], uv_tri[keep]


def load_sources(mpfb2: Path, segmentation: Path, rig: str = "cmu_mb") -> MakeHumanSources:
    """Read the base mesh, every target, the rig and the head segmentation from ``mpfb2``."""
    obj = read_obj(mpfb2 / "3dobjs" / "base.obj")
    if "body" not in obj.group_faces:
        raise AssetError(f"{mpfb2}/3dobjs/base.obj has no `body` group")
    quads, uv_quads = obj.group_faces["body"], obj.group_uv_faces["body"]
    body_index = np.unique(quads)
    remap = np.full(len(obj.vertices), -1, dtype=np.int64)
    remap[body_index] = np.arange(len(body_index))
    faces_full, uv_faces_full = _triangulate(quads, uv_quads)
    uv_used = np.unique(uv_faces_full)
    uv_remap = np.full(len(obj.uvs), -1, dtype=np.int64)
    uv_remap[uv_used] = np.arange(len(uv_used))
    uvs = obj.uvs[uv_used]

    targets = {}
    root = mpfb2 / "targets"
    for path in sorted(root.rglob("*.target.gz")):
        name = path.relative_to(root).as_posix()[: -len(".target.gz")]
        targets[name] = read_target(path)

    image, colors = read_segmentation(segmentation)
    labels = uv_labels(uvs, image, colors)
    head_uv = np.array([lab in HEAD_LABELS for lab in labels])
    return MakeHumanSources(
        base=obj.vertices,
        body_index=body_index,
        faces=remap[faces_full].astype(np.int32),
        uvs=uvs.astype(np.float32),
        uv_faces=uv_remap[uv_faces_full].astype(np.int32),
        targets=targets,
        rig=read_rig(mpfb2 / "rigs" / "standard" / f"rig.{rig}.json"),
        weights=read_weights(mpfb2 / "rigs" / "standard" / f"weights.{rig}.json"),
        groups=read_vertex_groups(mpfb2 / "mesh_metadata" / "basemesh_vertex_groups.json"),
        head_uv=head_uv,
        catalogue=read_json(root / "target.json"),
    )
