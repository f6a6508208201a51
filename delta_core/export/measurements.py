"""Body measurements of an avatar mesh in its standing rest pose, after ISO 8559-1 / ISO 7250-1.

The mesh is in the glTF frame (metres, +Y up, facing +Z, the person's left at +X), standing on
its lowest point, arms away from the body (A-pose). Landmarks come from the rig's joints and
from the surface:

- a *girth* is the perimeter of the convex hull of one closed loop of a planar section of the
  surface: a tape measure laid around the body bridges concave parts (between the breasts, the
  small of the back), as a hull does. The loop is the one that encloses a landmark (the trunk's
  axis, the thigh's axis...), so that arms or the other leg in the same plane are left out;
- the *crotch* is the lowest point of the mid-sagittal section (plane x = pelvis) between the
  knees and the pelvis;
- an *acromion* is taken as the top of the shoulder straight above the shoulder joint's
  centre. The bony acromion lies 1-3 cm further out, so ``shoulder_width`` reads smaller than
  an anthropometer's biacromial breadth; a smooth surface has no sharper landmark for it.

Each entry of :data:`DEFINITIONS` says how its value is taken. Values are metres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import ConvexHull, QhullError

from delta_core.errors import FitError
from delta_core.export.measurement_defs import (  # noqa: F401 (also importable from here)
    DEFINITIONS,
    METHOD,
    REPORT_VERSION,
    STANDARDS,
    UNIT,
    measurement_report,
)

_STEP = 0.005  # metres between the levels a band is searched at


@dataclass(frozen=True)
class JointRoles:
    """Which joints of the rig the landmarks come from (heads of bones; left before right)."""

    pelvis: str = "Hips"
    lower_back: str = "LowerBack"
    spine: str = "Spine"
    chest: str = "Spine1"
    neck: str = "Neck"
    head: str = "Head"
    hips: tuple[str, str] = ("LeftUpLeg", "RightUpLeg")
    knees: tuple[str, str] = ("LeftLeg", "RightLeg")
    shoulders: tuple[str, str] = ("LeftArm", "RightArm")
    elbows: tuple[str, str] = ("LeftForeArm", "RightForeArm")
    wrists: tuple[str, str] = ("LeftHand", "RightHand")


#: The joints of MakeHuman's ``cmu_mb`` rig, the Delta model's skeleton.
CMU_MB = JointRoles()


def measurements(vertices: np.ndarray, faces: np.ndarray, joints: np.ndarray,
                 joint_names: tuple[str, ...] | list[str], roles: JointRoles = CMU_MB
                 ) -> dict[str, float]:
    """The measurements of :data:`DEFINITIONS`, in metres, of a standing body.

    vertices (V, 3) metres, glTF frame; faces (F, 3); joints (J, 3) rest-pose joint positions
    named by ``joint_names``, from which ``roles`` picks the landmarks.
    """
    body = _Body(vertices, faces)
    j = _joint_lookup(joints, joint_names, roles)
    floor = float(body.vertices[:, 1].min())
    pelvis, chest_j = j(roles.pelvis), j(roles.chest)
    axis_xz = pelvis[[0, 2]]

    crotch = crotch_height(body, pelvis, max(j(k)[1] for k in roles.knees))
    waist_lo, waist_hi = j(roles.lower_back)[1], 0.5 * (j(roles.spine)[1] + chest_j[1])
    waist_y, waist = _extreme_girth(body, waist_lo, waist_hi, axis_xz, np.argmin)
    _, hip = _extreme_girth(body, crotch + 0.02, waist_y, axis_xz, np.argmax)
    armpit = armpit_height(body, chest_j, [j(s) for s in roles.shoulders])
    trunk_xz = chest_j[[0, 2]]
    bust_y = bust_level(body, waist_y, armpit, trunk_xz)
    chest = horizontal_girth(body, bust_y, trunk_xz)
    underbust = horizontal_girth(body, underbust_level(body, bust_y, waist_y, trunk_xz),
                                 trunk_xz)
    thighs = [horizontal_girth(body, crotch - 0.01, _along(j(h), j(k), crotch - 0.01))
              for h, k in zip(roles.hips, roles.knees, strict=True)]
    neck_base, head = j(roles.neck), j(roles.head)
    neck_centre = neck_base + (head - neck_base) / 3.0
    neck = girth(body, neck_centre, head - neck_base, neck_centre)
    acromia = [acromion(body, j(s)) for s in roles.shoulders]
    arms = [float(np.linalg.norm(a - j(e)) + np.linalg.norm(j(e) - j(w)))
            for a, e, w in zip(acromia, roles.elbows, roles.wrists, strict=True)]
    return {
        "height": float(body.vertices[:, 1].max()) - floor,
        "neck_girth": neck,
        "shoulder_width": float(np.linalg.norm(acromia[0] - acromia[1])),
        "chest_girth": chest,
        "underbust_girth": underbust,
        "waist_girth": waist,
        "hip_girth": hip,
        "thigh_girth": float(np.mean(thighs)),
        "arm_length": float(np.mean(arms)),
        "inside_leg": crotch - floor,
    }


class _Body:
    """The mesh, with coincident vertices (UV seams of a GLB) merged so that sections split
    into loops by face adjacency do not break at seams."""

    def __init__(self, vertices: np.ndarray, faces: np.ndarray) -> None:
        unique, index = np.unique(np.asarray(vertices, np.float64), axis=0, return_inverse=True)
        self.mesh = trimesh.Trimesh(unique, index.reshape(-1)[np.asarray(faces)], process=False)
        self.vertices = self.mesh.vertices
        self.adjacency = self.mesh.face_adjacency  # (E, 2) faces sharing an edge


def section_loops(body: _Body, origin: np.ndarray, normal: np.ndarray) -> list[np.ndarray]:
    """The closed curves where the plane (origin, normal) cuts the surface: one (N, 3) array of
    segment end points per connected piece (faces cut by the plane that share an edge)."""
    segments, cut = trimesh.intersections.mesh_plane(body.mesh, normal, origin,
                                                     return_faces=True)
    if len(cut) == 0:
        return []
    position = np.full(len(body.mesh.faces), -1)
    position[cut] = np.arange(len(cut))
    a, b = position[body.adjacency[:, 0]], position[body.adjacency[:, 1]]
    keep = (a >= 0) & (b >= 0)
    graph = coo_matrix((np.ones(keep.sum()), (a[keep], b[keep])), shape=(len(cut), len(cut)))
    count, label = connected_components(graph, directed=False)
    return [segments[label == k].reshape(-1, 3) for k in range(count)]


def girth(body: _Body, origin: np.ndarray, normal: np.ndarray, inside: np.ndarray) -> float:
    """Convex-hull perimeter (metres) of the section loop of plane (origin, normal) whose hull
    encloses the point ``inside`` (the smallest such loop); NaN when none does."""
    found = enclosing_loop(body, origin, normal, inside)
    return np.nan if found is None else found[0]


def enclosing_loop(body: _Body, origin: np.ndarray, normal: np.ndarray, inside: np.ndarray
                   ) -> tuple[float, np.ndarray] | None:
    """(hull perimeter, (N, 3) points) of the smallest section loop of plane (origin, normal)
    whose convex hull holds the point ``inside``; None when none does."""
    origin = np.asarray(origin, np.float64)
    basis = _plane_basis(np.asarray(normal, np.float64))
    centre = (np.asarray(inside, np.float64) - origin) @ basis.T
    best: tuple[float, np.ndarray] | None = None
    for loop in section_loops(body, origin, normal):
        try:
            hull = ConvexHull((loop - origin) @ basis.T)
        except QhullError:  # fewer than 3 distinct points: a grazing cut
            continue
        holds = np.all(hull.equations[:, :2] @ centre + hull.equations[:, 2] <= 1e-9)
        if holds and (best is None or hull.area < best[0]):
            best = (float(hull.area), loop)  # in 2-D, ConvexHull.area is the perimeter
    return best


def horizontal_girth(body: _Body, y: float, inside_xz: np.ndarray) -> float:
    """:func:`girth` of the horizontal section at height ``y`` around the point (x, z)."""
    x, z = np.asarray(inside_xz, np.float64)
    return girth(body, np.array([x, y, z]), np.array([0.0, 1.0, 0.0]), np.array([x, y, z]))


def crotch_height(body: _Body, pelvis: np.ndarray, knee_y: float) -> float:
    """Height of the lowest point of the mid-sagittal section (plane x = pelvis x) between
    the knees' height and the pelvis, within 20 cm of the pelvis front to back."""
    loops = section_loops(body, pelvis, np.array([1.0, 0.0, 0.0]))
    points = np.concatenate(loops) if loops else np.zeros((0, 3))
    near = (points[:, 1] > knee_y) & (points[:, 1] < pelvis[1]) & (
        np.abs(points[:, 2] - pelvis[2]) < 0.2)
    if not near.any():
        raise FitError("cannot find the crotch: the mesh has no surface between the legs "
                       "below the pelvis")
    return float(points[near, 1].min())


def armpit_height(body: _Body, chest: np.ndarray, shoulders: list[np.ndarray]) -> float:
    """The highest level below the shoulder joints at which the trunk's horizontal section is
    free of the arms: narrower (in x) than the shoulder joints are apart."""
    half_span = 0.5 * abs(shoulders[0][0] - shoulders[1][0])
    top = min(s[1] for s in shoulders)
    for y in np.arange(top, chest[1] - 0.3, -_STEP):
        loop = _horizontal_loop(body, float(y), chest[[0, 2]])
        if loop is not None and np.abs(loop[:, 0] - chest[0]).max() < half_span:
            return float(y)
    raise FitError("cannot find the armpits: the arms touch the trunk down to the waist")


def bust_level(body: _Body, waist_y: float, armpit_y: float, inside_xz: np.ndarray) -> float:
    """Level of the bust point: where the trunk reaches furthest forward (largest z) between
    half-way from the waist to the armpits and the armpits (the middle of the levels within
    1 mm of that, where the front is flat)."""
    levels = np.arange(armpit_y, 0.5 * (waist_y + armpit_y) - 1e-9, -_STEP)
    fronts = _fronts(body, levels, inside_xz)
    top = int(np.argmax(fronts))
    near = fronts >= fronts[top] - 0.001  # a flat chest: the middle of the plateau
    lo, hi = top, top
    while lo > 0 and near[lo - 1]:
        lo -= 1
    while hi < len(levels) - 1 and near[hi + 1]:
        hi += 1
    return float(0.5 * (levels[lo] + levels[hi]))


def underbust_level(body: _Body, bust_y: float, waist_y: float, inside_xz: np.ndarray
                    ) -> float:
    """Level of the under-bust fold: going down from the bust point, the first level below
    which the front of the trunk (averaged over 3 levels) stops receding (by 0.5 mm) for the
    next 1 cm, within 15 cm and not below the waist."""
    levels = np.arange(bust_y, max(bust_y - 0.15, waist_y) - 1e-9, -_STEP)
    fronts = np.convolve(_fronts(body, levels, inside_xz), np.ones(3) / 3, mode="same")
    for k in range(1, len(levels) - 3):
        if np.all(fronts[k + 1:k + 3] >= fronts[k] - 0.0005):
            return float(levels[k])
    return float(levels[-1])


def _fronts(body: _Body, levels: np.ndarray, inside_xz: np.ndarray) -> np.ndarray:
    """Largest z of the trunk's horizontal section loop at each level (-inf where none)."""
    loops = [_horizontal_loop(body, float(y), inside_xz) for y in levels]
    return np.array([-np.inf if loop is None else loop[:, 2].max() for loop in loops])


def acromion(body: _Body, shoulder: np.ndarray) -> np.ndarray:
    """The acromion landmark (3,) of one side, taken as the top of the shoulder straight above
    the shoulder joint: the highest point where the coronal section through the joint crosses
    the vertical line through it, below the head (no higher than 20 cm above the joint)."""
    segments = trimesh.intersections.mesh_plane(body.mesh, [0.0, 0.0, 1.0], shoulder)
    x0, x1 = segments[:, 0, 0] - shoulder[0], segments[:, 1, 0] - shoulder[0]
    crossing = (x0 * x1 <= 0) & (x0 != x1)
    t = x0[crossing] / (x0[crossing] - x1[crossing])
    ys = segments[crossing, 0, 1] + t * (segments[crossing, 1, 1] - segments[crossing, 0, 1])
    ys = ys[(ys > shoulder[1]) & (ys < shoulder[1] + 0.2)]
    if len(ys) == 0:
        raise FitError("cannot find the acromion: no surface above the shoulder joint")
    return np.array([shoulder[0], ys.max(), shoulder[2]])


def _horizontal_loop(body: _Body, y: float, inside_xz: np.ndarray) -> np.ndarray | None:
    """Points of the horizontal section loop at ``y`` whose hull holds (x, z), or None."""
    point = np.array([inside_xz[0], y, inside_xz[1]])
    found = enclosing_loop(body, point, np.array([0.0, 1.0, 0.0]), point)
    return None if found is None else found[1]


def _extreme_girth(body: _Body, low: float, high: float, inside_xz: np.ndarray, pick
                   ) -> tuple[float, float]:
    """(level, girth) of the smallest (``pick=np.argmin``) or largest (``np.argmax``)
    horizontal girth around (x, z) over levels from ``low`` to ``high`` every 5 mm."""
    if high <= low:
        raise FitError(f"landmarks out of order: a band from {low:.3f} m to {high:.3f} m")
    levels = np.arange(low, high + 1e-9, _STEP)
    values = np.array([horizontal_girth(body, float(y), inside_xz) for y in levels])
    if np.isnan(values).all():
        raise FitError(f"no closed section around the trunk between {low:.3f} and {high:.3f} m")
    k = int(pick(np.where(np.isnan(values), np.inf if pick is np.argmin else -np.inf, values)))
    return float(levels[k]), float(values[k])


def _along(a: np.ndarray, b: np.ndarray, y: float) -> np.ndarray:
    """(x, z) of the point at height ``y`` on the line through joints ``a`` and ``b``."""
    t = (y - a[1]) / (b[1] - a[1])
    return (a + t * (b - a))[[0, 2]]


def _plane_basis(normal: np.ndarray) -> np.ndarray:
    """(2, 3) orthonormal in-plane axes of the plane with this normal."""
    n = normal / np.linalg.norm(normal)
    helper = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 0.0, 1.0])
    u = np.cross(n, helper)
    u /= np.linalg.norm(u)
    return np.stack([u, np.cross(n, u)])


def _joint_lookup(joints: np.ndarray, joint_names, roles: JointRoles):
    index = {name: k for k, name in enumerate(joint_names)}
    wanted = [v for v in vars(roles).values() for v in ((v,) if isinstance(v, str) else v)]
    missing = [name for name in wanted if name not in index]
    if missing:
        raise FitError(f"cannot measure: the skeleton lacks the joints {', '.join(missing)}")
    positions = np.asarray(joints, np.float64)
    return lambda name: positions[index[name]]
