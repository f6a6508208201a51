"""Settings of the fitting core and the CLI (environment prefix ``DELTA_``)."""

from pathlib import Path

from pydantic import Field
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
