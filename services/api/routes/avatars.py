"""``/v1/avatars``: metadata, measurements and downloads (GLB, OBJ zip, PLY).

Downloads come from object storage: a short-lived presigned redirect (S3) or the file streamed
(local folder). The default GLB is made by the export stage; other formats and export options
are made by a worker on the ``export`` queue, once per option set, and kept under a key derived
from it (``services.exports``): the gateway answers 202 with ``Location`` to poll until it is
there, then redirects. Having one made needs the upload or admin scope; one already made is
there for any key that downloads.

An avatar is published stage by stage while its job runs (``services.jobs``: ``stage_avatars``):
every download and the measurements and poses serve the best stage published so far, or with
``?stage=`` an earlier one by name; the response's ``Delta-Avatar-Stage`` says which, and its
``ETag`` changes when a better stage lands.
Only the caller's tenant's avatars exist here; a tenant whose ``anonymise_faces`` is on gets
faces blurred unless a request sets ``anonymise_face=false``. Every download is audited.
"""

from __future__ import annotations

import contextlib
import hashlib
from typing import Annotated, Any, Literal

from fastapi import APIRouter, HTTPException, Query, Request, Response, status
from fastapi.responses import FileResponse, JSONResponse, RedirectResponse
from pydantic import BaseModel, Field
from sqlalchemy import select

from services import audit, exports, jobs
from services.api.deps import (
    AdminKey,
    CeleryDep,
    DbDep,
    DownloadKey,
    SettingsDep,
    StorageDep,
)
from services.api.schemas import (
    AvatarPublic,
    ErrorPublic,
    IdPath,
    MeasurementsPublic,
    PosesPublic,
    Stage,
)
from services.deletion import delete_avatar as delete_avatar_data
from services.errors import Conflict, NotFound, Unavailable
from services.models import ApiKey, Avatar, Tenant
from services.queue import send_export
from services.storage import ObjectStore

router = APIRouter(prefix="/v1/avatars", tags=["avatars"],
                   responses={401: {"model": ErrorPublic}, 403: {"model": ErrorPublic},
                              404: {"model": ErrorPublic}, 429: {"model": ErrorPublic}})

#: URL suffix -> (export format, media type).
FORMATS = {"glb": ("glb", "model/gltf-binary"), "obj.zip": ("obj", "application/zip"),
           "ply": ("ply", "application/octet-stream"), "vrm": ("vrm", "model/gltf-binary")}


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
    subdivisions: Annotated[int | None, Field(ge=0, le=2, description="1 or 2: the fine mesh "
                                              "subdivided (4x or 16x the triangles) with the "
                                              "displacement map baked in, instead of the "
                                              "normal map (needs stage 3).")] = None
    anonymise_face: bool | None = Field(
        None, description="Blur the face region of the texture and use the mean face shape "
        "(default: the tenant's anonymise_faces setting).")
    in_place: bool | None = Field(None, description="With animation: the root keeps its "
                                  "place on the floor (no horizontal root motion).")
    rig: Literal["mixamo", "unity", "unreal", "vrm"] | None = Field(
        None, description="Name the joints after a retarget preset (GLB).")
    compression: Literal["none", "quantize", "draco", "meshopt"] | None = Field(
        None, description="Vertex encoding (GLB): quantize (KHR_mesh_quantization), draco "
        "(KHR_draco_mesh_compression) or meshopt (EXT_meshopt_compression).")
    texture_format: Literal["png", "jpeg", "webp", "ktx2"] | None = Field(
        None, description="Texture encoding (GLB); webp uses EXT_texture_webp, ktx2 "
        "KHR_texture_basisu.")
    preset: Literal["web"] | None = Field(
        None, description="web: meshopt, KTX2, 1024-pixel textures (options given "
        "explicitly win).")

    vrm_name: Annotated[str | None, Field(min_length=1, max_length=200, description="VRM: the "
                                          "avatar's name (default: Delta avatar).")] = None
    vrm_authors: Annotated[str | None, Field(min_length=1, max_length=500, description="VRM: "
                                             "comma-separated authors (default: Delta).")] = None
    vrm_license_url: Annotated[str | None, Field(max_length=2000, description="VRM: the "
                                                 "licence URL (default: the VRM Public "
                                                 "License 1.0).")] = None
    vrm_avatar_permission: Literal["onlyAuthor", "onlySeparatelyLicensedPerson",
                                   "everyone"] | None = Field(
        None, description="VRM: who may use the avatar (default onlyAuthor).")
    vrm_commercial_usage: Literal["personalNonProfit", "personalProfit", "corporation"] | None \
        = Field(None, description="VRM: commercial use allowed (default personalNonProfit).")
    vrm_credit_notation: Literal["required", "unnecessary"] | None = Field(
        None, description="VRM: credit the authors (default required).")
    vrm_allow_redistribution: bool | None = Field(
        None, description="VRM: others may redistribute the file (default false).")
    vrm_modification: Literal["prohibited", "allowModification",
                              "allowModificationRedistribution"] | None = Field(
        None, description="VRM: others may modify it (default prohibited).")

    def export_kwargs(self, anonymise_default: bool = False) -> dict[str, Any]:
        """Options for ``export_avatar``; ``anonymise_face`` only when it is on; the VRM
        meta fields as ``vrm_meta``."""
        kw = self.model_dump(exclude_none=True)
        meta = {k[len("vrm_"):]: kw.pop(k) for k in list(kw) if k.startswith("vrm_")}
        if meta:
            kw["vrm_meta"] = meta
        if kw.pop("anonymise_face", anonymise_default):
            kw["anonymise_face"] = True
        if "pose" in kw and kw["pose"].isdigit():
            kw["pose"] = int(kw["pose"])
        return kw


def load_avatar(db, avatar_id: str, tenant_id: str) -> Avatar:
    """The avatar of ``tenant_id``; 404 when missing or another tenant's (the same answer)."""
    avatar = db.scalar(select(Avatar).where(Avatar.id == avatar_id,
                                            Avatar.tenant_id == tenant_id))
    if avatar is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no avatar {avatar_id!r}")
    return avatar


#: ``?stage=``: an earlier stage's avatar by name instead of the best so far.
StageQuery = Annotated[Stage | None, Query(
    description="The avatar of this stage (stage1, stage2, stage3) instead of the best one "
    "published so far; 404 naming the published stages when it has none.")]


def stage_avatar(avatar: Avatar, stage: str | None = None) -> jobs.StageAvatar:
    """The avatar's published avatar of ``stage`` (None: the best so far); 404 naming the
    published stages when there is none. A row without the statistics of its stages is its
    GLB alone."""
    published = jobs.stage_avatars(avatar.stats or {}, avatar.work_prefix)
    if not published:
        published = {"stage1": jobs.StageAvatar(
            "stage1", avatar.glb_key, f"{avatar.work_prefix}/avatar/poses.json",
            avatar.measurements or {}, None)}
    try:
        return jobs.choose_avatar(published, stage)
    except NotFound as exc:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"avatar {avatar.id!r} has {exc}") \
            from None


def avatar_notes(stats: dict, stage: str) -> dict:
    """``textured`` and ``warnings`` of the avatar of ``stage`` from the job's statistics
    (``{stage: stats}``): the warnings of that stage and the ones before it, once each (a
    marginal fit, other people, no usable background shot, no colour); textured unless it is
    stage 1's or stage 2 made no texture (a recording without colour)."""
    done = jobs.RECONSTRUCTION[:jobs.RECONSTRUCTION.index(stage) + 1]
    warnings = dict.fromkeys(w for s in done for w in (stats.get(s) or {}).get("warnings") or []
                             if isinstance(w, str))
    textured = stage != "stage1" and (stats.get("stage2") or {}).get("textured") is not False
    return {"textured": textured, "warnings": list(warnings)}


def _public(avatar: Avatar) -> AvatarPublic:
    best = stage_avatar(avatar)
    stages = list(jobs.stage_avatars(avatar.stats or {}, avatar.work_prefix)) or [best.stage]
    quality = best.quality
    return AvatarPublic(id=avatar.id, job_id=avatar.job_id, session_id=avatar.session_id,
                        created_at=avatar.created_at, measurements=best.measurements,
                        quality=quality, stage=best.stage, stages=stages,
                        **avatar_notes(avatar.stats or {}, best.stage),
                        downloads={**{s: f"/v1/avatars/{avatar.id}.{s}" for s in FORMATS},
                                   "poses": f"/v1/avatars/{avatar.id}/poses",
                                   **({"coverage": f"/v1/avatars/{avatar.id}/coverage.png"}
                                      if quality else {})})


#: Scopes that may have an export made (any key that downloads gets one already made).
MAKE_EXPORT_SCOPES = frozenset({"upload", "admin"})
#: Seconds a client polling an export being made is asked to wait.
EXPORT_POLL_S = 2


def _export_pending(db, store: ObjectStore, celery, avatar: Avatar, fmt: str,
                    kwargs: dict[str, Any], key: str, caller: ApiKey,
                    request: Request) -> Response:
    """The export ``key`` is not in storage: its reason when it cannot be made (400); else,
    for a key that may have it made, sent to a worker once (``services.exports``) and 202
    with ``Location`` to poll; 403 for a read-only key."""
    mark = exports.marker(store, key)
    if mark and mark.get("error"):
        raise HTTPException(status.HTTP_400_BAD_REQUEST, mark["error"])
    if not exports.in_progress(mark):
        if not caller.scope_set & MAKE_EXPORT_SCOPES:
            raise HTTPException(status.HTTP_403_FORBIDDEN,
                                "this export (format and options) is not made yet; a key "
                                "with the upload scope as well as read (or admin) has it "
                                "made, then any key that downloads gets it")
        exports.mark_requested(store, key)
        try:
            send_export(celery, avatar.id, fmt, kwargs, key)
        except Unavailable:
            exports.clear(store, key)
            raise
        audit.record(db, caller.tenant_id, caller, "avatar.export", "avatar", avatar.id,
                     format=fmt, **kwargs)
        db.commit()
    location = request.url.path + (f"?{request.url.query}" if request.url.query else "")
    return JSONResponse({"detail": "the export is being made; GET the Location again in a "
                         "few seconds", "location": location},
                        status_code=status.HTTP_202_ACCEPTED,
                        headers={"Location": location, "Retry-After": str(EXPORT_POLL_S)})


def _download(avatar_id: str, suffix: str, options: ExportOptions, stage: str | None,
              db, store, settings, celery, caller: ApiKey, request: Request) -> Response:
    avatar = load_avatar(db, avatar_id, caller.tenant_id)
    chosen = stage_avatar(avatar, stage)
    fmt, media_type = FORMATS[suffix]
    tenant = db.get(Tenant, caller.tenant_id)
    kwargs = options.export_kwargs(anonymise_default=bool(tenant and tenant.anonymise_faces))
    if suffix == "glb" and not kwargs:
        key = chosen.glb_key
    else:
        key = exports.export_key(avatar.work_prefix, fmt, suffix, kwargs, chosen.stage)
        if not store.exists(key):
            return _export_pending(db, store, celery, avatar, fmt,
                                   {**kwargs, "stage": chosen.stage}, key, caller, request)
    _audited(db, caller, avatar, suffix, stage=chosen.stage, **kwargs)
    return _send(store, key, media_type, f"avatar-{avatar.id}.{suffix}", settings,
                 chosen.stage)


def _audited(db, caller: ApiKey, avatar: Avatar, what: str, **options: Any) -> None:
    audit.record(db, caller.tenant_id, caller, "avatar.download", "avatar", avatar.id,
                 format=what, **options)
    db.commit()


def _send(store: ObjectStore, key: str, media_type: str, filename: str, settings,
          stage: str | None = None) -> Response:
    """Redirect to a short-lived presigned URL where the store makes them (S3); else stream
    the file (a local folder). With the ``stage`` it comes from: ``Delta-Avatar-Stage``, and
    an ``ETag`` of the stage and the stored object's version (a better stage: another)."""
    headers = {}
    if stage is not None:
        headers[STAGE_HEADER] = stage
        version = hashlib.sha256(f"{key}|{store.version(key)}".encode()).hexdigest()[:20]
        headers["ETag"] = f'"{stage}-{version}"'
    url = store.presign(key, settings.download_ttl_s)
    if url is not None:
        return RedirectResponse(url, status_code=307, headers=headers)
    return FileResponse(store.local_path(key), media_type=media_type, filename=filename,
                        headers=headers)


#: The response header naming the stage a download comes from.
STAGE_HEADER = "Delta-Avatar-Stage"


def _format_route(suffix: str):
    def download(avatar_id: IdPath, options: Annotated[ExportOptions, Query()],
                 request: Request, db: DbDep, store: StorageDep, settings: SettingsDep,
                 celery: CeleryDep, caller: DownloadKey, stage: StageQuery = None) -> Response:
        return _download(avatar_id, suffix, options, stage, db, store, settings, celery,
                         caller, request)

    router.add_api_route(
        f"/{{avatar_id}}.{suffix}", download, methods=["GET"], response_class=Response,
        summary=f"Download the avatar as {suffix.upper()}.",
        description="The best avatar published so far (the job publishes one after each "
        "stage), or `stage`'s; `Delta-Avatar-Stage` names it and the `ETag` changes when a "
        "better stage lands. "
        "Streamed from a local store; a 307 redirect to a short-lived presigned "
        "URL from S3. Another format or any export option: made once per option set by a "
        "worker and kept; until it is there the answer is 202 with `Location` (this URL) "
        "and `Retry-After` to poll. Having one made needs a key with the upload or admin "
        "scope (403 for a read key); one already made is there for any key that downloads.",
        responses={200: {"content": {FORMATS[suffix][1]: {}}},
                   202: {"description": "the export is being made: poll `Location`"},
                   307: {"description": "presigned storage URL"},
                   400: {"model": ErrorPublic}, 422: {"model": ErrorPublic},
                   503: {"model": ErrorPublic}})


for _suffix in FORMATS:
    _format_route(_suffix)


@router.get("/{avatar_id:stem}", summary="An avatar's metadata and download links.")
def get_avatar(avatar_id: IdPath, db: DbDep, caller: DownloadKey) -> AvatarPublic:
    return _public(load_avatar(db, avatar_id, caller.tenant_id))


@router.delete("/{avatar_id:stem}", status_code=204,
               summary="Delete an avatar and its files.",
               description="Removes the avatar's files, exports and its job's work folder "
               "(the fitted body) from storage, then its row; answers when that is done. A "
               "job still running (an avatar is published after each stage) is cancelled "
               "first. The session and its recording stay (DELETE the session to remove "
               "those).")
def delete_avatar(avatar_id: IdPath, db: DbDep, store: StorageDep, caller: AdminKey) -> Response:
    avatar = load_avatar(db, avatar_id, caller.tenant_id)
    with contextlib.suppress(Conflict):  # Conflict: final already
        jobs.cancel_job(db, avatar.job_id, caller.tenant_id)  # its later stages would fail
    delete_avatar_data(db, store, avatar, caller)
    db.commit()
    return Response(status_code=204)


@router.get("/{avatar_id}/measurements", summary="Body measurements of the avatar (metres).",
            description="Of the best avatar published so far, or of `stage`'s: each with its "
            "unit, its definition by ISO 8559-1 / ISO 7250-1, its landmarks and, when the "
            "avatar has a quality estimate, its uncertainty.")
def get_measurements(avatar_id: IdPath, db: DbDep, caller: DownloadKey,
                     stage: StageQuery = None) -> MeasurementsPublic:
    chosen = stage_avatar(load_avatar(db, avatar_id, caller.tenant_id), stage)
    return MeasurementsPublic.of(avatar_id, chosen.stage, chosen.measurements, chosen.quality)


@router.get("/{avatar_id}/poses", summary="Per-frame poses: joints in depth-camera "
            "coordinates (metres) and pose parameters.",
            description="Of the best avatar published so far, or of `stage`'s: streamed "
            "from a local store, a 307 redirect to a short-lived presigned URL from S3.",
            response_model=PosesPublic,
            responses={307: {"description": "presigned storage URL"}})
def get_poses(avatar_id: IdPath, db: DbDep, store: StorageDep, settings: SettingsDep,
              caller: DownloadKey, stage: StageQuery = None) -> Response:
    avatar = load_avatar(db, avatar_id, caller.tenant_id)
    chosen = stage_avatar(avatar, stage)
    key = chosen.poses_key
    if not store.exists(key):
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"avatar {avatar_id!r} has no poses")
    _audited(db, caller, avatar, "poses", stage=chosen.stage)
    return _send(store, key, "application/json", f"poses-{avatar.id}.json", settings,
                 chosen.stage)


@router.get("/{avatar_id}/coverage.png", summary="The coverage map: what the recording saw "
            "of the body, in the model's UV layout.", response_class=Response,
            description="An RGBA PNG over the avatar's texture layout: green where the body "
            "was seen well in enough frames, yellow where seen but not enough, red where never "
            "seen; transparent outside the UV charts (to lay over the texture).",
            responses={200: {"content": {"image/png": {}}}})
def get_coverage(avatar_id: IdPath, db: DbDep, store: StorageDep, settings: SettingsDep,
                 caller: DownloadKey) -> Response:
    avatar = load_avatar(db, avatar_id, caller.tenant_id)
    key = f"{avatar.work_prefix}/coverage.png"
    if not store.exists(key):
        raise HTTPException(status.HTTP_404_NOT_FOUND,
                            f"avatar {avatar_id!r} has no coverage map")
    _audited(db, caller, avatar, "coverage")
    return _send(store, key, "image/png", f"coverage-{avatar.id}.png", settings)
