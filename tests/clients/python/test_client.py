"""The client's downloads: export options as query strings, presigned redirects followed
without the API key, nothing left behind when the service refuses; finalise's ``until``."""

import json

import httpx
import pytest
from delta_client import DeltaClient, DeltaClientError

pytestmark = pytest.mark.unit


def test_downloads_follow_presigned_redirects_without_the_api_key(tmp_path):
    seen = []

    def handler(request: httpx.Request) -> httpx.Response:
        seen.append((request.url.host, request.url.path, request.headers.get("x-api-key"),
                     dict(request.url.params)))
        if request.url.host == "delta.test":
            if request.url.path.endswith("/poses"):
                return httpx.Response(307, headers={"Location": "http://s3.test/p?sig=2"})
            if request.url.path.endswith(".ply"):
                return httpx.Response(404, json={"detail": "no avatar 'a2'"})
            return httpx.Response(307, headers={"Location": "http://s3.test/k?sig=1"})
        return httpx.Response(200, content=b"glTF" if request.url.path == "/k" else b'{"f": 1}')

    with DeltaClient("http://delta.test", "dk_secret",
                     transport=httpx.MockTransport(handler)) as api:
        dest = api.download_avatar("a1", tmp_path / "a.glb", lod=2, animation=True)
        assert dest.read_bytes() == b"glTF" and api.poses("a1") == {"f": 1}
        with pytest.raises(DeltaClientError) as missing:
            api.download_avatar("a2", tmp_path / "b.ply", fmt="ply")
    assert missing.value.status == 404 and not (tmp_path / "b.ply").exists()
    assert not list(tmp_path.glob("*.part"))
    assert seen[0] == ("delta.test", "/v1/avatars/a1.glb", "dk_secret",
                       {"lod": "2", "animation": "true"})
    assert seen[1] == ("s3.test", "/k", None, {"sig": "1"})
    assert seen[3][:3] == ("s3.test", "/p", None)


def test_finalise_sends_until_only_when_given():
    seen = []
    job = {"id": "j1", "session_id": "s1", "state": "queued", "plan": ["stage1", "export"],
           "current_stage": None, "progress": 0.0, "stages": {}, "error": None, "attempts": 0,
           "avatar_id": None, "created_at": None, "updated_at": None, "finished_at": None}

    def handler(request: httpx.Request) -> httpx.Response:
        seen.append((request.method, request.url.path, request.content))
        if request.content and b"stage3" in request.content:
            return httpx.Response(403, json={"detail": "this tenant's jobs may run up to "
                                             "stage1; asked for stage3"})
        return httpx.Response(202, json=job)

    with DeltaClient("http://delta.test", "dk_secret",
                     transport=httpx.MockTransport(handler)) as api:
        assert api.finalise("s1").plan == ["stage1", "export"]
        assert api.finalise("s1", until="stage1").id == "j1"
        with pytest.raises(DeltaClientError) as refused:
            api.finalise("s1", until="stage3")
    assert refused.value.status == 403 and "up to stage1" in refused.value.detail
    assert not refused.value.retryable
    assert [(m, p) for m, p, _ in seen] == [("POST", "/v1/sessions/s1/finalise")] * 3
    assert seen[0][2] == b"" and json.loads(seen[1][2]) == {"until": "stage1"}


def test_an_export_being_made_is_polled_until_it_is_there(tmp_path, monkeypatch):
    import delta_client.client

    monkeypatch.setattr(delta_client.client.time, "sleep", lambda s: None)
    polls = []

    def handler(request: httpx.Request) -> httpx.Response:
        if request.url.host == "s3.test":
            return httpx.Response(200, content=b"ply made")
        polls.append(dict(request.url.params))
        if len(polls) < 3:
            return httpx.Response(202, json={"detail": "being made"},
                                  headers={"Location": "/v1/avatars/a1.ply?lod=2",
                                           "Retry-After": "2"})
        return httpx.Response(307, headers={"Location": "http://s3.test/e?sig=1"})

    with DeltaClient("http://delta.test", "dk_secret",
                     transport=httpx.MockTransport(handler)) as api:
        dest = api.download_avatar("a1", tmp_path / "a.ply", fmt="ply", lod=2)
    assert dest.read_bytes() == b"ply made" and polls == [{"lod": "2"}] * 3


def _job(state: str, stages: dict, plan=("stage1", "stage2", "stage3", "export"),
         avatar_id: str | None = "a1") -> dict:
    return {"id": "j1", "session_id": "s1", "state": state, "plan": list(plan),
            "current_stage": None, "progress": 0.5, "stages": stages, "error": None,
            "attempts": 1, "avatar_id": avatar_id, "created_at": None, "updated_at": None,
            "finished_at": None}


DONE1 = {"state": "done", "progress": 1.0, "stats": {"avatar": {"stage": "stage1"}}}
RUNNING = {"state": "running", "progress": 0.3}


def test_wait_for_a_stage_returns_once_its_avatar_is_published_and_it_downloads_by_name(
        tmp_path):
    answers = iter([_job("running", {"stage1": RUNNING}, avatar_id=None),
                    _job("running", {"stage1": DONE1, "stage2": RUNNING})])
    seen = []

    def handler(request: httpx.Request) -> httpx.Response:
        seen.append((request.url.path, dict(request.url.params)))
        if request.url.path == "/v1/jobs/j1":
            return httpx.Response(200, json=next(answers))
        return httpx.Response(200, content=b"glTF stage 1")

    with DeltaClient("http://delta.test", "dk_secret",
                     transport=httpx.MockTransport(handler)) as api:
        job = api.wait("j1", stage="stage1", poll_s=0.01)
        assert job.state == "running" and job.avatar_stages == ["stage1"]
        api.download_avatar(job.avatar_id, tmp_path / "preview.glb", stage="stage1")
        with pytest.raises(ValueError, match="stage must be one of"):
            api.wait("j1", stage="stage4")
    assert (tmp_path / "preview.glb").read_bytes() == b"glTF stage 1"
    assert seen[-1] == ("/v1/avatars/a1.glb", {"stage": "stage1"})


def test_wait_for_a_stage_the_job_does_not_reach():
    answers = iter([_job("running", {"stage1": RUNNING}, plan=("stage1", "export")),
                    _job("failed", {"stage1": {"state": "failed", "progress": 0.4}})])

    def handler(request: httpx.Request) -> httpx.Response:
        return httpx.Response(200, json=next(answers))

    from delta_client import JobFailed

    with DeltaClient("http://delta.test", "dk_secret",
                     transport=httpx.MockTransport(handler)) as api:
        with pytest.raises(ValueError, match="runs stage1, export: no stage2"):
            api.wait("j1", stage="stage2")
        with pytest.raises(JobFailed):
            api.wait("j1", stage="stage1", poll_s=0.01)


def test_measurements_are_the_values_and_the_details_the_whole_answer():
    doc = {"avatar_id": "a1", "stage": "stage1", "unit": "m", "method": "hull girths",
           "measurements": {"waist_girth": {
               "value": 0.7412, "unit": "m", "standard": "ISO 8559-1:2017 5.3.10 waist girth",
               "definition": "waist girth", "landmarks": ["Spine joint"],
               "uncertainty": None}},
           "values": {"waist_girth": 0.7412}}
    seen = []

    def handler(request: httpx.Request) -> httpx.Response:
        seen.append(str(request.url))
        return httpx.Response(200, json=doc)

    with DeltaClient("http://delta.test", "dk_secret",
                     transport=httpx.MockTransport(handler)) as api:
        assert api.measurements("a1") == {"waist_girth": 0.7412}
        details = api.measurement_details("a1", stage="stage1")
    assert details["measurements"]["waist_girth"]["standard"].startswith("ISO 8559-1")
    assert seen == ["http://delta.test/v1/avatars/a1/measurements",
                    "http://delta.test/v1/avatars/a1/measurements?stage=stage1"]
