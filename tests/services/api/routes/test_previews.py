import io

import numpy as np
import pytest
from PIL import Image

from tests.services.conftest import write_recording

pytestmark = pytest.mark.unit


def _session_with_recording(gw, tmp_path) -> str:
    from delta_core.io.recording import pack_recording

    archive = pack_recording(write_recording(tmp_path / "rec", frames=3), tmp_path / "rec.tar")
    sid = gw.client.post("/v1/sessions", json={}, headers=gw.h("upload")).json()["id"]
    r = gw.client.put(f"/v1/sessions/{sid}/recording", content=archive.read_bytes(),
                      headers=gw.h("upload"))
    assert r.status_code == 200, r.text
    return sid


def test_preview_is_depth_beside_colour_and_kept(gateway, tmp_path):
    gw = gateway
    sid = _session_with_recording(gw, tmp_path)
    r = gw.client.get(f"/v1/sessions/{sid}/preview.jpg", params={"frames": 3},
                      headers=gw.h("read"))
    assert r.status_code == 200 and r.headers["content-type"] == "image/jpeg"
    sheet = np.asarray(Image.open(io.BytesIO(r.content)).convert("RGB"))
    # 3 frames, two a row: 2 rows of 64x48 depth + 64x48 colour tiles, 2 pairs wide
    assert sheet.shape == (96, 256, 3)
    depth_tile = sheet[:48, :64].astype(int)
    # the box (1.5 m, nearest: dark violet) in front of the wall (2 m, farthest: yellow)
    box, wall = depth_tile[24, 24], depth_tile[2, 2]
    assert box[1] < 40 and box[2] > 50 and wall[0] > 200 and wall[1] > 190 and wall[2] < 90
    assert sheet[48:, 128:].mean() < 5  # the empty fourth cell
    store = gw.client.app.state.storage
    assert [k for k in store.list("") if sid in k and k.endswith(".jpg")]
    again = gw.client.get(f"/v1/sessions/{sid}/preview.jpg", params={"frames": 3},
                          headers=gw.h("read"))
    assert again.content == r.content


def test_preview_needs_a_recording_and_a_key(gateway):
    gw = gateway
    sid = gw.client.post("/v1/sessions", json={}, headers=gw.h("upload")).json()["id"]
    r = gw.client.get(f"/v1/sessions/{sid}/preview.jpg", headers=gw.h("read"))
    assert r.status_code == 404 and "no uploaded recording" in r.json()["detail"]
    assert gw.client.get(f"/v1/sessions/{sid}/preview.jpg").status_code == 401
    assert gw.client.get("/v1/sessions/nope/preview.jpg", headers=gw.h("read")).status_code == 404
    r = gw.client.get(f"/v1/sessions/{sid}/preview.jpg", params={"frames": 9},
                      headers=gw.h("read"))
    assert r.status_code == 422


def test_another_tenants_preview_is_not_found(gateway, tmp_path):
    from services.db import transaction
    from services.keys import create_key
    from services.tenants import create_tenant

    gw = gateway
    sid = _session_with_recording(gw, tmp_path)
    with transaction(gw.client.app.state.db) as db:
        create_tenant(db, "other")
        other = create_key(db, "other-read", ["read"], "other")[1]
    r = gw.client.get(f"/v1/sessions/{sid}/preview.jpg", headers={"X-API-Key": other})
    assert r.status_code == 404 and r.json()["detail"] == f"no scan session {sid!r}"
    assert gw.client.get(f"/v1/sessions/{sid}/preview.jpg", headers=gw.h("read")).status_code \
        == 200
