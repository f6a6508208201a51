"""Worker settings (environment prefix ``DELTA_``)."""

from __future__ import annotations

from pydantic import Field

from services.settings import ServiceSettings


class WorkerSettings(ServiceSettings):
    """Which queues a worker consumes, how many jobs it runs at once, and for how long."""

    queues: list[str] = Field(default_factory=lambda: ["stage1", "stage2", "stage3", "export"],
                              description="Celery queues this worker consumes.")
    concurrency: int = Field(1, ge=1, description="Jobs run at once (one per core or GPU).")
    stage_time_limit_s: int = Field(
        3600, ge=1, description="A stage running longer than this fails the job.")
