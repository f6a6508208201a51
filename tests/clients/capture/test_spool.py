"""The local queue: entries are packed whole, keep the server's ids, and leave when sent."""

import json
import tarfile

import pytest
from delta_capture.spool import Spool

from tests.services.conftest import write_recording

pytestmark = pytest.mark.unit


def test_queue_keeps_order_ids_and_moves_sent_and_refused(tmp_path):
    rec = write_recording(tmp_path / "rec", frames=2)
    spool = Spool(tmp_path / "spool")
    first = spool.add(rec, label="kiosk 1", subject_sex="female")
    second = spool.add(rec)
    assert [e.id for e in spool.pending()] == [first.id, second.id]
    with tarfile.open(spool.archive(first)) as tar:
        names = tar.getnames()
    assert "recording.json" in names and "frames/000001_depth.png" in names
    assert first.size == spool.archive(first).stat().st_size

    first = spool.update(first, session_id="s1")
    reread = Spool(tmp_path / "spool").pending()[0]  # as a restarted process sees it
    assert (reread.session_id, reread.label, reread.subject_sex) == ("s1", "kiosk 1", "female")

    sent = spool.mark_sent(spool.update(first, job_id="j1"))
    assert json.loads((sent / "entry.json").read_text())["job_id"] == "j1"
    assert not (sent / "recording.tar").exists()
    refused = spool.mark_refused(second, "recording.json: not a recording")
    assert (refused / "recording.tar").exists() and "not a recording" in \
        (refused / "reason.txt").read_text()
    assert spool.pending() == []


def test_half_made_entries_are_not_pending(tmp_path):
    spool = Spool(tmp_path / "spool")
    (spool.root / "incoming" / "x").mkdir()  # a process killed while packing
    (spool.root / "pending" / "junk").mkdir()  # no entry.json
    assert spool.pending() == []
