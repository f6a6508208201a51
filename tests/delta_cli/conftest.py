"""The service environment of ``tests/services`` serves the command's service tests too."""

from tests.services.conftest import service_env  # noqa: F401
