"""Property-based tests of the manifest parser: whatever the input, a ``Manifest`` or a
``RecordingError``, never another exception."""

import copy
import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from delta_core.errors import RecordingError
from delta_core.io.recording import Manifest, parse_manifest

pytestmark = pytest.mark.unit

VALID = {
    "format": "delta-recording", "version": 1, "device": {"kind": "kinect-v2"},
    "subject": {"sex": "male"}, "fps": 30.0,
    "depth": {"width": 512, "height": 424, "unit_m": 0.001,
              "intrinsics": {"fx": 365.5, "fy": 365.5, "cx": 255.5, "cy": 211.5,
                             "k1": 0, "k2": 0, "p1": 0, "p2": 0, "k3": 0}},
    "color": {"width": 1920, "height": 1080,
              "intrinsics": {"fx": 1060.0, "fy": 1060.0, "cx": 959.5, "cy": 539.5}},
    "depth_to_color": {"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
                       "translation_m": [0.052, 0, 0]},
    "background": [{"depth": "background/depth.png", "color": "background/color.jpg"}],
    "frames": [{"index": 0, "t_ms": 0.0, "depth": "frames/0_d.png", "color": "frames/0_c.jpg"},
               {"index": 1, "t_ms": 33.3, "depth": "frames/1_d.png", "color": "frames/1_c.jpg"}],
}

json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=20),
    lambda children: st.lists(children, max_size=4)
    | st.dictionaries(st.text(max_size=10), children, max_size=4),
    max_leaves=20,
)


def parses_or_refuses(data) -> Manifest | None:
    try:
        return parse_manifest(data)
    except RecordingError as exc:
        assert str(exc).startswith("recording.json: ") and "\n" not in str(exc)
        return None


def test_the_valid_manifest_parses():
    m = parse_manifest(json.dumps(VALID))
    assert len(m.frames) == 2 and m.depth_size == (512, 424)
    no_subject = {k: v for k, v in VALID.items() if k != "subject"}
    assert parse_manifest(no_subject).subject.sex is None
    assert parse_manifest({**VALID, "subject": None}).subject.sex is None
    assert parse_manifest({**VALID, "subject": {}}).subject.sex is None


@settings(max_examples=100, deadline=None)
@given(st.binary(max_size=200))
def test_arbitrary_bytes(data):
    assert parses_or_refuses(data) is None


@settings(max_examples=100, deadline=None)
@given(json_values)
def test_arbitrary_json(value):
    parses_or_refuses(json.dumps(value))


def paths(value, prefix=()):
    """Every key path into a nested dict/list."""
    yield prefix
    if isinstance(value, dict):
        for k, v in value.items():
            yield from paths(v, (*prefix, k))
    elif isinstance(value, list):
        for k, v in enumerate(value):
            yield from paths(v, (*prefix, k))


ALL_PATHS = [p for p in paths(VALID) if p]


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(st.sampled_from(ALL_PATHS), json_values | st.just("<delete>")),
                min_size=1, max_size=3))
def test_mutated_valid_manifest(mutations):
    data = copy.deepcopy(VALID)
    for path, value in mutations:
        parent = data
        try:
            for key in path[:-1]:
                parent = parent[key]
            if value == "<delete>":
                del parent[path[-1]]
            else:
                parent[path[-1]] = value
        except (KeyError, IndexError, TypeError):
            continue  # an earlier mutation removed or replaced this path
    text = json.dumps(data)
    manifest = parses_or_refuses(text)
    if manifest is not None:  # whatever was accepted obeys the format's rules
        indices = [f.index for f in manifest.frames]
        assert len(set(indices)) == len(indices)
        times = [f.t_ms for f in manifest.frames]
        assert times == sorted(times)
        assert manifest.depth.intrinsics.fx > 0 and manifest.version == 1


def test_deeply_nested_json_is_refused():
    deep = '{"format": "delta-recording", "version": 1, "x": ' + "[" * 100000 + "]" * 100000 + "}"
    assert parses_or_refuses(deep) is None
