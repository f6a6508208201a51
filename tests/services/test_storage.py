import io

import pytest

from services.storage import LocalStore, StorageError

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
