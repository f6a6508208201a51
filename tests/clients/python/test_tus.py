"""The resumable upload's state machine against a small in-memory tus server: resuming from
the journal, damaged and cut-off chunks, a server that goes away, expired uploads."""

import base64
import hashlib

import httpx
import pytest
from delta_client import Backoff, DeltaClient, UploadJournal
from delta_client.errors import ServerUnreachable

pytestmark = pytest.mark.unit

FAST = Backoff(first_s=0.001, max_s=0.001, jitter=0, give_up_after_s=5)


class TusServer:
    """Just enough of tus 1.0.0 (creation, checksum) to drive the client; ``faults`` is a
    list of what to do to the next PATCH requests (``"down"``, ``"cut"``, ``"corrupt"``)."""

    def __init__(self):
        self.uploads: dict[str, bytearray] = {}
        self.lengths: dict[str, int] = {}
        self.faults: list[str] = []
        self.patched_bytes = 0
        self.created = 0

    def __call__(self, request: httpx.Request) -> httpx.Response:
        h = request.headers
        if request.method == "POST":
            uid, self.created = f"u{self.created}", self.created + 1
            self.uploads[uid], self.lengths[uid] = bytearray(), int(h["upload-length"])
            assert base64.b64decode(h["upload-metadata"].split()[1]) == b"s1"
            return httpx.Response(201, headers={"Location": f"/v1/uploads/{uid}"})
        uid = request.url.path.rsplit("/", 1)[1]
        if uid not in self.uploads:
            return httpx.Response(404, json={"detail": f"no upload {uid!r}"})
        data = self.uploads[uid]
        if request.method == "HEAD":
            return httpx.Response(200, headers={"Upload-Offset": str(len(data))})
        fault = self.faults.pop(0) if self.faults else None
        if fault == "down":
            raise httpx.ConnectError("connection refused")
        body = request.read()
        if int(h["upload-offset"]) != len(data):
            return httpx.Response(409, json={"detail": "offset mismatch"})
        algo, digest = h["upload-checksum"].split()
        if fault == "corrupt":
            body = body[:-1] + bytes([body[-1] ^ 1])
        self.patched_bytes += len(body)
        if fault == "cut" or hashlib.new(algo, body).digest() != base64.b64decode(digest):
            return httpx.Response(460, json={"detail": "checksum mismatch"})
        data += body
        return httpx.Response(204, headers={"Upload-Offset": str(len(data))})


@pytest.fixture()
def archive(tmp_path):
    path = tmp_path / "rec.tar"
    path.write_bytes(bytes(range(256)) * 40)  # 10,240 bytes
    return path


def client(server):
    return DeltaClient("http://delta.test", "dk_x", transport=httpx.MockTransport(server))


def test_chunks_arrive_in_order_and_progress_is_reported(archive):
    server, progress = TusServer(), []
    with client(server) as api:
        result = api.upload("s1", archive, chunk_bytes=4096, backoff=FAST,
                            on_progress=lambda o, n: progress.append(o))
    assert bytes(server.uploads["u0"]) == archive.read_bytes()
    assert progress == [0, 4096, 8192, 10240]
    assert (result.resumed_from, result.sent_bytes, result.length) == (0, 10240, 10240)


def test_faults_are_retried_and_nothing_is_lost(archive):
    server, retries = TusServer(), []
    server.faults = ["down", "corrupt", "cut", None, "down"]
    with client(server) as api:
        api.upload("s1", archive, chunk_bytes=4096, backoff=FAST,
                   on_retry=lambda exc, wait: retries.append(exc.status))
    assert bytes(server.uploads["u0"]) == archive.read_bytes()
    assert retries == [0, 460, 460, 0]


def test_journal_resumes_where_the_server_is(archive, tmp_path):
    server = TusServer()
    journal = tmp_path / "upload.json"
    server.faults = [None, "down"]
    with client(server) as api, pytest.raises(ServerUnreachable):
        api.upload("s1", archive, chunk_bytes=4096, journal=journal,
                   backoff=Backoff(first_s=0.001, jitter=0, give_up_after_s=0.0))
    assert len(server.uploads["u0"]) == 4096 and UploadJournal(journal).load().url \
        == "/v1/uploads/u0"
    server.patched_bytes = 0
    with client(server) as api:  # a new process, same journal
        result = api.upload("s1", archive, chunk_bytes=4096, journal=journal, backoff=FAST)
    assert (result.resumed_from, result.sent_bytes, server.patched_bytes) == (4096, 6144, 6144)
    assert list(server.uploads) == ["u0"] and bytes(server.uploads["u0"]) == \
        archive.read_bytes()
    with client(server) as api:  # finished: nothing is sent again
        again = api.upload("s1", archive, journal=journal, backoff=FAST)
    assert again.sent_bytes == 0 and again.resumed_from == 10240


def test_journal_of_another_file_or_a_forgotten_upload_starts_afresh(archive, tmp_path):
    server = TusServer()
    journal = tmp_path / "upload.json"
    with client(server) as api:
        api.upload("s1", archive, journal=journal, backoff=FAST)
        archive.write_bytes(b"other bytes")
        api.upload("s1", archive, journal=journal, backoff=FAST)
        assert list(server.uploads) == ["u0", "u1"]
        del server.uploads["u1"]  # expired and purged on the server
        api.upload("s1", archive, journal=journal, backoff=FAST)
    assert bytes(server.uploads["u2"]) == b"other bytes"
