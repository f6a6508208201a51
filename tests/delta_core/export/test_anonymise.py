"""The anonymised face, on the real Delta model (skips without model files): the blurred
texture differs from the original only in the face region of the texture map."""

from __future__ import annotations

import io

import numpy as np
import pygltflib as gl
import pytest
from PIL import Image
from scipy.ndimage import binary_dilation

from delta_core.export.anonymise import blur_face, face_mask, face_vertices
from delta_core.export.avatar import FittedAvatar, export_avatar
from delta_core.model import rest_joints

pytestmark = pytest.mark.slow
SIZE = 512


@pytest.fixture(scope="module")
def model(female_model):
    return female_model


@pytest.fixture(scope="module")
def texture() -> np.ndarray:
    return np.random.default_rng(3).integers(0, 256, (SIZE, SIZE, 3), dtype=np.uint8)


def _head_labels(shape: tuple[int, int]) -> np.ndarray:
    """Texels the MakeHuman segmentation marks as head, eyes or mouth; skips without assets."""
    from delta_core.io.assets import mpfb2_dir
    from delta_core.io.makehuman import HEAD_LABELS, read_segmentation
    from delta_core.settings import CoreSettings

    folder = mpfb2_dir(CoreSettings().assets_dir).parent / "segmentation"
    if not folder.is_dir():
        pytest.skip("no MakeHuman segmentation assets")
    image, colors = read_segmentation(folder)
    small = np.asarray(Image.fromarray(image).resize(shape[::-1], Image.NEAREST))
    return np.any([np.all(small == colors[name], axis=-1) for name in HEAD_LABELS
                   if name in colors], axis=0)


def test_face_is_the_front_of_the_head(model):
    face = face_vertices(model)
    head = np.asarray(model.head_mask)
    assert not np.any(face & ~head)
    assert 0.2 < face.sum() / head.sum() < 0.7
    verts = np.asarray(model.fine.template)
    skull = np.asarray(rest_joints(model.fine, model.fine.template))[
        model.joint_names.index("Head")]
    back_of_head = head & (verts[:, 2] < skull[2])
    assert back_of_head.sum() > 100 and not np.any(face & back_of_head)


def test_mask_lies_in_the_head_segment_of_the_uv_map(model):
    mask = face_mask(model, (SIZE, SIZE))
    head = binary_dilation(_head_labels((SIZE, SIZE)), iterations=2)
    assert mask.sum() > 0.02 * SIZE * SIZE
    assert mask[~head].sum() == 0
    assert mask.sum() < 0.6 * head.sum()  # hair, ears, neck and the back stay out


def test_blur_changes_only_the_face_region(model, texture):
    blurred = blur_face(model, texture)
    mask = face_mask(model, texture.shape[:2])
    changed = np.any(blurred != texture, axis=-1)
    assert not np.any(changed & ~mask)
    assert changed[mask].mean() > 0.9
    # the face is smooth afterwards: neighbouring texels nearly agree, unlike the noise before
    inner = mask & np.roll(mask, 1, axis=1)
    step = np.abs(np.diff(blurred.astype(int), axis=1))[inner[:, 1:]].mean()
    assert step < 0.1 * np.abs(np.diff(texture.astype(int), axis=1))[inner[:, 1:]].mean()


def _glb_texture(glb: bytes) -> np.ndarray:
    gltf = gl.GLTF2.load_from_bytes(glb)
    material = gltf.materials[0].pbrMetallicRoughness.baseColorTexture
    image = gltf.images[gltf.textures[material.index].source]
    view = gltf.bufferViews[image.bufferView]
    data = gltf.binary_blob()[view.byteOffset:view.byteOffset + view.byteLength]
    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"))


def test_export_option_blurs_the_glb_texture_in_the_face_only(model, texture):
    joints = len(model.joint_names)
    avatar = FittedAvatar(beta=np.zeros(2), beta_head=None, offsets=None,
                          theta=np.zeros((1, joints, 3)), trans=np.zeros((1, 3)), fps=15.0,
                          texture=texture)
    plain = _glb_texture(export_avatar(model, avatar, lod=2))
    anonymous = _glb_texture(export_avatar(model, avatar, lod=2, anonymise_face=True))
    assert np.array_equal(plain, texture)
    changed = np.any(plain != anonymous, axis=-1)
    mask = face_mask(model, texture.shape[:2])
    assert changed.any() and not np.any(changed & ~mask)


def _ply_vertices(data: bytes) -> np.ndarray:
    import trimesh

    return np.asarray(trimesh.load(io.BytesIO(data), file_type="ply", process=False).vertices)


def _obj_normal_map(data: bytes) -> np.ndarray:
    import zipfile

    with zipfile.ZipFile(io.BytesIO(data)) as archive:
        return np.asarray(Image.open(io.BytesIO(archive.read("avatar_normal.png"))))


def test_two_faces_on_one_body_become_the_same_anonymised_face(model):
    """Same body, different faces (head components, face offsets, face displacement): the
    anonymised avatars have one face shape and one normal map; the body is untouched."""
    from scipy.ndimage import gaussian_filter

    rng = np.random.default_rng(5)
    joints, n = len(model.joint_names), model.fine.template.shape[0]
    face = face_vertices(model)
    body_offsets = np.where(face[:, None], 0.0, rng.normal(0, 0.002, (n, 3)))
    displacement = 0.002 * gaussian_filter(rng.normal(size=(128, 128)), 3.0)
    uv_face = face_mask(model, displacement.shape)

    def person(seed: int) -> FittedAvatar:
        r = np.random.default_rng(seed)
        own = displacement.copy()
        own[uv_face] = r.normal(0, 0.001, uv_face.sum())
        return FittedAvatar(
            beta=np.array([0.4, -0.2]), beta_head=r.normal(0, 1, 5),
            offsets=body_offsets + np.where(face[:, None], r.normal(0, 0.003, (n, 3)), 0.0),
            theta=np.zeros((1, joints, 3)), trans=np.zeros((1, 3)), fps=15.0,
            displacement=own)

    one, two = person(1), person(2)
    plain = [_ply_vertices(export_avatar(model, p, "ply")) for p in (one, two)]
    anon = [_ply_vertices(export_avatar(model, p, "ply", anonymise_face=True)) for p in (one, two)]
    head = np.asarray(model.head_mask)
    assert np.abs(plain[0] - plain[1])[face].max() > 1e-3  # two different faces
    np.testing.assert_allclose(anon[0], anon[1], atol=1e-6)  # one face after
    np.testing.assert_allclose(anon[0][~head], plain[0][~head], atol=1e-6)  # body untouched
    maps = [_obj_normal_map(export_avatar(model, p, "obj", anonymise_face=True))
            for p in (one, two)]
    assert np.array_equal(maps[0], maps[1])
    plain_map = _obj_normal_map(export_avatar(model, one, "obj"))
    outside = ~binary_dilation(uv_face, iterations=2)
    # outside the face only the global uv scale of the normal map moves (the mean face):
    # at most one level of rounding
    step = np.abs(plain_map.astype(int) - maps[0].astype(int))
    assert step[outside].max() <= 1 and step[uv_face].max() > 1


def test_a_face_of_one_colour_stays_that_colour(model):
    """The blur is normalised over face texels: a uniform face keeps its colour exactly, up to
    the chart's edges (nothing from outside the face bleeds in)."""
    texture = np.zeros((SIZE, SIZE, 3), dtype=np.uint8)
    mask = face_mask(model, (SIZE, SIZE))
    texture[mask] = (201, 150, 99)
    assert np.array_equal(blur_face(model, texture), texture)
