"""The client's downloads: export options as query strings, presigned redirects followed
without the API key, nothing left behind when the service refuses."""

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
