"""Finding the person in a recording's depth frames, with or without a usable background shot.

With a background shot that passes :func:`~delta_core.geometry.background.check_background`
each frame's foreground is what lies in front of the shot. Without one (missing, empty or
stale) the room's large planes, floor and walls, are found by RANSAC on the frames' farthest
depth and removed. Either way what is left is split into surfaces connected on the depth image
(no step between neighbours beyond the same-surface limit). Surfaces that one hides in part
are put back together where a body was split (an arm across the hips, a held object in front
of the belly), and every group of a person's size is a person: 0.8-2.2 m tall, 0.15-1.8 m
wide, at most 1.2 m deep, 0.5-5 m away. The subject's mask is its group plus the pieces it
hides that belong to no one else (the far arm seen past the body); what is in front of it
stays out.

Several people: the subject is the one with the lowest score, the horizontal offset of its
image centre from the image centre as a share of half the image width plus its median depth
over ``NEAR_SCALE_M``: nearest the middle of the view and the camera. When the runner-up's score
is within ``AMBIGUOUS_MARGIN`` (median over the frames) the choice is ambiguous and the result
carries a refusal. So does a stature (the subject's top above the fitted floor plane) outside
the adult range the shape space holds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from delta_core.geometry.background import (
    MIN_SUPPORT,
    BackgroundCheck,
    background_model,
    check_background,
    foreground_mask,
    pixel_ray_grid,
    same_surface_limit_m,
    surface_support,
)
from delta_core.geometry.camera import Intrinsics

#: A point lies on a plane within this many metres plus this fraction of its depth.
PLANE_TOLERANCE_M = 0.02
PLANE_TOLERANCE_REL = 0.008
#: RANSAC: planes tried per round, points scored per try, rounds (each removes its inliers
#: from the search), planes kept at most; planes are searched among every this many pixels'
#: points along each image axis.
PLANE_TRIES = 256
PLANE_SAMPLE = 20_000
PLANE_ROUNDS = 10
MAX_PLANES = 6
PLANE_STRIDE = 2
#: A room plane holds at least this share of the points and spans this many metres both ways
#: (its inliers' 2nd-98th percentile extent; a body's front is never that large and flat), and
#: at most this share of the points lies beyond it (nothing is seen through a wall or floor).
MIN_PLANE_SHARE = 0.03
MIN_PLANE_EXTENT_M = 1.0
MAX_BEYOND_SHARE = 0.05
#: The floor's normal is within this angle of the camera's up (-y), the camera this high above.
FLOOR_TILT_DEG = 35.0
FLOOR_MIN_HEIGHT_M = 0.3
#: Body-sized clusters (metres; pixels at the least).
BODY_HEIGHT_M = (0.8, 2.2)
BODY_WIDTH_M = (0.15, 1.8)
BODY_DEPTH_M = 1.2
BODY_RANGE_M = (0.5, 5.0)
MIN_BODY_PX = 300
#: Extents are robust percentile ranges; the top is the height of the this-many-th highest
#: point (a few stray pixels aside; the crown seen from below reads 1-2 cm low).
EXTENT_PERCENTILES = (2.0, 98.0)
TOP_RANK = 5
#: Subject score: depth scale (metres) and the margin below which the choice is ambiguous.
NEAR_SCALE_M = 4.0
AMBIGUOUS_MARGIN = 0.1
#: Supported statures (metres): the shape spaces hold adults of 1.63 +- 0.07 m (female) and
#: 1.77 +- 0.075 m (male).
STATURE_RANGE_M = (1.40, 2.10)
#: Surfaces within this many pixels of each other in the image meet (flying pixels between
#: them are gone). Surfaces of at least ``ATTACH_PX`` pixels form one group when one hides
#: the other, they come within ``TOUCH_GAP_M`` and the depth step where they meet is below
#: ``TOUCH_STEP_M``, or a third hides both, both have ``MIN_BODY_PX`` and they come within
#: ``MERGE_GAP_M``; one that the subject hides in part (an arm seen past the body) joins it
#: when within ``ATTACH_M`` of its points.
NEAR_PX = 3
ATTACH_PX = 64
TOUCH_GAP_M = 0.15
TOUCH_STEP_M = 0.5
MERGE_GAP_M = 0.45
ATTACH_M = 0.5
#: A mask within this many pixels of an image edge touches it.
BORDER_PX = 2

BY_BACKGROUND = "background shot"
BY_PLANES = "planes and clusters"


@dataclass(frozen=True)
class Plane:
    """Points ``p`` with ``normal @ p + offset_m = 0`` in the camera frame; ``normal`` (3,)
    unit, towards the camera (``offset_m`` >= 0 is the camera's distance to the plane)."""

    normal: np.ndarray
    offset_m: float

    def distance_m(self, points: np.ndarray) -> np.ndarray:
        """Signed distance (...) of points (..., 3), positive on the camera's side."""
        return points @ self.normal + self.offset_m


@dataclass(frozen=True)
class Person:
    """A body-sized cluster in one frame.

    ``labels`` its surfaces in the frame's component image, ``pixels`` its size,
    ``centre_px`` (u, v) its mean pixel, ``depth_m`` its median depth, ``top_m`` its highest
    point above the floor (its vertical extent without a floor), ``width_m`` its horizontal
    extent, ``score`` the subject score (lower: more likely the subject).
    """

    labels: tuple[int, ...]
    pixels: int
    centre_px: tuple[float, float]
    depth_m: float
    top_m: float
    width_m: float
    score: float


@dataclass(frozen=True)
class SubjectMasks:
    """Where the subject is in every frame, how that was found and what speaks against it.

    ``masks`` (F, H, W) bool the subject's pixels; ``method`` :data:`BY_BACKGROUND` or
    :data:`BY_PLANES`; ``background`` the background shot's check; ``people`` the most people
    seen in one frame, ``others`` the ones not chosen in that frame; ``ambiguous`` two of them
    scored about alike; ``cut_off`` the image edges ("top", "bottom", "left", "right") the
    subject touches in most frames; ``stature_estimate_m`` the subject's top above the floor
    (median over the frames where the head is in view; ``None`` when not measurable);
    ``warnings`` for a person to read; ``refusal`` why the recording cannot be fitted, if so.
    """

    masks: np.ndarray
    method: str
    background: BackgroundCheck
    people: int
    others: tuple[Person, ...]
    ambiguous: bool
    cut_off: tuple[str, ...]
    stature_estimate_m: float | None
    warnings: tuple[str, ...]
    refusal: str | None


def _tolerance_m(z: np.ndarray) -> np.ndarray:
    return PLANE_TOLERANCE_M + PLANE_TOLERANCE_REL * z


def _refine(points: np.ndarray) -> tuple[np.ndarray, float]:
    """Least-squares plane (normal, offset) through points (N, 3)."""
    chosen = points.astype(np.float64)
    centre = chosen.mean(axis=0)
    normal = np.linalg.svd(chosen - centre, full_matrices=False)[2][-1]
    return normal, float(-normal @ centre)


def _extent_m(points: np.ndarray, normal: np.ndarray) -> float:
    """Smaller of the two in-plane extents (robust) of points (N, 3) on a plane."""
    a = np.cross(normal, [1.0, 0.0, 0.0] if abs(normal[0]) < 0.9 else [0.0, 1.0, 0.0])
    a /= np.linalg.norm(a)
    coords = points @ np.stack([a, np.cross(normal, a)], axis=1)
    lo, hi = np.percentile(coords, EXTENT_PERCENTILES, axis=0)
    return float((hi - lo).min())


def scene_planes(depth_m: np.ndarray, rays: np.ndarray, seed: int = 0) -> tuple[Plane, ...]:
    """The room's large planes in a depth image (H, W) metres (``rays`` (H, W, 3), z = 1),
    largest first: RANSAC on every ``PLANE_STRIDE``-th pixel's point (deterministic per
    ``seed``), refined by least squares on the largest connected piece of its inliers in the
    image, kept when that piece is large and little is seen beyond the plane (a slab
    through several people standing side by side in front of a wall is no room plane)."""
    from scipy.ndimage import label

    rng = np.random.default_rng(seed)
    grid = (slice(None, None, PLANE_STRIDE), slice(None, None, PLANE_STRIDE))
    depth = np.asarray(depth_m, dtype=np.float32)[grid]
    points = rays[grid] * depth[..., None]
    tolerance = _tolerance_m(depth)
    remaining = depth > 0
    least = max(MIN_PLANE_SHARE * remaining.sum(), 3)
    planes: list[Plane] = []
    for _ in range(PLANE_ROUNDS):
        candidates = points[remaining]
        if len(planes) == MAX_PLANES or len(candidates) < least:
            break
        sample = candidates[rng.choice(len(candidates), min(PLANE_SAMPLE, len(candidates)),
                                       replace=False)]
        a, b, c = (sample[rng.integers(0, len(sample), PLANE_TRIES)] for _ in range(3))
        normals = np.cross(b - a, c - a)
        length = np.linalg.norm(normals, axis=1, keepdims=True)
        normals = normals / np.maximum(length, 1e-12)
        offsets = -np.einsum("kd,kd->k", normals, a)
        hits = np.abs(sample @ normals.T + offsets) < _tolerance_m(sample[:, 2])[:, None]
        best = int(np.argmax(np.where(length[:, 0] > 1e-9, hits.sum(axis=0), -1)))
        normal, offset = normals[best].astype(np.float64), float(offsets[best])
        for _ in range(2):
            inliers = remaining & (np.abs(points @ normal + offset) < tolerance)
            pieces, count = label(inliers, np.ones((3, 3), dtype=bool))
            if count == 0:
                break
            piece = pieces == 1 + np.argmax(np.bincount(pieces.ravel())[1:])
            normal, offset = _refine(points[piece])
        remaining &= ~inliers
        sign = 1.0 if offset >= 0 else -1.0
        beyond = np.mean(sign * (points[depth > 0] @ normal + offset)
                         < -tolerance[depth > 0])
        if (count and piece.sum() >= least and beyond <= MAX_BEYOND_SHARE
                and _extent_m(points[piece], normal) >= MIN_PLANE_EXTENT_M):
            planes.append(Plane(sign * normal, sign * offset))
    return tuple(planes)


def floor_plane(planes: tuple[Plane, ...]) -> Plane | None:
    """The lowest of ``planes`` facing up (within ``FLOOR_TILT_DEG`` of the camera's -y) at
    least ``FLOOR_MIN_HEIGHT_M`` below the camera, or ``None``."""
    up = np.cos(np.deg2rad(FLOOR_TILT_DEG))
    floors = [p for p in planes if -p.normal[1] >= up and p.offset_m >= FLOOR_MIN_HEIGHT_M]
    return max(floors, key=lambda p: p.offset_m, default=None)


def off_planes(depth_m: np.ndarray, rays: np.ndarray, planes: tuple[Plane, ...]) -> np.ndarray:
    """Measured pixels (H, W) bool of a depth image (H, W) metres on none of ``planes``: their
    depth differs from where their ray meets the plane by the plane tolerance or more (along
    the ray, as background subtraction measures: a floor seen at a grazing angle keeps a thin
    band, so the feet stay). ``rays`` (H, W, 3) the pixels' rays (z = 1)."""
    points = rays * depth_m[..., None]
    keep = depth_m > 0
    for plane in planes:
        per_depth = np.maximum(np.abs(rays @ plane.normal), 1e-6)
        keep &= np.abs(plane.distance_m(points)) >= _tolerance_m(depth_m) * per_depth
    return keep


def surface_components(depth_m: np.ndarray, mask: np.ndarray) -> tuple[np.ndarray, int]:
    """Split ``mask`` (H, W) bool of a depth image (H, W) metres into surfaces: 8-neighbours
    belong together when their depths differ by less than the same-surface limit. Returns
    labels (H, W) int32 (0 outside ``mask``, 1..n) and n."""
    height, width = mask.shape
    index = np.full(mask.shape, -1, dtype=np.int64)
    index[mask] = np.arange(int(mask.sum()))
    rows, cols = [], []
    for dv, du in ((0, 1), (1, 0), (1, 1), (1, -1)):
        a = (slice(0, height - dv), slice(max(-du, 0), width - max(du, 0)))
        b = (slice(dv, height), slice(max(du, 0), width - max(-du, 0)))
        za, zb = depth_m[a], depth_m[b]
        link = mask[a] & mask[b] & (np.abs(za - zb) < same_surface_limit_m(np.minimum(za, zb)))
        rows.append(index[a][link])
        cols.append(index[b][link])
    n_nodes = int(mask.sum())
    rows_all, cols_all = np.concatenate(rows), np.concatenate(cols)
    graph = coo_matrix((np.ones(len(rows_all), dtype=np.int8), (rows_all, cols_all)),
                       shape=(n_nodes, n_nodes))
    count, node_labels = connected_components(graph, directed=False)
    labels = np.zeros(mask.shape, dtype=np.int32)
    labels[mask] = node_labels + 1
    return labels, count


def hidden_surfaces(depth_m: np.ndarray, labels: np.ndarray) -> dict[int, dict[int, float]]:
    """Which surfaces each surface hides in part, and the median depth step (metres) where
    they meet: ``{front: {behind: step}}`` over the surfaces ``labels`` (H, W) of a depth
    image (H, W) metres that come within ``NEAR_PX`` pixels of each other in the image,
    ``front`` nearer along most of where they meet."""
    height, width = labels.shape
    firsts, seconds, steps = [], [], []
    for k in range(1, NEAR_PX + 1):
        for dv, du in ((0, k), (k, 0), (k, k), (k, -k)):
            a = (slice(0, height - dv), slice(max(-du, 0), width - max(du, 0)))
            b = (slice(dv, height), slice(max(du, 0), width - max(-du, 0)))
            la, lb = labels[a], labels[b]
            meet = (la > 0) & (lb > 0) & (la != lb)
            la, lb = la[meet], lb[meet]
            b_farther = depth_m[b][meet] - depth_m[a][meet]
            firsts.append(np.minimum(la, lb))
            seconds.append(np.maximum(la, lb))
            steps.append(np.where(la < lb, b_farther, -b_farther))  # second's depth - first's
    first, second, step = (np.concatenate(x) for x in (firsts, seconds, steps))
    pairs, inverse = np.unique(np.stack([first, second], axis=1), axis=0, return_inverse=True)
    inverse = inverse.ravel()
    order = np.lexsort((step, inverse))
    starts = np.concatenate([[0], np.cumsum(np.bincount(inverse, minlength=len(pairs)))])
    medians = step[order][(starts[:-1] + starts[1:]) // 2]
    hidden: dict[int, dict[int, float]] = {}
    for (x, y), median in zip(pairs.tolist(), medians.tolist(), strict=True):
        if median != 0:
            front, behind = (x, y) if median > 0 else (y, x)
            hidden.setdefault(front, {})[behind] = abs(median)
    return hidden


def _points(depth_m: np.ndarray, rays: np.ndarray, part: np.ndarray) -> np.ndarray:
    v, u = np.nonzero(part)
    return rays[v, u] * depth_m[v, u, None]


def _gap_m(a: np.ndarray, b: np.ndarray, limit_m: float) -> float:
    """Smallest distance between point sets (N, 3) and (M, 3), ``inf`` beyond ``limit_m``."""
    from scipy.spatial import cKDTree

    return float(cKDTree(a).query(b, distance_upper_bound=limit_m)[0].min())


def surface_groups(depth_m: np.ndarray, labels: np.ndarray, rays: np.ndarray,
                   hidden: dict[int, dict[int, float]]) -> list[list[int]]:
    """The surfaces of ``labels`` (H, W) of at least ``ATTACH_PX`` pixels, grouped: two go
    together when one hides the other in part, they come within ``TOUCH_GAP_M`` of each other
    and the depth step where they meet is below ``TOUCH_STEP_M`` (an arm across the hips, not
    a hand reaching past someone behind), or when a third hides both, both have
    ``MIN_BODY_PX`` pixels and they come within ``MERGE_GAP_M`` (a body that a held object
    splits; small pieces would chain one person to the next)."""
    sizes = np.bincount(labels.ravel())
    big = [k for k in range(1, len(sizes)) if sizes[k] >= ATTACH_PX]
    root = {k: k for k in big}

    def find(k: int) -> int:
        while root[k] != k:
            k = root[k]
        return k

    points: dict[int, np.ndarray] = {}

    def near(x: int, y: int, gap_m: float) -> bool:
        for k in (x, y):
            if k not in points:
                points[k] = _points(depth_m, rays, labels == k)
        return _gap_m(points[x], points[y], gap_m) < gap_m

    for front, behind in sorted(hidden.items()):
        for x, step in sorted(behind.items()):
            if (front in root and x in root and find(x) != find(front)
                    and step < TOUCH_STEP_M and near(front, x, TOUCH_GAP_M)):
                root[find(x)] = find(front)
        halves = sorted(k for k in behind if sizes[k] >= MIN_BODY_PX)
        for i, x in enumerate(halves):
            for y in halves[i + 1:]:
                if find(x) != find(y) and near(x, y, MERGE_GAP_M):
                    root[find(y)] = find(x)
    groups: dict[int, list[int]] = {}
    for k in big:
        groups.setdefault(find(k), []).append(k)
    return list(groups.values())


def _horizontal_axis(up: np.ndarray) -> np.ndarray:
    """The camera's x axis made horizontal (orthogonal to ``up``), unit (3,)."""
    x = np.array([1.0, 0.0, 0.0]) - up[0] * up
    return x / np.linalg.norm(x)


def people_in_frame(depth_m: np.ndarray, labels: np.ndarray, rays: np.ndarray,
                    floor: Plane | None, intr: Intrinsics,
                    groups: list[list[int]]) -> tuple[Person, ...]:
    """The body-sized ones among the surface ``groups`` (of :func:`surface_groups`) of
    ``labels`` (H, W) of a depth frame (H, W) metres (``rays`` (H, W, 3)), best subject score
    first. Heights are measured above ``floor``, or along the camera's -y without one."""
    up = floor.normal if floor is not None else np.array([0.0, -1.0, 0.0])
    across = _horizontal_axis(up)
    forward = np.cross(up, across)
    sizes = np.bincount(labels.ravel())
    half_width = depth_m.shape[1] / 2
    people = []
    for group in groups:
        if sizes[group].sum() < MIN_BODY_PX:
            continue
        v, u = np.nonzero(np.isin(labels, group))
        z = depth_m[v, u]
        median_z = float(np.median(z))
        if not BODY_RANGE_M[0] <= median_z <= BODY_RANGE_M[1]:
            continue
        points = rays[v, u] * z[:, None]
        heights = floor.distance_m(points) if floor is not None else points @ up
        lo, hi = np.percentile(heights, EXTENT_PERCENTILES)
        w_lo, w_hi = np.percentile(points @ across, EXTENT_PERCENTILES)
        d_lo, d_hi = np.percentile(points @ forward, EXTENT_PERCENTILES)
        tall, wide = hi - lo, w_hi - w_lo
        if not (BODY_HEIGHT_M[0] <= tall <= BODY_HEIGHT_M[1]
                and BODY_WIDTH_M[0] <= wide <= BODY_WIDTH_M[1] and d_hi - d_lo <= BODY_DEPTH_M):
            continue
        top = float(np.partition(heights, -TOP_RANK)[-TOP_RANK])
        score = abs(u.mean() - intr.cx) / half_width + median_z / NEAR_SCALE_M
        people.append(Person(tuple(group), len(u), (float(u.mean()), float(v.mean())),
                             median_z, top if floor is not None else float(tall), float(wide),
                             float(score)))
    return tuple(sorted(people, key=lambda p: p.score))


def subject_mask(depth_m: np.ndarray, labels: np.ndarray, rays: np.ndarray,
                 people: tuple[Person, ...], hidden: dict[int, dict[int, float]]) -> np.ndarray:
    """The pixels (H, W) bool of ``people[0]`` and of the surfaces of ``labels`` (H, W) it
    hides in part that are no person and lie within ``ATTACH_M`` of it (a depth step cut off
    the far arm of a body seen from the side). What is in front of the body stays out."""
    mask = np.isin(labels, people[0].labels)
    sizes = np.bincount(labels.ravel())
    taken = {k for p in people for k in p.labels}
    behind = {k for front in people[0].labels for k in hidden.get(front, ())
              if k not in taken and sizes[k] >= ATTACH_PX}
    if not behind:
        return mask
    body = _points(depth_m, rays, mask)
    out = mask.copy()
    for k in sorted(behind):
        part = labels == k
        if _gap_m(body, _points(depth_m, rays, part), ATTACH_M) < ATTACH_M:
            out |= part
    return out


def _hidden_by_something(labels: np.ndarray, person: Person,
                         hidden: dict[int, dict[int, float]]) -> bool:
    """Whether a surface of at least ``ATTACH_PX`` pixels not of ``person`` hides part of it."""
    sizes = np.bincount(labels.ravel())
    return any(k not in person.labels and sizes[k] >= ATTACH_PX
               and behind.keys() & set(person.labels) for k, behind in hidden.items())


def _edges(mask: np.ndarray) -> tuple[str, ...]:
    """The image edges a mask (H, W) comes within ``BORDER_PX`` of."""
    sides = {"top": mask[:BORDER_PX], "bottom": mask[-BORDER_PX:],
             "left": mask[:, :BORDER_PX], "right": mask[:, -BORDER_PX:]}
    return tuple(side for side, strip in sides.items() if strip.any())


def find_subject(depth_frames_m: np.ndarray, background_depth_m: np.ndarray | None,
                 intr: Intrinsics, *, seed: int = 0) -> SubjectMasks:
    """Find the subject in depth frames (F, H, W) metres (0 = none) of one camera with
    ``intr``, given the background shot (H, W) metres or ``None``; see the module docstring.
    ``seed`` makes the plane search deterministic."""
    frames = np.asarray(depth_frames_m, dtype=np.float32)
    n_frames, height, width = frames.shape
    check = check_background(background_depth_m, frames)
    rays = pixel_ray_grid(width, height, intr)
    warnings: list[str] = []
    if check.usable:
        model = background_model(background_depth_m, intr)
        static, method = np.asarray(background_depth_m, dtype=np.float32), BY_BACKGROUND
    else:
        static, method = frames.max(axis=0), BY_PLANES
        warnings.append(f"{check.reason}; the person is found by {BY_PLANES} instead")
    planes = scene_planes(static, rays, seed)
    floor = floor_plane(planes)
    masks = np.zeros(frames.shape, dtype=bool)
    seen: list[tuple[Person, ...]] = []
    blocked = np.zeros(n_frames, dtype=bool)
    for i, depth in enumerate(frames):
        if check.usable:
            candidates = foreground_mask(depth, model)
        else:
            candidates = off_planes(depth, rays, planes)
            candidates &= surface_support(np.where(candidates, depth, 0.0)) >= MIN_SUPPORT
        labels, _ = surface_components(depth, candidates)
        hidden = hidden_surfaces(depth, labels)
        people = people_in_frame(depth, labels, rays, floor, intr,
                                 surface_groups(depth, labels, rays, hidden))
        seen.append(people)
        if people:
            masks[i] = subject_mask(depth, labels, rays, people, hidden)
            blocked[i] = _hidden_by_something(labels, people[0], hidden)
        elif check.usable:
            masks[i] = candidates
    if blocked.any():
        warnings.append(f"something in front of the person hides part of the body in "
                        f"{np.count_nonzero(blocked)} of {n_frames} frames (left out of the "
                        f"person's pixels)")
    return _summarise(masks, method, check, seen, floor, warnings)


def _summarise(masks: np.ndarray, method: str, check: BackgroundCheck,
               seen: list[tuple[Person, ...]], floor: Plane | None,
               warnings: list[str]) -> SubjectMasks:
    """The :class:`SubjectMasks` of the per-frame choices ``seen`` (people by score)."""
    n_frames = len(masks)
    missing = sum(not people for people in seen)
    if missing:
        warnings.append(f"no body-sized person in {missing} of {n_frames} frames"
                        + ("; those frames keep the whole foreground" if check.usable else ""))
    most = max(range(n_frames), key=lambda i: len(seen[i]))
    people, others = len(seen[most]), seen[most][1:]
    margins = [p[1].score - p[0].score for p in seen if len(p) > 1]
    ambiguous = bool(margins) and float(np.median(margins)) < AMBIGUOUS_MARGIN
    if people > 1:
        where = ", ".join(f"{p.depth_m:.1f} m away at pixel column {p.centre_px[0]:.0f}"
                          for p in others)
        warnings.append(f"{people} people in view; the subject is the one nearest the image "
                        f"centre and the camera, the others are {where}")
    touched = [_edges(m) for m in masks]
    cut_off = tuple(side for side in ("top", "bottom", "left", "right")
                    if 2 * sum(side in t for t in touched) > n_frames)
    for side in cut_off:
        count = sum(side in t for t in touched)
        warnings.append(f"the person touches the {side} image edge in {count} of {n_frames} "
                        f"frames: part of the body is out of view")
    tops = [p[0].top_m for p, t in zip(seen, touched, strict=True) if p and "top" not in t]
    stature = float(np.median(tops)) if tops and floor is not None else None
    if floor is None:
        warnings.append("no floor plane found: the stature is not measured")
    elif stature is None and any(seen):
        warnings.append("the head is out of view in every frame: the stature is not measured")
    refusal = None
    if not any(seen):
        refusal = "no person found in any frame"
    elif ambiguous:
        refusal = (f"{people} people are about equally near the image centre and the camera "
                   f"(scores differ by {float(np.median(margins)):.2f}, less than "
                   f"{AMBIGUOUS_MARGIN}): which one is the subject is unclear")
    elif stature is not None and not STATURE_RANGE_M[0] <= stature <= STATURE_RANGE_M[1]:
        lo, hi = STATURE_RANGE_M
        refusal = (f"the person measures {stature:.2f} m tall, outside the supported adult "
                   f"range {lo:.2f}-{hi:.2f} m (the body model holds adults of 1.63 +- 0.07 m "
                   f"(female) and 1.77 +- 0.075 m (male))")
    return SubjectMasks(masks, method, check, people, others, ambiguous, cut_off, stature,
                        tuple(warnings), refusal)
