"""Write ``docs/reference/openapi.json`` and ``docs/reference/http.md`` from the gateway's schema.

    .venv/bin/python scripts/gen_openapi.py          # rewrite both files
    .venv/bin/python scripts/gen_openapi.py --check  # exit 1 when either is stale

The gateway is built with ``services.api.app.create_app`` on throw-away settings (a temporary
data folder, SQLite, the local object store, ``DELTA_ENV=test``) and asked for its OpenAPI
document; nothing is served and no request is made. ``http.md`` renders the same document as
markdown tables (operations by tag, then the schemas), so the site needs no JavaScript.
``tests/docs/test_docs.py`` fails when the committed files differ from a regeneration.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
OUT_DIR = REPO / "docs" / "reference"
JSON_OUT = OUT_DIR / "openapi.json"
MD_OUT = OUT_DIR / "http.md"
METHODS = ("get", "put", "post", "patch", "delete", "head", "options")


@contextlib.contextmanager
def _throwaway_environment() -> Iterator[Path]:
    """A temporary data folder as the working directory (so no ``.env`` is read) with the
    ``DELTA_`` variables the gateway needs; everything is restored afterwards."""
    saved_env, saved_cwd = dict(os.environ), os.getcwd()
    with tempfile.TemporaryDirectory(prefix="delta-openapi-") as tmp:
        for name in [k for k in os.environ if k.startswith("DELTA_")]:
            del os.environ[name]
        os.environ.update({"DELTA_ENV": "test", "DELTA_SECRET_KEY": "openapi-generation",
                           "DELTA_DATA_DIR": tmp, "DELTA_EMBEDDED_WORKER": "false"})
        os.chdir(tmp)
        try:
            yield Path(tmp)
        finally:
            os.chdir(saved_cwd)
            os.environ.clear()
            os.environ.update(saved_env)


def _migrate() -> None:
    """Bring the throw-away database to the schema's head, for a ``create_app`` that expects
    a migrated database (whatever the module layout; best effort)."""
    from services import db
    from services.settings import ServiceSettings

    engine = db.make_engine(ServiceSettings().database_url)
    try:
        for name in ("upgrade", "init_db"):
            if hasattr(db, name):
                getattr(db, name)(engine)
                return
    finally:
        engine.dispose()


def openapi_schema() -> dict[str, Any]:
    """The gateway's OpenAPI document."""
    with _throwaway_environment():
        from services.api.app import create_app

        try:
            app = create_app()
        except Exception:  # e.g. a gateway that refuses an unmigrated database
            _migrate()
            app = create_app()
        schema = app.openapi()
        engine = getattr(app.state, "engine", None)
        if engine is not None:
            engine.dispose()
    return schema


# --- markdown ------------------------------------------------------------------------------


def _ref_name(ref: str) -> str:
    return ref.rsplit("/", 1)[-1]


def _anchor(name: str) -> str:
    return "schema-" + name.lower()


def type_of(schema: dict[str, Any]) -> str:
    """A short markdown rendering of a JSON schema's type."""
    if not schema:
        return "any"
    if "$ref" in schema:
        name = _ref_name(schema["$ref"])
        return f"[{name}](#{_anchor(name)})"
    if "anyOf" in schema or "oneOf" in schema:
        options = schema.get("anyOf") or schema.get("oneOf")
        parts = [type_of(s) for s in options if s.get("type") != "null"]
        text = " or ".join(parts)
        return text + (" or null" if any(s.get("type") == "null" for s in options) else "")
    if "allOf" in schema and len(schema["allOf"]) == 1:
        return type_of(schema["allOf"][0])
    if "enum" in schema:
        return " | ".join(f"`{v}`" for v in schema["enum"])
    if "const" in schema:
        return f"`{schema['const']}`"
    kind = schema.get("type", "any")
    if kind == "array":
        return f"array of {type_of(schema.get('items', {}))}"
    if kind == "object" and "additionalProperties" in schema:
        extra = schema["additionalProperties"]
        return "object" if extra is True or not extra else f"object of {type_of(extra)}"
    if "format" in schema:
        return f"{kind} ({schema['format']})"
    return kind


def _limits(schema: dict[str, Any]) -> str:
    words = (("minimum", "≥"), ("exclusiveMinimum", ">"), ("maximum", "≤"),
             ("exclusiveMaximum", "<"), ("minLength", "length ≥"), ("maxLength", "length ≤"),
             ("pattern", "matches"))
    out = []
    for key, word in words:
        if key in schema:
            value = schema[key]
            out.append(f"{word} `{value}`" if key == "pattern" else f"{word} {value}")
    if "default" in schema and schema["default"] is not None:
        out.append(f"default `{json.dumps(schema['default'])}`")
    return ", ".join(out)


def _cell(text: Any) -> str:
    return " ".join(str(text).split()).replace("|", "\\|") if text not in (None, "") else "—"


def _content_types(content: dict[str, Any]) -> str:
    parts = []
    for media, spec in content.items():
        schema = spec.get("schema")
        parts.append(f"`{media}`" + (f": {type_of(schema)}" if schema else ""))
    return "; ".join(parts)


def _operation(lines: list[str], path: str, method: str, op: dict[str, Any]) -> None:
    lines += [f"### `{method.upper()} {path}`", ""]
    if op.get("summary"):
        lines += [op["summary"], ""]
    if op.get("description"):
        lines += [" ".join(op["description"].split()), ""]
    auth = "API key (`X-API-Key` or `Authorization: Bearer`)" if op.get("security") else "none"
    lines += [f"Authentication: {auth}.", ""]
    params = op.get("parameters", [])
    if params:
        lines += ["| parameter | in | type | required | description |", "|---|---|---|---|---|"]
        for p in params:
            schema = p.get("schema", {})
            kind = type_of(schema)
            limits = _limits(schema)
            if limits:
                kind += f" ({limits})"
            desc = p.get("description") or schema.get("description")
            lines.append(f"| `{p['name']}` | {p['in']} | {_cell(kind)} | "
                         f"{'yes' if p.get('required') else 'no'} | {_cell(desc)} |")
        lines.append("")
    body = op.get("requestBody")
    if body:
        lines += [f"Request body: {_content_types(body.get('content', {}))}"
                  f"{' (required)' if body.get('required') else ''}.", ""]
    responses = op.get("responses", {})
    if responses:
        lines += ["| status | meaning | body |", "|---|---|---|"]
        for status, resp in sorted(responses.items()):
            lines.append(f"| {status} | {_cell(resp.get('description'))} | "
                         f"{_cell(_content_types(resp.get('content', {})))} |")
        lines.append("")


def _schemas(lines: list[str], schemas: dict[str, Any]) -> None:
    lines += ["## Schemas", ""]
    for name in sorted(schemas):
        schema = schemas[name]
        lines += [f"### {name} {{#{_anchor(name)}}}", ""]
        if schema.get("description"):
            lines += [" ".join(schema["description"].split()), ""]
        props = schema.get("properties", {})
        if not props:
            lines += [f"Type: {type_of(schema)}.", ""]
            continue
        required = set(schema.get("required", ()))
        lines += ["| field | type | required | description |", "|---|---|---|---|"]
        for field, spec in props.items():
            kind = type_of(spec)
            limits = _limits(spec)
            if limits:
                kind += f" ({limits})"
            lines.append(f"| `{field}` | {_cell(kind)} | {'yes' if field in required else 'no'}"
                         f" | {_cell(spec.get('description'))} |")
        lines.append("")


def render_markdown(schema: dict[str, Any]) -> str:
    info = schema.get("info", {})
    lines = [
        "# HTTP API reference", "",
        "<!-- Generated by scripts/gen_openapi.py from the gateway's OpenAPI document; do not",
        "     edit. Regenerate with: .venv/bin/python scripts/gen_openapi.py -->", "",
        f"{info.get('title', 'Delta')} {info.get('version', '')}: "
        f"{' '.join(info.get('description', '').split())}", "",
        "The same document as JSON: [openapi.json](openapi.json) (OpenAPI "
        f"{schema.get('openapi', '3')}); a running gateway serves it at `/openapi.json` and an "
        "interactive page at `/docs`. The [HTTP API guide](../api.md) explains the flow, "
        "scopes and errors with examples.", "",
    ]
    by_tag: dict[str, list[tuple[str, str, dict[str, Any]]]] = {}
    for path, item in schema.get("paths", {}).items():
        for method in METHODS:
            if method in item:
                tag = (item[method].get("tags") or ["other"])[0]
                by_tag.setdefault(tag, []).append((path, method, item[method]))
    tag_order = [t["name"] for t in schema.get("tags", [])]
    tag_order += [t for t in by_tag if t not in tag_order]
    lines += ["| operation | summary |", "|---|---|"]
    for tag in tag_order:
        for path, method, op in by_tag.get(tag, []):
            lines.append(f"| `{method.upper()} {path}` | {_cell(op.get('summary'))} |")
    lines.append("")
    for tag in tag_order:
        if tag not in by_tag:
            continue
        lines += [f"## {tag}", ""]
        for path, method, op in by_tag[tag]:
            _operation(lines, path, method, op)
    _schemas(lines, schema.get("components", {}).get("schemas", {}))
    return "\n".join(lines).rstrip() + "\n"


def render() -> dict[Path, str]:
    """File -> text of both generated files."""
    schema = openapi_schema()
    return {JSON_OUT: json.dumps(schema, indent=1, ensure_ascii=False) + "\n",
            MD_OUT: render_markdown(schema)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--check", action="store_true", help="exit 1 if a file is not current")
    args = p.parse_args(argv)
    files = render()
    if args.check:
        stale = [f for f, text in files.items() if not f.exists() or f.read_text() != text]
        for f in stale:
            print(f"{f.relative_to(REPO)} is stale: run scripts/gen_openapi.py", file=sys.stderr)
        return 1 if stale else 0
    OUT_DIR.mkdir(parents=True, exist_ok=True)
    for f, text in files.items():
        f.write_text(text)
        print(f"wrote {f.relative_to(REPO)}")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(REPO))
    sys.exit(main())
