import numpy as np
import pytest

from delta_core.synth.motion import FRAME_MS, MOTIONS, partial_exit, static8, turn_walk

pytestmark = pytest.mark.unit

#: The cmu_mb bone names the motions drive, root first (as the model orders them).
NAMES = ("Hips", "LeftUpLeg", "RightUpLeg", "Spine", "LeftLeg", "RightLeg", "LeftArm",
         "RightArm", "LeftForeArm", "RightForeArm", "Spine1", "Head")


def _yaw(motion) -> np.ndarray:
    return motion.theta[:, 0, 1]


@pytest.mark.parametrize("name", sorted(MOTIONS))
def test_every_motion_has_consistent_shapes_and_times(name):
    m = MOTIONS[name](13, NAMES, np.random.default_rng(0))
    assert m.theta.shape == (13, len(NAMES), 3) and m.trans.shape == (13, 3)
    assert np.all(np.diff(m.t_ms) > 0)
    frames = m.t_ms / FRAME_MS
    assert np.allclose(frames, np.round(frames), atol=1e-3)  # on the 30 fps grid
    again = MOTIONS[name](13, NAMES, np.random.default_rng(0))
    assert np.array_equal(m.theta, again.theta) and np.array_equal(m.trans, again.trans)


def test_static8_turns_45_degrees_per_frame_in_a_pose():
    m = static8(8, NAMES, np.random.default_rng(0))
    assert np.allclose(np.rad2deg(_yaw(m)), np.arange(8) * 45.0)
    assert not m.theta[:, 1:].any() and not m.trans.any()


def test_turn_walk_turns_a_full_circle_then_walks_towards_the_sensor_and_bows():
    m = turn_walk(60, NAMES, np.random.default_rng(0))
    yaw = _yaw(m)
    assert yaw.max() == pytest.approx(2 * np.pi, abs=0.15)
    assert np.all(np.diff(yaw[: int(60 * 0.6)]) > 0)
    assert m.trans[0, 2] == 0.0 and m.trans[-1, 2] == pytest.approx(0.8, abs=0.05)
    legs = m.theta[:, NAMES.index("LeftUpLeg"), 0]
    assert np.abs(legs[:30]).max() == 0.0 and np.abs(legs[40:50]).max() > 0.1  # walks later
    spine = m.theta[:, NAMES.index("Spine"), 0]
    assert spine[:50].max() == 0.0 and spine[-1] > 0.25  # bows forward at the end


def test_partial_exit_goes_sideways_and_comes_back():
    m = partial_exit(30, NAMES, np.random.default_rng(0))
    assert m.trans[:, 0].max() > 1.4  # beyond the ~1.5 m half width of the view at 2.2 m
    assert m.trans[-1, 0] < 0.3


def test_free_moves_arms_and_legs():
    m = MOTIONS["free"](40, NAMES, np.random.default_rng(1))
    for name in ("LeftArm", "RightArm", "LeftLeg", "RightUpLeg", "LeftForeArm"):
        assert np.ptp(m.theta[:, NAMES.index(name)], axis=0).max() > 0.2
