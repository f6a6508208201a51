"""Gateway settings (environment prefix ``DELTA_``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from services.settings import ServiceSettings


class ApiSettings(ServiceSettings):
    """Where the gateway listens and whom it lets in."""

    host: str = Field("127.0.0.1", description="Interface uvicorn binds.")
    port: int = Field(8000, ge=1, le=65535, description="TCP port uvicorn binds.")
    cors_origins: list[str] = Field(default_factory=list, description="Allowed dashboard origins.")
    max_upload_mb: int = Field(2048, ge=1, description="Largest accepted recording, in MiB.")
    until_stage: Literal["stage1", "stage2", "stage3"] = Field(
        "stage3", description="Last reconstruction stage of a job whose finalise request names "
        "none (`until`), capped by its tenant's `max_stage`: stage1 the body from the shape "
        "space and its poses, stage2 adds the texture and personalised shape, stage3 the "
        "displacement map.")
    upload_expiry_h: int = Field(
        72, ge=1, description="Hours an incomplete resumable upload is kept.")
    rate_limit_per_s: float = Field(
        200.0, gt=0, description="Requests per second per API key: 200 lets one key poll 200 "
        "jobs once a second (a dashboard wall); each response says what is left "
        "(RateLimit-Remaining).")
    rate_limit_burst: int = Field(1000, ge=1, description="Requests a key may make at once.")
    embedded_worker: bool = Field(
        True, description="delta serve also starts one stage worker beside the gateway.")
    download_ttl_s: int = Field(300, ge=1, description="Lifetime of presigned download URLs.")
