import io

import pytest

from services.db import transaction
from services.models import Avatar, Job, ScanSession

pytestmark = pytest.mark.unit


def _avatar(gw) -> str:
    store = gw.client.app.state.storage
    store.put_file("jobs/j1/work/avatar.glb", io.BytesIO(b"glTF\x02\x00\x00\x00 made by export"))
    with transaction(gw.client.app.state.db) as db:
        session = ScanSession(state="finalised")
        db.add(session)
        db.flush()
        db.add(Job(id="j1", session_id=session.id, state="succeeded", stages={}))
        db.flush()
        avatar = Avatar(job_id="j1", session_id=session.id, glb_key="jobs/j1/work/avatar.glb",
                        work_prefix="jobs/j1/work", measurements={"height_m": 1.71})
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
    assert r.json() == {"height_m": 1.71}
    glb = gw.client.get(f"/v1/avatars/{aid}.glb", headers=gw.h("read"))
    assert glb.status_code == 200 and glb.content.startswith(b"glTF")
    assert glb.headers["content-type"] == "model/gltf-binary"
    assert f"avatar-{aid}.glb" in glb.headers["content-disposition"]


def test_bad_export_options_and_unknown_avatars(gateway):
    gw = gateway
    aid = _avatar(gw)
    r = gw.client.get(f"/v1/avatars/{aid}.glb", params={"pose": "sideways"},
                      headers=gw.h("read"))
    assert r.status_code == 422 and r.json()["detail"].startswith("query.pose: String should")
    r = gw.client.get(f"/v1/avatars/{aid}.glb", params={"texture_size": 10},
                      headers=gw.h("read"))
    assert r.status_code == 422
    r = gw.client.get("/v1/avatars/nope.ply", headers=gw.h("read"))
    assert r.status_code == 404 and "nope" in r.json()["detail"]
