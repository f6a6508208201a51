"""``/v1/uploads/``: resumable uploads by the tus 1.0.0 protocol (https://tus.io/protocols/
resumable-upload) with the creation, termination, checksum and expiration extensions.

Creation needs the metadata ``session_id`` (a session that is not finalised). Bytes are
appended to a partial file in the gateway's spool folder, chunk by chunk, never held in
memory; a chunk whose ``Upload-Checksum`` does not match, or that was cut off while a checksum
was announced, is discarded. When the last byte arrives the file becomes the session's
recording in storage, or, when it is not an archive, is refused and removed. Incomplete uploads
expire after ``upload_expiry_h`` (410 Gone; their partial files go when the next upload is
created). Uploads, like sessions, exist only for keys of the tenant that created them.
"""

from __future__ import annotations

import base64
import binascii
import fcntl
import hashlib
from datetime import UTC, datetime, timedelta
from email.utils import format_datetime
from pathlib import Path

from fastapi import APIRouter, HTTPException, Request, Response, status
from sqlalchemy import select
from starlette.concurrency import run_in_threadpool
from starlette.requests import ClientDisconnect

from delta_core.errors import RecordingError
from services import audit
from services.api.deps import DbDep, SettingsDep, StorageDep, UploadKey
from services.api.schemas import ErrorPublic, IdPath
from services.models import ApiKey, Upload, utcnow
from services.sessions import check_open, load_session, spool_dir, store_recording

TUS_VERSION = "1.0.0"
EXTENSIONS = "creation,termination,checksum,expiration"
CHECKSUMS = ("sha1", "sha256", "md5")
CHECKSUM_MISMATCH = 460

router = APIRouter(prefix="/v1/uploads", tags=["uploads"],
                   responses={401: {"model": ErrorPublic}, 403: {"model": ErrorPublic},
                              404: {"model": ErrorPublic}, 412: {"model": ErrorPublic}})


def _header(name: str, description: str, required: bool = False, **schema) -> dict:
    """An OpenAPI header parameter (the routes read tus headers themselves)."""
    return {"name": name, "in": "header", "required": required, "description": description,
            "schema": {"type": "string", **schema}}


def _out(description: str, **schema) -> dict:
    """An OpenAPI response header."""
    return {"description": description, "schema": {"type": "string", **schema}}


_TUS_RESUMABLE = _header("Tus-Resumable", "The protocol version: 1.0.0.", True, enum=[TUS_VERSION])
_INT = {"pattern": r"^\d+$"}
_ANSWER = {"Tus-Resumable": _out("1.0.0")}
_EXPIRES = {"Upload-Expires": _out("When the incomplete upload expires (an HTTP date).")}
_OFFSET = {"Upload-Offset": _out("Bytes received so far.", **_INT)}
OPENAPI = {
    "create": {"parameters": [
        _TUS_RESUMABLE,
        _header("Upload-Length", "The recording's size in bytes (at least 1).", True,
                pattern=r"^[1-9][0-9]*$"),
        _header("Upload-Metadata", "Comma-separated `key base64(value)` pairs; `session_id` "
                "is required, `filename` optional.", True)],
        "responses": {"201": {"description": "Created.", "headers": {
            **_ANSWER, **_OFFSET, **_EXPIRES,
            "Location": _out("The upload's URL, for HEAD, PATCH and DELETE.")}}}},
    "head": {"parameters": [_TUS_RESUMABLE], "responses": {"200": {
        "description": "Where the upload is.", "headers": {
            **_ANSWER, **_OFFSET,
            "Upload-Length": _out("The recording's size in bytes.", **_INT)}}}},
    "patch": {"parameters": [
        _TUS_RESUMABLE,
        _header("Upload-Offset", "Where this chunk starts: the offset HEAD answered.", True,
                **_INT),
        _header("Content-Type", "application/offset+octet-stream", True,
                enum=["application/offset+octet-stream"]),
        _header("Upload-Checksum", "`<algorithm> base64(digest)` of this chunk (sha1, sha256 "
                "or md5); a mismatch answers 460 and discards the chunk.")],
        "requestBody": {"required": True, "content": {
            "application/offset+octet-stream": {"schema": {"type": "string",
                                                           "format": "binary"}}}},
        "responses": {"204": {"description": "The chunk is stored.", "headers": {
            **_ANSWER, **_OFFSET, **_EXPIRES}}}},
    "delete": {"parameters": [_TUS_RESUMABLE], "responses": {"204": {
        "description": "Dropped.", "headers": _ANSWER}}},
    "options": {"responses": {"204": {"description": "The server's capabilities.", "headers": {
        **_ANSWER, "Tus-Version": _out("1.0.0"),
        "Tus-Extension": _out(EXTENSIONS),
        "Tus-Max-Size": _out("The largest upload in bytes.", **_INT),
        "Tus-Checksum-Algorithm": _out(",".join(CHECKSUMS))}}}},
}


def _tus_headers(**extra: str) -> dict[str, str]:
    return {"Tus-Resumable": TUS_VERSION, "Cache-Control": "no-store", **extra}


def _require_tus(request: Request) -> None:
    if request.headers.get("tus-resumable") != TUS_VERSION:
        raise HTTPException(status.HTTP_412_PRECONDITION_FAILED,
                            f"Tus-Resumable must be {TUS_VERSION}",
                            headers={"Tus-Version": TUS_VERSION})


def _metadata(header: str | None) -> dict[str, str]:
    meta = {}
    for pair in filter(None, (p.strip() for p in (header or "").split(","))):
        name, _, value = pair.partition(" ")
        try:
            meta[name] = base64.b64decode(value, validate=True).decode() if value else ""
        except (binascii.Error, UnicodeDecodeError):
            raise HTTPException(status.HTTP_400_BAD_REQUEST,
                                f"Upload-Metadata value of {name!r} is not base64 text") from None
        if "\x00" in name + meta[name]:
            raise HTTPException(status.HTTP_400_BAD_REQUEST,
                                f"Upload-Metadata {name!r} must not contain NUL characters")
    return meta


def _part(settings, upload_id: str) -> Path:
    return spool_dir(settings) / f"{upload_id}.part"


def _expires(upload: Upload, settings) -> datetime:
    return upload.created_at + timedelta(hours=settings.upload_expiry_h)


def _expires_header(upload: Upload, settings) -> dict[str, str]:
    return {"Upload-Expires": http_date(_expires(upload, settings))}


def http_date(when: datetime) -> str:
    """``when`` as an HTTP date (RFC 9110: ``Sun, 06 Nov 1994 08:49:37 GMT``), whatever its
    zone object (naive: taken as UTC)."""
    aware = when if when.tzinfo is not None else when.replace(tzinfo=UTC)
    return format_datetime(aware.astimezone(UTC), usegmt=True)


def _load(db, upload_id: str, settings, tenant_id: str) -> Upload:
    upload = db.scalar(select(Upload).where(Upload.id == upload_id,
                                            Upload.tenant_id == tenant_id))
    if upload is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no upload {upload_id!r}",
                            headers=_tus_headers())
    if upload.completed_at is None and _expires(upload, settings) < utcnow():
        raise HTTPException(status.HTTP_410_GONE, "the upload expired; start a new one",
                            headers=_tus_headers())
    return upload


def _purge_expired(db, settings) -> None:
    """Drop incomplete uploads older than ``upload_expiry_h`` and their partial files, and
    partial files of that age without an upload (their tenant was purged elsewhere)."""
    cutoff = utcnow() - timedelta(hours=settings.upload_expiry_h)
    for upload in db.scalars(select(Upload).where(Upload.completed_at.is_(None),
                                                  Upload.created_at < cutoff)):
        _part(settings, upload.id).unlink(missing_ok=True)
        db.delete(upload)
    for part in spool_dir(settings).glob("*.part"):
        old = part.stat().st_mtime < cutoff.timestamp()
        if old and db.get(Upload, part.stem) is None:
            part.unlink(missing_ok=True)


@router.options("/", status_code=204, summary="tus: the server's capabilities.",
                openapi_extra=OPENAPI["options"])
@router.options("/{upload_id}", status_code=204, include_in_schema=False)
def options(settings: SettingsDep) -> Response:
    return Response(status_code=204, headers=_tus_headers(
        **{"Tus-Version": TUS_VERSION, "Tus-Extension": EXTENSIONS,
           "Tus-Max-Size": str(settings.max_upload_mb << 20),
           "Tus-Checksum-Algorithm": ",".join(CHECKSUMS)}))


@router.post("/", status_code=201, summary="tus creation: start an upload.",
             responses={409: {"model": ErrorPublic}, 413: {"model": ErrorPublic}},
             openapi_extra=OPENAPI["create"])
def create_upload(request: Request, db: DbDep, settings: SettingsDep, key: UploadKey) -> Response:
    _require_tus(request)
    try:
        length = int(request.headers["upload-length"])
        if length < 1:
            raise ValueError
    except (KeyError, ValueError):
        raise HTTPException(status.HTTP_400_BAD_REQUEST,
                            "Upload-Length must be a positive integer") from None
    if length > settings.max_upload_mb << 20:
        raise HTTPException(status.HTTP_413_CONTENT_TOO_LARGE,
                            f"the recording is larger than {settings.max_upload_mb} MiB")
    meta = _metadata(request.headers.get("upload-metadata"))
    if "session_id" not in meta:
        raise HTTPException(status.HTTP_400_BAD_REQUEST,
                            "Upload-Metadata must name the scan session (session_id)")
    session = load_session(db, meta["session_id"], key.tenant_id)
    check_open(session)
    _purge_expired(db, settings)
    upload = Upload(session_id=session.id, tenant_id=session.tenant_id, length=length, offset=0,
                    meta=meta, created_at=utcnow())
    db.add(upload)
    db.commit()
    _part(settings, upload.id).touch()
    return Response(status_code=201, headers=_tus_headers(
        Location=f"/v1/uploads/{upload.id}", **{"Upload-Offset": "0"},
        **_expires_header(upload, settings)))


@router.head("/{upload_id}", summary="tus: how many bytes have arrived.",
             openapi_extra=OPENAPI["head"])
def head_upload(upload_id: IdPath, request: Request, db: DbDep, settings: SettingsDep,
                key: UploadKey) -> Response:
    _require_tus(request)
    upload = _load(db, upload_id, settings, key.tenant_id)
    return Response(status_code=200, headers=_tus_headers(
        **{"Upload-Offset": str(upload.offset), "Upload-Length": str(upload.length)}))


def _checksum(header: str | None):
    if not header:
        return None, None
    algo, _, digest = header.partition(" ")
    if algo not in CHECKSUMS:
        raise HTTPException(status.HTTP_400_BAD_REQUEST,
                            f"unsupported checksum algorithm {algo!r} (use {', '.join(CHECKSUMS)})")
    try:
        return hashlib.new(algo), base64.b64decode(digest, validate=True)
    except binascii.Error:
        raise HTTPException(status.HTTP_400_BAD_REQUEST,
                            "Upload-Checksum digest is not base64") from None


@router.patch("/{upload_id}", status_code=204, summary="tus: append bytes at Upload-Offset.",
              responses={409: {"model": ErrorPublic}, 415: {"model": ErrorPublic},
                         422: {"model": ErrorPublic}, 423: {"model": ErrorPublic},
                         460: {"model": ErrorPublic}},
              openapi_extra=OPENAPI["patch"])
async def patch_upload(upload_id: IdPath, request: Request, db: DbDep, settings: SettingsDep,
                       store: StorageDep, key: UploadKey) -> Response:
    _require_tus(request)
    if request.headers.get("content-type") != "application/offset+octet-stream":
        raise HTTPException(status.HTTP_415_UNSUPPORTED_MEDIA_TYPE,
                            "Content-Type must be application/offset+octet-stream")
    upload = await run_in_threadpool(_load, db, upload_id, settings, key.tenant_id)
    try:
        offset = int(request.headers["upload-offset"])
    except (KeyError, ValueError):
        raise HTTPException(status.HTTP_400_BAD_REQUEST, "Upload-Offset must be an integer") \
            from None
    hasher, expected = _checksum(request.headers.get("upload-checksum"))
    path = _part(settings, upload.id)
    if upload.completed_at is not None or not path.exists():
        raise HTTPException(status.HTTP_409_CONFLICT, "the upload is complete or was terminated")
    with path.open("r+b") as f:
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise HTTPException(status.HTTP_423_LOCKED,
                                "another request is writing to this upload") from None
        on_disk = f.seek(0, 2)
        if offset != upload.offset or on_disk < offset:
            raise HTTPException(status.HTTP_409_CONFLICT, f"Upload-Offset is {offset}, the "
                                f"upload is at {upload.offset}", headers=_tus_headers())
        f.seek(offset)
        f.truncate()
        end, cut_off = offset, False
        try:
            async for chunk in request.stream():
                if end + len(chunk) > upload.length:
                    f.truncate(offset)
                    raise HTTPException(status.HTTP_400_BAD_REQUEST,
                                        "the body runs past Upload-Length; chunk discarded")
                f.write(chunk)
                end += len(chunk)
                if hasher:
                    hasher.update(chunk)
        except ClientDisconnect:
            cut_off = True
        if hasher and (cut_off or hasher.digest() != expected):
            f.truncate(offset)
            end = offset
            if not cut_off:
                raise HTTPException(CHECKSUM_MISMATCH, "Upload-Checksum does not match the "
                                    "chunk; chunk discarded", headers=_tus_headers())
        f.flush()
    upload.offset = end
    if end == upload.length:
        await run_in_threadpool(_complete, db, store, upload, path, key)
    else:
        await run_in_threadpool(db.commit)
    expiry = _expires_header(upload, settings) if end < upload.length else {}
    return Response(status_code=204, headers=_tus_headers(**{"Upload-Offset": str(end)},
                                                          **expiry))


def _complete(db, store, upload: Upload, path: Path, key: ApiKey) -> None:
    """Make the finished upload the session's recording, or refuse it and drop it.

    When storage fails the partial file is kept: an empty PATCH at the end tries again."""
    session = load_session(db, upload.session_id, upload.tenant_id)
    try:
        if session.state == "finalised":
            raise HTTPException(status.HTTP_409_CONFLICT, "the session was finalised meanwhile; "
                                "the upload is dropped")
        store_recording(store, session, path)
    except (HTTPException, RecordingError) as exc:
        upload.completed_at = utcnow()
        if isinstance(exc, RecordingError):
            session.error = str(exc)
        db.commit()
        path.unlink(missing_ok=True)
        if isinstance(exc, HTTPException):
            raise
        raise HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT,
                            f"{exc}; the upload is dropped") from None
    upload.completed_at = utcnow()
    audit.record(db, session.tenant_id, key, "recording.upload", "session", session.id,
                 bytes=session.recording_bytes, upload_id=upload.id)
    db.commit()
    path.unlink(missing_ok=True)


@router.delete("/{upload_id}", status_code=204, summary="tus termination: drop an upload.",
               openapi_extra=OPENAPI["delete"])
def delete_upload(upload_id: IdPath, request: Request, db: DbDep, settings: SettingsDep,
                  key: UploadKey) -> Response:
    _require_tus(request)
    upload = _load(db, upload_id, settings, key.tenant_id)
    _part(settings, upload.id).unlink(missing_ok=True)
    db.delete(upload)
    db.commit()
    return Response(status_code=204, headers=_tus_headers())
