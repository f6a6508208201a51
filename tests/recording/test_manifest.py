"""The manifest schema: what it accepts and keeps, and refusals that name the field and rule.
(Arbitrary and mutated inputs: tests/delta_core/io/test_recording_manifest.py.)"""

import copy
import json

import pytest
from delta_recording import (
    Intrinsics,
    Manifest,
    ManifestHead,
    RecordingFormatError,
    parse_manifest,
    relative_path,
)

pytestmark = pytest.mark.unit

VALID = {
    "format": "delta-recording", "version": 1,
    "device": {"kind": "kinect-v2", "driver": "libfreenect2 0.2.1", "serial": "0123"},
    "subject": {"sex": "female"}, "fps": 30.0,
    "depth": {"width": 512, "height": 424, "unit_m": 0.001,
              "intrinsics": {"fx": 365.5, "fy": 365.5, "cx": 255.5, "cy": 211.5,
                             "k1": 0.09, "k2": -0.27, "p1": 0, "p2": 0, "k3": 0.09}},
    "color": {"width": 1920, "height": 1080,
              "intrinsics": {"fx": 1060.0, "fy": 1060.0, "cx": 959.5, "cy": 539.5}},
    "depth_to_color": {"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
                       "translation_m": [0.052, 0, 0]},
    "background": [{"depth": "background/depth.png", "color": "background/color.jpg"}],
    "frames": [{"index": 0, "t_ms": 0.0, "depth": "frames/000000_depth.png",
                "color": "frames/000000_color.jpg"},
               {"index": 1, "t_ms": 33.3, "depth": "frames/000001_depth.png",
                "color": "frames/000001_color.jpg", "exposure_us": 12}],
    "future_field": [1, 2],
}


def changed(path: str, value):
    """VALID with the field at the dotted ``path`` set to ``value`` (``...``: removed)."""
    data = copy.deepcopy(VALID)
    *parents, last = [int(p) if p.isdigit() else p for p in path.split(".")]
    target = data
    for key in parents:
        target = target[key]
    if value is ...:
        del target[last]
    else:
        target[last] = value
    return data


def test_a_valid_manifest_parses_with_its_cameras_and_unknown_keys():
    m = parse_manifest(json.dumps(VALID))
    assert isinstance(m, Manifest) and m.depth_size == (512, 424) and m.color_size == (1920, 1080)
    assert m.depth.intrinsics == Intrinsics(365.5, 365.5, 255.5, 211.5, k1=0.09, k2=-0.27,
                                            k3=0.09)
    assert m.depth.intrinsics.distorted and not m.color.intrinsics.distorted
    assert m.model_extra["future_field"] == [1, 2]
    assert m.frames[1].model_extra["exposure_us"] == 12
    assert parse_manifest(m.model_dump_json()) == m


def test_a_subclass_parses_as_itself():
    class WithRig(Manifest):
        @property
        def cameras(self):
            return self.depth.intrinsics, self.color.intrinsics

    parsed = WithRig.parse(VALID)
    assert type(parsed) is WithRig and parsed.cameras[1].fx == 1060.0


def test_subject_may_be_absent_or_null():
    assert parse_manifest(changed("subject", ...)).subject.sex is None
    assert parse_manifest(changed("subject", None)).subject.sex is None


def test_a_head_is_a_manifest_without_image_lists():
    head = {k: v for k, v in VALID.items() if k not in ("background", "frames")}
    parsed = ManifestHead.parse(head, "head")
    assert type(parsed) is ManifestHead and parsed.fps == 30.0
    with pytest.raises(RecordingFormatError, match=r"^head: fps: Field required"):
        ManifestHead.parse({k: v for k, v in head.items() if k != "fps"}, "head")
    with pytest.raises(RecordingFormatError, match=r"^recording\.json: frames: Field "
                                                   "required"):
        parse_manifest(head)


REFUSALS = [
    ("format", "tum-rgbd", r"format 'tum-rgbd' is not 'delta-recording'"),
    ("format", ..., r"format None is not 'delta-recording'"),
    ("version", 2, r"version 2 is newer than this reader knows \(1\)"),
    ("version", 0, r"version: version 0 does not exist"),
    ("device", ..., r"device: Field required"),
    ("device.kind", ..., r"device\.kind: Field required"),
    ("subject.sex", "other", r"subject\.sex: Input should be 'female' or 'male'"),
    ("fps", 0, r"fps: Input should be greater than 0"),
    ("depth.width", 0, r"depth\.width: Input should be greater than 0"),
    ("color.height", 20000, r"color\.height: Input should be less than or equal to 16384"),
    ("depth.unit_m", 2.0, r"depth\.unit_m: Input should be less than or equal to 1"),
    ("depth.intrinsics.fx", -1, r"depth\.intrinsics: focal lengths fx, fy must be positive"),
    ("color.intrinsics.k1", float("nan"), r"color\.intrinsics: intrinsics must be finite"),
    ("color.intrinsics.cy", ..., r"color\.intrinsics\.cy: Field required"),
    ("depth_to_color.rotation", [[2, 0, 0], [0, 1, 0], [0, 0, 1]],
     r"depth_to_color\.rotation: rotation must be a proper rotation matrix"),
    ("depth_to_color.rotation", [[-1, 0, 0], [0, 1, 0], [0, 0, 1]],
     r"depth_to_color\.rotation: rotation must be a proper rotation matrix"),
    ("depth_to_color.translation_m", [0, 0], r"depth_to_color\.translation_m: List should "
                                             r"have at least 3 items"),
    ("background", [], r"background: no background shot \(a recording without one needs "
                       r"minor_version 1\)"),
    ("color", ..., r"color: missing \(a recording without colour needs minor_version 1\)"),
    ("minor_version", -1, r"minor_version: Input should be greater than or equal to 0"),
    ("frames", [], r"frames: List should have at least 1 item"),
    ("frames.1.index", 0, r"frames\[1\]: frame index 0 is listed twice"),
    ("frames.1.index", -1, r"frames\.1\.index: Input should be greater than or equal to 0"),
    ("frames.1.t_ms", -1.0, r"frames\[1\]: t_ms -1\.0 decreases"),
    ("frames.1.t_ms", float("inf"), r"frames\.1\.t_ms: Input should be a finite number"),
    ("frames.1.color", "frames/000000_color.jpg",
     r"frames\[1\]: image 'frames/000000_color\.jpg' is listed twice"),
    ("frames.0.depth", "background/depth.png",
     r"frames\[0\]: image 'background/depth\.png' is listed twice"),
    ("frames.0.depth", "../d.png", r"frames\.0\.depth: path '\.\./d\.png' leaves the recording"),
    ("frames.0.color", "/etc/passwd", r"frames\.0\.color: path '/etc/passwd' leaves"),
    ("background.0.depth", "C:bg.png", r"background\.0\.depth: path 'C:bg\.png' leaves"),
    ("background.0.color", "bg\\c.jpg", r"background\.0\.color: path 'bg\\\\c\.jpg' is not a "
                                        "relative POSIX path"),
]


@pytest.mark.parametrize(("path", "value", "message"), REFUSALS,
                         ids=[f"{p}={v!r}"[:40] for p, v, _ in REFUSALS])
def test_refusals_name_the_field_and_the_rule(path, value, message):
    with pytest.raises(RecordingFormatError, match=r"^recording\.json: .*" + message) as exc:
        parse_manifest(json.dumps(changed(path, value)))
    assert "\n" not in str(exc.value)


def without_colour(data: dict) -> dict:
    """``data`` with no colour stream and no colour images."""
    data = {k: v for k, v in copy.deepcopy(data).items() if k not in ("color", "depth_to_color")}
    for pair in [*data.get("background", []), *data["frames"]]:
        pair.pop("color")
    return data


def test_minor_version_1_allows_no_background_shot_and_no_colour():
    """Format 1.1: the background shot and colour are optional; 1.0 manifests stay valid."""
    assert parse_manifest(VALID).minor_version == 0 and parse_manifest(VALID).has_background
    bare = {**without_colour(VALID), "minor_version": 1}
    del bare["background"]
    m = parse_manifest(json.dumps(bare))
    assert not m.has_color and not m.has_background and m.color_size is None
    assert m.color is None and m.depth_to_color is None
    assert [f.images for f in m.frames] == [("frames/000000_depth.png",),
                                            ("frames/000001_depth.png",)]
    assert parse_manifest(m.model_dump_json()) == m
    assert parse_manifest({**bare, "minor_version": 7}).minor_version == 7  # newer: read
    no_shot = {**changed("background", []), "minor_version": 1}
    assert parse_manifest(no_shot).has_color and not parse_manifest(no_shot).has_background


@pytest.mark.parametrize(("data", "message"), [
    ({**without_colour(VALID), "minor_version": 0},
     r"color: missing \(a recording without colour needs minor_version 1\)"),
    ({**changed("depth_to_color", ...), "minor_version": 1},
     r"depth_to_color: missing \(the recording has a colour stream\)"),
    ({**changed("frames.1.color", ...), "minor_version": 1},
     r"frames\[1\]: color: missing \(the recording has a colour stream\)"),
    ({**without_colour(VALID), "minor_version": 1,
      "background": [{"depth": "background/depth.png", "color": "background/color.jpg"}]},
     r"background\[0\]: color: 'background/color\.jpg' listed, but the recording has no "
     r"colour stream"),
], ids=["no-colour-in-1.0", "no-depth-to-color", "a-frame-without-colour",
        "colour-without-a-stream"])
def test_colour_is_all_or_nothing(data, message):
    with pytest.raises(RecordingFormatError, match=r"^recording\.json: " + message):
        parse_manifest(data)


def test_several_problems_are_counted_in_one_line():
    data = changed("fps", -1)
    data["depth"]["width"] = 0
    with pytest.raises(RecordingFormatError, match=r"\(and 1 more problems\)$"):
        parse_manifest(data)


@pytest.mark.parametrize(("text", "message"), [
    (b"\xff\xfe", "malformed JSON"), ("[1, 2]", "the manifest must be a JSON object"),
    ("{", "malformed JSON")])
def test_what_is_not_a_json_object_is_refused(text, message):
    with pytest.raises(RecordingFormatError, match=f"^upload/recording.json: {message}"):
        parse_manifest(text, "upload/recording.json")


def test_format_errors_are_value_errors():
    assert issubclass(RecordingFormatError, ValueError)


def test_relative_path_rules():
    assert relative_path("ground_truth/scan.ply") == "ground_truth/scan.ply"
    for bad in ("", "/abs", "a/../b", "a\\b", "a\x00b", "D:x"):
        with pytest.raises(ValueError, match="path"):
            relative_path(bad)


# --- bounds checked before decoding (#31, defect 4: the manifest bomb) ----------------------

FRAME = b'{"index": 0, "t_ms": 0.0, "depth": "frames/0_depth.png", "color": "frames/0_c.jpg"}'


def _with_frames(n: int) -> bytes:
    text = json.dumps({k: v for k, v in VALID.items() if k != "frames"})
    return text[:-1].encode() + b', "frames": [' + b", ".join([FRAME] * n) + b"]}"


def _refused_cheaply(data: bytes, traced: bool = True) -> str:
    """The refusal of ``data``, checked to take under two seconds and (``traced``) to allocate
    (Python objects, beyond the text itself) less than a megabyte."""
    import time
    import tracemalloc

    t0 = time.monotonic()
    with pytest.raises(RecordingFormatError) as refused:
        parse_manifest(data)
    seconds = time.monotonic() - t0
    if not traced:
        assert seconds < 2.0, seconds
        return str(refused.value)
    tracemalloc.start()
    try:
        with pytest.raises(RecordingFormatError):
            parse_manifest(data)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert seconds < 2.0 and peak < 1 << 20, (seconds, peak)
    return str(refused.value)


def test_a_57_mib_manifest_is_refused_before_it_is_decoded():
    bomb = _with_frames(700_000)  # 57 MiB: under the 64 MiB cap on the file
    assert 56 << 20 < len(bomb) < 64 << 20
    assert "more than 1000000 JSON values" in _refused_cheaply(bomb)


def test_more_frames_than_an_archive_can_hold_are_refused_naming_the_list():
    from delta_recording.manifest import check_bounds

    check_bounds(_with_frames(10_000))
    message = _refused_cheaply(_with_frames(10_001), traced=False)  # tracing: seconds
    assert message == "recording.json: frames: more than 10000 entries"


@pytest.mark.parametrize(("data", "message"), [
    (b'{"format": "delta-recording", "version": 1, "x": ' + b"[" * 17 + b"]" * 17 + b"}",
     "recording.json: x[0][0][0][0][0][0][0][0][0][0][0][0][0][0][0]: nested deeper than 16"),
    (b'{"format": "delta-recording", "device": {"kind": "' + b"k" * 5000 + b'"}}',
     "recording.json: device.kind: a string longer than 4096 bytes"),
    (b'{"format": "delta-recording", "device": {' + b", ".join(
        b'"k%d": 1' % i for i in range(1001)) + b"}}",
     "recording.json: device: more than 1000 keys"),
])
def test_nesting_strings_and_keys_are_bounded_naming_the_place(data, message):
    assert _refused_cheaply(data).startswith(message)


def test_bounds_read_strings_whole_escapes_included():
    from delta_recording.manifest import ManifestLimits, check_bounds

    tricky = json.dumps({"a": 'x"], [[[{"', "b": "\\\\", "c": [[1, 2]]}).encode()
    check_bounds(tricky, ManifestLimits(max_depth=3, max_items=2))
    with pytest.raises(RecordingFormatError, match=r"c\[0\]: more than 1 entries"):
        check_bounds(tricky, ManifestLimits(max_items=1))
    check_bounds(json.dumps(VALID))  # text as str too
