"""The Delta body model's fitted avatar as a :class:`RiggedMesh`, and its motion as an
:class:`Animation`: the adapter between :mod:`delta_core.model` and the writers.

Level of detail 1 is the fine mesh, 2 the coarse one (its UVs are interpolated from the fine
layout through the coarse-in-fine embedding). A pose other than the rest A-pose is *baked*:
the vertices and joints are posed by the model's skinning and that becomes the bind pose. The
exported mesh is moved to stand on the origin (lowest point at y = 0, root joint above the
origin); the shift is recorded in ``extras["offset_m"]``.
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra
from scipy.spatial.transform import Rotation

from delta_core.export.floor import floor_frame
from delta_core.export.rigged_mesh import Animation, RiggedMesh
from delta_core.model import DeltaModel, pose_vertices, rest_joints, rest_vertices

#: T-pose: (upper-arm joint, elbow joint, direction the upper arm points in), cmu_mb names.
T_POSE_ARMS = (("LeftArm", "LeftForeArm", (1.0, 0.0, 0.0)),
               ("RightArm", "RightForeArm", (-1.0, 0.0, 0.0)))
LODS = (1, 2)


def rigged_mesh_from_model(model: DeltaModel, beta, beta_head=None, offsets=None,
                           pose: str | np.ndarray = "a-pose", lod: int = 1,
                           texture: np.ndarray | None = None,
                           normal_map: np.ndarray | None = None) -> RiggedMesh:
    """The avatar of shape ``beta (K,)`` (+ ``beta_head (Kh,)``, fine ``offsets (Vf,3)``
    metres) as a :class:`RiggedMesh`.

    pose: "a-pose" (the model's rest pose), "t-pose" (upper arms horizontal, see
        :func:`t_pose_theta`) or a (J, 3) axis-angle ``theta`` of the model (e.g. a frame's).
    lod: 1 = fine mesh, 2 = coarse mesh.
    texture, normal_map: (H, W, 3) uint8 maps over the model's UV layout, or None.
    """
    if lod not in LODS:
        raise ValueError(f"lod must be 1 or 2, got {lod}")
    fine_rest = np.asarray(rest_vertices(model.fine, _array(beta), _array(beta_head),
                                         _array(offsets)), np.float64)
    if lod == 1:
        body, rest = model.fine, fine_rest
        uvs, uv_faces = np.asarray(model.uvs), np.asarray(model.uv_faces)
    else:
        body = model.coarse
        rest = np.einsum("vkc,vk->vc", fine_rest[np.asarray(model.coarse_idx)],
                         np.asarray(model.coarse_bary, np.float64))
        uvs, uv_faces = coarse_uvs(model)
    joints = np.asarray(rest_joints(body, jnp.asarray(rest, jnp.float32)), np.float64)
    if isinstance(pose, str) and pose == "a-pose":
        vertices, pose_name = rest, "a-pose"
    else:
        if isinstance(pose, str) and pose == "t-pose":
            theta, pose_name = t_pose_theta(joints, model.joint_names), "t-pose"
        elif isinstance(pose, str):
            raise ValueError(f"pose must be 'a-pose', 't-pose' or a (J, 3) array, got {pose!r}")
        else:
            theta, pose_name = np.asarray(pose, np.float32), "custom"
        posed, posed_joints = pose_vertices(body, jnp.asarray(rest, jnp.float32),
                                            jnp.asarray(theta, jnp.float32), jnp.zeros(3))
        vertices, joints = np.asarray(posed, np.float64), np.asarray(posed_joints, np.float64)
    offset = np.array([-joints[0, 0], -vertices[:, 1].min(), -joints[0, 2]])
    extras: dict[str, Any] = {
        "sex": model.sex, "units": "metres", "pose": pose_name, "lod": lod,
        "beta": np.asarray(beta, np.float64).tolist(),
        "beta_head": None if beta_head is None else np.asarray(beta_head, np.float64).tolist(),
        "offset_m": offset.tolist(),
        "model": {"format_version": model.meta.get("format_version"),
                  "source": model.meta.get("source")},
    }
    return RiggedMesh(
        vertices=(vertices + offset).astype(np.float32),
        faces=np.asarray(body.faces, np.int32),
        uvs=uvs.astype(np.float32), uv_faces=uv_faces.astype(np.int32),
        joint_names=tuple(model.joint_names), parents=tuple(body.parents),
        joints=(joints + offset).astype(np.float32),
        skin_weights=np.asarray(body.skin_weights, np.float32),
        texture=texture, normal_map=normal_map, extras=extras,
    )


def animation_from_poses(theta: np.ndarray, trans: np.ndarray, fps: float) -> Animation:
    """The model's per-frame poses, ``theta (T, J, 3)`` axis-angles and ``trans (T, 3)``
    metres, as an :class:`Animation` of an A-pose :class:`RiggedMesh` of the same model."""
    theta = np.asarray(theta, np.float64)
    quats = Rotation.from_rotvec(theta.reshape(-1, 3)).as_quat().reshape(*theta.shape[:2], 4)
    return Animation(fps=float(fps), rotations=quats,
                     root_translation=np.asarray(trans, np.float64))


def floor_animation(model: DeltaModel, mesh: RiggedMesh, theta: np.ndarray, trans: np.ndarray,
                    fps: float, beta, beta_head=None, offsets=None, *, in_place: bool = False,
                    up: np.ndarray | None = None) -> Animation:
    """The per-frame poses ``theta (T, J, 3)``, ``trans (T, 3)`` (the model's y-up frame of
    the camera, metres) as an :class:`Animation` of the A-pose ``mesh`` in the floor frame
    (:mod:`delta_core.export.floor`): feet on y = 0, the root above the origin and facing +Z
    in the first frame, the root's motion on the floor plane (none across it with
    ``in_place``: the root keeps its height above the floor and its rotation).

    beta, beta_head, offsets: the body's shape (its fine mesh, posed per frame, finds the
    floor). up: (3,) the floor's normal in the model's frame, when known.
    """
    theta, trans = np.asarray(theta, np.float64), np.asarray(trans, np.float64)
    rest = rest_vertices(model.fine, _array(beta), _array(beta_head), _array(offsets))
    lowest = _lowest_vertices(model, rest)
    posed = jax.jit(jax.vmap(lambda t, x: pose_vertices(model.fine, rest, t, x)[0][lowest]))
    body = np.concatenate([np.asarray(posed(jnp.asarray(theta[k:k + 64], jnp.float32),
                                            jnp.asarray(trans[k:k + 64], jnp.float32)))
                           for k in range(0, len(theta), 64)])
    root_rest = mesh.joints[0].astype(np.float64) - np.asarray(mesh.extras["offset_m"])
    roots = Rotation.from_rotvec(theta[:, 0]).as_matrix()
    frame = floor_frame(roots, root_rest + trans, body, up)
    motion = animation_from_poses(theta, trans, fps)
    rotations = motion.rotations.copy()
    rotations[:, 0] = Rotation.from_matrix(frame.rotation @ roots).as_quat()
    root = frame.apply(root_rest + trans)
    if in_place:
        root[:, [0, 2]] = 0.0
    return Animation(fps=motion.fps, rotations=rotations,
                     root_translation=root - mesh.joints[0].astype(np.float64))


def _lowest_vertices(model: DeltaModel, rest, share: float = 0.25) -> np.ndarray:
    """Indices of the fine rest vertices in the lowest ``share`` of the body (feet, legs):
    the ones that can touch the floor standing."""
    height = np.asarray(rest)[:, 1]
    return np.flatnonzero(height <= height.min() + share * (height.max() - height.min()))


def t_pose_theta(joints: np.ndarray, joint_names: tuple[str, ...]) -> np.ndarray:
    """(J, 3) axis-angles that turn each upper arm (shoulder joint to elbow joint of
    :data:`T_POSE_ARMS`) from the rest pose ``joints (J, 3)`` to horizontal, pointing
    sideways; every other joint keeps its rest rotation (zero)."""
    index = {name: k for k, name in enumerate(joint_names)}
    theta = np.zeros((len(joint_names), 3))
    for shoulder, elbow, target in T_POSE_ARMS:
        bone = joints[index[elbow]] - joints[index[shoulder]]
        rotation, _ = Rotation.align_vectors([target], [bone / np.linalg.norm(bone)])
        theta[index[shoulder]] = rotation.as_rotvec()
    return theta


def coarse_uvs(model: DeltaModel) -> tuple[np.ndarray, np.ndarray]:
    """UVs of the coarse mesh: (N, 2) UVs and (Fc, 3) per-corner indices into them.

    Each coarse vertex lies in a fine triangle (``coarse_idx``, ``coarse_bary``); its UV is
    the barycentric blend of that triangle's corner UVs. Coarse triangles are larger than the
    fine ones and some straddle a UV seam, where those UVs would stretch across the atlas. So
    each corner's UV is taken in the seam-free neighbourhood of one corner of its triangle
    (the fine triangles reachable from that corner's host triangle across UV-continuous edges
    within 1.5 coarse edge lengths, choosing the corner that needs the fewest changes): a corner
    outside it gets the UV that the affine UV map of the nearest triangle inside it gives
    (an extrapolation a little beyond the seam).
    """
    faces = np.asarray(model.fine.faces)
    uv_faces = np.asarray(model.uv_faces)
    uvs = np.asarray(model.uvs, np.float64)
    verts = np.asarray(model.fine.template, np.float64)
    idx = np.asarray(model.coarse_idx)
    bary = np.asarray(model.coarse_bary, np.float64)
    coarse_faces = np.asarray(model.coarse.faces)
    face_of = {tuple(f): k for k, f in enumerate(faces.tolist())}
    host = np.array([face_of[tuple(row)] for row in idx.tolist()])  # fine face per coarse vertex
    own = np.einsum("vk,vkc->vc", bary, uvs[uv_faces[host]])
    points = np.einsum("vk,vkc->vc", bary, verts[idx])  # coarse vertices on the fine surface
    edge = np.linalg.norm(points[coarse_faces] - points[np.roll(coarse_faces, 1, axis=1)], axis=2)
    reach = _seamless_reach(faces, uv_faces, verts, np.unique(host), 1.5 * float(edge.max()))
    centroids = verts[faces].mean(axis=1)
    new_uvs: list[np.ndarray] = []
    corner_uv = coarse_faces.copy()
    for f, corners in enumerate(coarse_faces):
        outside = [[c for c in corners if host[c] not in reach[host[a]]] for a in corners]
        anchor = int(np.argmin([len(o) for o in outside]))
        region = np.fromiter(reach[host[corners[anchor]]], dtype=np.int64)
        for k, c in enumerate(corners):
            if c in outside[anchor]:
                nearest = region[np.argmin(np.linalg.norm(centroids[region] - points[c], axis=1))]
                new_uvs.append(_affine_uv(points[c], verts[faces[nearest]],
                                          uvs[uv_faces[nearest]]))
                corner_uv[f, k] = len(own) + len(new_uvs) - 1
    return np.concatenate([own, *([np.stack(new_uvs)] if new_uvs else [])]), corner_uv


def _seamless_reach(faces: np.ndarray, uv_faces: np.ndarray, verts: np.ndarray,
                    sources: np.ndarray, limit: float) -> dict[int, set[int]]:
    """For each face in ``sources``, the faces within geodesic distance ``limit`` (between
    centroids) across edges that are continuous in UV (both end points share UV points)."""
    sharing: dict[tuple[int, int, int, int], list[int]] = {}
    for f, (face, uv_face) in enumerate(zip(faces.tolist(), uv_faces.tolist(), strict=True)):
        for k in range(3):
            a, b = face[k], face[(k + 1) % 3]
            ua, ub = uv_face[k], uv_face[(k + 1) % 3]
            sharing.setdefault((a, b, ua, ub) if a < b else (b, a, ub, ua), []).append(f)
    pairs = np.array([fs for fs in sharing.values() if len(fs) == 2])
    centroids = verts[faces].mean(axis=1)
    length = np.linalg.norm(centroids[pairs[:, 0]] - centroids[pairs[:, 1]], axis=1)
    graph = coo_matrix((length, (pairs[:, 0], pairs[:, 1])), shape=(len(faces),) * 2).tocsr()
    reach: dict[int, set[int]] = {}
    for start in range(0, len(sources), 64):
        chunk = sources[start:start + 64]
        dist = dijkstra(graph, directed=False, indices=chunk, limit=limit)
        for row, source in zip(dist, chunk, strict=True):
            reach[int(source)] = set(np.flatnonzero(np.isfinite(row)).tolist())
    return reach


def _affine_uv(point: np.ndarray, triangle: np.ndarray, triangle_uvs: np.ndarray) -> np.ndarray:
    """UV (2,) of ``point (3,)`` under the affine map of a triangle (3, 3) -> its UVs (3, 2),
    after projecting the point onto the triangle's plane (barycentrics may leave [0, 1])."""
    e1, e2 = triangle[1] - triangle[0], triangle[2] - triangle[0]
    gram = np.array([[e1 @ e1, e1 @ e2], [e1 @ e2, e2 @ e2]])
    d = point - triangle[0]
    s, t = np.linalg.solve(gram, [d @ e1, d @ e2])
    return triangle_uvs[0] + s * (triangle_uvs[1] - triangle_uvs[0]) + t * (
        triangle_uvs[2] - triangle_uvs[0])


def _array(value):
    return None if value is None else np.asarray(value, np.float32)
