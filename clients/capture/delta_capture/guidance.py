"""Live guidance from depth alone: where the person is, whether they are fully in view, at a
good distance, with the arms away from the body, and which body regions have been seen.

A light, pure-numpy cousin of the service's person finding (``delta_core.geometry.person``),
made to run several times a second on a kiosk's 2-core CPU:

1. Depth frames are taken at every ``stride``-th pixel (Kinect v2: 512x424 -> 128x106).
2. The foreground is what lies in front of the background shot by more than
   ``FOREGROUND_M`` plus ``FOREGROUND_REL`` of its depth.
3. The foreground splits into surfaces connected on the image (4-neighbours whose depths
   differ by less than ``SURFACE_STEP_M`` plus ``SURFACE_STEP_REL`` of the depth).
   Surfaces whose image boxes touch (``JOIN_PX``) at about the same depth (``ATTACH_M``)
   form a group (a body split where a hand or a thigh hides part of it); a group of a
   person's size (``BODY_HEIGHT_M``, ``BODY_WIDTH_M``, ``BODY_RANGE_M``) is a person, one of
   a person's height but wider is people side by side. The subject is the person nearest the
   middle of the view and the camera, as in the service.
4. The subject's orientation about the vertical comes from the principal axis of its chest
   band's points seen from above (the shoulder line, arms included): an axis, known up to a
   half turn, followed from estimate to estimate, so a person who starts facing the sensor
   (as they are asked to) is tracked all the way round.
5. Each estimate adds to the coverage: the side of the trunk facing the sensor (front, left,
   back, right, each within 45 degrees of the view), the head (the top of the body in view),
   the legs (the feet in view) and the arms (seen apart from the trunk, facing the sensor
   or turned away). A region is seen once ``frames_per_region`` estimates saw it.

Camera frame: x right, y down, z forward (metres). Yaw (degrees): 0 facing the sensor,
positive turning to the person's left (anticlockwise seen from above), 90 the right side
towards the sensor.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from delta_recording import Intrinsics

#: A pixel is foreground when nearer than the background shot by this much (metres, plus a
#: share of its depth).
FOREGROUND_M = 0.06
FOREGROUND_REL = 0.02
#: Neighbours on one surface differ in depth by less than this (metres, plus a share of the
#: depth; at stride 4 a pixel spans ~2 cm at 2 m, so surfaces seen obliquely stay whole).
SURFACE_STEP_M = 0.08
SURFACE_STEP_REL = 0.03
#: A person's size (metres) and range; surfaces smaller than ``MIN_PIECE_PX`` (strided
#: pixels) are specks.
BODY_HEIGHT_M = (0.8, 2.3)
BODY_WIDTH_M = (0.15, 1.8)
BODY_RANGE_M = (0.5, 5.0)
MIN_BODY_PX = 120
MIN_PIECE_PX = 4
ATTACH_M = 0.5
JOIN_PX = 2
#: Subject score (as the service's): depth scale and the margin of an ambiguous choice.
NEAR_SCALE_M = 4.0
AMBIGUOUS_MARGIN = 0.1
#: Robust extents leave out this share of the points at either end.
EXTENT_SHARE = 0.02
#: Bands of the body as shares of its image height from its top: the head (arms raised
#: above it?), the chest (orientation), the arms (apart from the trunk?).
HEAD_BAND = (0.0, 0.10)
CHEST_BAND = (0.18, 0.40)
ARM_BAND = (0.30, 0.48)
#: Arms are apart from the trunk when at least this share of the arm band's rows shows three
#: or more runs (arm, trunk, arm); raised when this share of the head band's rows shows two.
ARMS_AWAY_SHARE = 0.35
ARMS_RAISED_SHARE = 0.4
#: A run break: a depth step between horizontal neighbours larger than this (metres).
RUN_STEP_M = 0.12
#: Arms are judged only when the trunk faces the sensor or turns away from it this closely.
ARMS_VIEW_DEG = 35.0
#: The trunk's side facing the sensor is "seen" within this many degrees of it.
INCIDENCE_DEG = 45.0

#: A frame this close to its due time is due (time stamps in ms are not exact in seconds).
DUE_SLACK_S = 1e-3

EDGES = ("top", "bottom", "left", "right")
REGIONS = ("front", "left", "back", "right", "head", "arms", "legs")
#: Yaw (degrees) at which each side of the trunk faces the sensor.
SIDE_YAW_DEG = {"front": 0.0, "right": 90.0, "back": 180.0, "left": -90.0}


@dataclass(frozen=True)
class GuidanceSettings:
    """How the guidance looks and what it asks for.

    ``stride`` pixels per estimate pixel along each axis; ``margin`` the share of the image
    height to keep free above the head and below the feet (and of the width at the sides);
    ``distance_m`` the good range of the subject's median depth; ``frames_per_region``
    estimates that must see a region; ``rate_hz`` estimates per second of device time;
    ``max_turn_deg_s`` the fastest good turn."""

    stride: int = 4
    margin: float = 0.02
    distance_m: tuple[float, float] = (1.5, 2.6)
    frames_per_region: int = 3
    rate_hz: float = 5.0
    max_turn_deg_s: float = 60.0


DEFAULT_SETTINGS = GuidanceSettings()


@dataclass(frozen=True)
class Body:
    """One person in a strided frame: ``mask`` (h, w) bool, ``pixels``, ``centre_px`` (u, v)
    in full-image pixels, ``depth_m`` median depth, ``height_m``/``width_m`` robust extents,
    ``box`` (top, bottom, left, right) strided pixel rows/columns (inclusive),
    ``score`` (lower: more likely the subject)."""

    mask: np.ndarray
    pixels: int
    centre_px: tuple[float, float]
    depth_m: float
    height_m: float
    width_m: float
    box: tuple[int, int, int, int]
    score: float


@dataclass(frozen=True)
class FrameEstimate:
    """What one depth frame shows.

    ``people`` persons found (a crowd, people side by side touching in the image, counts
    as two); ``ambiguous`` a crowd, or two of them about equally likely the subject;
    ``subject`` the chosen one (None: nobody); ``cut_off`` the image edges the subject comes
    within the margin of; ``arms`` "away", "against", "raised" or None (not judged: nobody,
    or side-on); ``axis_deg`` the shoulder line's angle seen from above (-90, 90], None
    without a subject; ``size`` (h, w) of the strided image."""

    people: int
    ambiguous: bool
    subject: Body | None
    cut_off: tuple[str, ...]
    arms: str | None
    axis_deg: float | None
    size: tuple[int, int]

    @property
    def found(self) -> bool:
        return self.subject is not None


@dataclass(frozen=True)
class Coverage:
    """The coverage so far: ``counts`` per region (``REGIONS`` order), the tracked yaw
    (degrees, unwrapped; None before the first subject) and its time (seconds), the turn
    rate (degrees per second, smoothed) and the total turn (max minus min yaw)."""

    counts: tuple[int, ...] = (0,) * len(REGIONS)
    yaw_deg: float | None = None
    axis_deg: float | None = None
    t_s: float | None = None
    rate_deg_s: float = 0.0
    yaw_range_deg: tuple[float, float] | None = None

    def count(self, region: str) -> int:
        return self.counts[REGIONS.index(region)]

    def seen(self, region: str, frames_per_region: int) -> bool:
        return self.count(region) >= frames_per_region

    def missing(self, frames_per_region: int) -> tuple[str, ...]:
        return tuple(r for r in REGIONS if not self.seen(r, frames_per_region))

    def complete(self, frames_per_region: int) -> bool:
        return not self.missing(frames_per_region)

    def share(self, frames_per_region: int) -> dict[str, float]:
        """Per region, how far it is seen, 0..1."""
        return {r: min(1.0, c / frames_per_region) for r, c in zip(REGIONS, self.counts,
                                                                    strict=True)}


# -- finding the person ---------------------------------------------------------------


def strided(depth_m: np.ndarray, stride: int) -> np.ndarray:
    """Every ``stride``-th pixel of a depth image (H, W) metres: (ceil(H/s), ceil(W/s))
    float32."""
    return np.ascontiguousarray(depth_m[::stride, ::stride], dtype=np.float32)


def foreground(depth_m: np.ndarray, background_m: np.ndarray | None) -> np.ndarray:
    """Measured pixels (h, w) bool nearer than the background (h, w) metres (0: not
    measured; ``None``: no shot, every measured pixel within ``BODY_RANGE_M``)."""
    measured = depth_m > 0
    if background_m is None:
        return measured & (depth_m >= BODY_RANGE_M[0]) & (depth_m <= BODY_RANGE_M[1])
    return measured & ((background_m <= 0)
                       | (depth_m < background_m - FOREGROUND_M - FOREGROUND_REL * depth_m))


def components(mask: np.ndarray, depth_m: np.ndarray) -> tuple[np.ndarray, int]:
    """Surfaces of ``mask`` (h, w) bool: 4-neighbours whose depths (h, w) metres differ by
    less than the surface step belong together. Returns labels (h, w) int32 (0 outside the
    mask, 1..n, largest first) and n. Union-find by hooking and pointer jumping, in numpy."""
    h, w = mask.shape
    limit = SURFACE_STEP_M + SURFACE_STEP_REL * depth_m
    index = np.arange(h * w).reshape(h, w)
    right = mask[:, :-1] & mask[:, 1:] & (np.abs(depth_m[:, :-1] - depth_m[:, 1:])
                                          < limit[:, :-1])
    down = mask[:-1] & mask[1:] & (np.abs(depth_m[:-1] - depth_m[1:]) < limit[:-1])
    a = np.concatenate([index[:, :-1][right], index[:-1][down]])
    b = np.concatenate([index[:, 1:][right], index[1:][down]])
    parent = np.arange(h * w)
    while len(a):
        pa, pb = parent[a], parent[b]
        differ = pa != pb
        if not differ.any():
            break
        a, b, pa, pb = a[differ], b[differ], pa[differ], pb[differ]
        np.minimum.at(parent, np.maximum(pa, pb), np.minimum(pa, pb))
        while True:  # point every node at its root
            grand = parent[parent]
            if np.array_equal(grand, parent):
                break
            parent = grand
    roots = parent.reshape(h, w)[mask]
    if roots.size == 0:
        return np.zeros((h, w), np.int32), 0
    unique, inverse, sizes = np.unique(roots, return_inverse=True, return_counts=True)
    rank = np.empty(len(unique), np.int32)
    rank[np.argsort(-sizes, kind="stable")] = np.arange(1, len(unique) + 1)
    labels = np.zeros((h, w), np.int32)
    labels[mask] = rank[inverse.ravel()]
    return labels, len(unique)


def _rays(shape: tuple[int, int], intr: Intrinsics, stride: int) -> tuple[np.ndarray,
                                                                           np.ndarray]:
    """x/z and y/z (h, w) of the strided pixels' rays."""
    h, w = shape
    u = np.arange(w) * stride
    v = np.arange(h) * stride
    return (np.broadcast_to(((u - intr.cx) / intr.fx)[None, :], (h, w)),
            np.broadcast_to(((v - intr.cy) / intr.fy)[:, None], (h, w)))


def _extent(values: np.ndarray) -> float:
    """Robust extent of values (n,): the spread between the ``EXTENT_SHARE`` lowest and
    highest."""
    n = len(values)
    k = int(EXTENT_SHARE * n)
    lo, hi = np.partition(values, (k, n - 1 - k))[[k, n - 1 - k]]
    return float(hi - lo)


def find_people(depth_m: np.ndarray, mask: np.ndarray, intr: Intrinsics, stride: int
                ) -> tuple[list[Body], int]:
    """Persons in a strided depth image (h, w) metres with foreground ``mask``, best subject
    first, and the number of crowds: groups of a person's height but wider than one person
    (people side by side whose arms touch). Surfaces (largest first) join a group when their
    image boxes come within ``JOIN_PX`` of its box and their mean depths within ``ATTACH_M``
    (a body split where a hand or a thigh hides part of it); a group of a person's size is a
    person."""
    labels, count = components(mask, depth_m)
    if count == 0:
        return [], 0
    h, w = mask.shape
    flat = labels.ravel()
    sizes = np.bincount(flat, minlength=count + 1)
    keep = int(np.sum(sizes[1:] >= MIN_PIECE_PX))  # labels are by size
    if keep == 0:
        return [], 0
    inside = (flat > 0) & (flat <= keep)
    lab = flat[inside]
    rows, cols = np.divmod(np.flatnonzero(inside), w)
    mean_z = np.bincount(lab, depth_m.ravel()[inside], keep + 1)[1:] / sizes[1:keep + 1]
    box = np.empty((keep, 4), np.int64)  # top, bottom, left, right
    box[:, 0] = box[:, 2] = np.iinfo(np.int64).max
    box[:, 1] = box[:, 3] = -1
    np.minimum.at(box[:, 0], lab - 1, rows)
    np.maximum.at(box[:, 1], lab - 1, rows)
    np.minimum.at(box[:, 2], lab - 1, cols)
    np.maximum.at(box[:, 3], lab - 1, cols)
    groups: list[list] = []  # [members, box, pixels, mean depth]
    for k in range(keep):
        t, b, l, r = box[k]
        for group in groups:
            gt, gb, gl, gr = group[1]
            if (t <= gb + JOIN_PX and b >= gt - JOIN_PX and l <= gr + JOIN_PX
                    and r >= gl - JOIN_PX and abs(mean_z[k] - group[3]) < ATTACH_M):
                n = group[2] + sizes[k + 1]
                group[3] = (group[3] * group[2] + mean_z[k] * sizes[k + 1]) / n
                group[0].append(k + 1)
                group[1] = (min(t, gt), max(b, gb), min(l, gl), max(r, gr))
                group[2] = n
                break
        else:
            groups.append([[k + 1], (t, b, l, r), int(sizes[k + 1]), float(mean_z[k])])
    rx, ry = _rays(mask.shape, intr, stride)
    people, crowds = [], 0
    half_width = w * stride / 2.0
    for members, (t, b, l, r), pixels, zm in groups:
        if pixels < MIN_BODY_PX or not BODY_RANGE_M[0] <= zm <= BODY_RANGE_M[1]:
            continue
        part = np.isin(labels, members) if len(members) > 1 else labels == members[0]
        z = depth_m[part]
        height, width = _extent(ry[part] * z), _extent(rx[part] * z)
        if BODY_HEIGHT_M[0] <= height <= BODY_HEIGHT_M[1] and width > BODY_WIDTH_M[1]:
            crowds += 1  # people side by side, touching in the image
            continue
        if not (BODY_HEIGHT_M[0] <= height <= BODY_HEIGHT_M[1]
                and BODY_WIDTH_M[0] <= width):
            continue
        pr, pc = np.nonzero(part)
        u, v = float(pc.mean() * stride), float(pr.mean() * stride)
        zmed = float(np.median(z))
        score = abs(u - half_width) / half_width + zmed / NEAR_SCALE_M
        people.append(Body(part, int(pixels), (u, v), zmed, height, width,
                           (int(t), int(b), int(l), int(r)), score))
    return sorted(people, key=lambda body: body.score), crowds


# -- the subject's pose -------------------------------------------------------------------


def _band(body: Body, band: tuple[float, float]) -> slice:
    top, bottom = body.box[0], body.box[1]
    span = bottom - top + 1
    return slice(top + int(band[0] * span), top + max(int(band[1] * span), 1))


def row_runs(mask_rows: np.ndarray, depth_rows: np.ndarray) -> np.ndarray:
    """Runs per row (r,) of a mask (r, w) bool, a depth step over ``RUN_STEP_M`` between
    neighbours also starting a new run."""
    starts = mask_rows[:, :1].astype(np.int32).sum(axis=1)
    inside = mask_rows[:, 1:] & mask_rows[:, :-1]
    step = np.abs(depth_rows[:, 1:] - depth_rows[:, :-1]) > RUN_STEP_M
    rising = mask_rows[:, 1:] & ~mask_rows[:, :-1]
    return starts + (rising | (inside & step)).sum(axis=1)


def arm_state(body: Body, depth_m: np.ndarray) -> str:
    """"raised" (something beside the head), "away" (arms apart from the trunk), or
    "against", from the runs of the body's mask rows."""
    mask = body.mask
    head = _band(body, HEAD_BAND)
    runs = row_runs(mask[head], depth_m[head])
    if len(runs) and np.mean(runs >= 2) >= ARMS_RAISED_SHARE:
        return "raised"
    arms = _band(body, ARM_BAND)
    runs = row_runs(mask[arms], depth_m[arms])
    return "away" if len(runs) and np.mean(runs >= 3) >= ARMS_AWAY_SHARE else "against"


def shoulder_axis_deg(body: Body, depth_m: np.ndarray, intr: Intrinsics, stride: int
                      ) -> float:
    """The angle (degrees, (-90, 90]) from the camera's x axis towards its z axis of the
    principal axis of the chest band's points seen from above: the shoulder line."""
    band = _band(body, CHEST_BAND)
    rx, _ = _rays(depth_m.shape, intr, stride)
    part = body.mask[band]
    z = depth_m[band][part]
    x = rx[band][part] * z
    if len(z) < 3:
        return 0.0
    x, z = x - x.mean(), z - z.mean()
    cxx, czz, cxz = float(x @ x), float(z @ z), float(x @ z)
    angle = 0.5 * np.degrees(np.arctan2(2.0 * cxz, cxx - czz))
    return float(angle if angle > -90.0 else angle + 180.0)


def cut_edges(body: Body, size: tuple[int, int], margin: float) -> tuple[str, ...]:
    """Image edges (``EDGES``) the body comes within ``margin`` of (share of the height for
    top and bottom, of the width for the sides)."""
    h, w = size
    mv, mu = max(1, round(margin * h)), max(1, round(margin * w))
    top, bottom, left, right = body.box
    hits = (top < mv, bottom > h - 1 - mv, left < mu, right > w - 1 - mu)
    return tuple(e for e, hit in zip(EDGES, hits, strict=True) if hit)


def estimate_frame(depth_m: np.ndarray, background_m: np.ndarray | None, intr: Intrinsics,
                   settings: GuidanceSettings = DEFAULT_SETTINGS) -> FrameEstimate:
    """The estimate of one depth frame (H, W) metres (0: not measured) against the
    background shot (H, W) metres (None: none), both full size; ``intr`` the depth camera's.
    """
    s = settings.stride
    depth = strided(depth_m, s)
    background = None if background_m is None else strided(background_m, s)
    people, crowds = find_people(depth, foreground(depth, background), intr, s)
    if not people:
        return FrameEstimate(2 * crowds, crowds > 0, None, (), None, None, depth.shape)
    subject = people[0]
    ambiguous = crowds > 0 or (len(people) > 1
                               and people[1].score - subject.score < AMBIGUOUS_MARGIN)
    cut = cut_edges(subject, depth.shape, settings.margin)
    arms = None if "top" in cut else arm_state(subject, depth)
    return FrameEstimate(len(people) + 2 * crowds, ambiguous, subject, cut, arms,
                         shoulder_axis_deg(subject, depth, intr, s), depth.shape)


# -- coverage -----------------------------------------------------------------------------


def _wrap(deg: float, period: float) -> float:
    """``deg`` into [-period/2, period/2)."""
    return (deg + period / 2.0) % period - period / 2.0


def facing_side(yaw_deg: float) -> str:
    """The side of the trunk facing the sensor at this yaw."""
    return min(SIDE_YAW_DEG, key=lambda s: abs(_wrap(yaw_deg - SIDE_YAW_DEG[s], 360.0)))


def update_coverage(coverage: Coverage, estimate: FrameEstimate, t_s: float,
                    settings: GuidanceSettings = DEFAULT_SETTINGS) -> Coverage:
    """The coverage after one more estimate at ``t_s`` seconds. A frame adds to it when one
    subject is found at a usable distance (within 0.5 m of the good range): its yaw follows
    the shoulder axis (a change of less than a quarter turn since the last estimate: the
    shorter way round), the side facing the sensor within ``INCIDENCE_DEG`` counts, the head
    when the top is in view, the legs when the feet are, the arms when seen apart from the
    trunk while facing the sensor or turned away."""
    body = estimate.subject
    near, far = settings.distance_m
    if body is None or estimate.ambiguous or not near - 0.5 <= body.depth_m <= far + 0.5:
        return coverage
    axis = float(estimate.axis_deg)
    if coverage.yaw_deg is None:
        yaw, rate = axis, 0.0
    else:
        step = _wrap(axis - coverage.axis_deg, 180.0)
        yaw = coverage.yaw_deg + step
        dt = max(t_s - coverage.t_s, 1e-3)
        rate = 0.5 * coverage.rate_deg_s + 0.5 * step / dt
    counts = dict(zip(REGIONS, coverage.counts, strict=True))
    side = facing_side(yaw)
    if abs(_wrap(yaw - SIDE_YAW_DEG[side], 360.0)) <= INCIDENCE_DEG:
        counts[side] += 1
    if "top" not in estimate.cut_off:
        counts["head"] += 1
    if "bottom" not in estimate.cut_off:
        counts["legs"] += 1
    if estimate.arms == "away" and abs(_wrap(yaw, 180.0)) <= ARMS_VIEW_DEG:
        counts["arms"] += 1
    lo, hi = coverage.yaw_range_deg or (yaw, yaw)
    return Coverage(tuple(counts[r] for r in REGIONS), yaw, axis, t_s, rate,
                    (min(lo, yaw), max(hi, yaw)))


# -- instructions -------------------------------------------------------------------------


@dataclass(frozen=True)
class Instruction:
    """One short instruction: ``code`` for machines, ``text`` for the person."""

    code: str
    text: str


FIND = Instruction("find", "Please stand about 2 metres in front of the sensor.")
ONE_PERSON = Instruction("one-person", "Only one person, please.")
FEET_CUT = Instruction("step-back-feet", "Step back, your feet are cut off.")
HEAD_CUT = Instruction("step-back-head", "Step back, your head is cut off.")
MOVE_LEFT = Instruction("move-left", "Move a little to your left.")
MOVE_RIGHT = Instruction("move-right", "Move a little to your right.")
TOO_NEAR = Instruction("step-back", "Step back a little.")
TOO_FAR = Instruction("come-closer", "Come a little closer.")
LOWER_ARMS = Instruction("lower-arms", "Lower your arms a little.")
ARMS_AWAY = Instruction("arms-away", "Hold your arms a little away from your body.")
TURN_LEFT = Instruction("turn-left", "Turn slowly to your left.")
KEEP_TURNING = Instruction("keep-turning", "Keep turning slowly.")
SLOWER = Instruction("slower", "Turn more slowly, please.")
FACE_SENSOR = Instruction("face-sensor", "Face the sensor, arms a little away from your body.")
DONE = Instruction("done", "Done, thank you. You can step away.")


def instruct(estimate: FrameEstimate, coverage: Coverage,
             settings: GuidanceSettings = DEFAULT_SETTINGS) -> Instruction:
    """The one instruction that matters most now: done when every region is seen; else
    find the person, one person only, in view (feet, head, sides), distance, arms, then the
    turn (slower when too fast), and last the arms seen apart from the body."""
    n = settings.frames_per_region
    if coverage.complete(n):
        return DONE
    body = estimate.subject
    if estimate.people > 1:
        return ONE_PERSON
    if body is None:
        return FIND
    near, far = settings.distance_m
    if "bottom" in estimate.cut_off:
        return FEET_CUT
    if "top" in estimate.cut_off:
        return HEAD_CUT
    if "left" in estimate.cut_off and "right" not in estimate.cut_off:
        return MOVE_LEFT  # the image's left is the person's right when facing the sensor
    if "right" in estimate.cut_off and "left" not in estimate.cut_off:
        return MOVE_RIGHT
    if body.depth_m < near or estimate.cut_off:
        return TOO_NEAR
    if body.depth_m > far:
        return TOO_FAR
    if estimate.arms == "raised":
        return LOWER_ARMS
    facing = coverage.yaw_deg is not None and abs(_wrap(coverage.yaw_deg, 180.0)) \
        <= ARMS_VIEW_DEG
    if facing and estimate.arms == "against" and not coverage.seen("arms", n):
        return ARMS_AWAY
    sides = ("front", "left", "back", "right")
    if all(coverage.seen(s, n) for s in sides):
        return FACE_SENSOR if not coverage.seen("arms", n) else KEEP_TURNING
    if abs(coverage.rate_deg_s) > settings.max_turn_deg_s:
        return SLOWER
    if coverage.rate_deg_s < -10.0:
        return KEEP_TURNING  # turning to the right is as good
    return TURN_LEFT


@dataclass(frozen=True)
class Steady:
    """An instruction shown until another has been due for ``hold`` estimates in a row
    (no flicker between two at a threshold)."""

    shown: Instruction | None = None
    candidate: Instruction | None = None
    streak: int = 0
    hold: int = 2

    def update(self, due: Instruction) -> Steady:
        if self.shown is None or due == self.shown or due == DONE:
            return replace(self, shown=due, candidate=None, streak=0)
        streak = self.streak + 1 if due == self.candidate else 1
        if streak >= self.hold:
            return replace(self, shown=due, candidate=None, streak=0)
        return replace(self, candidate=due, streak=streak)


# -- the running guide -------------------------------------------------------------------


@dataclass
class Guide:
    """Guidance over a stream of frames: estimates at ``settings.rate_hz`` of device time,
    the coverage, the steady instruction. ``observe`` returns the new estimate (None when the
    frame was not due)."""

    background_m: np.ndarray | None
    intrinsics: Intrinsics
    settings: GuidanceSettings = field(default_factory=GuidanceSettings)
    coverage: Coverage = field(default_factory=Coverage)
    steady: Steady = field(default_factory=Steady)
    estimate: FrameEstimate | None = None
    _last_t_s: float | None = None

    def due(self, t_s: float) -> bool:
        """Whether a frame at ``t_s`` seconds is due for an estimate."""
        return (self._last_t_s is None
                or t_s - self._last_t_s >= 1.0 / self.settings.rate_hz - DUE_SLACK_S)

    def observe(self, t_s: float, depth_m: np.ndarray) -> FrameEstimate | None:
        if not self.due(t_s):
            return None
        self._last_t_s = t_s
        estimate = estimate_frame(depth_m, self.background_m, self.intrinsics, self.settings)
        self.coverage = update_coverage(self.coverage, estimate, t_s, self.settings)
        self.steady = self.steady.update(instruct(estimate, self.coverage, self.settings))
        self.estimate = estimate
        return estimate

    @property
    def instruction(self) -> Instruction:
        return self.steady.shown or FIND

    @property
    def complete(self) -> bool:
        return self.coverage.complete(self.settings.frames_per_region)
