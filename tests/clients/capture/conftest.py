"""Recordings of the numpy mannequin (``mannequin.py``), written once per test session with
the format's writer: a full turn, a half turn, a turn with the feet cut off, two people."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from delta_recording import RecordingWriter

from tests.clients.capture import mannequin as mq

COLOR_SIZE = (64, 53)  # small colour images: the guidance reads depth only


def _head() -> dict:
    h, w = mq.SIZE
    intr = {"fx": mq.KINECT.fx, "fy": mq.KINECT.fy, "cx": mq.KINECT.cx, "cy": mq.KINECT.cy}
    cw, ch = COLOR_SIZE
    return {"device": {"kind": "synthetic", "serial": "mannequin"}, "subject": {},
            "fps": 30.0,
            "depth": {"width": w, "height": h, "unit_m": 0.001, "intrinsics": intr},
            "color": {"width": cw, "height": ch,
                      "intrinsics": {"fx": 46.0, "fy": 46.0, "cx": (cw - 1) / 2,
                                     "cy": (ch - 1) / 2}},
            "depth_to_color": {"rotation": np.eye(3).tolist(), "translation_m": [0, 0, 0]}}


def write_mannequin(folder: Path, scenes: list[tuple[mq.Person, ...]], step_ms: float = 500.0,
                    background: np.ndarray | None = None) -> Path:
    """A recording of one frame per scene (people), ``step_ms`` apart."""
    color = np.full((COLOR_SIZE[1], COLOR_SIZE[0], 3), 128, np.uint8)
    with RecordingWriter(folder, _head(), color_suffix=".png") as rec:
        rec.add_background(mq.background() if background is None else background, color)
        for i, people in enumerate(scenes):
            rec.add_frame(i * step_ms, mq.frame(*people, noise_m=0.004, seed=i), color)
    return folder


def turn(degrees: float, frames: int, **person) -> list[tuple[mq.Person, ...]]:
    """A person turning to their left by ``degrees`` over ``frames`` frames."""
    return [(mq.Person(yaw_deg=degrees * i / (frames - 1), **person),) for i in range(frames)]


@pytest.fixture(scope="session")
def recordings(tmp_path_factory) -> dict[str, Path]:
    """Mannequin recordings by name, all turning at 30 degrees/s: ``full`` (a full turn, 15
    degrees a frame), ``half`` (half a turn, 22.5 degrees a frame), ``feet`` (a full turn 1.3 m
    from the sensor: feet and head cut off) and ``two`` (a full turn with a second person
    beside), 45 degrees a frame."""
    root = tmp_path_factory.mktemp("mannequin")
    other = mq.Person(x_m=0.95, distance_m=2.6, arms="against")
    return {
        "full": write_mannequin(root / "full", turn(360, 25)),
        "half": write_mannequin(root / "half", turn(180, 9), step_ms=750.0),
        "feet": write_mannequin(root / "feet", turn(360, 9, distance_m=1.3), step_ms=1500.0),
        "two": write_mannequin(root / "two", [s + (other,) for s in turn(360, 9)],
                               step_ms=1500.0),
    }
