"""The pipeline's work-folder plumbing (no fitting)."""

import io
import json
import zipfile

import numpy as np
import pytest
import trimesh

from delta_core.errors import FitError
from delta_core.pipeline import alignment_sequence, latest_result, run_stage

pytestmark = pytest.mark.unit


def test_a_stage_needs_the_ones_before_it(tmp_path):
    with pytest.raises(FitError, match="stage2 needs the result of stage1"):
        run_stage("stage2", tmp_path / "rec", tmp_path / "work")


def test_alignments_are_exported_as_one_ply_per_frame(female_model, tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    n_v = len(female_model.fine.template)
    alignments = np.random.default_rng(0).normal(0, 1, (2, n_v, 3)).astype(np.float32)
    (work / "stage1.json").write_text(json.dumps({"sex": "female", "fps": 30.0}))
    (work / "stage2.json").write_text(json.dumps({"sex": "female", "fps": 30.0}))
    np.savez(work / "stage2.npz", frames=np.array([3, 7]), alignments=alignments,
             beta=np.zeros(20))
    assert latest_result(work)[0] == "stage2"
    with zipfile.ZipFile(io.BytesIO(alignment_sequence(work))) as zf:
        assert zf.namelist() == ["frame_000003.ply", "frame_000007.ply"]
        mesh = trimesh.load(io.BytesIO(zf.read("frame_000007.ply")), file_type="ply",
                            process=False)
    np.testing.assert_allclose(mesh.vertices, alignments[1], atol=1e-6)
    assert len(mesh.faces) == len(female_model.fine.faces)


def test_no_alignments_before_stage_2(tmp_path):
    with pytest.raises(FitError, match="no stage-2 alignments"):
        alignment_sequence(tmp_path)
