"""The Python SDK against a real ``delta serve`` process (the full upload → avatar path runs
through it in ``tests/services/test_demo.py`` and ``tests/clients/capture/test_cli.py``)."""

import subprocess
import sys

import pytest
from delta_client import DeltaClient, DeltaClientError, JobFailed

from tests.conftest import free_port

pytestmark = pytest.mark.integration


def make_key(env, *scopes):
    args = [sys.executable, "-m", "delta_cli", "keys", "create", "sdk-test"]
    for s in scopes:
        args += ["--scope", s]
    out = subprocess.run(args, env=env, capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    return out.stdout.split()[0]


def test_sdk_sessions_and_errors(delta_serve, delta_env, tmp_path):
    key = make_key(delta_env, "upload", "read")
    with DeltaClient(delta_serve, key) as delta:
        assert delta.health()["status"] == "ok"
        session = delta.create_session("kiosk 1")
        with pytest.raises(DeltaClientError) as nothing_uploaded:
            delta.finalise(session)
        assert nothing_uploaded.value.status == 409 and "recording" in nothing_uploaded.value.detail
        bad = tmp_path / "bad.tar"
        bad.write_bytes(b"not an archive")
        with pytest.raises(DeltaClientError) as refused:
            delta.upload_recording(session, bad)
        assert 400 <= refused.value.status < 500 and refused.value.detail
    with DeltaClient(delta_serve, "dk_wrong_key") as stranger:
        with pytest.raises(DeltaClientError) as denied:
            stranger.create_session()
        assert denied.value.status == 401


@pytest.fixture()
def queue_only(service_env, tmp_path):
    """A real gateway without a worker: jobs stay queued until cancelled."""
    from tests.services.conftest import Service

    svc = Service(service_env, tmp_path / "service")
    svc.serve("--no-worker")
    yield svc
    svc.stop()


def test_sdk_resumable_upload_and_job_control(queue_only, recording_tar, tmp_path):
    from delta_client import Job, ServerUnreachable

    svc = queue_only
    with DeltaClient(svc.base, svc.key("upload", "read")) as delta:
        session = delta.create_session("kiosk 2", subject_sex="female")
        progress = []
        result = delta.upload(session, recording_tar, chunk_bytes=8192,
                              journal=tmp_path / "upload.json",
                              on_progress=lambda offset, length: progress.append(offset))
        size = recording_tar.stat().st_size
        assert result.length == size and result.sent_bytes == size and progress[-1] == size
        assert delta.upload_offset(result.url) == size
        uploaded = delta.session(session)
        assert uploaded.state == "uploaded" and uploaded.recording_bytes == size

        job = delta.finalise(session)
        assert isinstance(job, Job) and job.state == "queued" and job.plan
        with pytest.raises(DeltaClientError) as again:
            delta.finalise(session)
        assert again.value.status == 409 and job.id in again.value.body["detail"]
        listed = delta.jobs(session_id=session)
        assert listed.total == 1 and listed.items[0].id == job.id
        assert delta.jobs(state="succeeded", session_id=session).total == 0

        cancelled = delta.cancel(job.id)
        assert cancelled.state == "cancelled"
        events = list(delta.events(job.id))
        assert events and events[-1].state == "cancelled"
        with pytest.raises(JobFailed) as failed:
            delta.wait(job.id, events=True, timeout_s=30)
        assert failed.value.job.state == "cancelled"
        assert delta.retry(job.id).state == "queued"
        with pytest.raises(TimeoutError):
            delta.wait(job.id, timeout_s=1, poll_s=0.2)
        delta.cancel(job.id)
        with pytest.raises(DeltaClientError) as missing:
            delta.avatar("nope")
        assert missing.value.status in (403, 404)
    with DeltaClient(f"http://127.0.0.1:{free_port()}", "dk_x") as nowhere, \
            pytest.raises(ServerUnreachable) as down:
        nowhere.health()
    assert down.value.status == 0 and down.value.retryable
