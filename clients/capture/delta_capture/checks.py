"""Checks before upload: a recording the service would refuse, or reconstruct badly, is
stopped at the kiosk with the reason, while the person is still there to record again.

The frames are looked at as the live guidance does (:mod:`delta_capture.guidance`), a few
per second of the recording. A **refusal** stops the upload: fewer than ``MIN_FRAMES``
frames, nobody found in most frames, two people about equally likely the subject in most
frames, or most of the body (more than half of the regions) never seen. A **warning**
stops it too unless the operator accepts the warnings: the person cut off at an image edge in
most frames, other people in view, no usable background shot (the service then finds the
person without it, less well; the person checks are skipped), a body region never seen.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from delta_recording import MANIFEST_NAME, parse_manifest
from PIL import Image

from delta_capture.guidance import (
    DEFAULT_SETTINGS,
    REGIONS,
    Coverage,
    FrameEstimate,
    GuidanceSettings,
    estimate_frame,
    update_coverage,
)

REFUSE, WARN = "refuse", "warn"
#: The fewest frames a reconstruction is worth (the static protocol's 8 views).
MIN_FRAMES = 8
#: At most this many frames are looked at, at most ``RATE_HZ`` per second of the recording.
MAX_CHECKED = 120
RATE_HZ = 5.0
#: "Most frames": more than this share of the frames looked at.
MOST = 0.5
#: A usable background shot measures this share of the pixels at least, and the frames see
#: past it (depth beyond it by more than ``BEHIND_M``) in at most ``MAX_BEHIND`` of theirs.
MIN_MEASURED = 0.5
BEHIND_M = 0.1
MAX_BEHIND = 0.02
EDGE_WORDS = {"top": "the top (the head)", "bottom": "the bottom (the feet)",
              "left": "the left edge", "right": "the right edge"}


@dataclass(frozen=True)
class Finding:
    """``level`` ``REFUSE`` or ``WARN``, a short ``code``, the ``reason`` for a person."""

    level: str
    code: str
    reason: str


@dataclass(frozen=True)
class CheckReport:
    """What the checks found in a recording of ``frames`` frames (``checked`` looked at),
    and the coverage they saw."""

    findings: tuple[Finding, ...]
    frames: int
    checked: int
    coverage: Coverage

    @property
    def refusals(self) -> tuple[Finding, ...]:
        return tuple(f for f in self.findings if f.level == REFUSE)

    @property
    def warnings(self) -> tuple[Finding, ...]:
        return tuple(f for f in self.findings if f.level == WARN)

    def blocks(self, accept_warnings: bool = False) -> bool:
        """Whether the upload must stop."""
        return bool(self.refusals or (self.warnings and not accept_warnings))

    def lines(self) -> list[str]:
        return [f"{f.level}: {f.reason}" for f in self.findings]


def background_problem(background_m: np.ndarray, frames_m: list[np.ndarray]) -> str | None:
    """Why the background shot (H, W) metres cannot segment the frames (each (H, W)
    metres), or None: it measures too little of the scene (empty), or the frames see past
    it (someone stood in it, or the camera moved)."""
    measured = float(np.mean(background_m > 0))
    if measured < MIN_MEASURED:
        return f"no usable background shot: it measures {100 * measured:.0f}% of the pixels"
    behind = [float(np.mean((f > 0) & (background_m > 0) & (f > background_m + BEHIND_M)))
              for f in frames_m]
    share = float(np.median(behind)) if behind else 0.0
    if share > MAX_BEHIND:
        return (f"no usable background shot: the frames see past it in {100 * share:.0f}% "
                "of the pixels (someone was in it, or the camera moved)")
    return None


def assess(n_frames: int, estimates: list[FrameEstimate], coverage: Coverage,
           background: str | None) -> tuple[Finding, ...]:
    """The findings from ``estimates`` of the frames looked at (of ``n_frames``), their
    ``coverage``, and the background shot's problem (None: usable)."""
    found: list[Finding] = []
    if n_frames < MIN_FRAMES:
        found.append(Finding(REFUSE, "too-few-frames",
                             f"too few frames: {n_frames} (at least {MIN_FRAMES}; record a "
                             "full turn)"))
    if background is not None:
        found.append(Finding(WARN, "no-background", background + "; the person checks were "
                             "skipped (record the empty scene before the person steps in)"))
        return tuple(found)
    n = max(len(estimates), 1)
    with_subject = [e for e in estimates if e.found]
    missing = len(estimates) - len(with_subject)
    if missing > MOST * n:
        found.append(Finding(REFUSE, "no-person",
                             f"no person found in {missing} of {len(estimates)} frames looked "
                             "at (stand 1.5-2.5 m from the sensor, whole body in view)"))
    ambiguous = sum(e.ambiguous for e in estimates)
    several = sum(e.people > 1 for e in estimates)
    if ambiguous > MOST * n:
        found.append(Finding(REFUSE, "several-people",
                             f"several people about equally near the centre and the sensor in "
                             f"{ambiguous} of {len(estimates)} frames (only one person, "
                             "please)"))
    elif several > MOST * n:
        found.append(Finding(WARN, "several-people",
                             f"other people in view in {several} of {len(estimates)} frames"))
    if any(f.level == REFUSE and f.code in ("no-person", "several-people") for f in found):
        return tuple(found)  # which person the rest would be about is unclear
    if with_subject:
        for edge in ("bottom", "top", "left", "right"):
            cut = sum(edge in e.cut_off for e in with_subject)
            if cut > MOST * len(with_subject):
                found.append(Finding(WARN, "cut-off",
                                     f"the person is cut off at {EDGE_WORDS[edge]} in {cut} of "
                                     f"{len(with_subject)} frames (step back, or move to the "
                                     "middle)"))
    unseen = [r for r in REGIONS if coverage.count(r) == 0]
    if with_subject and len(unseen) > len(REGIONS) / 2:
        found.append(Finding(REFUSE, "not-seen",
                             f"most of the body was never seen: {', '.join(unseen)} (turn "
                             "slowly all the way round, whole body in view)"))
    elif with_subject and unseen:
        found.append(Finding(WARN, "not-seen", f"never seen: {', '.join(unseen)}"))
    return tuple(found)


def _read_depth_m(path: Path, unit_m: float) -> np.ndarray:
    with Image.open(path) as image:
        return np.asarray(image).astype(np.float32) * unit_m


def check_recording(folder: Path, settings: GuidanceSettings = DEFAULT_SETTINGS
                    ) -> CheckReport:
    """Check the recording folder ``folder`` (read as the replay device reads it)."""
    folder = Path(folder)
    manifest = parse_manifest((folder / MANIFEST_NAME).read_bytes())
    unit_m = manifest.depth.unit_m
    entries = manifest.frames
    chosen, last_t = [], None
    for entry in entries:
        if last_t is None or entry.t_ms - last_t >= 1000.0 / RATE_HZ:
            chosen.append(entry)
            last_t = entry.t_ms
    if len(chosen) > MAX_CHECKED:
        chosen = [chosen[i] for i in np.linspace(0, len(chosen) - 1, MAX_CHECKED).astype(int)]
    frames_m = [_read_depth_m(folder / e.depth, unit_m) for e in chosen]
    if manifest.background:
        background_m = _read_depth_m(folder / manifest.background[0].depth, unit_m)
        problem = background_problem(background_m, frames_m)
    else:  # format 1.1: the service finds the person by planes and clusters
        background_m, problem = None, "no background shot (format 1.1)"
    estimates, coverage = [], Coverage()
    if problem is None:
        intr = manifest.depth.intrinsics
        for entry, depth_m in zip(chosen, frames_m, strict=True):
            estimate = estimate_frame(depth_m, background_m, intr, settings)
            coverage = update_coverage(coverage, estimate, entry.t_ms / 1000.0, settings)
            estimates.append(estimate)
    return CheckReport(assess(len(entries), estimates, coverage, problem), len(entries),
                       len(chosen), coverage)
