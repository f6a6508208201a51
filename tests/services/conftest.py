"""Fixtures of the service tests: a tiny valid recording archive, built by code."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest


def write_recording(folder: Path, frames: int = 2, size: tuple[int, int] = (64, 48)) -> Path:
    """A small valid recording folder: a flat wall at 2 m with a box in front, ``frames`` long."""
    from delta_core.io.recording import RecordingWriter

    w, h = size
    intr = {"fx": 60.0, "fy": 60.0, "cx": (w - 1) / 2, "cy": (h - 1) / 2,
            "k1": 0, "k2": 0, "p1": 0, "p2": 0, "k3": 0}
    head = {"format": "delta-recording", "version": 1,
            "device": {"kind": "synthetic"}, "subject": {"sex": "female"}, "fps": 30.0,
            "depth": {"width": w, "height": h, "unit_m": 0.001, "intrinsics": intr},
            "color": {"width": w, "height": h, "intrinsics": intr},
            "depth_to_color": {"rotation": np.eye(3).tolist(), "translation_m": [0.052, 0, 0]}}
    rng = np.random.default_rng(0)
    wall = np.full((h, w), 2.0)
    with RecordingWriter(folder, head, color_suffix=".png") as rec:
        rec.add_background(wall, rng.integers(0, 255, (h, w, 3), dtype=np.uint8))
        for i in range(frames):
            depth = wall.copy()
            depth[h // 4: 3 * h // 4, w // 4 + i: w // 2 + i] = 1.5
            rec.add_frame(i * 33.3, depth, rng.integers(0, 255, (h, w, 3), dtype=np.uint8))
    return folder


@pytest.fixture()
def recording_tar(tmp_path: Path) -> Path:
    """A valid ``.tar`` recording archive."""
    from delta_core.io.recording import pack_recording

    return pack_recording(write_recording(tmp_path / "rec"), tmp_path / "recording.tar")
