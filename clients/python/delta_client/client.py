"""A thin client of the gateway's ``/v1`` routes, for kiosks, dashboards and third-party apps.

Only HTTP: no dependency on the fitting core. Errors of the service (HTTP 4xx/5xx with a JSON
``detail``) become :class:`DeltaClientError` carrying the status and that message.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import httpx

FINAL_STATES = ("succeeded", "failed", "cancelled")


class DeltaClientError(Exception):
    """The service refused a request: ``status`` and its one-line ``detail``."""

    def __init__(self, status: int, detail: str):
        super().__init__(f"HTTP {status}: {detail}")
        self.status, self.detail = status, detail


class JobFailed(DeltaClientError):
    """A job ended in ``failed`` or ``cancelled``; ``job`` is its last status."""

    def __init__(self, job: dict[str, Any]):
        super().__init__(200, f"job {job['id']} {job['state']}: {job.get('error')}")
        self.job = job


class DeltaClient:
    """``DeltaClient("http://host:8000", api_key)``; usable as a context manager."""

    def __init__(self, base_url: str, api_key: str, *, timeout_s: float = 600.0,
                 transport: httpx.BaseTransport | None = None):
        self._http = httpx.Client(base_url=base_url.rstrip("/"), timeout=timeout_s,
                                  headers={"X-API-Key": api_key}, transport=transport)

    def __enter__(self) -> DeltaClient:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        self._http.close()

    def _call(self, method: str, path: str, **kw: Any) -> httpx.Response:
        r = self._http.request(method, path, **kw)
        if r.status_code >= 400:
            try:
                detail = r.json().get("detail", r.text)
            except ValueError:
                detail = r.text
            raise DeltaClientError(r.status_code, str(detail))
        return r

    def health(self) -> dict[str, Any]:
        return self._call("GET", "/healthz").json()

    def create_session(self, label: str | None = None) -> str:
        """A new scan session's id."""
        return self._call("POST", "/v1/sessions", json={"label": label}).json()["id"]

    def upload_recording(self, session_id: str, archive: Path) -> None:
        """Upload a recording archive (.tar, .tar.zst, .zip) in one request, streamed."""
        with Path(archive).open("rb") as f:
            self._call("PUT", f"/v1/sessions/{session_id}/recording", content=f)

    def finalise(self, session_id: str) -> dict[str, Any]:
        """Validate the uploaded recording and queue its job; returns the job."""
        return self._call("POST", f"/v1/sessions/{session_id}/finalise").json()

    def job(self, job_id: str) -> dict[str, Any]:
        return self._call("GET", f"/v1/jobs/{job_id}").json()

    def wait(self, job_id: str, *, timeout_s: float = 3600.0, poll_s: float = 1.0,
             on_update: Callable[[dict[str, Any]], None] | None = None) -> dict[str, Any]:
        """Poll until the job ends; returns it when it succeeded, raises :class:`JobFailed`
        otherwise and ``TimeoutError`` after ``timeout_s``."""
        deadline = time.monotonic() + timeout_s
        job = self.job(job_id)
        while job["state"] not in FINAL_STATES:
            if time.monotonic() > deadline:
                raise TimeoutError(f"job {job_id} not finished after {timeout_s:.0f} s")
            time.sleep(poll_s)
            job = self.job(job_id)
            if on_update:
                on_update(job)
        if job["state"] != "succeeded":
            raise JobFailed(job)
        return job

    def download_avatar(self, avatar_id: str, dest: Path, fmt: str = "glb",
                        **options: Any) -> Path:
        """Save the avatar as ``fmt`` (glb, obj.zip, ply) with export options (lod,
        texture_size, pose, animation) to ``dest``; follows presigned redirects."""
        params = {k: str(v).lower() if isinstance(v, bool) else v for k, v in options.items()}
        with self._http.stream("GET", f"/v1/avatars/{avatar_id}.{fmt}", params=params,
                               follow_redirects=True) as r:
            if r.status_code >= 400:
                r.read()
                raise DeltaClientError(r.status_code, r.json().get("detail", r.text))
            with Path(dest).open("wb") as f:
                for chunk in r.iter_bytes(1 << 20):
                    f.write(chunk)
        return Path(dest)
