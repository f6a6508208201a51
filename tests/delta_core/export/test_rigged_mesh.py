"""RiggedMesh and Animation refuse inconsistent arrays with a message naming the field."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from delta_core.export.rigged_mesh import Animation

pytestmark = pytest.mark.unit


@pytest.mark.parametrize("change, message", [
    (dict(faces=np.array([[0, 1, 999]], np.int32), uv_faces=np.zeros((1, 3), np.int32)),
     "faces index outside"),
    (dict(skin_weights=np.zeros((3, 3), np.float32)), "skin_weights must have shape"),
    (dict(parents=(0, 0, 1)), "parents"),
    (dict(parents=(-1, 2, 0)), "before its children"),
    (dict(texture=np.zeros((4, 4), np.uint8)), "texture must be"),
])
def test_inconsistent_meshes_are_refused(make_arm, change, message):
    with pytest.raises(ValueError, match=message):
        dataclasses.replace(make_arm(), **change)


def test_animation_shapes():
    Animation(fps=30.0, rotations=np.zeros((2, 3, 4)), root_translation=np.zeros((2, 3)))
    with pytest.raises(ValueError, match="root_translation"):
        Animation(fps=30.0, rotations=np.zeros((2, 3, 4)), root_translation=np.zeros((3, 3)))
    with pytest.raises(ValueError, match="fps"):
        Animation(fps=0.0, rotations=np.zeros((2, 3, 4)), root_translation=np.zeros((2, 3)))
