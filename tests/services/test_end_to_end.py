"""The whole service with real processes: a kiosk uploads with tuspy, a worker runs the job,
the job's outcome is read back through the API and the GLB downloaded."""

from __future__ import annotations

import base64
import socket
import subprocess
import sys
import time
from pathlib import Path
from urllib.parse import urlparse

import httpx
import pytest
from tusclient import client as tus

from tests.services.conftest import Service

pytestmark = [pytest.mark.integration, pytest.mark.slow]

JOB_TIMEOUT_S = 600


#: A short ``delta synth`` recording: the service is under test here, not the fit's accuracy
#: (the shared fixtures are for benchmarks), so two stage-1 intervals are enough.
SYNTH_ARGS = ("--motion", "static8", "--frames", "4", "--color-size", "480x270")


def _recording(tmp_path: Path) -> Path:
    """A short ``delta synth`` recording, packed as a kiosk uploads it."""
    archive = tmp_path / "synth.tar.zst"
    subprocess.run([sys.executable, "-m", "delta_cli", "synth", *SYNTH_ARGS, str(archive)],
                   check=True, timeout=600)
    return archive


def tus_upload(base: str, key: str, session_id: str, path: Path, chunk: int) -> str:
    uploader = tus.TusClient(base + "/v1/uploads/", headers={"X-API-Key": key}).uploader(
        file_path=str(path), chunk_size=chunk, metadata={"session_id": session_id},
        upload_checksum=True)
    uploader.upload()
    return uploader.url


def wait_job(base: str, key: str, job_id: str, timeout_s: float = JOB_TIMEOUT_S) -> dict:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        job = httpx.get(f"{base}/v1/jobs/{job_id}", headers={"X-API-Key": key}).json()
        if job["state"] in ("succeeded", "failed", "cancelled"):
            return job
        time.sleep(0.5)
    raise TimeoutError(f"job {job_id} not finished within {timeout_s} s: {job}")


def kiosk(svc: Service, recording: Path) -> str:
    """Upload like a kiosk (tuspy, in chunks with checksums) and finalise; returns the job id."""
    upload = svc.key("upload")
    h = {"X-API-Key": upload}
    sid = httpx.post(svc.base + "/v1/sessions", json={"label": "e2e"}, headers=h).json()["id"]
    size = recording.stat().st_size
    tus_upload(svc.base, upload, sid, recording, chunk=max(1 << 14, size // 4))
    r = httpx.post(f"{svc.base}/v1/sessions/{sid}/finalise", headers=h, timeout=120)
    assert r.status_code == 202, r.text
    return r.json()["id"]


def dashboard(svc: Service, job_id: str) -> dict:
    """Follow the job like a dashboard (server-sent events); returns the final job."""
    read = svc.key("read")
    deadline = time.monotonic() + JOB_TIMEOUT_S
    states = []
    with httpx.stream("GET", f"{svc.base}/v1/jobs/{job_id}/events", headers={"X-API-Key": read},
                      timeout=60) as events:
        assert events.headers["content-type"].startswith("text/event-stream")
        for line in events.iter_lines():
            states += [line] if line.startswith("data:") else []
            assert time.monotonic() < deadline, (
                f"job {job_id} not finished within {JOB_TIMEOUT_S} s: {states[-1:]}\n"
                f"{svc.logs()}")
    assert states, "no server-sent events"
    job = wait_job(svc.base, read, job_id)
    assert f'"state":"{job["state"]}"' in states[-1]
    return job


def wait_running(svc: Service, job_id: str, min_progress: float = 0.0) -> dict:
    """Wait until a worker runs the job (and its stage is past ``min_progress``)."""
    key = svc.key("read")
    deadline = time.monotonic() + JOB_TIMEOUT_S
    while True:
        job = httpx.get(f"{svc.base}/v1/jobs/{job_id}", headers={"X-API-Key": key}).json()
        stage = job["current_stage"]
        final = job["state"] in ("succeeded", "failed", "cancelled")
        if final or (stage and job["stages"][stage]["progress"] > min_progress):
            return job
        assert time.monotonic() < deadline, job
        time.sleep(0.2)


def wait_stage_running(svc: Service, job_id: str, stage: str) -> dict:
    """Wait until the job runs ``stage`` (every stage before it done); the job then."""
    key = svc.key("read")
    deadline = time.monotonic() + JOB_TIMEOUT_S
    while True:
        job = httpx.get(f"{svc.base}/v1/jobs/{job_id}", headers={"X-API-Key": key}).json()
        assert job["state"] not in ("succeeded", "failed", "cancelled"), (job, svc.logs())
        if job["current_stage"] == stage and job["stages"][stage]["state"] == "running":
            return job
        assert time.monotonic() < deadline, job
        time.sleep(0.2)


def stage_glb(svc: Service, avatar_id: str, stage: str | None = None
              ) -> tuple[httpx.Response, bytes]:
    """The gateway's answer to a GLB download (a presigned redirect from S3) and the GLB."""
    read = {"X-API-Key": svc.key("read")}
    params = {"stage": stage} if stage else {}
    r = httpx.get(f"{svc.base}/v1/avatars/{avatar_id}.glb", params=params, headers=read)
    assert r.status_code == 307, r.text
    glb = httpx.get(r.headers["location"], timeout=120)
    assert glb.status_code == 200 and glb.content[:4] == b"glTF"
    return r, glb.content


def textured(glb: bytes) -> bool:
    import pygltflib

    return bool(pygltflib.GLTF2.load_from_bytes(glb).images)


def work_folder(seaweedfs, job_id: str) -> list[str]:
    """The names in a job's work folder in the S3 store, read with boto3 directly."""
    import boto3

    s3 = boto3.client("s3", endpoint_url=seaweedfs.endpoint, region_name="us-east-1",
                      aws_access_key_id=seaweedfs.access_key,
                      aws_secret_access_key=seaweedfs.secret_key)
    listed = s3.list_objects_v2(Bucket=seaweedfs.bucket,
                                Prefix=f"delta/tenants/default/jobs/{job_id}/work/")["Contents"]
    return sorted(o["Key"].split("/work/", 1)[1] for o in listed)


def check_outcome(svc: Service, job: dict) -> None:
    assert job["state"] == "succeeded", (job, svc.logs())
    assert all(job["stages"][s]["state"] == "done" for s in job["plan"])
    assert job["plan"][-1] == "export" and job["progress"] == 1.0
    read = {"X-API-Key": svc.key("read")}
    aid = job["avatar_id"]
    glb = httpx.get(f"{svc.base}/v1/avatars/{aid}.glb", headers=read, follow_redirects=True,
                    timeout=120)
    assert glb.status_code == 200 and glb.content[:4] == b"glTF"
    import pygltflib

    gltf = pygltflib.GLTF2.load_from_bytes(glb.content)
    assert gltf.meshes and gltf.skins
    meta = httpx.get(f"{svc.base}/v1/avatars/{aid}", headers=read).json()
    assert meta["measurements"], meta
    poses = httpx.get(f"{svc.base}/v1/avatars/{aid}/poses", headers=read,
                      follow_redirects=True).json()
    assert len(poses["frames"]) == job["stages"]["stage1"]["stats"]["frames_used"]


def _made(url: str, params: dict, headers: dict, within_s: float = 300) -> httpx.Response:
    """GET an export, polling while the gateway answers 202 (a worker is making it)."""
    deadline = time.monotonic() + within_s
    while True:
        r = httpx.get(url, params=params, headers=headers, timeout=60)
        if r.status_code != 202 or time.monotonic() > deadline:
            return r
        time.sleep(float(r.headers["retry-after"]))


def test_embedded_default_end_to_end(service_env, tmp_path):
    svc = Service(service_env, tmp_path / "svc")
    try:
        svc.serve()  # gateway + embedded worker, SQLite broker and database, local folder
        assert httpx.get(svc.base + "/readyz").json()["problems"] == []
        job = dashboard(svc, kiosk(svc, _recording(tmp_path)))
        check_outcome(svc, job)
        # other formats and options are made by the worker on demand (a key that uploads
        # has them made), then kept: a read key gets them
        read = {"X-API-Key": svc.key("read")}
        maker = {"X-API-Key": svc.key("upload", "read")}
        url = f"{svc.base}/v1/avatars/{job['avatar_id']}"
        assert httpx.get(url + ".ply", headers=read).status_code == 403
        ply = _made(url + ".ply", {}, maker)
        assert ply.status_code == 200 and ply.content.startswith(b"ply")
        assert httpx.get(url + ".ply", headers=read).content == ply.content
        posed = _made(url + ".glb", {"pose": "0", "lod": 2}, maker)
        assert posed.status_code == 200 and posed.content[:4] == b"glTF", posed.text
        bad = _made(url + ".glb", {"pose": "999"}, maker)
        assert 400 <= bad.status_code < 500 and bad.json()["detail"], bad.text
    finally:
        svc.stop()


def test_redis_and_s3_end_to_end_with_killed_workers_and_stage2_in_parts(
        service_env, tmp_path, redis_server, seaweedfs):
    """Redis broker, SeaweedFS storage, gateway and worker processes, a job up to stage 2 in
    parts of two frames: both workers are SIGKILLed in the middle of stage 1, two new ones
    finish the job — each running parts of stage 2 — and the work folder keeps the stages'
    outputs only. Stage 1's avatar downloads while stage 2 runs; then the GLB served is
    stage 2's, and stage 1's stays downloadable by name."""
    service_env.update(
        DELTA_BROKER_URL=redis_server.url, DELTA_STORAGE_URL=f"s3://{seaweedfs.bucket}/delta",
        DELTA_S3_ENDPOINT_URL=seaweedfs.endpoint, DELTA_S3_ACCESS_KEY=seaweedfs.access_key,
        DELTA_S3_SECRET_KEY=seaweedfs.secret_key, DELTA_EMBEDDED_WORKER="false",
        DELTA_VISIBILITY_TIMEOUT_S="30",  # > the stale-heartbeat retry delay
        DELTA_UNTIL_STAGE="stage2", DELTA_STAGE2_FRAMES_PER_PART="2")
    svc = Service(service_env, tmp_path / "svc")
    try:
        svc.serve()
        first = [svc.worker(), svc.worker()]
        ready = httpx.get(svc.base + "/readyz").json()
        assert ready["problems"] == [], ready
        job_id = kiosk(svc, _recording(tmp_path))
        running = wait_running(svc, job_id, min_progress=0.15)  # fitting, past the reading
        assert running["state"] == "running" and running["current_stage"] == "stage1", running
        for worker in first:
            svc.kill(worker)
        svc.worker()
        svc.worker()
        # progressive delivery (#24): stage 1's avatar is there while stage 2 runs
        running = wait_stage_running(svc, job_id, "stage2")
        read = {"X-API-Key": svc.key("read")}
        aid = running["avatar_id"]
        meta = httpx.get(f"{svc.base}/v1/avatars/{aid}", headers=read).json()
        assert (meta["stage"], meta["stages"]) == ("stage1", ["stage1"]), meta
        early, preview = stage_glb(svc, aid)
        assert early.headers["delta-avatar-stage"] == "stage1" and not textured(preview)
        still = httpx.get(f"{svc.base}/v1/jobs/{job_id}", headers=read).json()
        assert still["stages"]["stage2"]["state"] == "running", still  # downloaded meanwhile
        job = dashboard(svc, job_id)
        check_outcome(svc, job)
        assert job["plan"] == ["stage1", "stage2", "export"]
        # then the GLB served is stage 2's (textured; another ETag); stage 1's stays by name
        meta = httpx.get(f"{svc.base}/v1/avatars/{aid}", headers=read).json()
        assert (meta["stage"], meta["stages"]) == ("stage2", ["stage1", "stage2"]), meta
        late, final = stage_glb(svc, aid)
        assert late.headers["delta-avatar-stage"] == "stage2" and textured(final)
        assert late.headers["etag"] != early.headers["etag"]
        again, kept = stage_glb(svc, aid, "stage1")
        assert kept == preview and again.headers["etag"] == early.headers["etag"]
        parts = job["stages"]["stage2"]["stats"]["parts"]
        frames = job["stages"]["stage1"]["stats"]["frames_used"]
        assert parts["split"] == [list(range(i, min(i + 2, frames))) for i in range(0, frames, 2)]
        assert len({s["worker"] for s in parts["steps"] if s["part"] >= 0}) == 2, parts
        rounds = job["stages"]["stage2"]["stats"]["rounds"]
        assert len(parts["steps"]) == 1 + len(rounds) * (len(parts["split"]) + 1)
        names = work_folder(seaweedfs, job_id)
        assert names == ["avatar/avatar.glb", "avatar/avatar.json", "avatar/poses.json",
                         "avatar/stage1/avatar.glb", "avatar/stage1/avatar.json",
                         "avatar/stage1/poses.json", "coverage.png", "quality.json",
                         "stage1.json", "stage1.npz", "stage2.json", "stage2.npz",
                         "subject.npz", "texture.png", "texture_stage1.png"], names
    finally:
        svc.stop()


def test_upload_cut_at_half_resumes_after_a_gateway_restart(service_env, tmp_path, recording_tar):
    service_env["DELTA_EMBEDDED_WORKER"] = "false"
    svc = Service(service_env, tmp_path / "svc")
    try:
        svc.serve()
        key = svc.key("upload")
        h = {"X-API-Key": key}
        sid = httpx.post(svc.base + "/v1/sessions", json={}, headers=h).json()["id"]
        data = recording_tar.read_bytes()
        r = httpx.post(svc.base + "/v1/uploads/", headers={
            **h, "Tus-Resumable": "1.0.0", "Upload-Length": str(len(data)),
            "Upload-Metadata": "session_id " + base64.b64encode(sid.encode()).decode()})
        url = svc.base + r.headers["location"]
        half = len(data) // 2
        # one PATCH announcing the whole file whose connection drops after half of it
        with socket.create_connection(("127.0.0.1", svc.port)) as s:
            s.sendall((f"PATCH {urlparse(url).path} HTTP/1.1\r\nHost: x\r\nX-API-Key: {key}\r\n"
                       f"Tus-Resumable: 1.0.0\r\nUpload-Offset: 0\r\n"
                       f"Content-Type: application/offset+octet-stream\r\n"
                       f"Content-Length: {len(data)}\r\n\r\n").encode() + data[:half])
            time.sleep(0.5)
        tus_head = {**h, "Tus-Resumable": "1.0.0"}
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            offset = int(httpx.head(url, headers=tus_head).headers["upload-offset"])
            if offset == half:
                break
            time.sleep(0.2)
        assert offset == half
        gateway = svc.procs[0]  # the gateway restarts in between: offsets live in the database
        gateway.terminate()
        gateway.wait(20)
        svc.serve()
        uploader = tus.TusClient(svc.base + "/v1/uploads/", headers=h).uploader(
            file_path=str(recording_tar), url=url, chunk_size=len(data))
        assert uploader.offset == half  # tuspy asked the server where to go on
        uploader.upload()
        assert int(httpx.head(url, headers=tus_head).headers["upload-offset"]) == len(data)
        session = httpx.get(f"{svc.base}/v1/sessions/{sid}", headers=h).json()
        assert session["state"] == "uploaded" and session["recording_bytes"] == len(data)
        stored = (Path(service_env["DELTA_DATA_DIR"]) / "objects" / "tenants" / "default"
                  / "sessions" / sid)
        assert (stored / "recording.tar").read_bytes() == data
    finally:
        svc.stop()

