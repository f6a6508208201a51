"""Settings shared by the gateway and the workers (environment prefix ``DELTA_``).

The embedded defaults need no server: object storage is a local folder, metadata a SQLite
file, the Celery broker a SQLite file through kombu's SQLAlchemy transport. Outside
``env=development`` a secret left at its default is refused.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import Field, SecretStr, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

DEFAULT_SECRET = "dev-insecure-change-me"


def _data_dir() -> Path:
    return Path.home() / ".cache" / "delta"


class ServiceSettings(BaseSettings):
    """What both services need: where metadata, objects and the queue live."""

    model_config = SettingsConfigDict(env_prefix="DELTA_", env_file=".env", extra="ignore")

    env: Literal["development", "test", "production"] = "development"
    data_dir: Path = Field(default_factory=_data_dir, description="Local state root.")
    database_url: str = Field("", description="SQLAlchemy URL; default SQLite in data_dir.")
    broker_url: str = Field("", description="Celery broker; default SQLite in data_dir.")
    storage_url: str = Field(
        "", description="file:///path for a local folder or s3://bucket for S3; default "
        "file://<data_dir>/objects.")
    s3_endpoint_url: str | None = Field(
        None, description="S3-compatible endpoint (SeaweedFS, MinIO).")
    s3_access_key: str | None = None
    s3_secret_key: SecretStr | None = None
    s3_region: str = "us-east-1"
    s3_sse: Literal["none", "AES256", "aws:kms"] = Field(
        "none", description="Server-side encryption of every object written to S3 (encryption "
        "at rest): none, AES256 (keys managed by the store) or aws:kms.")
    s3_sse_kms_key_id: str | None = Field(
        None, description="With s3_sse=aws:kms: the KMS key id (absent: the account default).")
    visibility_timeout_s: int = Field(
        3600, ge=1, description="Redis broker: a task unacknowledged this long (its worker "
        "died) is delivered again; must exceed the longest stage.")
    retention_interval_s: int = Field(
        3600, ge=60, description="How often Celery beat (delta beat) runs the retention task.")
    secret_key: SecretStr = Field(
        SecretStr(DEFAULT_SECRET), description="Signs download URLs; must be set in production.")
    log_format: Literal["text", "json"] = Field(
        "text", description="Log lines on standard error: text, or json (one object a line "
        "with ts, level, logger, message, request_id, job_id).")
    log_level: Literal["DEBUG", "INFO", "WARNING", "ERROR"] = Field(
        "INFO", description="The least severe log level written.")
    access_log: bool = Field(
        True, description="The gateway logs a line per request (off in `delta serve --demo`).")

    @model_validator(mode="after")
    def _fill_defaults_and_refuse_unsafe(self) -> ServiceSettings:
        if not self.database_url:
            self.database_url = f"sqlite:///{self.data_dir / 'delta.sqlite'}"
        if not self.broker_url:
            self.broker_url = f"sqla+sqlite:///{self.data_dir / 'broker.sqlite'}"
        if not self.storage_url:
            self.storage_url = f"file://{self.data_dir / 'objects'}"
        if self.env != "development" and self.secret_key.get_secret_value() == DEFAULT_SECRET:
            raise ValueError(
                f"DELTA_SECRET_KEY is at its default value, which is only allowed with "
                f"DELTA_ENV=development (now {self.env})")
        if not self.storage_url.startswith(("file://", "s3://")):
            raise ValueError(f"DELTA_STORAGE_URL must start with file:// or s3:// "
                             f"(got {self.storage_url!r})")
        return self
