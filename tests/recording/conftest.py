"""A small recording head and frames, as a capture device or the synth would give them."""

import numpy as np
import pytest

W, H, WC, HC = 40, 30, 48, 36


def make_head(**changes):
    intr = {"fx": 50.0, "fy": 50.0, "cx": (W - 1) / 2, "cy": (H - 1) / 2}
    head = {"device": {"kind": "openni2", "driver": "test", "registered": True},
            "subject": {"sex": "male"}, "fps": 30.0,
            "depth": {"width": W, "height": H, "unit_m": 0.0001, "intrinsics": intr},
            "color": {"width": WC, "height": HC, "intrinsics": {**intr, "cx": 23.5}},
            "depth_to_color": {"rotation": np.eye(3).tolist(), "translation_m": [-0.025, 0, 0]}}
    head.update(changes)
    return head


def raw_frame(rng):
    return (rng.integers(0, 40000, (H, W), dtype=np.uint16),
            rng.integers(0, 256, (HC, WC, 3), dtype=np.uint8))


@pytest.fixture()
def head():
    return make_head()
