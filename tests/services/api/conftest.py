"""An in-process gateway (``TestClient``) on a temporary SQLite database, local storage and
SQLite broker, with one API key per scope."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from services.api.app import create_app
from services.api.settings import ApiSettings
from services.db import transaction
from services.keys import create_key


@dataclass
class Gateway:
    client: TestClient
    keys: dict[str, str]  # scope -> key
    settings: ApiSettings

    def h(self, scope: str = "upload", **extra: str) -> dict[str, str]:
        return {"X-API-Key": self.keys[scope], **extra}


def make_gateway(tmp_path: Path, **overrides) -> Gateway:
    settings = ApiSettings(env="test", secret_key="test-secret", data_dir=tmp_path / "data",
                           **overrides)
    app = create_app(settings)
    keys = {}
    with transaction(app.state.db) as db:
        for scope in ("upload", "read", "admin"):
            keys[scope] = create_key(db, f"test-{scope}", [scope])[1]
    return Gateway(TestClient(app), keys, settings)


@pytest.fixture()
def gateway(tmp_path: Path) -> Iterator[Gateway]:
    gw = make_gateway(tmp_path)
    with gw.client:
        yield gw
