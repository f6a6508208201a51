"""The documentation cannot go stale: the generated reference pages equal a regeneration, the
site builds with ``mkdocs build --strict`` and needs nothing from the network, the README
stays a short front door into the site, and no development diary creeps back in."""

from __future__ import annotations

import importlib.util
import os
import re
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import pytest

REPO = Path(__file__).resolve().parents[2]
DOCS = REPO / "docs"
README = REPO / "README.md"
#: "session 3", "Session 10": the development diary's way of dating a result.
DIARY = re.compile(r"session [0-9]+", re.IGNORECASE)


def _script(name: str) -> ModuleType:
    """A generator in ``scripts/`` as a module (scripts/ is not a package)."""
    path = REPO / "scripts" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"_docs_{name}", path)
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _stale(path: Path, script: str) -> str:
    return (f"{path.relative_to(REPO)} is not what {script} generates now: run "
            f".venv/bin/python scripts/{script}.py and commit the result")


@pytest.mark.unit
def test_cli_reference_is_current():
    gen = _script("gen_cli_reference")
    assert gen.OUT.read_text() == gen.render(), _stale(gen.OUT, "gen_cli_reference")


@pytest.mark.unit
def test_cli_reference_covers_every_command():
    from delta_cli import build_parser

    gen = _script("gen_cli_reference")
    page = gen.OUT.read_text()
    for _depth, _summary, sub in gen._walk(build_parser()):
        assert f" {sub.prog} {{#" in page, f"{sub.prog} is missing from the CLI reference"


@pytest.mark.unit
def test_settings_reference_is_current():
    gen = _script("gen_settings_reference")
    assert gen.OUT.read_text() == gen.render(), _stale(gen.OUT, "gen_settings_reference")


@pytest.mark.unit
def test_settings_reference_lists_every_field_of_every_settings_class():
    gen = _script("gen_settings_reference")
    classes = gen.settings_classes()
    names = {c.__name__ for c in classes}
    assert {"CoreSettings", "ServiceSettings", "ApiSettings", "WorkerSettings"} <= names
    page = gen.OUT.read_text()
    for cls in classes:
        assert f"## {cls.__name__}" in page, f"{cls.__name__} has no section"
        for field in cls.model_fields:
            variable = gen.env_name(cls, field)
            assert f"`{variable}`" in page, f"{variable} ({cls.__name__}.{field}) is missing"


@pytest.mark.unit
def test_settings_discovery_finds_a_class_it_was_not_told_about(tmp_path, monkeypatch):
    gen = _script("gen_settings_reference")
    package = tmp_path / "somewhere"
    (package / "deep").mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "deep" / "__init__.py").write_text("")
    (package / "deep" / "moved.py").write_text(
        "from pydantic import Field\n"
        "from pydantic_settings import BaseSettings, SettingsConfigDict\n\n"
        "class MovedSettings(BaseSettings):\n"
        "    model_config = SettingsConfigDict(env_prefix='DELTA_')\n"
        "    new_knob: int = Field(3, description='A knob.')\n")
    monkeypatch.setattr(gen, "REPO", tmp_path)
    monkeypatch.setattr(gen, "PACKAGES", ("somewhere",))
    monkeypatch.syspath_prepend(str(tmp_path))
    (cls,) = gen.settings_classes()
    assert cls.__name__ == "MovedSettings"
    assert "| `DELTA_NEW_KNOB` | integer | `3` | A knob. |" in gen.render()


@pytest.mark.unit
def test_openapi_reference_is_current():
    gen = _script("gen_openapi")
    for path, text in gen.render().items():
        assert path.read_text() == text, _stale(path, "gen_openapi")


@pytest.mark.unit
def test_http_reference_lists_every_operation():
    import json

    gen = _script("gen_openapi")
    schema = json.loads(gen.JSON_OUT.read_text())
    page = gen.MD_OUT.read_text()
    for path, item in schema["paths"].items():
        for method in item:
            if method in gen.METHODS:
                assert f"### `{method.upper()} {path}`" in page


@pytest.mark.slow
def test_site_builds_strict(tmp_path):
    site = tmp_path / "site"
    run = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(site)],
                         cwd=REPO, capture_output=True, text=True, timeout=600,
                         env={**os.environ, "NO_MKDOCS_2_WARNING": "1"})
    assert run.returncode == 0, run.stdout[-4000:] + run.stderr[-4000:]
    pages = list(site.rglob("*.html"))
    assert (site / "index.html").is_file() and len(pages) > 20
    # offline: no page loads a script, stylesheet, font or image from another host
    external = re.compile(
        r"<(?:script|link|img|iframe|source)\b[^>]*\b(?:src|href)=\"(?:https?:)?//", re.IGNORECASE)
    for page in pages:
        text = page.read_text()
        assert not external.search(text), f"{page.relative_to(site)} loads something remote"
        assert "fonts.googleapis" not in text and "unpkg.com" not in text, page
    # the offline search index, usable from file://
    assert (site / "search" / "search_index.js").is_file()


def _markdown_files() -> list[Path]:
    return [README, REPO / "CHANGELOG.md", *sorted(DOCS.rglob("*.md"))]


def _documented_files() -> list[Path]:
    """The docs and every source file's docstrings and comments."""
    code = [p for folder in ("delta_core", "services", "delta_cli", "clients", "recording")
            for p in sorted((REPO / folder).rglob("*")) if p.suffix in (".py", ".md", ".js")
            and "node_modules" not in p.parts]
    return [*_markdown_files(), *code]


@pytest.mark.unit
def test_no_development_diary_in_the_docs_and_the_code():
    found = [f"{path.relative_to(REPO)}:{n}: {line.strip()}"
             for path in _documented_files()
             for n, line in enumerate(path.read_text().splitlines(), 1)
             if DIARY.search(line)]
    assert not found, "dated diary entries belong in git history:\n" + "\n".join(found)


@pytest.mark.unit
def test_readme_is_a_short_front_door_into_the_site():
    text = README.read_text()
    assert len(text.splitlines()) <= 250
    assert "bash deploy/setup.sh test" in text  # CI's .ci/run calls exactly this
    assert "bash deploy/setup.sh run" in text
    links = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text)
    local = [link for link in links if "://" not in link]
    for link in local:
        assert (REPO / link).exists(), f"README links to {link}, which does not exist"
    into_site = {link for link in local if link.startswith("docs/") and link.endswith(".md")}
    for page in ("docs/getting-started.md", "docs/api.md", "docs/method/index.md",
                 "docs/accuracy.md", "docs/reference/settings.md"):
        assert page in into_site, f"the README does not link to {page}"
