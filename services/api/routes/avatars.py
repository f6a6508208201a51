"""``/v1/avatars``: metadata, measurements and downloads (GLB, OBJ zip, PLY).

Downloads come from object storage: a short-lived presigned redirect (S3) or the file streamed
(local folder). The default GLB is made by the export stage; other formats and export options
are made on first request from the job's work folder and kept under a key derived from them.
"""

from __future__ import annotations

import hashlib
import json
import tempfile
from pathlib import Path
from typing import Annotated, Any

from fastapi import APIRouter, HTTPException, Query, status
from fastapi.responses import FileResponse, RedirectResponse, Response
from pydantic import BaseModel, Field

from services.api.deps import DbDep, DownloadKey, SettingsDep, StorageDep
from services.api.schemas import AvatarPublic, ErrorPublic
from services.models import Avatar
from services.storage import LocalStore
from services.worker.workdir import download_prefix

router = APIRouter(prefix="/v1/avatars", tags=["avatars"],
                   responses={401: {"model": ErrorPublic}, 403: {"model": ErrorPublic},
                              404: {"model": ErrorPublic}, 429: {"model": ErrorPublic}})

#: URL suffix -> (export format, media type).
FORMATS = {"glb": ("glb", "model/gltf-binary"), "obj.zip": ("obj", "application/zip"),
           "ply": ("ply", "application/octet-stream")}


class ExportOptions(BaseModel):
    """Export options, as query parameters; all absent: the avatar as the export stage made it."""

    lod: Annotated[int | None, Field(ge=1, le=2, description="Level of detail: 1 fine, 2 "
                                     "coarse.")] = None
    texture_size: Annotated[int | None, Field(ge=16, le=8192, description="Texture side in "
                                              "pixels: 512, 1024 or 2048 (default: as fitted).")] \
        = None
    pose: Annotated[str | None, Field(pattern=r"^(a-pose|t-pose|\d+)$",
                                      description="a-pose, t-pose or a frame index.")] = None
    animation: bool | None = Field(None, description="Include the recorded motion (GLB).")

    def export_kwargs(self) -> dict[str, Any]:
        kw = self.model_dump(exclude_none=True)
        if "pose" in kw and kw["pose"].isdigit():
            kw["pose"] = int(kw["pose"])
        return kw


def load_avatar(db, avatar_id: str) -> Avatar:
    avatar = db.get(Avatar, avatar_id)
    if avatar is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no avatar {avatar_id!r}")
    return avatar


def _public(avatar: Avatar) -> AvatarPublic:
    return AvatarPublic(id=avatar.id, job_id=avatar.job_id, session_id=avatar.session_id,
                        created_at=avatar.created_at, measurements=avatar.measurements,
                        downloads={**{s: f"/v1/avatars/{avatar.id}.{s}" for s in FORMATS},
                                   "poses": f"/v1/avatars/{avatar.id}/poses"})


def _export(store, avatar: Avatar, fmt: str, kwargs: dict[str, Any], key: str) -> None:
    from delta_core import pipeline

    with tempfile.TemporaryDirectory(prefix="delta-export-") as tmp:
        work = Path(tmp) / "work"
        download_prefix(store, avatar.work_prefix, work)
        out = Path(tmp) / "out"
        out.write_bytes(pipeline.export_avatar(work, fmt, **kwargs))
        with out.open("rb") as f:
            store.put_file(key, f)


def _download(avatar_id: str, suffix: str, options: ExportOptions,
              db, store, settings) -> Response:
    avatar = load_avatar(db, avatar_id)
    fmt, media_type = FORMATS[suffix]
    kwargs = options.export_kwargs()
    if suffix == "glb" and not kwargs:
        key = avatar.glb_key
    else:
        digest = hashlib.sha256(json.dumps([fmt, kwargs], sort_keys=True).encode()).hexdigest()
        key = f"{avatar.work_prefix}/exports/{digest[:16]}.{suffix}"
        if not store.exists(key):
            _export(store, avatar, fmt, kwargs, key)
    return _send(store, key, media_type, f"avatar-{avatar.id}.{suffix}", settings)


def _send(store, key: str, media_type: str, filename: str, settings) -> Response:
    """Stream ``key`` from a local store; redirect to a short-lived presigned URL on S3."""
    if isinstance(store, LocalStore):
        return FileResponse(store.path(key), media_type=media_type, filename=filename)
    return RedirectResponse(store.presign(key, settings.download_ttl_s), status_code=307)


def _format_route(suffix: str):
    def download(avatar_id: str, options: Annotated[ExportOptions, Query()],
                 db: DbDep, store: StorageDep, settings: SettingsDep, _: DownloadKey) -> Response:
        return _download(avatar_id, suffix, options, db, store, settings)

    router.add_api_route(
        f"/{{avatar_id}}.{suffix}", download, methods=["GET"], response_class=Response,
        summary=f"Download the avatar as {suffix.upper()}.",
        description="Streamed from a local store; a 307 redirect to a short-lived presigned "
        "URL from S3.", responses={200: {"content": {FORMATS[suffix][1]: {}}},
                                   307: {"description": "presigned storage URL"},
                                   422: {"model": ErrorPublic}})


for _suffix in FORMATS:
    _format_route(_suffix)


@router.get("/{avatar_id}", summary="An avatar's metadata and download links.")
def get_avatar(avatar_id: str, db: DbDep, _: DownloadKey) -> AvatarPublic:
    return _public(load_avatar(db, avatar_id))


@router.get("/{avatar_id}/measurements", summary="Body measurements of the avatar (metres).")
def get_measurements(avatar_id: str, db: DbDep, _: DownloadKey) -> dict[str, Any]:
    return load_avatar(db, avatar_id).measurements


@router.get("/{avatar_id}/poses", summary="Per-frame poses: joints in depth-camera "
            "coordinates (metres) and pose parameters.", response_class=Response,
            responses={200: {"content": {"application/json": {}}}})
def get_poses(avatar_id: str, db: DbDep, store: StorageDep, settings: SettingsDep,
              _: DownloadKey) -> Response:
    avatar = load_avatar(db, avatar_id)
    key = f"{avatar.work_prefix}/avatar/poses.json"
    if not store.exists(key):
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"avatar {avatar_id!r} has no poses")
    return _send(store, key, "application/json", f"poses-{avatar.id}.json", settings)
