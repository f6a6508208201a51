"""JAX's persistent compilation cache, at the edge: the stages' solvers take tens of seconds to
compile on a CPU, so entry points (CLI, workers, tests) keep compiled programs on disk."""

from __future__ import annotations

from pathlib import Path


def enable_compilation_cache(cache_dir: Path) -> Path:
    """Store and reuse compiled XLA programs under ``cache_dir`` (created if needed)."""
    import jax

    cache_dir.mkdir(parents=True, exist_ok=True)
    jax.config.update("jax_compilation_cache_dir", str(cache_dir))
    jax.config.update("jax_persistent_cache_min_compile_time_secs", 1.0)
    return cache_dir
