import pytest

pytestmark = pytest.mark.unit


def test_openapi_documents_resources_schemas_and_auth(gateway):
    spec = gateway.client.get("/openapi.json").json()
    paths = spec["paths"]
    for path in ("/v1/sessions", "/v1/sessions/{session_id}/finalise", "/v1/uploads/",
                 "/v1/jobs", "/v1/jobs/{job_id}/events", "/v1/avatars/{avatar_id}.glb"):
        assert path in paths, path
    schemas = spec["components"]["schemas"]
    assert {"SessionCreate", "SessionPublic", "JobPublic", "JobList", "AvatarPublic"} <= set(
        schemas)
    assert set(spec["components"]["securitySchemes"]) == {"APIKeyHeader", "HTTPBearer"}
    assert paths["/v1/jobs"]["get"]["security"] == [{"APIKeyHeader": []}, {"HTTPBearer": []}]
    glb_params = {p["name"] for p in paths["/v1/avatars/{avatar_id}.glb"]["get"]["parameters"]}
    assert {"lod", "texture_size", "pose", "animation", "subdivisions"} <= glb_params
