import base64
import hashlib

import pytest

pytestmark = pytest.mark.unit

TUS = {"Tus-Resumable": "1.0.0"}
OCTETS = {"Content-Type": "application/offset+octet-stream", **TUS}


def _b64(s: str) -> str:
    return base64.b64encode(s.encode()).decode()


def _create(gw, sid: str, length: int):
    return gw.client.post("/v1/uploads/", headers=gw.h(**TUS, **{
        "Upload-Length": str(length),
        "Upload-Metadata": f"session_id {_b64(sid)},filename {_b64('rec.tar')}"}))


def _patch(gw, url: str, offset: int, data: bytes, checksum: bytes | None = None):
    extra = {"Upload-Offset": str(offset)}
    if checksum is not None:
        extra["Upload-Checksum"] = "sha1 " + base64.b64encode(checksum).decode()
    return gw.client.patch(url, content=data, headers=gw.h(**OCTETS, **extra))


def _offset(gw, url: str) -> int:
    r = gw.client.head(url, headers=gw.h(**TUS))
    assert r.status_code == 200 and r.headers["cache-control"] == "no-store"
    return int(r.headers["upload-offset"])


@pytest.fixture()
def sid(gateway) -> str:
    return gateway.client.post("/v1/sessions", json={}, headers=gateway.h()).json()["id"]


def test_options_announce_the_extensions(gateway):
    r = gateway.client.options("/v1/uploads/")
    assert r.status_code == 204 and r.headers["tus-version"] == "1.0.0"
    assert set(r.headers["tus-extension"].split(",")) == {"creation", "termination", "checksum",
                                                          "expiration"}
    assert "sha1" in r.headers["tus-checksum-algorithm"]


def test_chunks_with_checksums_then_complete(gateway, sid, recording_tar):
    gw, data = gateway, recording_tar.read_bytes()
    r = _create(gw, sid, len(data))
    assert r.status_code == 201 and r.headers["tus-resumable"] == "1.0.0"
    url = r.headers["location"]
    half = len(data) // 2
    bad = _patch(gw, url, 0, data[:half], hashlib.sha1(b"other").digest())
    assert bad.status_code == 460 and "checksum" in bad.json()["detail"].lower()
    assert _offset(gw, url) == 0
    ok = _patch(gw, url, 0, data[:half], hashlib.sha1(data[:half]).digest())
    assert ok.status_code == 204 and ok.headers["upload-offset"] == str(half)
    assert _offset(gw, url) == half
    stale = _patch(gw, url, 0, data[:half])
    assert stale.status_code == 409 and str(half) in stale.json()["detail"]
    assert gw.client.get(f"/v1/sessions/{sid}", headers=gw.h()).json()["state"] == "open"
    done = _patch(gw, url, half, data[half:], hashlib.sha1(data[half:]).digest())
    assert done.status_code == 204 and done.headers["upload-offset"] == str(len(data))
    s = gw.client.get(f"/v1/sessions/{sid}", headers=gw.h()).json()
    assert s["state"] == "uploaded" and s["recording_bytes"] == len(data)
    stored = f"tenants/default/sessions/{sid}/recording.tar"  # the fixture's default tenant
    assert gw.client.app.state.storage.open(stored).read() == data
    assert not any((gw.settings.data_dir / "uploads").glob("*.part"))


def test_protocol_errors_are_4xx_json(tmp_path):
    from tests.services.api.conftest import make_gateway

    gw = make_gateway(tmp_path, max_upload_mb=1)
    sid = gw.client.post("/v1/sessions", json={}, headers=gw.h()).json()["id"]
    r = gw.client.post("/v1/uploads/", headers=gw.h(**{"Upload-Length": "10"}))
    assert r.status_code == 412 and "Tus-Resumable" in r.json()["detail"]
    r = _create(gw, sid, (1 << 20) + 1)
    assert r.status_code == 413 and "MiB" in r.json()["detail"]
    r = gw.client.post("/v1/uploads/", headers=gw.h(**TUS, **{"Upload-Length": "10"}))
    assert r.status_code == 400 and "session_id" in r.json()["detail"]
    r = _create(gw, "nope", 10)
    assert r.status_code == 404
    url = _create(gw, sid, 10).headers["location"]
    r = _patch(gw, url, 0, b"x" * 11)
    assert r.status_code == 400 and "Upload-Length" in r.json()["detail"]
    assert _offset(gw, url) == 0
    r = gw.client.patch(url, content=b"x", headers=gw.h(**TUS, **{"Upload-Offset": "0"}))
    assert r.status_code == 415


def test_not_an_archive_is_refused_on_completion(gateway, sid):
    gw = gateway
    url = _create(gw, sid, 600).headers["location"]
    r = _patch(gw, url, 0, b"no archive here" * 40)
    assert r.status_code == 422 and "not a recording archive" in r.json()["detail"]
    assert list(gw.client.app.state.storage.list("sessions")) == []
    assert gw.client.get(f"/v1/sessions/{sid}", headers=gw.h()).json()["state"] == "open"


def test_termination_removes_the_partial_file(gateway, sid):
    gw = gateway
    url = _create(gw, sid, 100).headers["location"]
    assert _patch(gw, url, 0, b"y" * 40).status_code == 204
    assert any((gw.settings.data_dir / "uploads").glob("*.part"))
    assert gw.client.delete(url, headers=gw.h(**TUS)).status_code == 204
    assert not any((gw.settings.data_dir / "uploads").glob("*.part"))
    assert gw.client.head(url, headers=gw.h(**TUS)).status_code == 404


def test_incomplete_uploads_expire_and_are_purged(gateway, sid):
    from datetime import timedelta

    from services.db import transaction
    from services.models import Upload

    gw = gateway
    r = _create(gw, sid, 100)
    assert r.headers["upload-expires"].endswith("GMT")
    url = r.headers["location"]
    assert _patch(gw, url, 0, b"z" * 10).status_code == 204
    upload_id = url.rsplit("/", 1)[1]
    with transaction(gw.client.app.state.db) as db:
        up = db.get(Upload, upload_id)
        up.created_at = up.created_at - timedelta(hours=gw.settings.upload_expiry_h + 1)
    r = gw.client.head(url, headers=gw.h(**TUS))
    assert r.status_code == 410
    assert _patch(gw, url, 10, b"z").status_code == 410
    part = gw.settings.data_dir / "uploads" / f"{upload_id}.part"
    assert part.exists()
    _create(gw, sid, 100)  # creating the next upload purges expired ones
    assert not part.exists() and gw.client.head(url, headers=gw.h(**TUS)).status_code == 404


def test_partial_files_without_an_upload_go_once_expired(gateway, sid):
    import os
    import time

    gw = gateway
    spool = gw.settings.data_dir / "uploads"
    spool.mkdir(parents=True, exist_ok=True)
    stale, recent = spool / f"{'a' * 32}.part", spool / f"{'b' * 32}.part"
    for part in (stale, recent):
        part.write_bytes(b"left by a purged tenant")
    old = time.time() - (gw.settings.upload_expiry_h + 1) * 3600
    os.utime(stale, (old, old))
    kept = _create(gw, sid, 100).headers["location"].rsplit("/", 1)[1]
    assert not stale.exists() and recent.exists() and (spool / f"{kept}.part").exists()


@pytest.mark.parametrize("zone", ["timezone0", "zoneinfo", "naive", "plus2"])
def test_upload_expires_is_an_http_date_whatever_the_zone_object(zone):
    from datetime import datetime, timedelta, timezone
    from zoneinfo import ZoneInfo

    from services.api.routes.uploads import _expires_header
    from services.models import Upload

    base = datetime(2026, 3, 1, 12, 0, 0)
    created = {"timezone0": base.replace(tzinfo=timezone(timedelta(0))),
               "zoneinfo": base.replace(tzinfo=ZoneInfo("Etc/UTC")),
               "naive": base,
               "plus2": (base + timedelta(hours=2)).replace(tzinfo=timezone(timedelta(hours=2)))}
    upload = Upload(created_at=created[zone], length=1)

    class Settings:
        upload_expiry_h = 24

    expires = _expires_header(upload, Settings())
    assert expires == {"Upload-Expires": "Mon, 02 Mar 2026 12:00:00 GMT"}


def test_utc_datetime_gives_the_utc_zone_object_whatever_the_driver_gives():
    from datetime import UTC, datetime, timedelta, timezone

    from services.models import UTCDateTime

    t = UTCDateTime()
    plus2 = datetime(2026, 3, 1, 14, tzinfo=timezone(timedelta(hours=2)))
    for value in (datetime(2026, 3, 1, 12), datetime(2026, 3, 1, 12, tzinfo=timezone(timedelta(0))),
                  plus2):
        out = t.process_result_value(value, None)
        assert out.tzinfo is UTC and out == datetime(2026, 3, 1, 12, tzinfo=UTC)
    assert t.process_result_value(None, None) is None


def test_a_refused_tus_upload_leaves_nothing_stored_and_the_session_says_why(gateway, sid):
    gw, data = gateway, b"not an archive" * 100
    url = _create(gw, sid, len(data)).headers["location"]
    r = _patch(gw, url, 0, data)
    assert r.status_code == 422
    s = gw.client.get(f"/v1/sessions/{sid}", headers=gw.h("read")).json()
    assert s["state"] == "open" and "not a recording archive" in s["error"]
    store = gw.client.app.state.storage
    assert list(store.list(f"tenants/default/sessions/{sid}")) == []
    assert not any((gw.settings.data_dir / "uploads").glob("*.part"))
