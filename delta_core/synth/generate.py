"""Generate one synthetic recording: subject, texture, motion, room, sensor, ground truth.

The thin driver of ``delta synth``. Everything random flows from one ``numpy`` seed through
independent child streams (subject, texture, motion, each frame's noise), so one seed gives the
same files. Images go through :class:`~delta_core.io.recording.RecordingWriter`; the ground
truth follows ``docs/recording-format.md`` and the shared fixtures' conventions:
``scan.ply`` (true A-pose surface, model frame, metres, with vertex colours), ``scan_skin.npz``
(4 skinning weights per scan vertex), ``frames.json`` (per frame the joints in depth-camera
coordinates and per-bone 3x4 skin matrices), ``texture.png`` (the true albedo, sRGB),
``subject.json`` (the true shape coefficients, stature and the per-frame model pose) and
``labels.npz`` (``labels`` (F, H, W) uint8: what each depth pixel sees, by the majority of its
sub-sample rays: :data:`ROOM`, :data:`SUBJECT`, ``SUBJECT + k`` the k-th other person,
:data:`OBJECT` the held box).

Test scenes for finding the person: a background shot that is empty, stale (the room from
another camera pose) or occupied (the subject stands in it), other people in the room, a box
held in front of the body, the head out of view, non-square depth pixels and a scaled-down
(child-sized) body; and, as format 1.1 allows, no background shot and no colour.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from delta_core import __version__
from delta_core.errors import DeltaError
from delta_core.geometry.camera import Intrinsics
from delta_core.geometry.color import to_srgb8
from delta_core.geometry.uv_atlas import sample_uv
from delta_core.synth import render, scene, sensor, subject, texture
from delta_core.synth.motion import MOTIONS, standing
from delta_core.synth.posing import pose_frame

DEPTH_SIZE = (512, 424)
DEPTH_INTRINSICS = scene.DEPTH_CAMERAS["kinect-v2"]
COLOR_SIZE = (1920, 1080)
COLOR_INTRINSICS = Intrinsics(fx=1060.0, fy=1060.0, cx=959.5, cy=539.5)
#: ``X_color = X_depth + DEPTH_TO_COLOR_M`` (Kinect v2: colour camera 5.2 cm beside the depth one).
DEPTH_TO_COLOR_M = np.array([0.052, 0.0, 0.0])
#: Sub-sample rays per depth pixel side in noisy mode (mixed pixels need more than one).
SUPERSAMPLE = 2
#: ``labels.npz`` codes.
ROOM, SUBJECT, OBJECT = 0, 1, 255
#: Colour of the held box (linear albedo, cardboard).
BOX_ALBEDO = (0.45, 0.32, 0.18)
#: ``cut_off``: the sensor this close to the subject, pitched this far down: the head is out
#: of view.
CUT_OFF_DISTANCE_M = 1.6
CUT_OFF_PITCH_DEG = 12.0
#: ``ambiguous``: the sensor moved this far right, the other person as far right of it.
AMBIGUOUS_SHIFT_M = 0.6
JOINT_DEFINITION = "head of each cmu_mb bone (rotation centre), depth-camera frame, metres"
SKIN_MATRICES_DEFINITION = (
    "per bone 3x4 [R|t] mapping scan.ply bind-pose points to depth-camera points; "
    "posed = sum_k w_k (R_k x + t_k) with scan_skin.npz (4 weights per scan vertex)")


class SynthError(DeltaError):
    """A ``delta synth`` request that cannot be generated (unknown motion, bad size...)."""


@dataclass(frozen=True)
class SynthSpec:
    """What to generate. ``color_size`` (width, height) scales the Kinect v2 colour camera.

    Scenes for finding the person: ``background`` one of
    :data:`~delta_core.synth.scene.BACKGROUNDS`; ``people`` in the room (1-4; the others at
    :data:`~delta_core.synth.scene.OTHER_SPOTS`); ``ambiguous``: two people equally far left
    and right of the view's centre; ``held_object``: a box in front of the body; ``cut_off``:
    the head out of view; ``intrinsics`` a key of :data:`~delta_core.synth.scene.DEPTH_CAMERAS`;
    ``scale`` the subject's size (below 1: child-sized, outside the shape space); ``color``
    False: a depth-only recording (no colour stream; ``background="none"``: no shot).
    ``regional_cm``: the peak (cm) of the large regional fields beyond the shape space (belly,
    chest, buttocks, thighs, hips, upper back, shoulders; :data:`~delta_core.synth.subject.
    REGIONS`), added with or without ``clean``; 0 none.
    """

    motion: str = "turn-walk"
    frames: int = 30
    sex: str = "female"
    seed: int = 0
    color_size: tuple[int, int] = COLOR_SIZE
    clean: bool = False
    texture_size: int = 1024
    placement: scene.SensorPlacement = field(default_factory=scene.SensorPlacement)
    noise: sensor.ToFNoise = field(default_factory=sensor.ToFNoise)
    background: str = "clean"
    people: int = 1
    ambiguous: bool = False
    held_object: bool = False
    cut_off: bool = False
    intrinsics: str = "kinect-v2"
    scale: float = 1.0
    regional_cm: float = 0.0
    color: bool = True

    @property
    def depth_intrinsics(self) -> Intrinsics:
        return scene.DEPTH_CAMERAS[self.intrinsics]

    @property
    def camera_placement(self) -> scene.SensorPlacement:
        """``placement`` moved for ``cut_off`` and ``ambiguous``."""
        placement = self.placement
        if self.cut_off:
            placement = replace(placement, distance_m=CUT_OFF_DISTANCE_M,
                                pitch_deg=CUT_OFF_PITCH_DEG)
        if self.ambiguous:
            placement = replace(placement, lateral_m=placement.lateral_m + AMBIGUOUS_SHIFT_M)
        return placement

    def other_spots(self) -> tuple[tuple[float, float], ...]:
        """Room (x, z) of each other person."""
        if self.ambiguous:
            return ((2 * self.camera_placement.lateral_m, 0.0),)
        return scene.OTHER_SPOTS[:self.people - 1]

    def check(self) -> None:
        """Raise :class:`SynthError` for a request that cannot be generated."""
        if self.motion not in MOTIONS:
            raise SynthError(f"unknown motion {self.motion!r}; choose one of {', '.join(MOTIONS)}")
        if self.frames < 1:
            raise SynthError(f"--frames must be at least 1, not {self.frames}")
        if self.seed < 0:
            raise SynthError(f"--seed must be a non-negative integer, not {self.seed}")
        if self.sex not in ("female", "male"):
            raise SynthError(f"--sex must be female or male, not {self.sex!r}")
        w, h = self.color_size
        if not (16 <= w <= 8192 and 16 <= h <= 8192):
            raise SynthError(f"colour size {w}x{h} is outside 16..8192 pixels per side")
        if self.background not in scene.BACKGROUNDS:
            raise SynthError(f"--background must be one of {', '.join(scene.BACKGROUNDS)}, not "
                             f"{self.background!r}")
        if not 1 <= self.people <= len(scene.OTHER_SPOTS) + 1:
            raise SynthError(f"--people must be 1 to {len(scene.OTHER_SPOTS) + 1}, not "
                             f"{self.people}")
        if self.ambiguous and self.people != 2:
            raise SynthError("--ambiguous places two people: give --people 2")
        if self.intrinsics not in scene.DEPTH_CAMERAS:
            raise SynthError(f"--intrinsics must be one of {', '.join(scene.DEPTH_CAMERAS)}, not "
                             f"{self.intrinsics!r}")
        if not 0.5 <= self.scale <= 1.3:
            raise SynthError(f"--scale must be 0.5 to 1.3, not {self.scale}")
        if not 0.0 <= self.regional_cm <= 8.0:
            raise SynthError(f"--regional-cm must be 0 to 8, not {self.regional_cm}")


def color_intrinsics(size: tuple[int, int]) -> Intrinsics:
    """The Kinect v2 colour camera scaled to ``size`` (width, height) pixels."""
    sx, sy = size[0] / COLOR_SIZE[0], size[1] / COLOR_SIZE[1]
    c = COLOR_INTRINSICS
    return Intrinsics(fx=c.fx * sx, fy=c.fy * sy, cx=(c.cx + 0.5) * sx - 0.5,
                      cy=(c.cy + 0.5) * sy - 0.5)


def _intrinsics_dict(intr: Intrinsics) -> dict[str, float]:
    return {k: float(getattr(intr, k)) for k in ("fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2",
                                                  "k3")}


def manifest_head(spec: SynthSpec) -> dict:
    """``recording.json`` without the image lists."""
    kind = "clean" if spec.clean else "Kinect v2 ToF noise model"
    colour = {"color": {"width": spec.color_size[0], "height": spec.color_size[1],
                        "intrinsics": _intrinsics_dict(color_intrinsics(spec.color_size))},
              "depth_to_color": {"rotation": np.eye(3).tolist(),
                                 "translation_m": DEPTH_TO_COLOR_M.tolist()}}
    return {
        "format": "delta-recording",
        "version": 1,
        "minor_version": 1,
        "device": {"kind": "synthetic", "driver": f"delta synth {__version__} (ray-cast, {kind})",
                   "serial": f"synth-seed-{spec.seed}", "emulates": "kinect-v2"},
        "subject": {"sex": spec.sex},
        "fps": 30.0,
        "depth": {"width": DEPTH_SIZE[0], "height": DEPTH_SIZE[1], "unit_m": spec.noise.unit_m,
                  "intrinsics": _intrinsics_dict(spec.depth_intrinsics)},
        **(colour if spec.color else {}),
        "synth": {"motion": spec.motion, "seed": spec.seed, "clean": spec.clean,
                  "background": spec.background, "people": spec.people,
                  "ambiguous": spec.ambiguous, "held_object": spec.held_object,
                  "cut_off": spec.cut_off, "intrinsics": spec.intrinsics, "scale": spec.scale,
                  "regional_cm": spec.regional_cm, "color": spec.color},
    }


@dataclass(frozen=True)
class Body:
    """The subject ready to pose (fine model resolution, model frame, numpy).

    ``rest (V,3)`` true A-pose surface incl. detail, ``faces (F,3)``, ``uvs (Vt,2)`` with
    ``uv_faces (F,3)``, ``skin_weights (V,J)``, ``rest_joints (J,3)``, ``albedo (T,T,3)``
    linear texture, and the drawn :class:`~delta_core.synth.subject.Subject`.
    """

    rest: np.ndarray
    faces: np.ndarray
    uvs: np.ndarray
    uv_faces: np.ndarray
    skin_weights: np.ndarray
    rest_joints: np.ndarray
    albedo: np.ndarray
    subject: subject.Subject


def make_body(model, spec: SynthSpec, rng_subject: np.random.Generator,
              rng_texture: np.random.Generator, scale: float = 1.0) -> Body:
    """Draw a subject of ``model`` (a ``DeltaModel``), ``scale`` times its size, and paint its
    texture."""
    import jax.numpy as jnp

    from delta_core.model import rest_joints, rest_vertices

    fine = model.fine
    faces = np.asarray(fine.faces)
    template = np.asarray(fine.template, dtype=np.float64)
    weights = np.asarray(fine.skin_weights, dtype=np.float64)
    normals = render.vertex_normals(template, faces)
    drawn = subject.random_subject(fine.shape_dirs.shape[-1], fine.head_dirs.shape[-1], template,
                                   normals, weights, model.joint_names, rng_subject, spec.clean,
                                   subject.DetailSpec(regional_mm=10.0 * spec.regional_cm))
    rest_j = rest_vertices(fine, jnp.asarray(drawn.beta, dtype=fine.template.dtype),
                           jnp.asarray(drawn.beta_head, dtype=fine.template.dtype),
                           jnp.asarray(drawn.offsets, dtype=fine.template.dtype))
    rest = scale * np.asarray(rest_j, dtype=np.float64)
    joints = scale * np.asarray(rest_joints(fine, rest_j), dtype=np.float64)
    uvs, uv_faces = np.asarray(model.uvs, dtype=np.float64), np.asarray(model.uv_faces)
    rest_normals = render.vertex_normals(rest, faces)
    texels = texture.texel_surface(uvs, uv_faces, rest, rest_normals, faces, weights,
                                   spec.texture_size)
    albedo = texture.paint(texels, joints, model.joint_names, texture.random_outfit(rng_texture),
                           rng_texture)
    return Body(rest, faces, uvs, uv_faces, weights, joints, albedo, drawn)


@dataclass(frozen=True)
class View:
    """A camera's rays: ``origin (3,)`` and ``rays (N,3)`` in the depth-camera frame, the same
    in the room frame (``room_origin``, ``room_rays``); directions have unit camera z."""

    origin: np.ndarray
    rays: np.ndarray
    room_origin: np.ndarray
    room_rays: np.ndarray


def _view(origin: np.ndarray, rays: np.ndarray, cam: scene.Rigid) -> View:
    room = cam.inverse()
    return View(origin.astype(np.float32), rays.astype(np.float32),
                room.apply(origin).astype(np.float32), (rays @ room.rotation.T).astype(np.float32))


@dataclass(frozen=True)
class Studio:
    """The room and the sensor, fixed over a recording.

    ``surfaces`` the room's, ``room_meshes`` the same in the depth-camera frame,
    ``camera_from_room`` their transform, ``depth`` the depth camera's rays (``depth_shape``
    (H, W, S): S sub-samples per pixel), ``color`` the colour camera's, ``light (3,)`` the
    point light (depth-camera frame).
    """

    surfaces: tuple[scene.Surface, ...]
    room_meshes: tuple[render.TriMesh, ...]
    camera_from_room: scene.Rigid
    depth: View
    depth_shape: tuple[int, int, int]
    color: View
    light: np.ndarray


def make_studio(spec: SynthSpec, placement: scene.SensorPlacement | None = None) -> Studio:
    """Place the room and precompute the rays of both cameras (at ``placement``, by default
    the spec's)."""
    placement = placement or spec.camera_placement
    surfaces = scene.room_surfaces()
    cam = placement.camera_from_room()
    meshes = tuple(render.TriMesh(cam.apply(s.mesh.vertices), s.mesh.faces) for s in surfaces)
    depth_rays = render.pixel_grid_rays(spec.depth_intrinsics, *DEPTH_SIZE,
                                        1 if spec.clean else SUPERSAMPLE)
    # colour rays: through the colour camera (X_color = X_depth + t), expressed in depth frame
    color_rays = render.pixel_grid_rays(color_intrinsics(spec.color_size), *spec.color_size)
    return Studio(surfaces, meshes, cam, _view(np.zeros(3), depth_rays.reshape(-1, 3), cam),
                  depth_rays.shape[:3], _view(-DEPTH_TO_COLOR_M, color_rays.reshape(-1, 3), cam),
                  cam.apply(placement.light_room))


@dataclass(frozen=True)
class Actor:
    """Something in the room besides the room: ``mesh`` in the depth-camera frame, its code in
    ``labels.npz``, and a ``body``'s texture or a plain linear ``albedo`` (3,)."""

    mesh: render.TriMesh
    label: int
    body: Body | None = None
    albedo: tuple[float, float, float] = BOX_ALBEDO


def _albedo(hits: render.Hits, view: View, studio: Studio,
            actors: tuple[Actor, ...]) -> np.ndarray:
    """Linear albedo (N,3) float32 at each hit of ``view``'s rays (0 where nothing was hit)."""
    albedo = np.zeros((len(hits.z), 3), dtype=np.float32)
    for i, surface in enumerate(studio.surfaces):
        on = np.flatnonzero(hits.mesh == i)
        points = view.room_origin + view.room_rays[on] * hits.z[on, None]
        albedo[on] = scene.room_albedo(surface.name, points)
    for i, actor in enumerate(actors, start=len(studio.surfaces)):
        on = np.flatnonzero(hits.mesh == i)
        if actor.body is None:
            albedo[on] = actor.albedo
        else:
            body = actor.body
            uv = render.interpolate(body.uvs, body.uv_faces, hits.triangle[on], hits.bary[on])
            albedo[on] = sample_uv(body.albedo, uv)
    return albedo


def _labels(mesh: np.ndarray, studio: Studio, actors: tuple[Actor, ...]) -> np.ndarray:
    """Per depth pixel (H,W) uint8 the label hit by at least half of its sub-sample rays
    (``mesh`` (H,W,S) the hit mesh index of each)."""
    labels = np.full(studio.depth_shape[:2], ROOM, dtype=np.uint8)
    for i, actor in enumerate(actors, start=len(studio.surfaces)):
        labels[2 * (mesh == i).sum(axis=2) >= mesh.shape[2]] = actor.label
    return labels


def render_frame(studio: Studio, spec: SynthSpec, rng: np.random.Generator,
                 actors: tuple[Actor, ...] = ()) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Depth (H,W) float32 metres, colour (Hc,Wc,3) uint8 and labels (H,W) uint8 of the room
    with ``actors``."""
    meshes = [*studio.room_meshes, *(a.mesh for a in actors)]
    h, w, s = studio.depth_shape
    hits = render.cast(meshes, studio.depth.origin, studio.depth.rays)
    labels = _labels(hits.mesh.reshape(h, w, s), studio, actors)
    if spec.clean:
        depth = sensor.ideal_depth(hits.z.reshape(h, w), spec.noise)
    else:
        reflectance = 0.3 + 0.7 * _albedo(hits, studio.depth, studio, actors).mean(axis=1)
        incidence = np.arccos(np.clip(hits.cos_incidence, 0.0, 1.0))
        depth = sensor.measure_depth(hits.z.reshape(h, w, s), incidence.reshape(h, w, s),
                                     reflectance.reshape(h, w, s), rng, spec.noise)
    hits = render.cast(meshes, studio.color.origin, studio.color.rays)
    normal = hits.normal
    for i, actor in enumerate(actors, start=len(studio.surfaces)):
        if actor.body is None:
            continue
        on = hits.mesh == i
        vertices, faces = actor.mesh.vertices, actor.mesh.faces
        smooth = render.vertex_normals(vertices, faces)
        n = render.interpolate(smooth, faces, hits.triangle[on], hits.bary[on])
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
        facing = np.einsum("ij,ij->i", n, studio.color.rays[on]) > 0
        normal = normal.copy()
        normal[on] = np.where(facing[:, None], -n, n)
    linear = render.lambert(_albedo(hits, studio.color, studio, actors), normal, hits.points,
                            studio.light)
    color = to_srgb8(linear)
    if not spec.clean:
        noisy = color + 1.5 * rng.standard_normal(color.shape, dtype=np.float32)
        color = np.clip(np.round(noisy), 0, 255).astype(np.uint8)
    cw, ch = spec.color_size
    return depth, color.reshape(ch, cw, 3), labels


def _top4(weights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The 4 largest skinning weights per vertex, renormalised: joints (V,4) uint8, weights
    (V,4) float32."""
    joints = np.argsort(-weights, axis=1)[:, :4]
    w = np.take_along_axis(weights, joints, axis=1)
    w = w / w.sum(axis=1, keepdims=True)
    return joints.astype(np.uint8), w.astype(np.float32)


def _vertex_colors(body: Body) -> np.ndarray:
    """sRGB (V,3) uint8 of the texture at each vertex's (first) uv point."""
    uv_of_vertex = np.zeros(len(body.rest), dtype=np.int64)
    uv_of_vertex[body.faces.ravel()] = body.uv_faces.ravel()
    return to_srgb8(sample_uv(body.albedo, body.uvs[uv_of_vertex]))


def _rounded(a: np.ndarray, decimals: int = 6) -> list:
    return np.round(np.asarray(a, dtype=np.float64), decimals).tolist()


def stature_m(body: Body) -> float:
    """Height (metres) of a body's rest surface, the A-pose standing on the floor."""
    return float(np.ptp(body.rest[:, 1]))


def write_ground_truth(writer, model, body: Body, frames: list[dict], cam: scene.Rigid,
                       labels: np.ndarray, others: list[dict], scale: float) -> None:
    """``ground_truth/`` files of the recording being written by ``writer``: ``labels``
    (F,H,W) uint8 per frame, ``others`` a description of each other person."""
    import trimesh

    from delta_core.io import images

    mesh = trimesh.Trimesh(body.rest, body.faces, vertex_colors=_vertex_colors(body),
                           process=False)
    mesh.export(writer.ground_truth_path("scan.ply"), file_type="ply", encoding="binary",
                vertex_normal=True)
    joints, weights = _top4(body.skin_weights)
    with writer.ground_truth_path("scan_skin.npz").open("wb") as f:
        np.savez(f, joints=joints, weights=weights, joint_names=np.array(model.joint_names))
    with writer.ground_truth_path("labels.npz").open("wb") as f:
        np.savez_compressed(f, labels=labels)
    images.write_color(writer.ground_truth_path("texture.png"), to_srgb8(body.albedo))
    poses = [{"index": f["index"], "theta": f.pop("theta"), "trans": f.pop("trans")}
             for f in frames]
    doc = {"joints": list(model.joint_names), "parents": list(model.fine.parents),
           "joint_definition": JOINT_DEFINITION,
           "skin_matrices_definition": SKIN_MATRICES_DEFINITION, "frames": frames}
    writer.ground_truth_path("frames.json").write_text(json.dumps(doc))
    truth = {"sex": model.sex, "beta": _rounded(body.subject.beta, 9),
             "beta_head": _rounded(body.subject.beta_head, 9),
             "detail_rms_mm": float(np.sqrt((body.subject.offsets ** 2).sum(1).mean()) * 1e3),
             "stature_m": round(stature_m(body), 6),
             "scale": scale,
             "camera_from_model": {"rotation": _rounded(cam.rotation, 12),
                                   "translation_m": _rounded(cam.translation, 12)},
             "pose_definition": "per frame theta (J,3) axis-angle and trans (3,) of "
                                "delta_core.model.pose_vertices in the model frame; depth-camera "
                                "points = camera_from_model applied to the posed vertices "
                                "(scale != 1: the model's body scaled about the model origin)",
             "others": others,
             "frames": poses}
    writer.ground_truth_path("subject.json").write_text(json.dumps(truth))


def _other_people(model, spec: SynthSpec, seeds: np.random.SeedSequence,
                  cam: scene.Rigid) -> tuple[tuple[Actor, ...], list[dict]]:
    """The other people standing at their spots, arms lowered, facing the sensor (bodies
    drawn from ``seeds``), and their ground-truth descriptions."""
    spots = spec.other_spots()
    actors, truth = [], []
    for k, ((x, z), seed) in enumerate(zip(spots, seeds.spawn(len(spots)), strict=True)):
        rng_subject, rng_texture = (np.random.default_rng(s) for s in seed.spawn(2))
        other = make_body(model, spec, rng_subject, rng_texture)
        frame = pose_frame(model.fine.parents, other.rest, other.rest_joints, other.skin_weights,
                           standing(model.joint_names), np.array([x, 0.0, z]))
        label = SUBJECT + 1 + k
        actors.append(Actor(render.TriMesh(cam.apply(frame.vertices), other.faces), label,
                            other))
        truth.append({"label": label, "spot_m": [x, z], "stature_m": round(stature_m(other), 6)})
    return tuple(actors), truth


def _background(spec: SynthSpec, studio: Studio, rng: np.random.Generator,
                occupants: tuple[Actor, ...]) -> tuple[np.ndarray, np.ndarray]:
    """Depth and colour of the background shot ``spec.background`` asks for (``occupants``:
    the first frame's actors, for an occupied shot)."""
    if spec.background == "empty":
        w, h = spec.color_size
        return np.zeros(studio.depth_shape[:2], np.float32), np.zeros((h, w, 3), np.uint8)
    if spec.background == "stale":
        return render_frame(make_studio(spec, scene.STALE_PLACEMENT), spec, rng)[:2]
    return render_frame(studio, spec, rng, occupants if spec.background == "occupied" else ())[:2]


def generate(out: Path, spec: SynthSpec, model, progress=None) -> Path:
    """Write the recording ``spec`` asks for into the new folder ``out``; returns ``out``.

    ``model`` is the ``DeltaModel`` of ``spec.sex``; ``progress(done, total)`` is called after
    each frame when given.
    """
    from scipy.spatial.transform import Rotation

    from delta_core.io.recording import RecordingWriter

    spec.check()
    streams = np.random.SeedSequence(spec.seed).spawn(6)
    rng_subject, rng_texture, rng_motion, rng_background = (
        np.random.default_rng(s) for s in streams[:4])
    frame_rngs = [np.random.default_rng(s) for s in streams[4].spawn(spec.frames)]
    body = make_body(model, spec, rng_subject, rng_texture, spec.scale)
    motion = MOTIONS[spec.motion](spec.frames, model.joint_names, rng_motion)
    studio = make_studio(spec)
    cam = studio.camera_from_room
    others, others_truth = _other_people(model, spec, streams[5], cam)
    posed = [pose_frame(model.fine.parents, body.rest, body.rest_joints, body.skin_weights,
                        theta, trans) for theta, trans in zip(motion.theta, motion.trans,
                                                               strict=True)]

    def actors(i: int) -> tuple[Actor, ...]:
        subject = Actor(render.TriMesh(cam.apply(posed[i].vertices), body.faces), SUBJECT, body)
        if not spec.held_object:
            return (subject, *others)
        facing = Rotation.from_rotvec(motion.theta[i, 0]).apply([0.0, 0.0, 1.0])
        box = scene.held_box(posed[i].joints[0], facing)
        return (subject, *others, Actor(render.TriMesh(cam.apply(box.vertices), box.faces),
                                        OBJECT))

    truth: list[dict] = []
    labels = []
    with RecordingWriter(Path(out), manifest_head(spec)) as writer:
        if spec.background != "none":
            depth, color = _background(spec, studio, rng_background, actors(0))
            writer.add_background(depth, color if spec.color else None)
        for i, (t_ms, theta, frame, rng) in enumerate(
                zip(motion.t_ms, motion.theta, posed, frame_rngs, strict=True)):
            depth, color, frame_labels = render_frame(studio, spec, rng, actors(i))
            index = writer.add_frame(float(t_ms), depth, color if spec.color else None)
            labels.append(frame_labels)
            skin = np.concatenate([np.einsum("ab,jbc->jac", cam.rotation, frame.skin[:, :, :3]),
                                   (cam.apply(frame.skin[:, :, 3]))[:, :, None]], axis=2)
            truth.append({"index": index, "t_ms": float(t_ms),
                          "joints_m": _rounded(cam.apply(frame.joints)),
                          "skin_matrices": _rounded(skin), "theta": _rounded(theta, 9),
                          "trans": _rounded(frame.trans, 9)})
            if progress is not None:
                progress(i + 1, spec.frames)
        write_ground_truth(writer, model, body, truth, cam, np.stack(labels), others_truth,
                           spec.scale)
    return Path(out)
