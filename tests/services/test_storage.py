import io
import os

import pytest

from services.storage import (
    LocalStore,
    S3Store,
    StorageError,
    download_prefix,
    fetch_object,
    local_copy,
    upload_changed,
)
from services.tenants import job_work_prefix

pytestmark = pytest.mark.unit


def test_local_store_round_trip_and_delete(tmp_path):
    store = LocalStore(tmp_path)
    assert store.put_file("rec/1/a.bin", io.BytesIO(b"abc")) == 3
    store.put_file("rec/1/b.bin", io.BytesIO(b"de"))
    store.put_file("rec/2/a.bin", io.BytesIO(b"f"))
    assert store.open("rec/1/a.bin").read() == b"abc"
    assert list(store.list("rec/1")) == ["rec/1/a.bin", "rec/1/b.bin"]
    assert store.delete_prefix("rec/1") == 2
    assert not store.exists("rec/1/a.bin") and store.exists("rec/2/a.bin")
    assert store.check() == []


@pytest.mark.parametrize("key", ["", "/abs", "a/../b", "a//b"])
def test_bad_keys_refused(tmp_path, key):
    with pytest.raises(StorageError):
        LocalStore(tmp_path).put_file(key, io.BytesIO(b""))


def test_failed_write_leaves_no_object(tmp_path):
    class Broken(io.RawIOBase):
        def readinto(self, b):
            raise OSError("network dropped")

    store = LocalStore(tmp_path)
    with pytest.raises(OSError):
        store.put_file("x/y.bin", Broken())
    assert list(store.list("")) == []


def test_prefixes_are_folders_and_single_objects_can_go(tmp_path):
    store = LocalStore(tmp_path)
    for key in ("tenants/a/x.bin", "tenants/ab/y.bin", "tenants/a/sub/z.bin"):
        store.put_file(key, io.BytesIO(b"1"))
    assert list(store.list("tenants/a")) == ["tenants/a/sub/z.bin", "tenants/a/x.bin"]
    assert store.delete_prefix("tenants/a") == 2
    assert list(store.list("")) == ["tenants/ab/y.bin"] and not (tmp_path / "tenants/a").exists()
    assert store.delete("tenants/ab/y.bin") and not store.delete("tenants/ab/y.bin")


def test_round_trip_uploads_only_what_the_stage_wrote(tmp_path):
    store = LocalStore(tmp_path / "objects")
    prefix = job_work_prefix("t1", "j1")
    store.put_file(f"{prefix}/stage1/fit.npz", io.BytesIO(b"one"))
    store.put_file(f"{prefix}/stage1/stats.json", io.BytesIO(b"{}"))
    store.put_file(job_work_prefix("t1", "j2") + "/other.bin", io.BytesIO(b"not mine"))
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


class _Client:
    """The few calls of boto3's S3 client that reading and presigning make."""

    def get_object(self, Bucket, Key):
        return {"Body": io.BytesIO(f"{Bucket}/{Key}".encode())}

    def generate_presigned_url(self, op, Params, ExpiresIn):
        return f"https://s3/{Params['Bucket']}/{Params['Key']}?expires={ExpiresIn}"


def test_a_local_store_has_files_and_s3_has_urls(tmp_path):
    local = LocalStore(tmp_path / "objects")
    local.put_file("a/rec.tar", io.BytesIO(b"here"))
    assert local.local_path("a/rec.tar") == tmp_path / "objects" / "a" / "rec.tar"
    assert local.presign("a/rec.tar", 60) is None
    assert local_copy(local, "a/rec.tar", tmp_path / "tmp") == local.local_path("a/rec.tar")
    s3 = S3Store("bucket", "delta", _Client())
    assert s3.local_path("a/rec.tar") is None
    assert s3.presign("a/rec.tar", 60) == "https://s3/bucket/delta/a/rec.tar?expires=60"
    copy = local_copy(s3, "a/rec.tar", tmp_path / "tmp")
    assert copy == tmp_path / "tmp" / "rec.tar" and copy.read_bytes() == b"bucket/delta/a/rec.tar"


def test_an_objects_version_changes_when_the_key_is_written_again(tmp_path):
    store = LocalStore(tmp_path)
    assert store.version("a/b") is None
    store.put_file("a/b", io.BytesIO(b"first"))
    first = store.version("a/b")
    assert first and store.version("a/b") == first
    store.put_file("a/b", io.BytesIO(b"first"))  # the same bytes, a later object
    assert store.version("a/b") not in (None, first)
