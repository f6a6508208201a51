import numpy as np
import pytest

from delta_core.geometry.background import pixel_ray_grid
from delta_core.geometry.person import (
    BY_BACKGROUND,
    BY_PLANES,
    find_subject,
    floor_plane,
    scene_planes,
    surface_components,
)

from .conftest import FLOOR_Y, WALL_Z, Box, Cylinder, render, render_people

pytestmark = pytest.mark.unit


def iou(a: np.ndarray, b: np.ndarray) -> float:
    return float((a & b).sum() / (a | b).sum())


def test_the_floor_and_the_wall_are_the_room_planes(scene):
    planes = scene_planes(scene.background, pixel_ray_grid(160, 120, scene.intr))
    assert len(planes) == 2
    floor = floor_plane(planes)
    assert floor is not None and floor.offset_m == pytest.approx(FLOOR_Y, abs=0.01)
    np.testing.assert_allclose(floor.normal, [0.0, -1.0, 0.0], atol=0.01)
    wall = next(p for p in planes if p is not floor)
    assert wall.offset_m == pytest.approx(WALL_Z, abs=0.01)
    np.testing.assert_allclose(wall.normal, [0.0, 0.0, -1.0], atol=0.01)


def test_planes_through_people_side_by_side_are_not_room_planes():
    """Five people in a row at one depth: a slab through them holds many points and spans
    metres both ways, but in pieces, so it is not removed as a wall."""
    s = render_people(tuple(Cylinder(x, 2.6, 0.2) for x in (-1.0, -0.5, 0.0, 0.5, 1.0)),
                      width=240)
    planes = scene_planes(s.depth, pixel_ray_grid(240, 120, s.intr))
    assert sorted(round(p.offset_m, 1) for p in planes) == [FLOOR_Y, WALL_Z]


def test_depth_steps_split_surfaces():
    depth = np.full((20, 30), 3.0, np.float32)
    depth[5:15, 5:12] = 2.0  # a step of 1 m: another surface
    depth[5:15, 12:20] = 2.02  # 2 cm on from it: the same one
    labels, count = surface_components(depth, np.ones(depth.shape, bool))
    assert count == 2
    assert len(np.unique(labels[5:15, 5:20])) == 1 and labels[0, 0] != labels[10, 10]


def test_with_a_clean_background_shot_the_subject_is_its_foreground(scene):
    found = find_subject(scene.depth[None], scene.background, scene.intr)
    assert found.method == BY_BACKGROUND and found.background.usable
    assert iou(found.masks[0], scene.person) > 0.9
    assert found.people == 1 and not found.ambiguous and found.refusal is None
    assert found.stature_estimate_m == pytest.approx(1.6, abs=0.03)


@pytest.mark.parametrize("background", ["none", "empty", "stale"])
def test_without_a_usable_shot_planes_and_clusters_find_the_person(scene, background):
    shot = {"none": None, "empty": np.zeros_like(scene.background),
            "stale": render(seed=1).background[::-1]}[background]  # another place: upside down
    found = find_subject(scene.depth[None], shot, scene.intr)
    assert found.method == BY_PLANES and not found.background.usable
    assert "planes and clusters instead" in found.warnings[0]
    assert iou(found.masks[0], scene.person) > 0.9
    assert found.stature_estimate_m == pytest.approx(1.6, abs=0.03)
    # what the old code did: every measured pixel is foreground without a shot
    assert (scene.depth > 0).mean() > 10 * scene.person.mean()


@pytest.mark.parametrize("shot", [True, False])
def test_of_two_people_the_central_nearer_one_is_the_subject(shot):
    s = render_people((Cylinder(0.9, 3.2), Cylinder(0.05, 2.4)))
    found = find_subject(s.depth[None], s.background if shot else None, s.intr)
    assert found.people == 2 and not found.ambiguous and found.refusal is None
    assert iou(found.masks[0], s.owner == 1) > 0.9
    (other,) = found.others
    assert other.centre_px[0] > 110 and other.depth_m == pytest.approx(3.2 - 0.15, abs=0.05)
    assert any("2 people in view" in w for w in found.warnings)


def test_of_four_people_the_central_one_is_chosen():
    s = render_people((Cylinder(-0.9, 2.4), Cylinder(0.8, 2.0), Cylinder(0.0, 2.9),
                       Cylinder(0.2, 3.6)), width=200)
    found = find_subject(s.depth[None], None, s.intr)
    assert found.people == 4 and not found.ambiguous
    assert iou(found.masks[0], s.owner == 2) > 0.9


def test_two_people_placed_alike_are_ambiguous_and_refused():
    s = render_people((Cylinder(-0.5, 2.6), Cylinder(0.5, 2.6)))
    found = find_subject(s.depth[None], s.background, s.intr)
    assert found.people == 2 and found.ambiguous
    assert "which one is the subject is unclear" in found.refusal


def test_a_child_sized_person_is_refused_with_the_measured_stature():
    s = render_people((Cylinder(0.0, 2.4, 0.12, 1.15),))
    found = find_subject(s.depth[None], s.background, s.intr)
    assert found.stature_estimate_m == pytest.approx(1.15, abs=0.03)
    assert found.refusal.startswith(f"the person measures {found.stature_estimate_m:.2f} m tall")
    assert "1.40-2.10 m" in found.refusal


def test_things_smaller_than_a_person_are_not_people():
    s = render_people((), (Box((-0.2, 0.6, 2.0), (0.2, 1.0, 2.3)),))
    found = find_subject(s.depth[None], None, s.intr)
    assert found.people == 0 and not found.masks.any()
    assert found.refusal == "no person found in any frame"


def test_a_person_whose_head_is_out_of_view_is_cut_off_and_not_measured():
    s = render_people((Cylinder(0.0, 1.8, 0.15, 1.9),))
    found = find_subject(np.stack([s.depth] * 3), s.background, s.intr)
    assert "top" in found.cut_off and found.stature_estimate_m is None
    assert any("top image edge in 3 of 3 frames" in w for w in found.warnings)


def test_an_object_in_front_is_left_out_and_the_body_it_splits_kept():
    body = Cylinder(0.0, 2.6, 0.2)
    s = render_people((body,), (Box((-0.25, 0.1, 2.0), (0.25, 0.4, 2.1)),))
    found = find_subject(s.depth[None], s.background, s.intr)
    assert iou(found.masks[0], s.owner == 0) > 0.9  # above and below the box
    assert not (found.masks[0] & (s.owner == 1)).any()
    assert any("something in front of the person" in w for w in found.warnings)
