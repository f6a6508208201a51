import io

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
    assert r.json() == {"height_m": 1.71}
    glb = gw.client.get(f"/v1/avatars/{aid}.glb", headers=gw.h("read"))
    assert glb.status_code == 200 and glb.content.startswith(b"glTF")
    assert glb.headers["content-type"] == "model/gltf-binary"
    assert f"avatar-{aid}.glb" in glb.headers["content-disposition"]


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
    r = gw.client.get(f"/v1/avatars/{aid}.glb", params={"lod": "2"}, headers=gw.h("read"))
    assert r.status_code == 400 and r.json()["detail"]  # export attempted: no fit in work/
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
