"""Request (``*Create``) and response (``*Public``) bodies of the ``/v1`` API."""

from __future__ import annotations

import math
from datetime import datetime
from typing import Annotated, Any, Literal

from fastapi import Path
from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field, StrictBool
from starlette.convertors import StringConvertor, register_url_convertor

from services.api import examples
from services.jobs import plan_of
from services.models import Job
from services.tenants import MAX_RETENTION_DAYS

#: What an id in a path may be: generated ids are hex (``services.models.new_id``), tenant
#: ids slugs; anything else (a NUL, a slash, 2 kB of text) is refused before the database.
ID_PATTERN = r"^[A-Za-z0-9_-]{1,64}$"


def _no_nul(value: str) -> str:
    if "\x00" in value:
        raise ValueError("must not contain NUL characters")
    try:
        value.encode("utf-8")
    except UnicodeEncodeError:
        raise ValueError("must be valid Unicode text (no lone surrogates)") from None
    return value


#: A string of untrusted input stored or looked up in the database: no NUL characters
#: (PostgreSQL's text cannot hold them), no lone surrogates (no database encodes them).
Text = Annotated[str, AfterValidator(_no_nul)]


def _json_number(value: Any) -> Any:
    if isinstance(value, bool | str):  # pydantic's lax mode would read "30" and true as ints
        raise ValueError("must be a JSON number")
    return value


#: An integer of a JSON body: a JSON number without a fraction (30 or 30.0), not "30" or true.
#: (Bounds go before the validator: ``Annotated[int, Field(ge=1), BeforeValidator(...)]``, so
#: that the JSON schema states them.)
JsonNumber = BeforeValidator(_json_number)
#: A retention period in days.
RetentionDays = Annotated[int, Field(ge=1, le=MAX_RETENTION_DAYS), JsonNumber]
#: A boolean of a JSON body: true or false, not 0, 1 or "yes".
JsonBool = StrictBool
#: An id as a path parameter.
IdPath = Annotated[str, Path(pattern=ID_PATTERN, max_length=64,
                             description="An id (letters, digits, - and _).")]


class StemConvertor(StringConvertor):
    """A path segment without a dot: ``/v1/avatars/{avatar_id:stem}`` leaves
    ``/v1/avatars/<id>.glb`` to the download routes (so that DELETE there is 405, not a 422
    for an id with a dot)."""

    regex = "[^/.]+"


register_url_convertor("stem", StemConvertor())
#: Bounds of ``offset`` in listings (a database's signed 64-bit integer is the hard limit).
MAX_OFFSET = 2**31
#: A reconstruction stage a job may stop after (``services.tenants.STAGES``).
Stage = Literal["stage1", "stage2", "stage3"]


class SessionCreate(BaseModel):
    model_config = ConfigDict(extra="forbid",
                              json_schema_extra={"examples": [examples.SESSION_CREATE]})
    subject_sex: Literal["female", "male"] | None = Field(
        None, description="Body-model shape space; absent: taken from the recording.")
    label: Text | None = Field(None, max_length=200, description="Free text, e.g. a kiosk id.")


#: Where a scan session is.
SessionState = Literal["open", "uploaded", "finalised", "rejected"]


class SessionPublic(BaseModel):
    model_config = ConfigDict(from_attributes=True,
                              json_schema_extra={"examples": [examples.SESSION_PUBLIC]})
    id: str
    state: SessionState = Field(
        description="rejected: the stored recording failed validation and was deleted; "
        "upload another.")
    subject_sex: str | None
    label: str | None
    error: str | None = Field(None, description="Why the last recording uploaded was refused "
                              "or rejected; null once one is stored.")
    recording_bytes: int | None = Field(description="Size of the stored recording archive.")
    recording_deleted_at: datetime | None = Field(
        None, description="When the recording was deleted (retention or request).")
    created_at: datetime
    updated_at: datetime


class SessionList(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [examples.SESSION_LIST]})
    items: list[SessionPublic]
    total: int = Field(description="Sessions that match, on every page.")
    limit: int
    offset: int


class JobCreate(BaseModel):
    """How far the job of a finalised session goes; no body: the deployment's default."""

    model_config = ConfigDict(json_schema_extra={"examples": [examples.JOB_CREATE]}, extra="forbid")
    until: Stage | None = Field(
        None, description="The last reconstruction stage to run, then the export; absent or "
        "null: the deployment's default (DELTA_UNTIL_STAGE), capped at the tenant's "
        "max_stage. Beyond max_stage: 403.")


class StagePublic(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [examples.STAGE_PUBLIC]})
    state: Literal["running", "done", "failed", "cancelled"]
    progress: float = Field(ge=0, le=1)
    message: str = ""
    started_at: datetime | None = None
    finished_at: datetime | None = None
    seconds: float | None = Field(None, description="Wall time of the finished stage.")
    stats: dict[str, Any] = Field(default_factory=dict)


class JobPublic(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [examples.JOB_PUBLIC]})
    id: str
    session_id: str
    state: Literal["queued", "running", "succeeded", "failed", "cancelled"]
    plan: list[str] = Field(description="The stages this job runs, in order.")
    current_stage: str | None
    progress: float = Field(ge=0, le=1, description="Overall, stages weighted equally.")
    stages: dict[str, StagePublic]
    error: str | None
    attempts: int
    avatar_id: str | None
    created_at: datetime
    updated_at: datetime
    finished_at: datetime | None

    @classmethod
    def of(cls, job: Job) -> JobPublic:
        stages = {k: StagePublic(**{f: v for f, v in rec.items() if f in StagePublic.model_fields})
                  for k, rec in (job.stages or {}).items()}
        plan = plan_of(job)
        done = sum(1.0 if s.state == "done" else s.progress
                   for k, s in stages.items() if k in plan)
        return cls.model_validate({
            "id": job.id, "session_id": job.session_id, "state": job.state,
            "current_stage": job.current_stage, "progress": round(done / len(plan), 4),
            "plan": plan,
            "stages": stages, "error": job.error, "attempts": job.attempts,
            "avatar_id": job.avatar_id, "created_at": job.created_at,
            "updated_at": job.updated_at, "finished_at": job.finished_at})


class JobList(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [examples.JOB_LIST]})
    items: list[JobPublic]
    total: int
    limit: int
    offset: int


class MeasurementErrorPublic(BaseModel):
    """How far one measurement can be trusted."""

    typical_mm: float = Field(description="Expected absolute error (mm).")
    interval_90_mm: list[float] = Field(description="[-e, +e] (mm): the true value lies "
                                        "within the measured one +/- e nine times in ten.")
    coverage: float = Field(description="Share (0-1) of the regions it depends on that the "
                            "recording saw well.")
    regions: list[str]


class RegionQualityPublic(BaseModel):
    """What the recording saw of one body region."""

    covered: float = Field(description="Share of its area seen at a good angle in enough "
                           "frames.")
    seen: float = Field(description="Share of its area seen at all.")
    mean_frames: float = Field(description="Frames a point of it was seen in, on average.")
    confidence: float = Field(description="0-1: coverage, lowered by a loose fit.")


class QualityPublic(BaseModel):
    """The quality estimate of an avatar: expected errors, coverage per body region and
    whether to record again (see the docs, "How far to trust an avatar")."""

    model_config = ConfigDict(extra="allow")
    stage: str = Field(description="The stage it was estimated after.")
    rescan_advised: bool
    reasons: list[str] = Field(description="Why to record again, in words for the person "
                               "scanned; empty when there is no need.")
    measurements: dict[str, MeasurementErrorPublic]
    regions: dict[str, RegionQualityPublic]
    fit: dict[str, Any] = Field(description="Frames fitted and the fit's residuals.")
    arm_abduction_deg: float | None = Field(None, description="Median angle of the upper "
                                            "arms from the trunk.")


class MeasurementPublic(BaseModel):
    """One body measurement: its value, unit, what it is by the standard, the landmarks it is
    taken from and, when the avatar has a quality estimate, how far to trust it."""

    model_config = ConfigDict(json_schema_extra={"examples": [examples.MEASUREMENT_PUBLIC]})
    value: float | None = Field(description="In `unit`; null: it could not be taken on this "
                                "body.")
    unit: Literal["m"] = "m"
    standard: str | None = Field(description="The standard's clause, e.g. ISO 8559-1:2017 "
                                 "5.3.10 waist girth; null for a measurement without one.")
    definition: str | None = Field(description="How the value is taken, in words.")
    landmarks: list[str] = Field(description="The body landmarks it is taken from.")
    uncertainty: MeasurementErrorPublic | None = Field(
        None, description="The expected error, from the avatar's quality estimate; null when "
        "there is none.")


class MeasurementsPublic(BaseModel):
    """The body measurements of an avatar, after ISO 8559-1 and ISO 7250-1, on its rest-pose
    mesh (see the docs, "Measurements")."""

    model_config = ConfigDict(json_schema_extra={"examples": [examples.MEASUREMENTS_PUBLIC]})
    avatar_id: str
    stage: Stage = Field(description="The stage whose avatar was measured.")
    unit: Literal["m"] = "m"
    method: str = Field(description="How the values are taken, in one line.")
    measurements: dict[str, MeasurementPublic]
    values: dict[str, float | None] = Field(description="The values alone (metres), by name.")

    @classmethod
    def of(cls, avatar_id: str, stage: str, values: dict[str, Any],
           quality: dict[str, Any] | None) -> MeasurementsPublic:
        """The document of measured ``values`` (metres), with each one's uncertainty from
        ``quality`` (the stage's quality estimate) where it has one."""
        from delta_core.export.measurement_defs import measurement_report

        known = {k: float(v) for k, v in values.items() if isinstance(v, int | float)}
        report = measurement_report(known)
        errors = (quality or {}).get("measurements") or {}
        items = {name: {**entry, "uncertainty": errors.get(name),  # as measured, unrounded
                        "value": None if math.isnan(known[name]) else known[name]}
                 for name, entry in report["measurements"].items()}
        return cls.model_validate({
            "avatar_id": avatar_id, "stage": stage, "unit": report["unit"],
            "method": report["method"], "measurements": items,
            "values": {k: entry["value"] for k, entry in items.items()}})


class JointPosePublic(BaseModel):
    """One frame of the fitted motion."""

    index: int = Field(description="The recording's frame index.")
    t_ms: float = Field(description="Its time in the recording (ms).")
    joints: dict[str, list[float]] = Field(description="Named joints (pelvis, left_knee, ...): "
                                           "[x, y, z] in metres, depth-camera frame.")
    joints_m: list[list[float]] = Field(description="Every joint of the model, in the order "
                                        "of `joint_names`: [x, y, z] in metres.")
    theta: list[float] = Field(description="The pose parameters (axis-angle, radians).")
    trans_m: list[float] = Field(description="The root translation [x, y, z] (metres).")
    confidence: list[float] | None = Field(
        None, description="Per joint (`joint_names` order), stage 1's share of its limb's "
        "vertices facing the camera that were seen in this frame; absent where it was not "
        "estimated.")


class PosesPublic(BaseModel):
    """``poses.json``: the fitted pose of every frame, in the depth camera's frame."""

    model_config = ConfigDict(extra="allow",
                              json_schema_extra={"examples": [examples.POSES_PUBLIC]})
    frame: str = Field(description="The coordinate frame, in words.")
    joint_names: list[str] = Field(description="The model's joints, in `joints_m` order.")
    named_joints: dict[str, str] = Field(description="Named joint -> the model's joint.")
    fps: float
    still: bool = Field(description="The subject stood still and turned (a static "
                        "protocol).")
    frames: list[JointPosePublic]


class AvatarPublic(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [examples.AVATAR_PUBLIC]})
    id: str
    job_id: str
    session_id: str
    created_at: datetime
    measurements: dict[str, float | None] = Field(
        description="The body measurements' values in metres, by name; "
        "GET .../measurements gives each with its unit, definition, landmarks and "
        "uncertainty.")
    quality: QualityPublic | None = Field(None, description="How far to trust the avatar; "
                                          "null for avatars made before it was estimated.")
    stage: Stage = Field("stage1", description="The stage the avatar comes from: the best "
                         "published so far (its job publishes one after each stage; "
                         "measurements, quality and downloads are this one's).")
    stages: list[Stage] = Field(default_factory=list, description="The stages whose avatar "
                                "is published, oldest first; any of them downloads with "
                                "`?stage=`.")
    textured: bool = Field(True, description="Whether the avatar has a texture: false for "
                           "stage 1's avatar and for one from a recording without colour "
                           "(no placeholder texture is made).")
    warnings: list[str] = Field(default_factory=list, description="What a person should know "
                                "before trusting the avatar, in plain words: a marginal fit "
                                "(the quality gate's warning), other people in view, no "
                                "usable background shot, no colour; empty when there is "
                                "nothing to say.")
    downloads: dict[str, str] = Field(description="Format -> download path.")


class TenantSettings(BaseModel):
    """Privacy settings of a tenant; absent fields are left as they are (null clears only a
    retention period: ``name`` and ``anonymise_faces`` cannot be null)."""

    model_config = ConfigDict(extra="forbid",
                              json_schema_extra={"examples": [examples.TENANT_SETTINGS]})
    name: Text = Field(None, min_length=1, max_length=200)  # type: ignore[assignment]
    recording_retention_days: RetentionDays | None = Field(
        None, description="Delete raw recordings this many days "
        "after their session was created; null: keep them.")
    avatar_retention_days: RetentionDays | None = Field(
        None, description="Delete avatars this many days after "
        "they were made; null: keep them.")
    anonymise_faces: JsonBool = Field(  # type: ignore[assignment]
        None, description="Downloads blur the face unless a request says anonymise_face=false.")


class TenantOperatorSettings(TenantSettings):
    """A tenant's settings as the operator changes them: its privacy settings and its
    limits."""
    model_config = ConfigDict(json_schema_extra={"examples": [examples.TENANT_OPERATOR_SETTINGS]})

    max_stage: Stage | None = Field(
        None, description="The last reconstruction stage the tenant's jobs may run; a "
        "finalise asking for more answers 403, one asking for nothing gets the deployment's "
        "default capped at this. Null: no limit.")


class TenantCreate(TenantOperatorSettings):
    model_config = ConfigDict(json_schema_extra={"examples": [examples.TENANT_CREATE]})
    id: str = Field(pattern=r"^[a-z0-9][a-z0-9-]{0,39}$",
                    description="A slug; also the tenant's storage prefix.")


class TenantPublic(BaseModel):
    model_config = ConfigDict(from_attributes=True,
                              json_schema_extra={"examples": [examples.TENANT_PUBLIC]})
    id: str
    name: str
    recording_retention_days: int | None
    avatar_retention_days: int | None
    anonymise_faces: bool
    max_stage: Stage | None = Field(description="The last reconstruction stage the tenant's "
                                  "jobs may run (set by the operator); null: no limit.")
    created_at: datetime
    disabled_at: datetime | None


class PurgePublic(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [examples.PURGE_PUBLIC]})
    tenant: TenantPublic
    objects_removed: int = Field(description="Stored objects deleted.")


class AuditEventPublic(BaseModel):
    model_config = ConfigDict(from_attributes=True,
                              json_schema_extra={"examples": [examples.AUDIT_EVENT_PUBLIC]})
    id: int
    at: datetime
    tenant_id: str
    key_id: str | None = Field(description="The API key that acted; null: the service itself "
                               "(retention) or the command line.")
    action: str = Field(description="<kind>.<verb>, e.g. avatar.download, session.delete.")
    object_kind: str
    object_id: str
    detail: dict[str, Any]


class AuditList(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [examples.AUDIT_LIST]})
    items: list[AuditEventPublic]
    total: int
    limit: int
    offset: int


class HealthPublic(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [
        {"status": "ok", "version": "0.9.0"}]})
    status: Literal["ok"]
    version: str = Field(description="The gateway's version.")


class ReadinessPublic(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [
        {"status": "ok", "problems": []},
        {"status": "unavailable", "problems": ["broker localhost:6379 is not reachable: "
                                               "Error 111 connecting to localhost:6379"]}]})
    status: Literal["ok", "unavailable"]
    problems: list[str] = Field(description="What is unreachable, one line each; empty when "
                                "ready.")


class FieldError(BaseModel):
    """One invalid input of a 422 (pydantic's error, as FastAPI reports it)."""

    model_config = ConfigDict(extra="allow")
    loc: list[str | int] = Field(description="Where: body, query, path or header, then the "
                                 "field names and list indices.")
    msg: str = Field(description="What is wrong with it.")
    type: str = Field(description="A stable kind of error, e.g. missing, string_too_long.")


class Problem(BaseModel):
    """Every error answer (HTTP 4xx and 5xx), an RFC 9457 problem, media type
    ``application/problem+json``."""

    model_config = ConfigDict(json_schema_extra={"examples": [{
        "type": "/problems/not-found", "title": "Not found", "status": 404,
        "detail": "no job 'f3a9c1d2e4b5a6978'", "instance": "/v1/jobs/f3a9c1d2e4b5a6978",
        "code": "not-found", "request_id": "8f14e45fceea167a5a36dedd4bea2543"}]})
    type: str = Field(description="The problem type, a URI reference: /problems/<code>, "
                      "resolved against the gateway (GET it for a description).")
    title: str = Field(description="A short summary of the problem type, the same for every "
                       "occurrence.")
    status: int = Field(ge=400, le=599, description="The HTTP status of this answer.")
    detail: str = Field(description="One line naming this occurrence's problem.")
    instance: str = Field(description="The path of the request that failed.")
    code: str = Field(description="The problem type as a stable machine-readable string "
                      "(the last segment of type), e.g. not-found, rate-limited.")
    request_id: str = Field(description="The request's id (its X-Request-ID), also in the "
                            "gateway's log lines of it.")
    errors: list[FieldError] | None = Field(
        None, description="400 malformed-json and 422 validation-error only: every invalid "
        "input with its location.")


#: Error bodies, as the routes declare them.
ErrorPublic = Problem
