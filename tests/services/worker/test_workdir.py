import io
import os

import pytest

from services.storage import LocalStore
from services.worker.workdir import download_prefix, fetch_object, upload_changed, work_prefix

pytestmark = pytest.mark.unit


def test_round_trip_uploads_only_what_the_stage_wrote(tmp_path):
    store = LocalStore(tmp_path / "objects")
    prefix = work_prefix("j1")
    store.put_file(f"{prefix}/stage1/fit.npz", io.BytesIO(b"one"))
    store.put_file(f"{prefix}/stage1/stats.json", io.BytesIO(b"{}"))
    store.put_file("jobs/j2/work/other.bin", io.BytesIO(b"not mine"))
    work = tmp_path / "work"
    before = download_prefix(store, prefix, work)
    assert sorted(before) == ["stage1/fit.npz", "stage1/stats.json"]
    assert (work / "stage1" / "fit.npz").read_bytes() == b"one"
    (work / "stage2").mkdir()
    (work / "stage2" / "poses.npz").write_bytes(b"two")
    (work / "stage1" / "stats.json").write_text('{"changed": true}')
    st = (work / "stage1" / "stats.json").stat()
    os.utime(work / "stage1" / "stats.json", ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))
    keys = upload_changed(store, prefix, work, before)
    assert keys == [f"{prefix}/stage1/stats.json", f"{prefix}/stage2/poses.npz"]
    assert store.open(f"{prefix}/stage2/poses.npz").read() == b"two"
    assert upload_changed(store, prefix, work, download_prefix(store, prefix, work)) == []


def test_fetch_object_streams_into_a_file(tmp_path):
    store = LocalStore(tmp_path / "objects")
    store.put_file("sessions/s/recording.tar", io.BytesIO(b"x" * 5000))
    dest = fetch_object(store, "sessions/s/recording.tar", tmp_path / "a" / "b.tar")
    assert dest.read_bytes() == b"x" * 5000
