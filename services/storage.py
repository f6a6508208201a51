"""Object storage behind one small interface: a local folder or an S3-compatible bucket.

Keys are ``/``-separated relative names (``tenants/<tenant>/sessions/<id>/recording.tar``, see
``services.tenants``). A prefix names a folder: ``list("a/b")`` and ``delete_prefix("a/b")``
reach ``a/b/...``, never ``a/bc/...``. Writes go to a temporary name first and are renamed
(local) or uploaded whole (S3), so a failed upload never leaves a half-written object under the
final key. S3 objects are written with the configured server-side encryption.

Beside the stores, the copying that the gateway and the workers share: an object into a file
(``fetch_object``, ``local_copy``), a prefix into a folder and back, uploading only what
changed (``download_prefix``, ``upload_changed``): a job's work folder lives in storage
between stages, and a re-run overwrites the same keys instead of duplicating.
"""

from __future__ import annotations

import builtins
import contextlib
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path, PurePosixPath
from typing import BinaryIO, Protocol
from urllib.parse import urlparse

from services.errors import Unavailable
from services.settings import ServiceSettings


class StorageError(Exception):
    """An object is missing or a key is malformed."""


class StorageUnavailable(Unavailable):
    """The store cannot be reached now (connection refused or cut, a timeout); try again
    later. The gateway answers 503 with ``Retry-After``, workers retry the task."""


@contextlib.contextmanager
def _reachable(bucket: str) -> Iterator[None]:
    """Transport failures of the S3 client (and ``OSError`` under it) as
    ``StorageUnavailable``; answers of the server (``ClientError``) pass unchanged."""
    from botocore.exceptions import ConnectionError as TransportError
    from botocore.exceptions import HTTPClientError

    try:
        yield
    except (TransportError, HTTPClientError, OSError) as exc:
        raise StorageUnavailable(f"storage (bucket {bucket!r}) is not reachable: {exc}") \
            from exc


def check_key(key: str) -> str:
    if not key or key.startswith("/") or any(p in ("..", ".", "") for p in key.split("/")):
        raise StorageError(f"invalid object key {key!r}")
    return key


class ObjectStore(Protocol):
    """What every store does; callers name no store class (``open_storage`` picks one).

    A store either has the objects as files on this machine (``local_path``) or hands out
    URLs to them (``presign``); the other method answers None."""

    def put_file(self, key: str, src: BinaryIO) -> int: ...
    def open(self, key: str) -> BinaryIO: ...
    def exists(self, key: str) -> bool: ...
    def version(self, key: str) -> str | None: ...
    def delete(self, key: str) -> bool: ...
    def delete_prefix(self, prefix: str) -> int: ...
    def list(self, prefix: str) -> Iterator[str]: ...
    def check(self) -> builtins.list[str]: ...
    def local_path(self, key: str) -> Path | None: ...
    def presign(self, key: str, seconds: int) -> str | None: ...


class LocalStore:
    """Objects as files under ``root``."""

    def __init__(self, root: Path):
        self.root = root

    def local_path(self, key: str) -> Path:
        """The object's file, read in place."""
        return self.root.joinpath(*PurePosixPath(check_key(key)).parts)

    def presign(self, key: str, seconds: int) -> None:
        """None: a local folder hands out no URLs (the gateway streams ``local_path``)."""
        return None

    def put_file(self, key: str, src: BinaryIO) -> int:
        target = self.local_path(key)
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=".upload-")
        try:
            with os.fdopen(fd, "wb") as dst:
                shutil.copyfileobj(src, dst, 1 << 20)
            os.replace(tmp, target)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        return target.stat().st_size

    def open(self, key: str) -> BinaryIO:
        try:
            return self.local_path(key).open("rb")
        except FileNotFoundError:
            raise StorageError(f"no object {key!r}") from None

    def exists(self, key: str) -> bool:
        return self.local_path(key).is_file()

    def version(self, key: str) -> str | None:
        """What tells this object from one written later under the same key (its file,
        size and modification time); None when there is none."""
        try:
            st = self.local_path(key).stat()
        except FileNotFoundError:
            return None
        return f"{st.st_ino}-{st.st_size}-{st.st_mtime_ns}"

    def delete(self, key: str) -> bool:
        """Remove one object; False when there was none."""
        try:
            self.local_path(key).unlink()
        except FileNotFoundError:
            return False
        return True

    def list(self, prefix: str) -> Iterator[str]:
        base = self.root / prefix if prefix else self.root
        if not base.exists():
            return
        for p in sorted(base.rglob("*")):
            if p.is_file() and not p.name.startswith(".upload-"):
                yield p.relative_to(self.root).as_posix()

    def delete_prefix(self, prefix: str) -> int:
        keys = list(self.list(check_key(prefix)))
        for key in keys:
            self.local_path(key).unlink(missing_ok=True)
        folder = self.root / prefix
        for sub in sorted((p for p in folder.rglob("*") if p.is_dir()), reverse=True):
            _remove_if_empty(sub)
        _remove_if_empty(folder)
        return len(keys)

    def check(self) -> builtins.list[str]:
        try:
            self.root.mkdir(parents=True, exist_ok=True)
            with tempfile.NamedTemporaryFile(dir=self.root, prefix=".upload-probe-"):
                pass
        except OSError as exc:
            return [f"storage folder {self.root} is not writable: {exc}"]
        return []


def _remove_if_empty(folder: Path) -> None:
    with contextlib.suppress(OSError):  # not empty, or not there
        folder.rmdir()


class S3Store:
    """Objects in an S3-compatible bucket (AWS, SeaweedFS, MinIO) through boto3.

    ``encryption``: the ``ServerSideEncryption`` of every object written ("AES256" or
    "aws:kms", with ``kms_key_id``), or None."""

    def __init__(self, bucket: str, prefix: str, client, encryption: str | None = None,
                 kms_key_id: str | None = None):
        self.bucket, self.prefix, self.client = bucket, prefix.strip("/"), client
        self.extra_args: dict[str, str] = {}
        if encryption:
            self.extra_args["ServerSideEncryption"] = encryption
        if kms_key_id:
            self.extra_args["SSEKMSKeyId"] = kms_key_id

    def _k(self, key: str) -> str:
        check_key(key)
        return f"{self.prefix}/{key}" if self.prefix else key

    def put_file(self, key: str, src: BinaryIO) -> int:
        with _reachable(self.bucket):
            self.client.upload_fileobj(src, self.bucket, self._k(key),
                                       ExtraArgs=self.extra_args or None)
            answer = self.client.head_object(Bucket=self.bucket, Key=self._k(key))
        return int(answer["ContentLength"])

    def open(self, key: str) -> BinaryIO:
        try:
            with _reachable(self.bucket):
                return self.client.get_object(Bucket=self.bucket, Key=self._k(key))["Body"]
        except self.client.exceptions.NoSuchKey:
            raise StorageError(f"no object {key!r}") from None

    def exists(self, key: str) -> bool:
        from botocore.exceptions import ClientError

        try:
            with _reachable(self.bucket):
                self.client.head_object(Bucket=self.bucket, Key=self._k(key))
            return True
        except ClientError:
            return False

    def version(self, key: str) -> str | None:
        """What tells this object from one written later under the same key (its ETag and
        time); None when there is none."""
        from botocore.exceptions import ClientError

        try:
            with _reachable(self.bucket):
                head = self.client.head_object(Bucket=self.bucket, Key=self._k(key))
        except ClientError:
            return None
        return f"{head.get('ETag')}-{head.get('LastModified')}"

    def delete(self, key: str) -> bool:
        """Remove one object; False when there was none."""
        found = self.exists(key)
        if found:
            with _reachable(self.bucket):
                self.client.delete_object(Bucket=self.bucket, Key=self._k(key))
        return found

    def list(self, prefix: str) -> Iterator[str]:
        strip = len(self.prefix) + 1 if self.prefix else 0
        folder = self._k(prefix) + "/" if prefix else (self.prefix + "/" if self.prefix else "")
        pages = self.client.get_paginator("list_objects_v2").paginate(
            Bucket=self.bucket, Prefix=folder)
        with _reachable(self.bucket):
            found = [obj["Key"][strip:] for page in pages for obj in page.get("Contents", [])]
        yield from found

    def delete_prefix(self, prefix: str) -> int:
        keys = list(self.list(check_key(prefix)))
        for i in range(0, len(keys), 1000):
            with _reachable(self.bucket):
                answer = self.client.delete_objects(Bucket=self.bucket, Delete={
                    "Objects": [{"Key": self._k(k)} for k in keys[i:i + 1000]]})
            if answer.get("Errors"):  # S3 reports failed keys in a 200 answer
                first = answer["Errors"][0]
                raise StorageError(f"{len(answer['Errors'])} object(s) under {prefix!r} were not "
                                   f"deleted: {first.get('Key')}: {first.get('Message')}")
        return len(keys)

    def local_path(self, key: str) -> None:
        """None: objects are not files here (``fetch_object`` copies one)."""
        return None

    def presign(self, key: str, seconds: int) -> str:
        """A URL that downloads the object, valid for ``seconds``."""
        return self.client.generate_presigned_url(
            "get_object", Params={"Bucket": self.bucket, "Key": self._k(key)}, ExpiresIn=seconds)

    def check(self) -> builtins.list[str]:
        try:
            self.client.head_bucket(Bucket=self.bucket)
        except Exception as exc:  # any transport or auth failure makes us unready
            return [f"bucket {self.bucket!r} is not reachable: {exc}"]
        return []


def open_storage(settings: ServiceSettings) -> ObjectStore:
    """The store that ``settings.storage_url`` names."""
    url = urlparse(settings.storage_url)
    if url.scheme == "file":
        return LocalStore(Path(url.path))
    import boto3

    client = boto3.client(
        "s3", endpoint_url=settings.s3_endpoint_url, region_name=settings.s3_region,
        aws_access_key_id=settings.s3_access_key,
        aws_secret_access_key=settings.s3_secret_key.get_secret_value()
        if settings.s3_secret_key else None)
    return S3Store(url.netloc, url.path, client,
                   encryption=None if settings.s3_sse == "none" else settings.s3_sse,
                   kms_key_id=settings.s3_sse_kms_key_id)


Snapshot = dict[str, tuple[int, int]]  # relative path -> (size in bytes, mtime in ns)


def fetch_object(store: ObjectStore, key: str, dest: Path) -> Path:
    """Stream object ``key`` into file ``dest`` (its folder is made); returns ``dest``."""
    dest.parent.mkdir(parents=True, exist_ok=True)
    with store.open(key) as src, dest.open("wb") as dst:
        shutil.copyfileobj(src, dst, 1 << 20)
    return dest


def local_copy(store: ObjectStore, key: str, folder: Path) -> Path:
    """Object ``key`` as a file: in place where the store has files, else fetched into
    ``folder``."""
    return store.local_path(key) or fetch_object(store, key, folder / PurePosixPath(key).name)


def download_prefix(store: ObjectStore, prefix: str, dest: Path) -> Snapshot:
    """Copy every object under ``prefix`` into ``dest``; returns what is there afterwards."""
    dest.mkdir(parents=True, exist_ok=True)
    for key in store.list(prefix):
        fetch_object(store, key, dest / key[len(prefix) + 1:])
    return snapshot(dest)


def snapshot(folder: Path) -> Snapshot:
    """Every file under ``folder`` with its size and modification time."""
    return {p.relative_to(folder).as_posix(): (p.stat().st_size, p.stat().st_mtime_ns)
            for p in folder.rglob("*") if p.is_file()}


def upload_changed(store: ObjectStore, prefix: str, folder: Path,
                   before: Snapshot) -> list[str]:
    """Upload files of ``folder`` that are new or changed since ``before``; returns their keys."""
    keys = []
    for rel, sig in sorted(snapshot(folder).items()):
        if before.get(rel) != sig:
            with (folder / rel).open("rb") as src:
                store.put_file(f"{prefix}/{rel}", src)
            keys.append(f"{prefix}/{rel}")
    return keys
