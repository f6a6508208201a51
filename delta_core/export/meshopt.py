"""meshoptimizer's vertex-cache and vertex-fetch reordering and its buffer codecs, through
``ctypes`` from the system library (Debian: ``libmeshoptimizer2d``, meshoptimizer 0.18, MIT).

:data:`LIBRARY` is None where the library is not installed; :data:`MISSING` then says why, and
the functions raise :class:`RuntimeError`. Only what the GLB export and its tests use is bound.
"""

from __future__ import annotations

import ctypes
import ctypes.util

import numpy as np

#: Names tried for the library: what the dynamic loader finds, then Debian's soname.
SONAMES = ("meshoptimizer", "libmeshoptimizer.so.2d")


def _load() -> ctypes.CDLL | None:
    for name in SONAMES:
        path = ctypes.util.find_library(name) if "." not in name else name
        if path is None:
            continue
        try:
            return ctypes.CDLL(path)
        except OSError:
            continue
    return None


LIBRARY = _load()
#: Why the meshopt encoding is not available (None: it is).
MISSING = (None if LIBRARY is not None else
           "the meshoptimizer library (Debian package libmeshoptimizer2d) is not installed")

_size, _uint_p, _byte_p = ctypes.c_size_t, ctypes.POINTER(ctypes.c_uint), ctypes.c_char_p
if LIBRARY is not None:
    for _name, _res, _args in (
            ("meshopt_optimizeVertexCache", None, (_uint_p, _uint_p, _size, _size)),
            ("meshopt_optimizeVertexFetchRemap", _size, (_uint_p, _uint_p, _size, _size)),
            ("meshopt_encodeIndexBuffer", _size, (ctypes.c_void_p, _size, _uint_p, _size)),
            ("meshopt_encodeIndexBufferBound", _size, (_size, _size)),
            ("meshopt_encodeIndexVersion", None, (ctypes.c_int,)),
            ("meshopt_decodeIndexBuffer", ctypes.c_int,
             (ctypes.c_void_p, _size, _size, _byte_p, _size)),
            ("meshopt_encodeVertexBuffer", _size,
             (ctypes.c_void_p, _size, ctypes.c_void_p, _size, _size)),
            ("meshopt_encodeVertexBufferBound", _size, (_size, _size)),
            ("meshopt_encodeVertexVersion", None, (ctypes.c_int,)),
            ("meshopt_decodeVertexBuffer", ctypes.c_int,
             (ctypes.c_void_p, _size, _size, _byte_p, _size))):
        _function = getattr(LIBRARY, _name)
        _function.restype, _function.argtypes = _res, _args


def _lib() -> ctypes.CDLL:
    if LIBRARY is None:
        raise RuntimeError(MISSING)
    return LIBRARY


def _uints(array: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(array, np.uint32).ravel()


def _ptr(array: np.ndarray):
    return array.ctypes.data_as(_uint_p)


def optimize_vertex_cache(indices: np.ndarray, vertex_count: int) -> np.ndarray:
    """(3F,) triangle ``indices`` reordered for the GPU's post-transform vertex cache (uint32)."""
    indices = _uints(indices)
    out = np.empty_like(indices)
    _lib().meshopt_optimizeVertexCache(_ptr(out), _ptr(indices), indices.size, vertex_count)
    return out


def optimize_vertex_fetch_remap(indices: np.ndarray, vertex_count: int) -> tuple[np.ndarray, int]:
    """The (vertex_count,) uint32 ``remap`` (old vertex -> new, in order of first use by
    ``indices``; ~0 for a vertex no index uses) and the number of vertices used."""
    indices = _uints(indices)
    remap = np.empty(vertex_count, np.uint32)
    unique = _lib().meshopt_optimizeVertexFetchRemap(_ptr(remap), _ptr(indices), indices.size,
                                                     vertex_count)
    return remap, int(unique)


def encode_index_buffer(indices: np.ndarray, vertex_count: int, version: int = 1) -> bytes:
    """(3F,) triangle ``indices`` as meshoptimizer's index codec stream (``version`` 0 or 1)."""
    lib, indices = _lib(), _uints(indices)
    if indices.size % 3:
        raise ValueError(f"{indices.size} indices are not whole triangles")
    out = np.empty(lib.meshopt_encodeIndexBufferBound(indices.size, vertex_count), np.uint8)
    lib.meshopt_encodeIndexVersion(version)
    size = lib.meshopt_encodeIndexBuffer(out.ctypes.data, out.size, _ptr(indices), indices.size)
    if size == 0:
        raise RuntimeError("meshoptimizer could not encode the index buffer")
    return out[:size].tobytes()


def encode_vertex_buffer(rows: np.ndarray, version: int = 0) -> bytes:
    """(count, stride) uint8 ``rows`` (one vertex each, stride a multiple of 4 up to 256) as
    meshoptimizer's vertex codec stream (``version`` 0, the one 0.18 writes)."""
    lib, rows = _lib(), np.ascontiguousarray(rows, np.uint8)
    count, stride = rows.shape
    if stride % 4 or stride > 256:
        raise ValueError(f"a vertex of {stride} bytes: the codec needs a multiple of 4 up to 256")
    out = np.empty(lib.meshopt_encodeVertexBufferBound(count, stride), np.uint8)
    lib.meshopt_encodeVertexVersion(version)
    size = lib.meshopt_encodeVertexBuffer(out.ctypes.data, out.size, rows.ctypes.data, count,
                                          stride)
    if size == 0:
        raise RuntimeError("meshoptimizer could not encode the vertex buffer")
    return out[:size].tobytes()


def decode_index_buffer(stream: bytes, count: int, index_size: int = 4) -> np.ndarray:
    """``count`` indices (uint16 for ``index_size`` 2, else uint32) from an index codec stream."""
    out = np.empty(count, np.uint16 if index_size == 2 else np.uint32)
    if _lib().meshopt_decodeIndexBuffer(out.ctypes.data, count, out.itemsize, stream,
                                        len(stream)) != 0:
        raise ValueError("not a valid meshoptimizer index stream")
    return out


def decode_vertex_buffer(stream: bytes, count: int, stride: int) -> np.ndarray:
    """(count, stride) uint8 rows from a vertex codec stream."""
    out = np.empty((count, stride), np.uint8)
    if _lib().meshopt_decodeVertexBuffer(out.ctypes.data, count, stride, stream,
                                         len(stream)) != 0:
        raise ValueError("not a valid meshoptimizer vertex stream")
    return out
