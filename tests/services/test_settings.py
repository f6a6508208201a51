import pytest
from pydantic import ValidationError

from services.api.settings import ApiSettings

pytestmark = pytest.mark.unit


def test_embedded_defaults_need_no_server(tmp_path, monkeypatch):
    monkeypatch.delenv("DELTA_DATABASE_URL", raising=False)  # DELTA_TEST_DATABASE sets it
    s = ApiSettings(data_dir=tmp_path)
    assert s.storage_url == f"file://{tmp_path / 'objects'}"
    assert s.database_url.startswith("sqlite:///") and s.broker_url.startswith("sqla+sqlite:///")


def test_default_secret_refused_outside_development(tmp_path):
    with pytest.raises(ValidationError, match="DELTA_SECRET_KEY"):
        ApiSettings(env="production", data_dir=tmp_path)
    assert ApiSettings(env="production", data_dir=tmp_path, secret_key="s3cret").env == "production"


def test_storage_scheme_checked(tmp_path):
    with pytest.raises(ValidationError, match="file:// or s3://"):
        ApiSettings(data_dir=tmp_path, storage_url="ftp://x")


def test_env_prefix(monkeypatch, tmp_path):
    monkeypatch.setenv("DELTA_PORT", "9123")
    monkeypatch.setenv("DELTA_DATA_DIR", str(tmp_path))
    assert ApiSettings().port == 9123


def test_every_setting_is_documented_in_env_example():
    import re

    from services.worker.settings import WorkerSettings
    from tests.conftest import REPO

    text = (REPO / ".env.example").read_text()
    documented = set(re.findall(r"^#? ?(DELTA_[A-Z0-9_]+)=", text, re.M))
    fields = {f"DELTA_{name.upper()}" for cls in (ApiSettings, WorkerSettings)
              for name in cls.model_fields}
    assert fields - documented == set()
