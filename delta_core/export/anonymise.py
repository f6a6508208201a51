"""Anonymised faces: the face region of a texture map blurred, so that an avatar can be shared
without the face (the paper blurred the faces of subjects who did not consent); and, since a
face's shape is as telling as its picture, the face's fine detail (per-vertex offsets and the
displacement map) taken out, leaving the model's face space to the caller (see
``delta_core.export.avatar``).

The face is the front of the model's head segment (MakeHuman's UV segmentation has one ``head``
label for the whole head): head vertices of the mean shape whose normal faces forward (+Z of
the model frame), a few cm in front of the skull's ``Head`` joint and above the chin, so the
back of the head, the hair, the ears and the neck stay sharp. The blur is a Gaussian of
:data:`BLUR_M` metres on the body (converted to texels through the face's UV scale),
normalised over face texels only, so nothing from the rest of the atlas bleeds in; texels
outside the face region are returned unchanged.
"""

from __future__ import annotations

import numpy as np
from scipy.ndimage import binary_dilation, gaussian_filter

from delta_core.model import DeltaModel, rest_joints, vertex_normals

#: Standard deviation of the blur on the body surface (eyes, nose and mouth are a few cm).
BLUR_M = 0.012
#: A face vertex's normal points at least this much forward (cosine to +Z).
FORWARD_COS = 0.2
#: The face lies this far in front of the ``Head`` joint at least (the ears do not).
FACE_FRONT_M = 0.03
#: The chin lies about this far below the ``Head`` joint (metres, mean shapes of both sexes).
CHIN_BELOW_HEAD_M = 0.045


def face_vertices(model: DeltaModel) -> np.ndarray:
    """``(Vf,)`` bool: fine-model vertices of the face (front of the head segment), judged on
    the mean shape in the rest pose."""
    rest = model.fine.template
    normals = np.asarray(vertex_normals(rest, model.fine.faces))
    joints = np.asarray(rest_joints(model.fine, rest))
    head = joints[model.joint_names.index("Head")]
    verts = np.asarray(rest)
    return (np.asarray(model.head_mask) & (normals[:, 2] > FORWARD_COS)
            & (verts[:, 2] > head[2] + FACE_FRONT_M) & (verts[:, 1] > head[1] - CHIN_BELOW_HEAD_M))


def face_mask(model: DeltaModel, shape: tuple[int, int]) -> np.ndarray:
    """``shape (H, W)`` bool: texels of a texture map over the model's UVs (row 0 at v = 1)
    covered by a face triangle (all three corners face vertices), grown by one texel so that
    bilinear sampling at the charts' edges sees blurred texels only."""
    from PIL import Image, ImageDraw

    faces = np.asarray(model.fine.faces)
    inside = face_vertices(model)[faces].all(axis=1)
    uv = np.asarray(model.uvs, dtype=np.float64)[np.asarray(model.uv_faces)[inside]]
    h, w = shape
    pix = np.stack([uv[..., 0] * w - 0.5, (1.0 - uv[..., 1]) * h - 0.5], axis=-1)  # (F,3,2)
    image = Image.new("1", (w, h), 0)
    draw = ImageDraw.Draw(image)
    for tri in pix:
        draw.polygon([tuple(p) for p in tri], fill=1, outline=1)
    return binary_dilation(np.asarray(image, dtype=bool))


def face_texels_per_metre(model: DeltaModel, size: int) -> float:
    """Texels of a ``size``-wide texture per metre of the mean face surface."""
    faces = np.asarray(model.fine.faces)
    inside = face_vertices(model)[faces].all(axis=1)
    p = np.asarray(model.fine.template, dtype=np.float64)[faces[inside]]
    q = np.asarray(model.uvs, dtype=np.float64)[np.asarray(model.uv_faces)[inside]]
    area_3d = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1).sum()
    e1, e2 = q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]
    area_uv = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]).sum()
    return float(size * np.sqrt(area_uv / area_3d))


def blur_face(model: DeltaModel, texture: np.ndarray) -> np.ndarray:
    """``texture (H, W, C)`` uint8 over the model's UVs with its face region blurred; every
    other texel unchanged."""
    h, w = texture.shape[:2]
    mask = face_mask(model, (h, w))
    out = texture.copy()
    if not mask.any():
        return out
    sigma = BLUR_M * face_texels_per_metre(model, w)
    # only the face's box (and the filter's reach, 4 sigma, beyond it) takes part
    rows, cols = np.nonzero(mask)
    pad = int(np.ceil(4 * sigma)) + 1
    box = (slice(max(rows.min() - pad, 0), rows.max() + pad + 1),
           slice(max(cols.min() - pad, 0), cols.max() + pad + 1))
    inside = mask[box]
    weight = gaussian_filter(inside.astype(np.float64), sigma)[inside]
    for ch in range(texture.shape[2]):
        blurred = gaussian_filter(texture[box][..., ch] * inside.astype(np.float64),
                                  sigma)[inside]
        values = np.clip(np.round(blurred / np.maximum(weight, 1e-12)), 0, 255)
        out[box][..., ch][inside] = values.astype(texture.dtype)
    return out


def flatten_face_offsets(model: DeltaModel, offsets: np.ndarray) -> np.ndarray:
    """``offsets (Vf, 3)`` metres with the face vertices' offsets set to zero."""
    out = np.array(offsets, copy=True)
    out[face_vertices(model)] = 0.0
    return out


def flatten_face_displacement(model: DeltaModel, displacement: np.ndarray) -> np.ndarray:
    """``displacement (H, W)`` metres over the UVs with the face region's texels set to zero
    (texels outside every chart, NaN, stay NaN)."""
    out = np.array(displacement, copy=True)
    face = face_mask(model, out.shape) & np.isfinite(out)
    out[face] = 0.0
    return out
