"""Typed results of the ``/v1`` API, built from its JSON bodies (``services/api/schemas.py``).

Times are timezone-aware ``datetime``; progress is a fraction in [0, 1]. Each result can also
be read like the JSON it came from (``job["state"]``), for callers written against dicts.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from datetime import datetime
from typing import Any

FINAL_STATES = ("succeeded", "failed", "cancelled")
#: The reconstruction stages, in order; each one's avatar is published when it is done.
STAGES = ("stage1", "stage2", "stage3")


def _time(value: str | None) -> datetime | None:
    return datetime.fromisoformat(value) if value else None


class _Readable:
    """``result["name"]`` is ``result.name``."""

    def __getitem__(self, name: str) -> Any:
        if name not in {f.name for f in fields(self)}:  # type: ignore[arg-type]
            raise KeyError(name)
        return getattr(self, name)


@dataclass(frozen=True)
class Session(_Readable):
    """A scan session: ``state`` open, uploaded or finalised."""

    id: str
    state: str
    subject_sex: str | None
    label: str | None
    recording_bytes: int | None
    created_at: datetime | None
    updated_at: datetime | None

    @classmethod
    def of(cls, body: dict[str, Any]) -> Session:
        return cls(id=body["id"], state=body["state"], subject_sex=body.get("subject_sex"),
                   label=body.get("label"), recording_bytes=body.get("recording_bytes"),
                   created_at=_time(body.get("created_at")),
                   updated_at=_time(body.get("updated_at")))


@dataclass(frozen=True)
class Stage(_Readable):
    """One stage of a job: ``state`` running, done, failed or cancelled; ``seconds`` of wall
    time once finished."""

    state: str
    progress: float
    message: str = ""
    started_at: datetime | None = None
    finished_at: datetime | None = None
    seconds: float | None = None
    stats: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def of(cls, body: dict[str, Any]) -> Stage:
        return cls(state=body["state"], progress=body.get("progress", 0.0),
                   message=body.get("message", ""), started_at=_time(body.get("started_at")),
                   finished_at=_time(body.get("finished_at")), seconds=body.get("seconds"),
                   stats=body.get("stats") or {})


@dataclass(frozen=True)
class Job(_Readable):
    """A reconstruction job: ``state`` queued, running, succeeded, failed or cancelled; the
    stages of ``plan`` in order; ``avatar_id`` once its first stage's avatar is published
    (``avatar_stages``)."""

    id: str
    session_id: str
    state: str
    plan: list[str]
    current_stage: str | None
    progress: float
    stages: dict[str, Stage]
    error: str | None
    attempts: int
    avatar_id: str | None
    created_at: datetime | None
    updated_at: datetime | None
    finished_at: datetime | None

    @property
    def finished(self) -> bool:
        return self.state in FINAL_STATES

    @property
    def avatar_stages(self) -> list[str]:
        """The stages whose avatar the job has published, oldest first: each stage but the
        plan's last publishes its own when it is done (its statistics note ``avatar``), the
        export the last one's."""
        def done(stage: str) -> bool:
            return stage in self.stages and self.stages[stage].state == "done"

        found = {s for s in STAGES if done(s) and "avatar" in self.stages[s].stats}
        planned = [s for s in self.plan if s in STAGES]
        if done("export") and planned:
            found.add(planned[-1])
        return [s for s in STAGES if s in found]

    @classmethod
    def of(cls, body: dict[str, Any]) -> Job:
        return cls(id=body["id"], session_id=body["session_id"], state=body["state"],
                   plan=list(body.get("plan", [])), current_stage=body.get("current_stage"),
                   progress=body.get("progress", 0.0),
                   stages={k: Stage.of(v) for k, v in (body.get("stages") or {}).items()},
                   error=body.get("error"), attempts=body.get("attempts", 0),
                   avatar_id=body.get("avatar_id"), created_at=_time(body.get("created_at")),
                   updated_at=_time(body.get("updated_at")),
                   finished_at=_time(body.get("finished_at")))


@dataclass(frozen=True)
class JobList(_Readable):
    """One page of jobs, newest first, and the ``total`` matching the filters."""

    items: list[Job]
    total: int
    limit: int
    offset: int

    @classmethod
    def of(cls, body: dict[str, Any]) -> JobList:
        return cls(items=[Job.of(j) for j in body["items"]], total=body["total"],
                   limit=body["limit"], offset=body["offset"])


@dataclass(frozen=True)
class MeasurementError(_Readable):
    """How far one measurement can be trusted: ``typical_mm`` its expected absolute error,
    ``interval_90_mm`` ``(-e, +e)`` (the true value lies within the measured one ± e nine
    times in ten), ``coverage`` (0-1) of the body ``regions`` it depends on."""

    typical_mm: float
    interval_90_mm: tuple[float, float]
    coverage: float
    regions: tuple[str, ...]


@dataclass(frozen=True)
class RegionQuality(_Readable):
    """What the recording saw of one body region (shares of its area, 0-1): ``covered`` at a
    good angle in enough frames, ``seen`` at all; ``mean_frames`` frames a point was seen in;
    ``confidence`` 0-1."""

    covered: float
    seen: float
    mean_frames: float
    confidence: float


@dataclass(frozen=True)
class Quality(_Readable):
    """The avatar's quality estimate: whether to record again (``rescan_advised``, with
    ``reasons`` in words for the person scanned), per measurement its expected error, per
    body region its coverage, and ``fit`` (frames fitted, residuals) after ``stage``."""

    stage: str
    rescan_advised: bool
    reasons: tuple[str, ...]
    measurements: dict[str, MeasurementError]
    regions: dict[str, RegionQuality]
    fit: dict[str, Any]
    arm_abduction_deg: float | None = None

    @classmethod
    def of(cls, body: dict[str, Any]) -> Quality:
        return cls(
            stage=body["stage"], rescan_advised=bool(body["rescan_advised"]),
            reasons=tuple(body.get("reasons") or ()),
            measurements={name: MeasurementError(m["typical_mm"], tuple(m["interval_90_mm"]),
                                                 m["coverage"], tuple(m.get("regions") or ()))
                          for name, m in (body.get("measurements") or {}).items()},
            regions={name: RegionQuality(r["covered"], r["seen"], r["mean_frames"],
                                         r["confidence"])
                     for name, r in (body.get("regions") or {}).items()},
            fit=body.get("fit") or {}, arm_abduction_deg=body.get("arm_abduction_deg"))


@dataclass(frozen=True)
class Avatar(_Readable):
    """An avatar, the best one its job has published so far (``stage``; every published one
    in ``stages``, oldest first, each downloadable by name): body ``measurements``
    (metres), ``downloads`` (format -> path; the coverage map under ``coverage``), the
    ``quality`` estimate (None for avatars made before it was estimated), whether it is
    ``textured`` (False: from a recording without colour, or from stage 1 alone) and the
    ``warnings`` a person should read before trusting it (a marginal fit, other people in
    view, no usable background shot, no colour)."""

    id: str
    job_id: str
    session_id: str
    created_at: datetime | None
    measurements: dict[str, Any]
    downloads: dict[str, str]
    quality: Quality | None = None
    textured: bool = True
    warnings: tuple[str, ...] = ()
    stage: str | None = None
    stages: tuple[str, ...] = ()

    @classmethod
    def of(cls, body: dict[str, Any]) -> Avatar:
        quality = body.get("quality")
        return cls(id=body["id"], job_id=body["job_id"], session_id=body["session_id"],
                   created_at=_time(body.get("created_at")),
                   measurements=body.get("measurements") or {},
                   downloads=body.get("downloads") or {},
                   quality=Quality.of(quality) if quality else None,
                   textured=bool(body.get("textured", True)),
                   warnings=tuple(body.get("warnings") or ()),
                   stage=body.get("stage"), stages=tuple(body.get("stages") or ()))


@dataclass(frozen=True)
class UploadResult(_Readable):
    """A finished resumable upload: its tus ``url``, ``length`` in bytes, the offset this call
    started at (``resumed_from``, > 0 when bytes of an earlier try were on the server) and the
    body bytes this call sent (``sent_bytes``, chunks sent again after an error included)."""

    url: str
    length: int
    resumed_from: int
    sent_bytes: int
