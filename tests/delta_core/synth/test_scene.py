import numpy as np
import pytest

from delta_core.synth.scene import RoomLayout, SensorPlacement, room_albedo, room_surfaces

pytestmark = pytest.mark.unit


def test_camera_from_room_is_a_rotation_looking_at_the_subject():
    placement = SensorPlacement(height_m=1.0, distance_m=2.2, pitch_deg=4.0)
    cam = placement.camera_from_room()
    r = cam.rotation
    assert np.allclose(r @ r.T, np.eye(3)) and np.linalg.det(r) == pytest.approx(1.0)
    pelvis = cam.apply(np.array([0.0, 1.0, 0.0]))  # the subject's spot at sensor height
    assert pelvis[0] == pytest.approx(0.0)
    assert pelvis[2] == pytest.approx(2.2, abs=0.01)
    assert pelvis[1] < 0  # pitched down: a point at sensor height is above the centre
    up = cam.apply(np.array([0.0, 2.0, 0.0])) - cam.apply(np.array([0.0, 1.0, 0.0]))
    assert up[1] < -0.99  # room up is image up (y down)
    left = cam.apply(np.array([1.0, 1.0, 0.0])) - pelvis
    assert left[0] == pytest.approx(1.0)  # the subject's left (+X) is the image's right
    assert np.allclose(cam.inverse().apply(pelvis), [0.0, 1.0, 0.0])


def test_room_has_floor_walls_and_furniture_with_albedo():
    layout = RoomLayout()
    surfaces = {s.name: s for s in room_surfaces(layout)}
    assert set(surfaces) == {"floor", "back_wall", "side_wall", "cabinet"}
    assert np.allclose(surfaces["floor"].mesh.vertices[:, 1], 0.0)
    assert np.allclose(surfaces["back_wall"].mesh.vertices[:, 2], layout.back_wall_z)
    for name, s in surfaces.items():
        points = s.mesh.vertices[s.mesh.faces].mean(axis=1)
        albedo = room_albedo(name, points, layout)
        assert albedo.shape == points.shape and (albedo >= 0).all() and (albedo <= 1).all()


def test_poster_is_a_high_contrast_checkerboard():
    layout = RoomLayout()
    cx, cy = layout.poster_centre
    x = np.linspace(cx - 0.2, cx + 0.2, 200)
    points = np.stack([x, np.full_like(x, cy + 0.01), np.full_like(x, layout.back_wall_z)], 1)
    albedo = room_albedo("back_wall", points, layout)[:, 0]
    assert albedo.min() < 0.05 and albedo.max() > 0.7
