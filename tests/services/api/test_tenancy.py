"""Two tenants on one in-process gateway: nothing of one is visible to the other, and the
answer to another tenant's id is the answer to a missing one."""

from __future__ import annotations

import base64
import io
import secrets

import pytest

from services.db import transaction
from services.keys import create_key
from services.models import Avatar, Job, StagePart
from services.tenants import create_tenant, job_work_prefix
from tests.services.api.conftest import Gateway, make_gateway

pytestmark = pytest.mark.unit


class Tenants:
    """A gateway with tenants ``a`` and ``b`` (a key per scope each) and an operator key."""

    def __init__(self, gw: Gateway):
        self.gw, self.client = gw, gw.client
        self.keys: dict[str, dict[str, str]] = {}
        with transaction(self.client.app.state.db) as db:
            for tenant in ("a", "b"):
                create_tenant(db, tenant)
                self.keys[tenant] = {s: create_key(db, f"{tenant}-{s}", [s], tenant)[1]
                                     for s in ("upload", "read", "admin")}
            self.operator = create_key(db, "ops", ["operator"])[1]

    def h(self, tenant: str, scope: str = "admin", **extra: str) -> dict[str, str]:
        return {"X-API-Key": self.keys[tenant][scope], **extra}

    def session_with_avatar(self, tenant: str, recording: bytes) -> dict[str, str]:
        """A finalised session of ``tenant`` with an incomplete tus upload, its job and an
        avatar whose files are in the tenant's storage (as the export stage leaves them); and
        a second, open session."""
        c, h = self.client, self.h(tenant)
        sid = c.post("/v1/sessions", json={"label": tenant}, headers=h).json()["id"]
        r = c.post("/v1/uploads/", headers={  # an upload left incomplete
            **h, "Tus-Resumable": "1.0.0", "Upload-Length": "10",
            "Upload-Metadata": "session_id " + base64.b64encode(sid.encode()).decode()})
        upload_id = r.headers["location"].rsplit("/", 1)[1]
        assert c.put(f"/v1/sessions/{sid}/recording", content=recording,
                     headers=h).status_code == 200
        job_id = c.post(f"/v1/sessions/{sid}/finalise", headers=h).json()["id"]
        open_sid = c.post("/v1/sessions", json={}, headers=h).json()["id"]
        store = c.app.state.storage
        work = job_work_prefix(tenant, job_id)
        for name in ("avatar/avatar.glb", "avatar/poses.json", "stage1.npz",
                     "exports/0123456789abcdef.ply"):
            store.put_file(f"{work}/{name}", io.BytesIO(b"glTF" + tenant.encode() * 10))
        with transaction(c.app.state.db) as db:
            avatar = Avatar(job_id=job_id, session_id=sid, tenant_id=tenant,
                            glb_key=f"{work}/avatar/avatar.glb", work_prefix=work,
                            measurements={"height_m": 1.7})
            db.add(avatar)
            db.add(StagePart(job_id=job_id, stage="stage2", round=0, part=0, worker="w"))
            db.flush()
            db.get(Job, job_id).avatar_id = avatar.id
            aid = avatar.id
        return {"session": sid, "open_session": open_sid, "job": job_id, "avatar": aid,
                "upload": upload_id}


@pytest.fixture()
def tenants(tmp_path):
    gw = make_gateway(tmp_path)
    with gw.client:
        yield Tenants(gw)


def _requests(ids: dict[str, str]) -> list[tuple[str, str, dict]]:
    """Every route that takes an id, as (method, path, extra request arguments)."""
    s, j, a, u = ids["session"], ids["job"], ids["avatar"], ids["upload"]
    patch = {"headers": {"Tus-Resumable": "1.0.0", "Upload-Offset": "0",
                         "Content-Type": "application/offset+octet-stream"},
             "content": b"0123456789"}
    return [
        ("GET", f"/v1/sessions/{s}", {}),
        ("PUT", f"/v1/sessions/{ids['open_session']}/recording", {"content": b"x" * 600}),
        ("POST", f"/v1/sessions/{ids['open_session']}/finalise", {}),
        ("GET", f"/v1/sessions/{s}/preview.jpg", {}),
        ("DELETE", f"/v1/sessions/{s}", {}),
        ("GET", f"/v1/jobs/{j}", {}),
        ("GET", f"/v1/jobs/{j}/events", {}),
        ("POST", f"/v1/jobs/{j}/cancel", {}),
        ("POST", f"/v1/jobs/{j}/retry", {}),
        ("GET", f"/v1/avatars/{a}", {}),
        ("GET", f"/v1/avatars/{a}/measurements", {}),
        ("GET", f"/v1/avatars/{a}/poses", {}),
        ("GET", f"/v1/avatars/{a}.glb", {}),
        ("GET", f"/v1/avatars/{a}.ply", {}),
        ("GET", f"/v1/avatars/{a}.obj.zip", {}),
        ("DELETE", f"/v1/avatars/{a}", {}),
        ("HEAD", f"/v1/uploads/{u}", {"headers": {"Tus-Resumable": "1.0.0"}}),
        ("PATCH", f"/v1/uploads/{u}", patch),
        ("DELETE", f"/v1/uploads/{u}", {"headers": {"Tus-Resumable": "1.0.0"}}),
    ]


SAME_ID = {"X-Request-ID": "probe-1"}


def _masked(ids: dict[str, str], text: str) -> str:
    for value in ids.values():
        text = text.replace(value, "<id>")
    return text


def test_other_tenants_ids_answer_like_missing_ones(tenants, recording_tar):
    a = tenants.session_with_avatar("a", recording_tar.read_bytes())
    store = tenants.client.app.state.storage
    objects_before = sorted(store.list(""))
    guessed = {k: secrets.token_hex(len(v) // 2) for k, v in a.items()}
    for (method, path, kw), (_, guess_path, guess_kw) in zip(_requests(a), _requests(guessed),
                                                            strict=True):
        extra = {**kw.pop("headers", {}), **SAME_ID}  # the request id is in the body too
        theirs = tenants.client.request(method, path, headers=tenants.h("b", **extra), **kw)
        guessed_headers = {**guess_kw.pop("headers", {}), **SAME_ID}
        missing = tenants.client.request(method, guess_path,
                                         headers=tenants.h("b", **guessed_headers), **guess_kw)
        assert theirs.status_code == missing.status_code == 404, (method, path, theirs.text)
        if method != "HEAD":
            assert _masked(a, theirs.text) == _masked(guessed, missing.text), (method, path)
    tus = {"Tus-Resumable": "1.0.0", "Upload-Length": "10"}
    answers = []
    for sid in (a["open_session"], guessed["open_session"]):  # a tus upload into their session
        meta = "session_id " + base64.b64encode(sid.encode()).decode()
        answers.append(tenants.client.post("/v1/uploads/", headers=tenants.h(
            "b", **tus, **SAME_ID, **{"Upload-Metadata": meta})))
    assert [r.status_code for r in answers] == [404, 404]
    assert _masked(a, answers[0].text) == _masked(guessed, answers[1].text)
    assert sorted(store.list("")) == objects_before  # nothing was changed or made
    # the owner still sees everything
    assert tenants.client.get(f"/v1/avatars/{a['avatar']}.glb",
                              headers=tenants.h("a", "read")).status_code == 200


def test_lists_and_the_audit_log_hold_only_the_callers_tenant(tenants, recording_tar):
    a = tenants.session_with_avatar("a", recording_tar.read_bytes())
    c = tenants.client
    listed = c.get("/v1/jobs", headers=tenants.h("b", "read")).json()
    assert listed["total"] == 0 and listed["items"] == []
    by_session = c.get("/v1/jobs", params={"session_id": a["session"]},
                       headers=tenants.h("b", "read")).json()
    assert by_session["total"] == 0
    assert c.get("/v1/jobs", headers=tenants.h("a", "read")).json()["total"] == 1
    assert c.get("/v1/audit", headers=tenants.h("b")).json()["total"] == 0
    events = c.get("/v1/audit", headers=tenants.h("a")).json()["items"]
    actions = {e["action"] for e in events}
    assert {"session.create", "recording.upload", "job.create"} <= actions
    key_a = tenants.keys["a"]["admin"].split("_")[1]
    assert all(e["tenant_id"] == "a" and e["key_id"] == key_a for e in events)
    assert c.get("/v1/audit", headers=tenants.h("a", "read")).status_code == 403


def test_downloads_and_deletions_are_audited(tenants, recording_tar):
    a = tenants.session_with_avatar("a", recording_tar.read_bytes())
    c = tenants.client
    assert c.get(f"/v1/avatars/{a['avatar']}.glb", headers=tenants.h("a", "read")).status_code \
        == 200
    assert c.delete(f"/v1/avatars/{a['avatar']}", headers=tenants.h("a", "read")).status_code \
        == 403  # deleting needs admin
    assert c.delete(f"/v1/avatars/{a['avatar']}", headers=tenants.h("a")).status_code == 204
    events = c.get("/v1/audit", headers=tenants.h("a"), params={"object_id": a["avatar"]}
                   ).json()["items"]
    assert [e["action"] for e in events] == ["avatar.delete", "avatar.download"]
    assert events[1]["key_id"] == tenants.keys["a"]["read"].split("_")[1]
    assert events[1]["detail"] == {"format": "glb", "stage": "stage1"}  # which avatar (#24)
    assert c.get(f"/v1/avatars/{a['avatar']}.glb", headers=tenants.h("a")).status_code == 404
    assert c.get(f"/v1/jobs/{a['job']}", headers=tenants.h("a")).json()["avatar_id"] is None


def test_operator_manages_tenants_and_admins_their_own_settings(tenants):
    c, op = tenants.client, {"X-API-Key": tenants.operator}
    r = c.post("/v1/tenants", json={"id": "gym-3", "name": "Gym 3",
                                    "recording_retention_days": 7}, headers=op)
    assert r.status_code == 201 and r.json()["recording_retention_days"] == 7
    assert c.post("/v1/tenants", json={"id": "gym-3"}, headers=op).status_code == 409
    assert c.post("/v1/tenants", json={"id": "Gym 3"}, headers=op).status_code == 422
    assert {t["id"] for t in c.get("/v1/tenants", headers=op).json()} == {
        "default", "a", "b", "gym-3"}
    for scope in ("upload", "read", "admin"):  # tenant keys do not manage tenants
        assert c.get("/v1/tenants", headers=tenants.h("a", scope)).status_code == 403
    assert c.get("/v1/jobs", headers=op).status_code == 403  # nor does the operator read data
    mine = c.patch("/v1/tenant", json={"avatar_retention_days": 30, "anonymise_faces": True},
                   headers=tenants.h("a"))
    assert mine.status_code == 200 and mine.json()["avatar_retention_days"] == 30
    assert c.get("/v1/tenant", headers=tenants.h("b")).json()["avatar_retention_days"] is None
    cleared = c.patch("/v1/tenant", json={"avatar_retention_days": None}, headers=tenants.h("a"))
    assert cleared.json()["avatar_retention_days"] is None and cleared.json()["anonymise_faces"]
    assert c.patch("/v1/tenant", json={"avatar_retention_days": 0},
                   headers=tenants.h("a")).status_code == 422
    r = c.post("/v1/tenants/b/disable", headers=op)
    assert r.status_code == 200 and r.json()["disabled_at"]


def test_a_disabled_tenants_keys_stop_working(tenants):
    c = tenants.client
    assert c.get("/v1/jobs", headers=tenants.h("b", "read")).status_code == 200
    with transaction(c.app.state.db) as db:
        from services.tenants import disable_tenant

        disable_tenant(db, "b")
    c.app.state.keys._keys.clear()  # the gateway's key cache (5 s) would keep it a moment
    r = c.get("/v1/jobs", headers=tenants.h("b", "read"))
    assert r.status_code == 401 and "unknown or revoked" in r.json()["detail"]
    assert c.get("/v1/jobs", headers=tenants.h("a", "read")).status_code == 200


def test_the_tenants_default_turns_face_blurring_on_unless_asked_otherwise():
    from services.api.routes.avatars import ExportOptions

    assert ExportOptions().export_kwargs(anonymise_default=True) == {"anonymise_face": True}
    assert ExportOptions().export_kwargs() == {}
    off = ExportOptions(anonymise_face=False, lod=2)
    assert off.export_kwargs(anonymise_default=True) == {"lod": 2}
    assert ExportOptions(anonymise_face=True).export_kwargs() == {"anonymise_face": True}


def test_only_the_operator_sets_a_tenants_max_stage(tenants, recording_tar):
    c, op = tenants.client, {"X-API-Key": tenants.operator}
    r = c.post("/v1/tenants", json={"id": "kiosk-9", "max_stage": "stage2"}, headers=op)
    assert r.status_code == 201 and r.json()["max_stage"] == "stage2"
    assert c.get("/v1/tenants/kiosk-9", headers=op).json()["max_stage"] == "stage2"
    assert c.post("/v1/tenants", json={"id": "kiosk-10", "max_stage": "export"},
                  headers=op).status_code == 422
    r = c.patch("/v1/tenants/a", json={"max_stage": "stage1"}, headers=op)
    assert r.status_code == 200 and r.json()["max_stage"] == "stage1"
    assert c.get("/v1/tenant", headers=tenants.h("a")).json()["max_stage"] == "stage1"
    assert c.get("/v1/tenant", headers=tenants.h("b")).json()["max_stage"] is None
    # the tenant's admin sees its maximum but cannot lift it
    r = c.patch("/v1/tenant", json={"max_stage": "stage3"}, headers=tenants.h("a"))
    assert r.status_code == 422 and "max_stage" in r.json()["detail"]
    assert c.get("/v1/tenant", headers=tenants.h("a")).json()["max_stage"] == "stage1"
    # each tenant's own maximum holds for its own jobs
    sids = {}
    for t in ("a", "b"):
        sids[t] = c.post("/v1/sessions", json={}, headers=tenants.h(t)).json()["id"]
        assert c.put(f"/v1/sessions/{sids[t]}/recording", content=recording_tar.read_bytes(),
                     headers=tenants.h(t)).status_code == 200
    r = c.post(f"/v1/sessions/{sids['a']}/finalise", json={"until": "stage2"},
               headers=tenants.h("a", "upload"))
    assert r.status_code == 403 and "up to stage1; asked for stage2" in r.json()["detail"]
    r = c.post(f"/v1/sessions/{sids['b']}/finalise", json={"until": "stage2"},
               headers=tenants.h("b", "upload"))
    assert r.status_code == 202 and r.json()["plan"] == ["stage1", "stage2", "export"]
