import io
import time

import pytest

from services.db import transaction
from services.models import Avatar, Job, ScanSession

pytestmark = pytest.mark.unit
WORK = "tenants/default/jobs/j1/work"  # the default tenant's job j1


def _avatar(gw) -> str:
    store = gw.client.app.state.storage
    store.put_file(f"{WORK}/avatar.glb", io.BytesIO(b"glTF\x02\x00\x00\x00 made by export"))
    with transaction(gw.client.app.state.db) as db:
        session = ScanSession(state="finalised", tenant_id="default")
        db.add(session)
        db.flush()
        db.add(Job(id="j1", session_id=session.id, state="succeeded", stages={},
                   tenant_id="default"))
        db.flush()
        avatar = Avatar(job_id="j1", session_id=session.id, tenant_id="default",
                        glb_key=f"{WORK}/avatar.glb",
                        work_prefix=WORK, measurements={"height_m": 1.71})
        db.add(avatar)
        db.flush()
        return avatar.id


def test_metadata_measurements_and_streamed_glb(gateway):
    gw = gateway
    aid = _avatar(gw)
    meta = gw.client.get(f"/v1/avatars/{aid}", headers=gw.h("read")).json()
    assert meta["measurements"] == {"height_m": 1.71}
    assert meta["downloads"]["glb"] == f"/v1/avatars/{aid}.glb"
    r = gw.client.get(f"/v1/avatars/{aid}/measurements", headers=gw.h("read"))
    assert r.json()["values"] == {"height_m": 1.71}
    glb = gw.client.get(f"/v1/avatars/{aid}.glb", headers=gw.h("read"))
    assert glb.status_code == 200 and glb.content.startswith(b"glTF")
    assert glb.headers["content-type"] == "model/gltf-binary"
    assert f"avatar-{aid}.glb" in glb.headers["content-disposition"]


MARGINAL = ("the fit explains the depth only in part: median residual 14.0 mm, 75% of the "
            "points explained")
NO_COLOUR = "the recording has no colour: the avatar is untextured"


@pytest.mark.parametrize(("stage2", "textured"), [({"textured": False, "warnings": [NO_COLOUR]},
                                                    False), ({}, True)],
                         ids=["no-colour", "textured"])
def test_the_avatar_resource_carries_the_fit_warnings_and_whether_it_is_textured(
        gateway, stage2, textured):
    """A marginal fit's warning (stage 1's statistics) reaches ``GET /v1/avatars/{id}``, and so
    does the untextured avatar of a recording without colour."""
    gw = gateway
    aid = _avatar(gw)
    with transaction(gw.client.app.state.db) as db:
        avatar = db.get(Avatar, aid)
        avatar.stats = {"stage1": {"warnings": [MARGINAL]}, "stage2": stage2,
                        "stage3": {"warnings": []}, "export": {"glb_bytes": 10}}
    meta = gw.client.get(f"/v1/avatars/{aid}", headers=gw.h("read")).json()
    assert meta["stage"] == "stage3" and meta["textured"] is textured
    assert meta["warnings"] == [MARGINAL, *stage2.get("warnings", [])]


def test_stage_1_s_avatar_is_untextured_and_without_warnings_when_there_are_none(gateway):
    gw = gateway
    meta = gw.client.get(f"/v1/avatars/{_avatar(gw)}", headers=gw.h("read")).json()
    assert meta["stage"] == "stage1" and meta["textured"] is False and meta["warnings"] == []


def test_poses_are_served_when_the_export_wrote_them(gateway):
    gw = gateway
    aid = _avatar(gw)
    assert gw.client.get(f"/v1/avatars/{aid}/poses", headers=gw.h("read")).status_code == 404
    gw.client.app.state.storage.put_file(f"{WORK}/avatar/poses.json",
                                         io.BytesIO(b'{"frames": [{"index": 0}]}'))
    r = gw.client.get(f"/v1/avatars/{aid}/poses", headers=gw.h("read"))
    assert r.status_code == 200 and r.json() == {"frames": [{"index": 0}]}


def test_bad_export_options_and_unknown_avatars(gateway):
    gw = gateway
    aid = _avatar(gw)
    r = gw.client.get(f"/v1/avatars/{aid}.glb", params={"pose": "sideways"},
                      headers=gw.h("read"))
    assert r.status_code == 422 and r.json()["detail"].startswith("query.pose: String should")
    r = gw.client.get(f"/v1/avatars/{aid}.glb", params={"texture_size": 10},
                      headers=gw.h("read"))
    assert r.status_code == 422
    r = gw.client.get(f"/v1/avatars/{aid}.glb", params={"subdivisions": 3},
                      headers=gw.h("read"))
    assert r.status_code == 422 and "subdivisions" in r.json()["detail"]
    assert not list(gw.client.app.state.storage.list(f"{WORK}/exports"))
    r = gw.client.get("/v1/avatars/nope.ply", headers=gw.h("read"))
    assert r.status_code == 404 and "nope" in r.json()["detail"]


@pytest.mark.integration
def test_s3_downloads_are_presigned_redirects(tmp_path, seaweedfs):
    import httpx

    from tests.services.api.conftest import make_gateway

    gw = make_gateway(tmp_path, storage_url=f"s3://{seaweedfs.bucket}/t",
                      s3_endpoint_url=seaweedfs.endpoint, s3_access_key=seaweedfs.access_key,
                      s3_secret_key=seaweedfs.secret_key, download_ttl_s=60)
    aid = _avatar(gw)
    r = gw.client.get(f"/v1/avatars/{aid}.glb", headers=gw.h("read"), follow_redirects=False)
    assert r.status_code == 307
    url = r.headers["location"]
    assert url.startswith(seaweedfs.endpoint) and ("Expires=" in url or "X-Amz-Expires" in url)
    body = httpx.get(url)
    assert body.status_code == 200 and body.content.startswith(b"glTF")
    assert httpx.get(url.replace("Signature=", "Signature=x")).status_code == 403


# --- exports made by a worker (#31, defect 10) ----------------------------------------------


@pytest.fixture()
def export_queue(monkeypatch) -> list[tuple]:
    """What the gateway sends to the export queue, instead of a broker."""
    sent: list[tuple] = []
    monkeypatch.setattr("services.api.routes.avatars.send_export",
                        lambda celery, *args: sent.append(args))
    return sent


def _worker_makes(gw, monkeypatch, args: tuple, made: bytes | Exception) -> None:
    """``delta.export_file`` as a worker runs it, on the gateway's storage and database."""
    from delta_core import pipeline
    from services.worker import runner, tasks

    def export_avatar(work, fmt, **options):
        if isinstance(made, Exception):
            raise made
        return made

    monkeypatch.setattr(pipeline, "export_avatar", export_avatar)
    settings = gw.settings
    monkeypatch.setattr(runner, "context", lambda: runner.WorkerContext(
        settings, gw.client.app.state.db, gw.client.app.state.storage))
    try:
        tasks.export_file.run(*args)
    except Exception as exc:  # Ignore: the task stops (its reason in the marker)
        assert type(exc).__name__ == "Ignore", exc


def test_an_export_is_made_by_a_worker_once_per_option_set_and_then_served(
        gateway, export_queue, monkeypatch):
    gw = gateway
    aid = _avatar(gw)
    url = f"/v1/avatars/{aid}.ply"
    t0 = time.monotonic()
    r = gw.client.get(url, params={"lod": 2}, headers=gw.h("admin"))
    assert r.status_code == 202 and time.monotonic() - t0 < 2  # nothing made here
    assert r.headers["location"] == f"{url}?lod=2" and r.headers["retry-after"]
    (args,) = export_queue
    assert args[:3] == (aid, "ply", {"lod": 2, "stage": "stage1"})
    # polled while it is being made: not sent again
    assert gw.client.get(url, params={"lod": 2}, headers=gw.h("admin")).status_code == 202
    assert len(export_queue) == 1
    _worker_makes(gw, monkeypatch, args, b"ply made by the worker")
    r = gw.client.get(url, params={"lod": 2}, headers=gw.h("read"))  # a read key gets it
    assert r.status_code == 200 and r.content == b"ply made by the worker"
    assert len(export_queue) == 1
    # another option set is another export
    assert gw.client.get(url, params={"lod": 1}, headers=gw.h("admin")).status_code == 202
    assert [a[2] for a in export_queue] == [{"lod": 2, "stage": "stage1"},
                                            {"lod": 1, "stage": "stage1"}]


def test_engine_and_delivery_options_reach_the_export_and_bad_ones_answer_422(
        gateway, export_queue):
    gw = gateway
    aid = _avatar(gw)
    url = f"/v1/avatars/{aid}.glb"
    options = {"animation": "true", "in_place": "true", "rig": "mixamo",
               "compression": "quantize", "texture_format": "webp"}
    assert gw.client.get(url, params=options, headers=gw.h("admin")).status_code == 202
    assert gw.client.get(url, params={"preset": "web"}, headers=gw.h("admin")).status_code \
        == 202
    assert [a[2] for a in export_queue] == [
        {"animation": True, "in_place": True, "rig": "mixamo", "compression": "quantize",
         "texture_format": "webp", "stage": "stage1"}, {"preset": "web", "stage": "stage1"}]
    for name, value in (("rig", "biped"), ("compression", "zip"), ("texture_format", "gif"),
                        ("preset", "print")):
        r = gw.client.get(url, params={name: value}, headers=gw.h("admin"))
        assert r.status_code == 422 and name in r.json()["detail"], r.text
    assert len(export_queue) == 2


def test_a_read_key_gets_exports_already_made_but_cannot_have_one_made(
        gateway, export_queue):
    gw = gateway
    aid = _avatar(gw)
    r = gw.client.get(f"/v1/avatars/{aid}.obj.zip", headers=gw.h("read"))
    assert r.status_code == 403 and "upload scope" in r.json()["detail"]
    assert export_queue == []
    glb = gw.client.get(f"/v1/avatars/{aid}.glb", headers=gw.h("read"))  # the stage's own
    assert glb.status_code == 200 and glb.content.startswith(b"glTF")


def test_options_the_avatar_cannot_honour_answer_400_with_the_workers_reason(
        gateway, export_queue, monkeypatch):
    from delta_core.errors import FitError

    gw = gateway
    aid = _avatar(gw)
    url = f"/v1/avatars/{aid}.glb"
    assert gw.client.get(url, params={"subdivisions": 1},
                         headers=gw.h("admin")).status_code == 202
    _worker_makes(gw, monkeypatch, export_queue[0], FitError("this avatar has no "
                                                             "displacement map"))
    for scope in ("admin", "read"):
        r = gw.client.get(url, params={"subdivisions": 1}, headers=gw.h(scope))
        assert r.status_code == 400 and "displacement map" in r.json()["detail"]
    assert len(export_queue) == 1


def test_an_export_asked_for_while_the_broker_is_down_answers_503(gateway, monkeypatch):
    from services.errors import Unavailable

    def down(*args):
        raise Unavailable("could not queue the export, broker unreachable: refused")

    monkeypatch.setattr("services.api.routes.avatars.send_export", down)
    gw = gateway
    aid = _avatar(gw)
    r = gw.client.get(f"/v1/avatars/{aid}.ply", headers=gw.h("admin"))
    assert r.status_code == 503 and r.headers["retry-after"]
    assert not list(gw.client.app.state.storage.list(f"{WORK}/exports"))  # no marker left



def test_the_quality_estimate_and_its_coverage_map(gateway):
    from delta_core.geometry.coverage import REGIONS
    from delta_core.quality import estimate_quality

    gw = gateway
    aid = _avatar(gw)
    meta = gw.client.get(f"/v1/avatars/{aid}", headers=gw.h("read")).json()
    assert meta["quality"] is None and "coverage" not in meta["downloads"]
    regions = {n: {"covered": 0.0 if n == "torso_back" else 0.9, "seen": 0.0
                   if n == "torso_back" else 0.9, "mean_frames": 3.0, "area_m2": 0.1}
               for n in REGIONS}
    fits = [{"index": i, "residual_mm": 2.7, "inlier_ratio": 0.999} for i in range(8)]
    quality = estimate_quality("stage1", regions, {"stage1": {"frames": 8, "frames_used": 8,
                                                              "fits": fits}}, 45.0)
    with transaction(gw.client.app.state.db) as db:
        db.get(Avatar, aid).stats = {"export": {"glb_bytes": 9, "quality": quality}}
    meta = gw.client.get(f"/v1/avatars/{aid}", headers=gw.h("read")).json()
    assert meta["quality"]["rescan_advised"] is True
    assert "the back was never seen" in meta["quality"]["reasons"]
    assert meta["quality"]["measurements"]["waist_girth"]["interval_90_mm"][1] > 0
    assert meta["downloads"]["coverage"] == f"/v1/avatars/{aid}/coverage.png"
    url = meta["downloads"]["coverage"]
    assert gw.client.get(url, headers=gw.h("read")).status_code == 404
    gw.client.app.state.storage.put_file(f"{WORK}/coverage.png", io.BytesIO(b"\x89PNG map"))
    r = gw.client.get(url, headers=gw.h("read"))
    assert r.status_code == 200 and r.content.startswith(b"\x89PNG")
    assert r.headers["content-type"] == "image/png"


def test_measurements_carry_unit_definition_landmarks_and_uncertainty(gateway):
    """Each measurement with its unit, ISO clause, definition and landmarks; its uncertainty
    from the quality estimate when the avatar has one (null before)."""
    from delta_core.geometry.coverage import REGIONS
    from delta_core.quality import estimate_quality

    gw = gateway
    aid = _avatar(gw)
    with transaction(gw.client.app.state.db) as db:
        db.get(Avatar, aid).measurements = {"waist_girth": 0.7412, "height": 1.70123456}
    doc = gw.client.get(f"/v1/avatars/{aid}/measurements", headers=gw.h("read")).json()
    waist = doc["measurements"]["waist_girth"]
    assert (waist["value"], waist["unit"], doc["unit"]) == (0.7412, "m", "m")
    assert waist["standard"].startswith("ISO 8559-1") and "5.3.10" in waist["definition"]
    assert waist["landmarks"] and waist["uncertainty"] is None
    # as measured (the avatar's own figures), not rounded like measurements.json
    assert doc["values"] == {"waist_girth": 0.7412, "height": 1.70123456}
    assert doc["stage"] == "stage1"
    regions = {n: {"covered": 0.9, "seen": 0.9, "mean_frames": 3.0, "area_m2": 0.1}
               for n in REGIONS}
    fits = [{"index": i, "residual_mm": 2.7, "inlier_ratio": 0.999} for i in range(8)]
    quality = estimate_quality("stage1", regions, {"stage1": {"frames": 8, "frames_used": 8,
                                                              "fits": fits}}, 45.0)
    with transaction(gw.client.app.state.db) as db:  # as the export stage records them
        db.get(Avatar, aid).stats = {"export": {"glb_bytes": 9, "quality": quality,
                                                "measurements": {"waist_girth": 0.7412}}}
    doc = gw.client.get(f"/v1/avatars/{aid}/measurements", headers=gw.h("read")).json()
    error = doc["measurements"]["waist_girth"]["uncertainty"]
    assert error == quality["measurements"]["waist_girth"]
    assert error["interval_90_mm"][1] > 0


def test_poses_are_declared_with_their_schema(gateway):
    spec = gateway.client.get("/openapi.json").json()
    op = spec["paths"]["/v1/avatars/{avatar_id}/poses"]["get"]
    assert op["responses"]["200"]["content"]["application/json"]["schema"] == {
        "$ref": "#/components/schemas/PosesPublic"}
    assert "307" in op["responses"]
    frame = spec["components"]["schemas"]["JointPosePublic"]["properties"]
    assert {"index", "t_ms", "joints", "joints_m", "theta", "trans_m"} <= set(frame)


# --- progressive delivery: an avatar per stage (#24) ----------------------------------------


def _running_job(gw, plan: list[str]) -> None:
    with transaction(gw.client.app.state.db) as db:
        session = ScanSession(state="finalised", tenant_id="default", recording_key="r.tar")
        db.add(session)
        db.flush()
        db.add(Job(id="j1", session_id=session.id, state="queued", stages={}, plan=plan,
                   tenant_id="default"))


def _publish(gw, stage: str, stats: dict, files: dict[str, bytes]) -> None:
    """``stage`` of job j1 finishes as a worker records it, having stored ``files``."""
    from services import jobs

    for name, body in files.items():
        gw.client.app.state.storage.put_file(f"{WORK}/{name}", io.BytesIO(body))
    with transaction(gw.client.app.state.db) as db:
        assert jobs.claim_stage(db, "j1", stage, 20.0).outcome == "run"
    with transaction(gw.client.app.state.db) as db:
        assert jobs.complete_stage(db, "j1", stage, 1.0, stats)


def test_a_stages_avatar_is_served_until_a_better_one_lands_then_stays_by_name(
        gateway, export_queue):
    gw = gateway
    _running_job(gw, ["stage1", "stage2", "export"])
    _publish(gw, "stage1", {"frames": 4, "avatar": {"stage": "stage1", "glb_bytes": 12,
                                                    "measurements": {"height_m": 1.6}}},
             {"avatar/stage1/avatar.glb": b"glTF stage 1", "avatar/stage1/poses.json":
              b'{"frames": [1]}'})
    with gw.client.app.state.db() as db:
        aid = db.get(Job, "j1").avatar_id
    meta = gw.client.get(f"/v1/avatars/{aid}", headers=gw.h("read")).json()
    assert (meta["stage"], meta["stages"], meta["measurements"]) == (
        "stage1", ["stage1"], {"height_m": 1.6})
    first = gw.client.get(f"/v1/avatars/{aid}.glb", headers=gw.h("read"))
    assert first.content == b"glTF stage 1" and first.headers["delta-avatar-stage"] == "stage1"
    r = gw.client.get(f"/v1/avatars/{aid}.glb", params={"stage": "stage2"},
                      headers=gw.h("read"))
    assert r.status_code == 404 and "published stages: stage1" in r.json()["detail"]
    r = gw.client.get(f"/v1/avatars/{aid}.glb", params={"stage": "stage9"},
                      headers=gw.h("read"))
    assert r.status_code == 422 and "stage" in r.json()["detail"]
    # an export of the stage-1 avatar is made from stage 1's result
    assert gw.client.get(f"/v1/avatars/{aid}.ply", headers=gw.h("admin")).status_code == 202

    _publish(gw, "stage2", {"frames": 4}, {})
    _publish(gw, "export", {"glb_bytes": 12, "measurements": {"height_m": 1.7}},
             {"avatar/avatar.glb": b"glTF stage 2", "avatar/poses.json": b'{"frames": [2]}'})
    meta = gw.client.get(f"/v1/avatars/{aid}", headers=gw.h("read")).json()
    assert (meta["stage"], meta["stages"], meta["measurements"]) == (
        "stage2", ["stage1", "stage2"], {"height_m": 1.7})
    best = gw.client.get(f"/v1/avatars/{aid}.glb", headers=gw.h("read"))
    assert best.content == b"glTF stage 2" and best.headers["delta-avatar-stage"] == "stage2"
    assert best.headers["etag"] != first.headers["etag"]
    again = gw.client.get(f"/v1/avatars/{aid}.glb", params={"stage": "stage1"},
                          headers=gw.h("read"))
    assert again.content == b"glTF stage 1" and again.headers["etag"] == first.headers["etag"]
    measured = gw.client.get(f"/v1/avatars/{aid}/measurements", params={"stage": "stage1"},
                             headers=gw.h("read")).json()
    assert (measured["values"], measured["stage"]) == ({"height_m": 1.6}, "stage1")
    assert gw.client.get(f"/v1/avatars/{aid}/poses", headers=gw.h("read")).json() == {
        "frames": [2]}
    assert gw.client.get(f"/v1/avatars/{aid}/poses", params={"stage": "stage1"},
                         headers=gw.h("read")).json() == {"frames": [1]}
    # exports are kept per stage: the best one's is another export than stage 1's
    assert gw.client.get(f"/v1/avatars/{aid}.ply", headers=gw.h("admin")).status_code == 202
    assert [(a[2], a[3].rsplit("/", 1)[1].split("-")[0]) for a in export_queue] == [
        ({"stage": "stage1"}, "stage1"), ({"stage": "stage2"}, "stage2")]
    assert gw.client.delete(f"/v1/avatars/{aid}", headers=gw.h("admin")).status_code == 204


def test_deleting_the_avatar_of_a_running_job_cancels_the_job(gateway):
    gw = gateway
    _running_job(gw, ["stage1", "stage2", "export"])
    _publish(gw, "stage1", {"avatar": {"stage": "stage1"}}, {"avatar/stage1/avatar.glb": b"glTF"})
    with gw.client.app.state.db() as db:
        aid = db.get(Job, "j1").avatar_id
    assert gw.client.delete(f"/v1/avatars/{aid}", headers=gw.h("admin")).status_code == 204
    with gw.client.app.state.db() as db:
        job = db.get(Job, "j1")
        assert job.state == "cancelled" and job.avatar_id is None
    assert not list(gw.client.app.state.storage.list(WORK))
