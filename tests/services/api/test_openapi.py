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


def test_the_tus_operations_declare_their_headers(gateway):
    paths = gateway.client.get("/openapi.json").json()["paths"]

    def headers(path: str, method: str) -> set[str]:
        return {p["name"] for p in paths[path][method]["parameters"] if p["in"] == "header"}

    def answered(path: str, method: str, code: str) -> set[str]:
        return set(paths[path][method]["responses"][code]["headers"])

    create, one = "/v1/uploads/", "/v1/uploads/{upload_id}"
    assert {"Tus-Resumable", "Upload-Length", "Upload-Metadata"} <= headers(create, "post")
    assert {"Tus-Resumable", "Upload-Offset", "Upload-Checksum"} <= headers(one, "patch")
    assert "Tus-Resumable" in headers(one, "head") and "Tus-Resumable" in headers(one, "delete")
    assert {"upload_id"} <= {p["name"] for p in paths[one]["patch"]["parameters"]}
    assert {"Location", "Upload-Offset", "Upload-Expires"} <= answered(create, "post", "201")
    assert {"Upload-Offset", "Upload-Length"} <= answered(one, "head", "200")
    assert {"Upload-Offset", "Tus-Resumable"} <= answered(one, "patch", "204")
    assert {"Tus-Version", "Tus-Extension", "Tus-Max-Size"} <= answered(create, "options", "204")


def test_malformed_json_answers_400_problem_as_the_openapi_declares(gateway):
    gw = gateway
    spec = gw.client.get("/openapi.json").json()
    declared = spec["paths"]["/v1/sessions"]["post"]["responses"]
    for code in ("400", "422"):
        ref = declared[code]["content"]["application/problem+json"]["schema"]["$ref"]
        assert ref == "#/components/schemas/Problem"
    shape = spec["components"]["schemas"]["Problem"]
    assert shape["properties"]["detail"]["type"] == "string" and "errors" in shape["properties"]
    for body in (b"{bad", b'{"label": "a"', b"\xff\xfe"):
        r = gw.client.post("/v1/sessions", content=body,
                           headers=gw.h(**{"Content-Type": "application/json"}))
        assert r.status_code == 400 and r.headers["content-type"] == "application/problem+json"
        assert r.json()["detail"].startswith("body: malformed JSON at character "), r.json()
        assert r.json()["code"] == "malformed-json" and isinstance(r.json()["errors"], list)
    # a lone surrogate is refused by name, and the answer is still valid UTF-8 JSON
    r = gw.client.post("/v1/sessions", content=b'{"label": "\\ud800"}',
                       headers=gw.h(**{"Content-Type": "application/json"}))
    assert r.status_code == 422 and r.json()["detail"].startswith("body.label: ")
    assert r.json()["code"] == "validation-error"


def test_every_operation_declares_its_errors_as_problems(gateway):
    spec = gateway.client.get("/openapi.json").json()
    assert "HTTPValidationError" not in spec["components"]["schemas"]
    for path, item in spec["paths"].items():
        for method, op in item.items():
            responses = op["responses"]
            assert "500" in responses, (method, path)
            if op.get("security"):
                assert {"401", "403", "429", "503"} <= set(responses), (method, path)
                assert "Retry-After" in responses["429"]["headers"]
                assert "RateLimit-Remaining" in responses["429"]["headers"]
            if "{" in path:
                assert "404" in responses, (method, path)
            for code, response in responses.items():
                assert "X-Request-ID" in response["headers"], (method, path, code)
                if int(code) >= 400:
                    assert set(response["content"]) == {"application/problem+json"}, (
                        method, path, code)


def test_the_api_docs_pages_load_their_files_from_the_gateway(gateway):
    c = gateway.client
    for page, files in (("/docs", ("swagger-ui-bundle.js", "swagger-ui.css")),
                        ("/redoc", ("redoc.standalone.js",))):
        html = c.get(page).text
        assert "cdn." not in html and "https://" not in html, page
        for name in files:
            assert f"/static/docs/{name}" in html
            r = c.get(f"/static/docs/{name}")
            assert r.status_code == 200 and len(r.content) > 10_000, name


def test_every_json_body_has_a_schema_with_an_example_that_it_validates(gateway):
    """Every request and response body in the OpenAPI is typed, and its schema's example is
    one the model itself accepts."""
    from pydantic import BaseModel

    from services.api import schemas
    from services.api.routes import webhooks

    spec = gateway.client.get("/openapi.json").json()
    components = spec["components"]["schemas"]
    for path, item in spec["paths"].items():
        for method, op in item.items():
            bodies = [op.get("requestBody", {}).get("content", {}).get("application/json")]
            bodies += [r.get("content", {}).get(t) for r in op["responses"].values()
                       for t in ("application/json", "application/problem+json")]
            for body in filter(None, bodies):
                schema = body.get("schema", {})
                assert schema, (method, path)  # typed
                ref = (schema.get("$ref") or schema.get("items", {}).get("$ref")
                       or next((s["$ref"] for s in schema.get("anyOf", []) if "$ref" in s),
                               None))
                assert ref, (method, path, schema)
                assert components[ref.rsplit("/", 1)[-1]].get("examples"), (method, path, ref)
    for module, name in [(m, n) for m in (schemas, webhooks) for n in dir(m)]:
        model = getattr(module, name)
        if isinstance(model, type) and issubclass(model, BaseModel) and model is not BaseModel:
            for example in model.model_json_schema().get("examples", []):
                model.model_validate(example)
