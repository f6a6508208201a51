"""The ctypes binding of the system's meshoptimizer library."""

import numpy as np
import pytest

from delta_core.export import meshopt

pytestmark = pytest.mark.skipif(meshopt.LIBRARY is None, reason=str(meshopt.MISSING))


def grid_triangles(n: int) -> np.ndarray:
    """(2 n², 3) triangles of an (n+1)² vertex grid, rows shuffled."""
    k = np.arange(n * n)
    a = k // n * (n + 1) + k % n
    faces = np.concatenate([np.stack([a, a + 1, a + n + 1], 1), np.stack([a + 1, a + n + 2,
                                                                             a + n + 1], 1)])
    return np.random.default_rng(0).permutation(faces)


def rotated_to_smallest(indices: np.ndarray) -> np.ndarray:
    """(F, 3) triangles, each rotated to start at its smallest index."""
    faces = indices.reshape(-1, 3).astype(np.int64)
    shift = np.argmin(faces, axis=1)[:, None]
    return np.take_along_axis(faces, (np.arange(3) + shift) % 3, axis=1)


def test_reordering_keeps_the_triangles_and_uses_vertices_in_order():
    faces = grid_triangles(20)
    count = 21 * 21
    cached = meshopt.optimize_vertex_cache(faces.ravel(), count)
    assert sorted(map(tuple, np.sort(cached.reshape(-1, 3), 1))) == sorted(
        map(tuple, np.sort(faces, 1)))
    remap, unique = meshopt.optimize_vertex_fetch_remap(cached, count)
    assert unique == count and sorted(remap) == list(range(count))
    first_use = remap[cached]
    assert np.all(np.maximum.accumulate(first_use) <= np.arange(first_use.size))


def test_index_and_vertex_streams_decode_to_what_was_encoded():
    faces = meshopt.optimize_vertex_cache(grid_triangles(16).ravel(), 17 * 17)
    for size in (2, 4):
        stream = meshopt.encode_index_buffer(faces, 17 * 17)
        assert stream[0] == 0xE1  # index codec version 1
        decoded = meshopt.decode_index_buffer(stream, faces.size, size)
        # the same triangles in the same order, each maybe rotated (its winding kept)
        assert decoded.itemsize == size
        assert np.array_equal(rotated_to_smallest(decoded), rotated_to_smallest(faces))
    rows = np.random.default_rng(1).integers(0, 8, (300, 12)).astype(np.uint8)
    stream = meshopt.encode_vertex_buffer(rows)
    assert stream[0] == 0xA0 and len(stream) < rows.nbytes
    assert np.array_equal(meshopt.decode_vertex_buffer(stream, 300, 12), rows)


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="not whole triangles"):
        meshopt.encode_index_buffer(np.arange(4), 4)
    with pytest.raises(ValueError, match="multiple of 4"):
        meshopt.encode_vertex_buffer(np.zeros((3, 6), np.uint8))
    with pytest.raises(ValueError, match="not a valid meshoptimizer vertex stream"):
        meshopt.decode_vertex_buffer(b"\xa0" + bytes(10), 300, 12)
