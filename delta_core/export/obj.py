"""A :class:`RiggedMesh` as a zipped Wavefront OBJ: ``avatar.obj`` + ``avatar.mtl`` + PNG maps.

The OBJ keeps the mesh's own topology (positions and UVs indexed separately, so no seam
splitting), with per-vertex normals; the skin is not part of the format. UVs are written as
they are (OBJ and :class:`RiggedMesh` share the v-up convention). The MTL names the texture as
``map_Kd`` and the tangent-space normal map as ``norm`` (the PBR extension of MTL).
"""

from __future__ import annotations

import io
import zipfile

import numpy as np

from delta_core.export.images import png_bytes
from delta_core.export.rigged_mesh import RiggedMesh
from delta_core.export.tangents import vertex_normals

OBJ_NAME, MTL_NAME = "avatar.obj", "avatar.mtl"
TEXTURE_NAME, NORMAL_MAP_NAME = "avatar_texture.png", "avatar_normal.png"


def write_obj_zip(mesh: RiggedMesh) -> bytes:
    """ZIP file content: ``avatar.obj``, ``avatar.mtl`` and the texture/normal-map PNGs the
    mesh has."""
    files = {OBJ_NAME: obj_text(mesh).encode(), MTL_NAME: mtl_text(mesh).encode()}
    if mesh.texture is not None:
        files[TEXTURE_NAME] = png_bytes(mesh.texture)
    if mesh.normal_map is not None:
        files[NORMAL_MAP_NAME] = png_bytes(mesh.normal_map)
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for name, data in files.items():  # PNGs are compressed already
            archive.writestr(name, data, compress_type=zipfile.ZIP_STORED
                             if name.endswith(".png") else zipfile.ZIP_DEFLATED)
    return out.getvalue()


def obj_text(mesh: RiggedMesh) -> str:
    """The OBJ file: ``v``, ``vt``, ``vn`` and ``f v/vt/vn`` lines (1-based), one material."""
    normals = vertex_normals(mesh.vertices, mesh.faces)
    corners = np.stack([mesh.faces, mesh.uv_faces, mesh.faces], axis=-1) + 1  # (F, 3, 3)
    lines = [f"mtllib {MTL_NAME}", "o avatar",
             _rows("v", mesh.vertices, "%.6f"), _rows("vt", mesh.uvs, "%.6f"),
             _rows("vn", normals, "%.5f"), "usemtl skin", "s 1",
             "\n".join("f " + " ".join("/".join(map(str, c)) for c in face)
                       for face in corners.tolist())]
    return "\n".join(line for line in lines if line) + "\n"


def mtl_text(mesh: RiggedMesh) -> str:
    """The MTL file: one diffuse, non-metallic, rough material ``skin``."""
    lines = ["newmtl skin", "Ka 0 0 0", "Kd 1 1 1", "Ks 0 0 0", "Ns 10", "d 1", "illum 1",
             "Pr 0.8", "Pm 0"]
    if mesh.texture is not None:
        lines.append(f"map_Kd {TEXTURE_NAME}")
    if mesh.normal_map is not None:
        lines.append(f"norm {NORMAL_MAP_NAME}")
    return "\n".join(lines) + "\n"


def _rows(tag: str, values: np.ndarray, fmt: str) -> str:
    out = io.StringIO()
    np.savetxt(out, np.asarray(values, dtype=np.float64), fmt=f"{tag} " + " ".join(
        [fmt] * values.shape[1]))
    return out.getvalue().rstrip("\n")
