"""Sending queued recordings against a real gateway: a run that died after finalising is
completed from the server's state, a refused recording is set aside with its reason."""

import pytest
from delta_capture.spool import Spool
from delta_capture.uploader import send, send_pending
from delta_client import Backoff, DeltaClient, DeltaClientError

from tests.services.conftest import Service, write_recording

pytestmark = pytest.mark.integration

FAST = Backoff(first_s=0.05, max_s=0.2, give_up_after_s=10)


@pytest.fixture()
def gateway(service_env, tmp_path):
    svc = Service(service_env, tmp_path / "service")
    svc.serve("--no-worker")
    yield svc
    svc.stop()


def test_run_that_died_after_finalising_is_completed_without_resending(gateway, tmp_path):
    spool = Spool(tmp_path / "spool")
    entry = spool.add(write_recording(tmp_path / "rec", frames=3))
    with DeltaClient(gateway.base, gateway.key("upload", "read")) as api:
        # the earlier run: session saved, upload journalled, finalised, then killed
        session = api.create_session("kiosk")
        entry = spool.update(entry, session_id=session)
        api.upload(session, spool.archive(entry), journal=spool.journal(entry))
        job = api.finalise(session)
        said = []
        done = send(api, spool, entry, backoff=FAST, say=said.append)
    assert done.job_id == job.id
    assert f"upload resumed at {entry.size} of {entry.size} bytes (sent 0 this time)" in said
    assert spool.pending() == [] and (spool.root / "sent" / entry.id / "entry.json").exists()


def test_refused_recording_is_set_aside_and_the_rest_is_sent(gateway, tmp_path):
    spool = Spool(tmp_path / "spool")
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "recording.json").write_text('{"format": "delta-recording", "version": 1}')
    refused = spool.add(bad)
    good = spool.add(write_recording(tmp_path / "rec", frames=2))
    said = []
    with DeltaClient(gateway.base, gateway.key("upload", "read")) as api, \
            pytest.raises(DeltaClientError) as error:
        send_pending(api, spool, backoff=FAST, say=said.append)
    assert error.value.status == 422
    aside = spool.root / "refused" / refused.id
    assert (aside / "recording.tar").exists()
    assert "recording.json: device" in (aside / "reason.txt").read_text()
    assert (spool.root / "sent" / good.id / "entry.json").exists()
    assert spool.pending() == []
    assert any(line.startswith(f"recording {good.id} sent; job ") for line in said)
