"""Settings of the fitting core and the CLI (environment prefix ``DELTA_``)."""

from pathlib import Path
from typing import Literal

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict


def _default_data_dir() -> Path:
    return Path.home() / ".cache" / "delta"


class CoreSettings(BaseSettings):
    """Where the core finds its data: the body-model assets and built model files."""

    model_config = SettingsConfigDict(env_prefix="DELTA_", env_file=".env", extra="ignore")

    data_dir: Path = Field(
        default_factory=_default_data_dir,
        description="Body-model assets and built model files (default ~/.cache/delta).",
    )

    stage2_full_resolution: bool = Field(
        False, description="Stage 2 adds a fourth round with E_U at the colour camera's full "
        "resolution (rounds at 1/4, 1/2, full); on a CPU about 2.4x the fitting time.")

    stage2_keyframes: int = Field(
        10, ge=0, description="Stage 2 fits its alignments, personalised shape and texture on "
        "this many frames, chosen for views spread around the body and a good stage-1 fit; "
        "the other frames keep stage 1's pose. 0 or `all`: every frame (the paper's full "
        "per-frame treatment, about 30 s of fitting per frame on a CPU).")

    stage3_frames: Literal["keyframes", "all"] = Field(
        "keyframes", description="The frames stage 3 fuses into P∪: stage 2's keyframes "
        "(their alignments), or all frames (the others through the posed personalised "
        "model).")

    @field_validator("stage2_keyframes", mode="before")
    @classmethod
    def _all_frames(cls, value):
        return 0 if isinstance(value, str) and value.strip().lower() == "all" else value

    @property
    def assets_dir(self) -> Path:
        """Unpacked MakeHuman/anny source assets."""
        return self.data_dir / "assets"

    @property
    def jax_cache_dir(self) -> Path:
        """JAX's persistent compilation cache."""
        return self.data_dir / "jax-cache"

    @property
    def models_dir(self) -> Path:
        """Built Delta model files (one per sex)."""
        return self.data_dir / "models"
