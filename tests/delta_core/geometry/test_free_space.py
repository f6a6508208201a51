import numpy as np
import pytest
import scipy.ndimage as ndi

from delta_core.geometry.cloud import frame_cloud

from .conftest import WALL_Z

pytestmark = pytest.mark.unit


def test_free_space_holds_what_the_camera_saw_past_the_person(scene):
    free = frame_cloud(scene.depth, None, scene.background, scene.rig,
                       with_free_space=True).free_space
    assert frame_cloud(scene.depth, None, scene.background, scene.rig).free_space is None
    u0, v0 = free.origin
    h, w = free.seen_m.shape
    box = (slice(v0, v0 + h), slice(u0, u0 + w))
    person = scene.person[box]
    # the person's own pixels are no evidence of free space; the wall beside them (past the
    # mixed pixels at the silhouette) is
    assert (free.seen_m[person] == 0).mean() > 0.97
    wall = ~ndi.binary_dilation(person) & (scene.background[box] > WALL_Z - 0.01)
    assert wall.sum() > 1000
    assert (np.abs(free.seen_m[wall] - WALL_Z) < 0.01).all()
    # nearest: a pixel not seen past, and no such pixel is nearer (brute force on a sample)
    rows, cols = np.nonzero(free.seen_m > 0)
    pick = np.random.default_rng(0).choice(len(rows), 200, replace=False)
    empty = np.argwhere(free.seen_m == 0)
    for r, c in zip(rows[pick], cols[pick], strict=True):
        nr, nc = free.nearest[r, c]
        assert free.seen_m[nr, nc] == 0
        best = np.min(np.hypot(*(empty - [r, c]).T))
        assert np.hypot(nr - r, nc - c) == pytest.approx(best)
