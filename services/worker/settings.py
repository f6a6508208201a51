"""Worker settings (environment prefix ``DELTA_``)."""

from __future__ import annotations

from pydantic import Field

from services.settings import ServiceSettings


class WorkerSettings(ServiceSettings):
    """Which queues a worker consumes, how many jobs it runs at once, for how long, and how
    stage 2 is split."""

    queues: list[str] = Field(default_factory=lambda: ["stage1", "stage2", "stage3", "export"],
                              description="Celery queues this worker consumes.")
    concurrency: int = Field(1, ge=1, description="Jobs run at once (one per core or GPU).")
    stage2_frames_per_part: int = Field(
        8, ge=0, description="Stage 2 runs in parts of this many frames per round, each a task "
        "any stage2 worker may take; 0: the whole stage in one task.")
    stage_time_limit_s: int = Field(
        3600, ge=1, description="A stage running longer than this fails the job.")
