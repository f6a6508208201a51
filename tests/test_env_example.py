"""``.env.example`` documents every setting of every settings class."""

import re
from pathlib import Path

import pytest

from delta_core.settings import CoreSettings
from services.api.settings import ApiSettings
from services.worker.settings import WorkerSettings

pytestmark = pytest.mark.unit


def test_every_setting_is_documented():
    text = (Path(__file__).parents[1] / ".env.example").read_text()
    documented = set(re.findall(r"^#?\s*DELTA_([A-Z0-9_]+)=", text, re.M))
    for cls in (CoreSettings, ApiSettings, WorkerSettings):
        for name in cls.model_fields:
            assert name.upper() in documented, f"{cls.__name__}.{name} missing from .env.example"
