"""Worker settings (environment prefix ``DELTA_``)."""

from __future__ import annotations

from pydantic import Field

from services.settings import ServiceSettings


class WorkerSettings(ServiceSettings):
    """Which queues a worker consumes and how many jobs it runs at once."""

    queues: list[str] = Field(default_factory=lambda: ["stage1", "stage2", "stage3", "export"],
                              description="Celery queues this worker consumes.")
    concurrency: int = Field(1, ge=1, description="Jobs run at once (one per core or GPU).")
