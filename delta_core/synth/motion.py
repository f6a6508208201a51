"""Motion programs: per-frame body pose and placement of the synthetic subject.

Pose convention of ``delta_core.model`` (SMPL-like): ``theta (T,J,3)`` axis-angles of each
joint relative to its parent in the rest frame's axes, ``theta[:, 0]`` the global orientation
about the root joint; ``trans (T,3)`` metres in the room frame (+Y up, the subject's spot at
the origin, the sensor on +Z). Joints are cmu_mb bone names. With the body facing +Z and its
left on +X: +z rotates the left arm up (-z the right), -x swings an arm or thigh forward, +x
bends a knee backwards and the spine or head forwards. Frame times are on the 30 fps grid.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

FRAME_MS = 1000.0 / 30.0


@dataclass(frozen=True)
class Motion:
    """``t_ms (T,)`` frame times, ``theta (T,J,3)`` radians, ``trans (T,3)`` metres."""

    t_ms: np.ndarray
    theta: np.ndarray
    trans: np.ndarray


class _Pose:
    """Builder of ``theta (T,J,3)`` by joint name."""

    def __init__(self, n: int, joint_names: tuple[str, ...]):
        self.names = joint_names
        self.theta = np.zeros((n, len(joint_names), 3))

    def add(self, name: str, axis: int, angle: np.ndarray | float) -> None:
        self.theta[:, self.names.index(name), axis] += angle


def _times(n: int, duration_ms: float) -> np.ndarray:
    """``n`` frame times spread over ``duration_ms`` on the 30 fps grid (strictly increasing)."""
    steps = np.round(np.arange(n) * (duration_ms / max(n, 1)) / FRAME_MS)
    steps = np.maximum.accumulate(np.maximum(steps, np.arange(n)))
    return np.round(steps * FRAME_MS, 3)


def _gait(pose: _Pose, phase: np.ndarray, amount: np.ndarray | float) -> None:
    """Walking legs and counter-swinging arms at gait ``phase`` (radians), scaled by ``amount``."""
    s = np.sin(phase)
    pose.add("LeftUpLeg", 0, -0.4 * s * amount)
    pose.add("RightUpLeg", 0, 0.4 * s * amount)
    pose.add("LeftLeg", 0, 0.55 * np.clip(np.sin(phase + 1.2), 0, None) * amount)
    pose.add("RightLeg", 0, 0.55 * np.clip(np.sin(phase + 1.2 + np.pi), 0, None) * amount)
    pose.add("LeftArm", 0, 0.3 * s * amount)
    pose.add("RightArm", 0, -0.3 * s * amount)


def _arms_down(pose: _Pose, amount: float) -> None:
    """Lower both arms from the A-pose towards the sides by ``amount`` radians."""
    pose.add("LeftArm", 2, -amount)
    pose.add("RightArm", 2, amount)


def standing(joint_names: tuple[str, ...], arms_down: float = 0.5) -> np.ndarray:
    """One pose (J,3): the A-pose with the arms lowered by ``arms_down`` radians (how the
    other people in a room stand)."""
    pose = _Pose(1, joint_names)
    _arms_down(pose, arms_down)
    return pose.theta[0]


def turn_walk(n: int, joint_names: tuple[str, ...], rng: np.random.Generator) -> Motion:
    """Turn 360 degrees in place (first 60 % of the time), walk 0.8 m towards the sensor
    (to 85 %), then bow so the face comes closer (the paper's Seq. 1 protocol)."""
    t = _times(n, 12000.0)
    f = t / 12000.0
    walking = (f >= 0.6) & (f < 0.85)
    pose = _Pose(n, joint_names)
    pose.add(joint_names[0], 1, 2 * np.pi * np.minimum(f / 0.6, 1.0))
    _arms_down(pose, rng.uniform(0.0, 0.2))
    _gait(pose, 2 * np.pi * 0.9 * t / 1000.0, walking.astype(float))
    bow = np.clip((f - 0.85) / 0.12, 0.0, 1.0)
    pose.add("Spine", 0, 0.3 * bow)
    pose.add("Spine1", 0, 0.25 * bow)
    pose.add("Head", 0, 0.2 * bow)
    trans = np.stack([np.zeros(n), np.zeros(n), 0.8 * np.clip((f - 0.6) / 0.25, 0.0, 1.0)], 1)
    return Motion(t, pose.theta, trans)


def static8(n: int, joint_names: tuple[str, ...], rng: np.random.Generator) -> Motion:
    """A-pose frames one second apart, turned by 45 degrees more each time."""
    pose = _Pose(n, joint_names)
    pose.add(joint_names[0], 1, np.deg2rad(45.0) * np.arange(n))
    return Motion(np.arange(n) * 1000.0, pose.theta, np.zeros((n, 3)))


def free(n: int, joint_names: tuple[str, ...], rng: np.random.Generator) -> Motion:
    """Free arm and leg motion (sums of random sinusoids per joint axis) while turning to and
    fro by up to 70 degrees."""
    t = _times(n, 10000.0) / 1000.0
    pose = _Pose(n, joint_names)

    def wave(amplitude: float) -> np.ndarray:
        freq = rng.uniform(0.15, 0.6, 2)
        phase = rng.uniform(0, 2 * np.pi, 2)
        return amplitude * 0.5 * np.sin(2 * np.pi * freq[:, None] * t + phase[:, None]).sum(0)

    pose.add(joint_names[0], 1, np.deg2rad(70.0) * np.sin(2 * np.pi * 0.08 * t))
    for side, sign in (("Left", 1.0), ("Right", -1.0)):
        pose.add(f"{side}Arm", 2, sign * (0.35 + wave(0.9)))  # up / down
        pose.add(f"{side}Arm", 0, wave(0.8))  # forward / back
        pose.add(f"{side}ForeArm", 0, -np.abs(wave(1.2)))  # elbow bend
        pose.add(f"{side}UpLeg", 0, -np.abs(wave(0.6)))  # thigh forward
        pose.add(f"{side}UpLeg", 2, sign * np.abs(wave(0.3)))  # leg out
        pose.add(f"{side}Leg", 0, np.abs(wave(0.9)))  # knee bend
    pose.add("Spine", 0, wave(0.15))
    pose.add("Spine", 2, wave(0.12))
    pose.add("Head", 0, wave(0.3))
    return Motion(np.round(t * 1000.0, 3), pose.theta, np.zeros((n, 3)))


def partial_exit(n: int, joint_names: tuple[str, ...], rng: np.random.Generator) -> Motion:
    """Walk sideways to the right until part of the body leaves the field of view, turn
    towards the sensor there, and walk back."""
    t = _times(n, 10000.0)
    f = t / 10000.0
    pose = _Pose(n, joint_names)
    pose.add(joint_names[0], 1, np.deg2rad(90.0) * np.cos(np.pi * f))
    _arms_down(pose, 0.3)
    speed = np.abs(np.cos(np.pi * f))
    _gait(pose, 2 * np.pi * 0.9 * t / 1000.0, speed)
    reach = rng.uniform(1.45, 1.7)
    trans = np.stack([reach * np.sin(np.pi * f), np.zeros(n), np.zeros(n)], axis=1)
    return Motion(t, pose.theta, trans)


#: ``delta synth --motion`` names -> programs ``(n_frames, joint_names, rng) -> Motion``.
MOTIONS: dict[str, Callable[[int, tuple[str, ...], np.random.Generator], Motion]] = {
    "turn-walk": turn_walk,
    "static8": static8,
    "free": free,
    "partial-exit": partial_exit,
}
