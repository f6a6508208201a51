"""The work folder's files: what is written is read back as it was, and a missing, corrupt or
half-written file is a clear error."""

from dataclasses import fields

import numpy as np
import pytest

from delta_core.errors import FitError
from delta_core.io.work_folder import (
    Stage1Result,
    Stage2Part,
    Stage2Result,
    Stage2RoundState,
    Stage3Result,
    completed_stages,
    latest_result,
    load_stats,
    remove_stage2_steps,
    save_stats,
    write_atomic,
)
from delta_core.stages.stage2 import AlignedFrames, Stage2State
from delta_core.stages.texture_map import TextureMap

pytestmark = pytest.mark.unit

T, J, V = 3, 5, 7  # frames, joints, vertices


def _stage1_arrays(rng: np.random.Generator) -> dict:
    return {"beta": rng.normal(size=20).astype(np.float32),
            "beta_head": rng.normal(size=20).astype(np.float32),
            "theta": rng.normal(size=(T, J, 3)).astype(np.float32),
            "trans": rng.normal(size=(T, 3)).astype(np.float32),
            "joints": rng.normal(size=(T, J, 3)).astype(np.float32),
            "frames": np.array([2, 5, 9]), "t_ms": np.array([66.7, 166.7, 300.0])}


def _results() -> list[Stage1Result]:
    rng = np.random.default_rng(0)
    s1 = _stage1_arrays(rng)
    s2 = {**s1, "offsets": rng.normal(size=(V, 3)).astype(np.float32),
          "alignments": rng.normal(size=(T, V, 3)).astype(np.float32)}
    displacement = rng.normal(size=(8, 8)).astype(np.float32)
    displacement[0] = np.nan  # outside the UV charts
    return [Stage1Result(**s1), Stage2Result(**s2),
            Stage3Result(**s2, displacement=displacement,
                         fused_preview=rng.normal(size=(11, 3)).astype(np.float32))]


def _assert_same(a: np.ndarray, b: np.ndarray) -> None:
    assert a.dtype == b.dtype and a.shape == b.shape
    assert np.array_equal(a, b, equal_nan=True)


@pytest.mark.parametrize("result", _results(), ids=lambda r: r.stage)
def test_a_stage_result_is_read_back_as_written(tmp_path, result):
    result.save(tmp_path)
    assert (tmp_path / f"{result.stage}.npz").is_file()
    back = type(result).load(tmp_path)
    for f in fields(result):
        _assert_same(getattr(back, f.name), getattr(result, f.name))


def test_the_latest_result_is_the_last_completed_stage_with_its_type(tmp_path):
    s1, s2, s3 = _results()
    with pytest.raises(FitError, match="holds no stage result"):
        latest_result(tmp_path)
    for result in (s1, s2, s3):
        result.save(tmp_path)
    save_stats(tmp_path, "stage1", {"stage": "stage1"})
    save_stats(tmp_path, "stage2", {"stage": "stage2"})
    assert completed_stages(tmp_path) == ["stage1", "stage2"]
    latest = latest_result(tmp_path)  # stage3.npz without stage3.json: not completed
    assert type(latest) is Stage2Result
    _assert_same(latest.alignments, s2.alignments)


def test_statistics_are_read_back_as_written(tmp_path):
    stats = {"stage": "stage1", "sex": "female", "fps": 30.0, "fits": [{"index": 2}]}
    save_stats(tmp_path, "stage1", stats)
    assert load_stats(tmp_path, "stage1") == stats
    assert (tmp_path / "stage1.json").read_text().startswith('{\n "stage": "stage1"')


@pytest.mark.parametrize("full_resolution", [False, True])
def test_a_round_state_is_read_back_as_written(tmp_path, full_resolution):
    """What the parts of stage 2 hand each other through the work folder."""
    rng = np.random.default_rng(0)
    texture = TextureMap(rng.integers(0, 255, (8, 8, 3), dtype=np.uint8),
                         rng.uniform(0, 1, (8, 8)).astype(np.float32))
    state = Stage2State(2, rng.normal(size=(V, 3)).astype(np.float32),
                        rng.normal(size=(T, J, 3)).astype(np.float32),
                        rng.normal(size=(T, 3)).astype(np.float32),
                        rng.normal(size=(T, V, 3)).astype(np.float32), texture, (64, 96, 4096))
    saved = Stage2RoundState(state, ({"round": 1}, {"round": 2}), full_resolution)
    saved.save(tmp_path)
    assert (tmp_path / "stage2" / "state_2.npz").is_file()
    back = Stage2RoundState.load(tmp_path, 2)
    assert back.rounds == saved.rounds and back.full_resolution == full_resolution
    assert back.state.rnd == 2 and back.state.window == (64, 96, 4096)
    for key in ("offsets", "theta", "trans", "alignments"):
        _assert_same(getattr(back.state, key), getattr(state, key))
    _assert_same(back.state.texture.srgb, texture.srgb)
    _assert_same(back.state.texture.weight, texture.weight)

    first = Stage2State(0, state.offsets, state.theta, state.trans, state.alignments, None,
                        None)
    Stage2RoundState(first, (), full_resolution).save(tmp_path)
    back = Stage2RoundState.load(tmp_path, 0)
    assert back.state.texture is None and back.state.window is None and back.rounds == ()
    with pytest.raises(FitError, match=r"round 4 has no starting state \(state_3.npz\)"):
        Stage2RoundState.load(tmp_path, 3)


def test_a_part_is_read_back_as_written(tmp_path):
    rng = np.random.default_rng(1)
    aligned = AlignedFrames(rng.normal(size=(2, V, 3)).astype(np.float32),
                            rng.normal(size=(2, J, 3)).astype(np.float32),
                            rng.normal(size=(2, 3)).astype(np.float32),
                            rng.uniform(size=(2, V)) > 0.5,
                            {"alignments_s": 1.5, "poses_s": 0.25})
    Stage2Part(1, 3, (4, 5), aligned).save(tmp_path)
    assert (tmp_path / "stage2" / "part_1_3.npz").is_file()
    back = Stage2Part.load(tmp_path, 1, 3)
    assert (back.rnd, back.part, back.frame_ids) == (1, 3, (4, 5))
    for key in ("alignments", "theta", "trans", "seen"):
        _assert_same(getattr(back.aligned, key), getattr(aligned, key))
    assert back.aligned.seconds == aligned.seconds
    with pytest.raises(FitError, match=r"round 2: part 1 is missing \(part_1_0.npz\)"):
        Stage2Part.load(tmp_path, 1, 0)
    remove_stage2_steps(tmp_path)
    assert list(tmp_path.iterdir()) == []


def test_a_missing_result_names_its_file(tmp_path):
    with pytest.raises(FitError, match="no stage2 result \\(stage2.npz\\)"):
        Stage2Result.load(tmp_path)
    with pytest.raises(FitError, match="no stage1 result \\(stage1.json\\)"):
        load_stats(tmp_path, "stage1")


@pytest.mark.parametrize("content", [b"", b"not a zip file", b"PK\x03\x04 truncated"],
                         ids=["empty", "garbage", "truncated"])
def test_an_unreadable_result_names_its_file(tmp_path, content):
    (tmp_path / "stage1.npz").write_bytes(content)
    with pytest.raises(FitError, match="stage1.npz: unreadable work-folder file"):
        Stage1Result.load(tmp_path)


def test_a_result_without_one_of_its_arrays_names_the_file_and_the_array(tmp_path):
    s1, s2, _ = _results()
    s1.save(tmp_path)
    (tmp_path / "stage1.npz").rename(tmp_path / "stage2.npz")  # no offsets, alignments
    with pytest.raises(FitError, match="stage2.npz: corrupt work-folder file "
                                       "\\(no offsets, alignments\\)"):
        Stage2Result.load(tmp_path)


def test_unreadable_statistics_name_their_file(tmp_path):
    (tmp_path / "stage2.json").write_text('{"stage": "sta')
    with pytest.raises(FitError, match="stage2.json: unreadable work-folder file"):
        load_stats(tmp_path, "stage2")


class _Unsavable:
    def __array__(self, *args, **kwargs):
        raise RuntimeError("disk full")


def test_a_failed_write_leaves_the_earlier_file_and_nothing_else(tmp_path):
    s1 = _results()[0]
    s1.save(tmp_path)
    before = (tmp_path / "stage1.npz").read_bytes()
    fields_ = {f.name: getattr(s1, f.name) for f in fields(s1)}
    with pytest.raises(RuntimeError, match="disk full"):  # fails after the first arrays
        Stage1Result(**{**fields_, "t_ms": _Unsavable()}).save(tmp_path)
    assert (tmp_path / "stage1.npz").read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["stage1.npz"]

    def half(f):
        f.write(b'{"stage": ')
        raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        write_atomic(tmp_path / "stage2.json", half)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["stage1.npz"]


def test_the_subjects_masks_round_trip_and_are_removed(tmp_path):
    from delta_core.io.work_folder import SubjectFile

    assert SubjectFile.load(tmp_path) is None
    masks = np.random.default_rng(0).random((3, 5, 7)) > 0.5
    SubjectFile(masks, "planes and clusters", np.asarray([0, 2, 4])).save(tmp_path)
    back = SubjectFile.load(tmp_path)
    assert np.array_equal(back.masks, masks) and back.method == "planes and clusters"
    assert back.frames.tolist() == [0, 2, 4]
    SubjectFile.remove(tmp_path)
    assert SubjectFile.load(tmp_path) is None
