"""Worker settings (environment prefix ``DELTA_``)."""

from __future__ import annotations

from pydantic import Field

from services.settings import ServiceSettings


class WorkerSettings(ServiceSettings):
    """Which queues a worker consumes, how many jobs it runs at once, for how long, how
    stage 2 is split, and how webhook deliveries are retried."""

    queues: list[str] = Field(default_factory=lambda: ["stage1", "stage2", "stage3", "export"],
                              description="Celery queues this worker consumes.")
    concurrency: int = Field(1, ge=1, description="Jobs run at once (one per core or GPU).")
    stage2_frames_per_part: int = Field(
        8, ge=0, description="Stage 2 runs in parts of this many frames per round, each a task "
        "any stage2 worker may take; 0: the whole stage in one task.")
    stage_time_limit_s: int = Field(
        3600, ge=1, description="A stage running longer than this fails the job.")
    webhook_timeout_s: float = Field(
        10.0, gt=0, description="A webhook endpoint that has not answered in this many seconds "
        "has failed that attempt.")
    webhook_max_attempts: int = Field(
        10, ge=1, description="Attempts of a webhook delivery before it is given up.")
    webhook_backoff_s: float = Field(
        30.0, ge=0, description="Wait after a webhook delivery's first failed attempt; doubled "
        "after each further one.")
    webhook_backoff_max_s: float = Field(
        3600.0, ge=0, description="The longest wait between two attempts of a webhook "
        "delivery.")
