"""A thin client of the gateway's ``/v1`` routes, for kiosks, dashboards and third-party apps.

Only HTTP (httpx): no dependency on the fitting core. An error answer (HTTP 4xx/5xx, an RFC 9457
problem with a one-line ``detail``, a ``code`` and the ``request_id``) becomes
:class:`DeltaClientError` carrying the status, that message and the body; no answer at all
becomes :class:`ServerUnreachable`.
"""

from __future__ import annotations

import contextlib
import json
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import httpx

from delta_client.errors import DeltaClientError, JobFailed, ServerUnreachable
from delta_client.models import STAGES, Avatar, Job, JobList, Session, UploadResult
from delta_client.retry import DEFAULT_BACKOFF, Backoff
from delta_client.tus import UploadJournal, upload_file

#: Avatar download formats (URL suffixes).
FORMATS = ("glb", "obj.zip", "ply")


def _error(r: httpx.Response) -> DeltaClientError:
    """The error of an answer: a problem (``application/problem+json``) or the older
    ``{"detail": ...}`` JSON, else its text."""
    try:
        body = r.json()
    except ValueError:
        body = {}
    body = body if isinstance(body, dict) else {}
    detail = body.get("detail") or body.get("title")
    retry_after = r.headers.get("retry-after")
    return DeltaClientError(r.status_code, str(detail or r.text or r.reason_phrase), body,
                            request_id=r.headers.get("x-request-id"),
                            retry_after_s=float(retry_after) if retry_after and
                            retry_after.isdigit() else None)


def _stage(stage: str | None) -> dict[str, str]:
    """``?stage=``: a stage's avatar by name (none: the best so far)."""
    if stage is not None and stage not in STAGES:
        raise ValueError(f"stage must be one of {', '.join(STAGES)}, not {stage!r}")
    return {"stage": stage} if stage else {}


def _idempotency(key: str | None) -> dict[str, str]:
    return {"Idempotency-Key": key} if key else {}


def _checked(r: httpx.Response) -> httpx.Response:
    if r.status_code >= 400:
        r.read()
        raise _error(r)
    return r


class DeltaClient:
    """``DeltaClient("http://host:8000", api_key)``; usable as a context manager.

    ``timeout_s`` bounds each request (connect, each read and write); ``transport`` replaces
    httpx's network transport (tests)."""

    def __init__(self, base_url: str, api_key: str, *, timeout_s: float = 600.0,
                 transport: httpx.BaseTransport | None = None):
        self.base_url = base_url.rstrip("/")
        self._http = httpx.Client(base_url=self.base_url, timeout=timeout_s,
                                  headers={"X-API-Key": api_key}, transport=transport)
        self._storage = httpx.Client(timeout=timeout_s, transport=transport)  # presigned URLs

    def __enter__(self) -> DeltaClient:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        self._http.close()
        self._storage.close()

    def _call(self, method: str, path: str, **kw: Any) -> httpx.Response:
        try:
            r = self._http.request(method, path, **kw)
        except httpx.TransportError as exc:
            raise ServerUnreachable(self.base_url, exc) from None
        if r.status_code >= 400:
            raise _error(r)
        return r

    # --- sessions and uploads -------------------------------------------------------------

    def health(self) -> dict[str, Any]:
        """``GET /healthz``: ``{"status": "ok", "version": ...}``."""
        return self._call("GET", "/healthz").json()

    def create_session(self, label: str | None = None, subject_sex: str | None = None, *,
                       idempotency_key: str | None = None) -> str:
        """A new scan session's id (``subject_sex`` female/male, absent: from the recording).

        With an ``idempotency_key`` (e.g. a UUID made once per intended session), calling again
        with the same key and arguments after a lost answer returns the same session."""
        body = {"label": label, "subject_sex": subject_sex}
        return self._call("POST", "/v1/sessions", json=body,
                          headers=_idempotency(idempotency_key)).json()["id"]

    def session(self, session_id: str) -> Session:
        return Session.of(self._call("GET", f"/v1/sessions/{session_id}").json())

    def upload_recording(self, session_id: str, archive: Path) -> Session:
        """Upload a small recording archive (.tar, .tar.zst, .zip) in one streamed request."""
        with Path(archive).open("rb") as f:
            r = self._call("PUT", f"/v1/sessions/{session_id}/recording", content=f)
        return Session.of(r.json())

    def upload(self, session_id: str, archive: Path, *, journal: Path | None = None,
               chunk_bytes: int = 4 << 20, backoff: Backoff = DEFAULT_BACKOFF,
               max_bytes_per_s: float | None = None,
               on_progress: Callable[[int, int], None] | None = None,
               on_retry: Callable[[DeltaClientError, float], None] | None = None
               ) -> UploadResult:
        """Upload a recording archive resumably (tus, ``/v1/uploads/``) in chunks of
        ``chunk_bytes``, retrying transient errors with ``backoff``, at most
        ``max_bytes_per_s``.

        With a ``journal`` file, a later call (after a crash or reboot) for the same file and
        session sends only the bytes the server lacks. ``on_progress(offset, length)`` in
        bytes; ``on_retry(error, wait_s)`` before each wait."""
        return upload_file(self._call, "/v1/uploads/", archive, session_id,
                           journal=UploadJournal(journal) if journal else None,
                           chunk_bytes=chunk_bytes, backoff=backoff,
                           max_bytes_per_s=max_bytes_per_s, on_progress=on_progress,
                           on_retry=on_retry)

    def upload_offset(self, upload_url: str) -> int:
        """How many bytes of a tus upload the server holds."""
        r = self._call("HEAD", upload_url, headers={"Tus-Resumable": "1.0.0"})
        return int(r.headers["upload-offset"])

    def finalise(self, session_id: str, until: str | None = None, *,
                 idempotency_key: str | None = None) -> Job:
        """Validate the uploaded recording and queue its job, which runs the reconstruction
        stages up to ``until`` (stage1, stage2 or stage3), then the export; None: the
        service's default, capped at the tenant's maximum. A stage beyond the tenant's
        maximum is refused (``DeltaClientError``, status 403). With an ``idempotency_key``,
        a repeated call answers the job of the first instead of 409."""
        body = {"json": {"until": until}} if until is not None else {}
        return Job.of(self._call("POST", f"/v1/sessions/{session_id}/finalise",
                                 headers=_idempotency(idempotency_key), **body).json())

    # --- jobs -----------------------------------------------------------------------------

    def job(self, job_id: str) -> Job:
        return Job.of(self._call("GET", f"/v1/jobs/{job_id}").json())

    def job_url(self, job_id: str) -> str:
        """The job's status URL (what a kiosk prints for the operator)."""
        return f"{self.base_url}/v1/jobs/{job_id}"

    def jobs(self, *, state: str | None = None, session_id: str | None = None,
             limit: int = 50, offset: int = 0) -> JobList:
        """Jobs, newest first, filtered by ``state`` and ``session_id``; one page."""
        params = {k: v for k, v in (("state", state), ("session_id", session_id),
                                    ("limit", limit), ("offset", offset)) if v is not None}
        return JobList.of(self._call("GET", "/v1/jobs", params=params).json())

    def cancel(self, job_id: str) -> Job:
        """Cancel a queued or running job (409 when it already ended)."""
        return Job.of(self._call("POST", f"/v1/jobs/{job_id}/cancel").json())

    def retry(self, job_id: str) -> Job:
        """Run a failed or cancelled job again from its first unfinished stage."""
        return Job.of(self._call("POST", f"/v1/jobs/{job_id}/retry").json())

    def events(self, job_id: str) -> Iterator[Job]:
        """The job's server-sent events: its status now and at each change, until it ends."""
        try:
            with self._http.stream("GET", f"/v1/jobs/{job_id}/events") as r:
                if r.status_code >= 400:
                    r.read()
                    raise _error(r)
                for line in r.iter_lines():
                    if line.startswith("data:"):
                        yield Job.of(json.loads(line[5:]))
        except httpx.TransportError as exc:
            raise ServerUnreachable(self.base_url, exc) from None

    def wait(self, job_id: str, *, stage: str | None = None, timeout_s: float = 3600.0,
             poll_s: float = 0.5, max_poll_s: float = 10.0, events: bool = False,
             on_update: Callable[[Job], None] | None = None) -> Job:
        """Follow the job until it ends, or with ``stage`` (stage1, stage2, stage3) until
        that stage's avatar is published (``Job.avatar_stages``; download it with
        ``download_avatar(job.avatar_id, ..., stage=stage)``) while later stages may still
        run. Returns the job then; raises :class:`JobFailed` when it failed or was cancelled
        first, ``ValueError`` when ``stage`` is not in the job's plan, ``TimeoutError``
        after ``timeout_s``.

        Polls every ``poll_s`` seconds, backing off by 1.5x up to ``max_poll_s`` while nothing
        changes, or (``events``) listens to server-sent events, reconnecting when the stream
        drops. ``on_update(job)`` hears of every change."""
        _stage(stage)

        def reached(job: Job) -> bool:
            return job.finished if stage is None else stage in job.avatar_stages

        deadline = time.monotonic() + timeout_s
        last: Job | None = None
        wait_s = poll_s
        while True:
            if events:
                try:
                    for job in self.events(job_id):
                        if job != last and on_update:
                            on_update(job)
                        last = job
                        if reached(job) or time.monotonic() > deadline:
                            break
                except ServerUnreachable:
                    pass
                job = last if last and (last.finished or reached(last)) else self.job(job_id)
            else:
                job = self.job(job_id)
                if job != last:
                    if on_update:
                        on_update(job)
                    wait_s = poll_s
                else:
                    wait_s = min(wait_s * 1.5, max_poll_s)
                last = job
            if stage is not None and job.plan and stage not in job.plan:
                raise ValueError(f"job {job_id} runs {', '.join(job.plan)}: no {stage}")
            if reached(job) and (stage is not None or job.state == "succeeded"):
                return job
            if job.finished:
                raise JobFailed(job)
            if time.monotonic() > deadline:
                what = f"{stage}'s avatar not published" if stage else "not finished"
                raise TimeoutError(f"job {job_id} {what} after {timeout_s:.0f} s")
            time.sleep(min(wait_s, max(0.0, deadline - time.monotonic())))

    # --- avatars --------------------------------------------------------------------------

    def avatar(self, avatar_id: str) -> Avatar:
        return Avatar.of(self._call("GET", f"/v1/avatars/{avatar_id}").json())

    def measurements(self, avatar_id: str, stage: str | None = None) -> dict[str, Any]:
        """Body measurements of the avatar (of ``stage``'s; None: the best so far), in
        metres, by name (the gateway's answer's ``values``; each one's unit, definition,
        landmarks and uncertainty are in :meth:`measurement_details`)."""
        return self.measurement_details(avatar_id, stage)["values"]

    def measurement_details(self, avatar_id: str, stage: str | None = None) -> dict[str, Any]:
        """The measurements document: per name its ``value`` (metres), ``unit``,
        ``standard``, ``definition``, ``landmarks`` and ``uncertainty`` (null without a
        quality estimate), under ``measurements``."""
        return self._call("GET", f"/v1/avatars/{avatar_id}/measurements",
                          params=_stage(stage)).json()

    def poses(self, avatar_id: str, stage: str | None = None) -> dict[str, Any]:
        """Per-frame poses (of ``stage``'s avatar; None: the best so far): joints in
        depth-camera coordinates (metres), pose parameters."""
        with self._get_stored(f"/v1/avatars/{avatar_id}/poses", _stage(stage)) as r:
            return json.loads(r.read())

    def download_avatar(self, avatar_id: str, dest: Path, fmt: str = "glb", *,
                        stage: str | None = None, lod: int | None = None,
                        texture_size: int | None = None, pose: str | int | None = None,
                        animation: bool | None = None) -> Path:
        """Save the avatar as ``fmt`` (glb, obj.zip, ply) to ``dest``: the best one its job
        has published so far, or ``stage``'s (stage1, stage2, stage3; 404 until that one is
        published). Export options: ``lod`` 1 fine / 2 coarse, ``texture_size`` in pixels,
        ``pose`` a-pose, t-pose or a frame index, ``animation`` the recorded motion (GLB).
        Follows presigned redirects (without the API key); ``dest`` appears only once
        complete."""
        if fmt not in FORMATS:
            raise ValueError(f"fmt must be one of {', '.join(FORMATS)}, not {fmt!r}")
        options = {**_stage(stage), "lod": lod, "texture_size": texture_size, "pose": pose,
                   "animation": None if animation is None else str(animation).lower()}
        params = {k: v for k, v in options.items() if v is not None}
        dest = Path(dest)
        part = dest.with_name(dest.name + ".part")
        try:
            with self._get_stored(f"/v1/avatars/{avatar_id}.{fmt}", params) as r, \
                    part.open("wb") as f:
                for chunk in r.iter_bytes(1 << 20):
                    f.write(chunk)
        except BaseException:
            part.unlink(missing_ok=True)
            raise
        part.replace(dest)
        return dest

    @contextlib.contextmanager
    def _get_stored(self, path: str, params: dict[str, Any], *,
                    made_within_s: float = 900.0) -> Iterator[httpx.Response]:
        """``GET path`` as a stream; a redirect to a presigned storage URL is followed
        without the API key (it is for the gateway only). An export being made (202 with
        ``Location`` and ``Retry-After``) is polled until it is there, for at most
        ``made_within_s``. Error answers raise."""
        deadline = time.monotonic() + made_within_s
        try:
            while True:
                with self._http.stream("GET", path, params=params) as r:
                    if r.status_code == 202 and time.monotonic() < deadline:
                        wait = r.headers.get("retry-after", "2")
                        time.sleep(float(wait) if wait.isdigit() else 2.0)
                        continue
                    if r.status_code == 202:
                        raise DeltaClientError(202, f"the export was not made within "
                                               f"{made_within_s:.0f} s; ask again later", {})
                    if r.is_redirect and "location" in r.headers:
                        location = str(r.url.join(r.headers["location"]))
                        with self._storage.stream("GET", location) as stored:
                            yield _checked(stored)
                    else:
                        yield _checked(r)
                    return
        except httpx.TransportError as exc:
            raise ServerUnreachable(self.base_url, exc) from None
