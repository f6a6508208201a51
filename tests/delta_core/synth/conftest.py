"""Fixtures of the synth tests: the built body model (skips when absent) and small recordings
generated once per session."""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def small_spec():
    """A fast recording request: 2 frames, small colour images and texture."""
    from delta_core.synth.generate import SynthSpec

    return SynthSpec(motion="turn-walk", frames=2, seed=7, color_size=(160, 90), texture_size=256)


@pytest.fixture(scope="session")
def clean_recording(female_model, small_spec, tmp_path_factory) -> Path:
    from dataclasses import replace

    from delta_core.synth.generate import generate

    out = tmp_path_factory.mktemp("synth") / "clean"
    return generate(out, replace(small_spec, clean=True), female_model)


@pytest.fixture(scope="session")
def noisy_recording(female_model, small_spec, tmp_path_factory) -> Path:
    from delta_core.synth.generate import generate

    out = tmp_path_factory.mktemp("synth") / "noisy"
    return generate(out, small_spec, female_model)
