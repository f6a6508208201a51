"""The kiosk flow: check the device, record the background shot, count down, guide the
subject through the capture, write the recording folder.

Two kinds of guidance: ``timed`` prompts of the paper's protocol by the time elapsed, or
``live`` instructions from each few frames' depth (:mod:`delta_capture.guidance`), which end
the recording once every body region has been seen. Either way the capture ends at
``duration_s``, and the operator may stop it (the recording is kept) or restart it (what was
recorded is dropped; the background shot is kept) through :class:`~delta_capture.controls.Controls`.
"""

from __future__ import annotations

import shutil
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from delta_recording import RecordingWriter

from delta_capture import protocol
from delta_capture.controls import RESTART, STOP, Controls
from delta_capture.devices import Device, Frame
from delta_capture.errors import CaptureError, DeviceError
from delta_capture.guidance import REGIONS, GuidanceSettings, Guide
from delta_capture.screen import KioskScreen, preview_image

#: JPEG quality of the kiosk's colour images: smaller uploads than the format's default 95
#: (a Kinect v2 frame is 0.47 MB at 92, 0.68 MB at 95).
JPEG_QUALITY = 92
RESTARTING = "Starting again."
STOPPED = "Stopped by the operator."

@dataclass(frozen=True)
class CaptureSettings:
    """Seconds to capture at most (``duration_s``; a replay may end sooner), to let the
    subject step out before the background shot and to count down before the capture; the
    subject's sex for the manifest (None: unknown); colour images as ``.jpg`` or ``.png``;
    ``guidance`` "timed" (the protocol's prompts) or "live" (from the depth, ending when the
    coverage is complete) with its ``guidance_settings``."""

    duration_s: float = 30.0
    step_out_s: float = 5.0
    countdown_s: int = 3
    sex: str | None = None
    color_suffix: str = ".jpg"
    guidance: str = "timed"
    guidance_settings: GuidanceSettings = field(default_factory=GuidanceSettings)


def describe(device: Device) -> str:
    """One line on the device: kind, driver, serial, stream sizes and rate."""
    i, c = device.info, device.info.calibration
    return (f"{i.kind} ({i.driver}{', ' + i.serial if i.serial else ''}): depth "
            f"{c.depth_size[0]}x{c.depth_size[1]}, colour {c.color_size[0]}x{c.color_size[1]}, "
            f"{i.fps:g} fps")


class _Restart(Exception):
    """The operator asked to record again."""


def _live_state(guide: Guide, elapsed_s: float, limit_s: float, frames: int) -> dict:
    n = guide.settings.frames_per_region
    e, c = guide.estimate, guide.coverage
    body = e.subject if e else None
    return {"phase": "recording", "instruction": {"code": guide.instruction.code,
                                                  "text": guide.instruction.text},
            "coverage": c.share(n), "counts": dict(zip(REGIONS, c.counts, strict=True)),
            "complete": guide.complete, "elapsed_s": elapsed_s, "limit_s": limit_s,
            "frames": frames, "people": e.people if e else 0,
            "distance_m": round(body.depth_m, 2) if body else None,
            "cut_off": list(e.cut_off) if e else [], "arms": e.arms if e else None,
            "yaw_deg": None if c.yaw_deg is None else round(c.yaw_deg, 1)}


def capture(device: Device, out: Path, settings: CaptureSettings,
            say: Callable[[str], None] = print,
            sleep: Callable[[float], None] = time.sleep, *,
            controls: Controls | None = None, screen: KioskScreen | None = None,
            note: Callable[[str], None] | None = None) -> Path:
    """Run the guided capture on ``device`` into the new folder ``out``; returns it.

    Prompts and instructions follow the frames' time stamps (device time), so a replay is
    guided like a live subject. ``say`` gets what the subject should hear, ``note`` (default
    ``say``) what the operator should read (coverage); ``screen`` shows the live guidance;
    ``controls`` carries the operator's stop and restart."""
    note = note or say
    say(f"device: {describe(device)}")
    say(protocol.STEP_OUT)
    if screen:
        screen.publish(phase="background", instruction={"code": "step-out",
                                                        "text": protocol.STEP_OUT},
                       limit_s=settings.duration_s)
    sleep(settings.step_out_s)
    background = device.background()
    stream = device.frames()
    while True:
        try:
            return _record(device, out, settings, background, stream, say, sleep, controls,
                           screen, note)
        except _Restart:
            shutil.rmtree(out, ignore_errors=True)
            say(RESTARTING)


def _record(device: Device, out: Path, settings: CaptureSettings, background: Frame, stream,
            say, sleep, controls: Controls | None, screen: KioskScreen | None, note) -> Path:
    head = device.info.manifest_head(settings.sex)
    unit_m = device.info.calibration.depth_unit_m
    guide = None
    if settings.guidance == "live":
        guide = Guide(background.depth.astype(np.float32) * unit_m,
                      device.info.calibration.depth, settings.guidance_settings)
    elif settings.guidance != "timed":
        raise ValueError(f"guidance must be live or timed, not {settings.guidance!r}")
    frames = 0
    with RecordingWriter(out, head, color_suffix=settings.color_suffix,
                         jpeg_quality=JPEG_QUALITY) as writer:
        writer.add_background(background.depth, background.color)
        say("background recorded; step in front of the sensor")
        for k in range(settings.countdown_s, 0, -1):
            say(f"starting in {k}")
            if screen:
                screen.publish(phase="countdown", instruction={"code": "countdown",
                                                               "text": f"Starting in {k}"})
            sleep(1.0)
        last: object = None
        seen: tuple[str, ...] = ()
        t0: float | None = None
        elapsed_s = 0.0
        ended = "end of the stream"
        for frame in stream:
            action = controls.poll() if controls else None
            if action == RESTART:
                raise _Restart
            if action == STOP:
                say(STOPPED)
                ended = "stopped"
                break
            t0 = frame.t_ms if t0 is None else t0
            elapsed_s = (frame.t_ms - t0) / 1000.0
            if elapsed_s > settings.duration_s:
                ended = f"{settings.duration_s:g} s limit"
                break
            writer.add_frame(frame.t_ms - t0, frame.depth, frame.color)
            frames += 1
            if guide is None:
                prompt = protocol.prompt_at(elapsed_s, settings.duration_s)
                if prompt is not last:
                    say(prompt.text)
                    last = prompt
                    if screen:
                        screen.publish(phase="recording",
                                       instruction={"code": "protocol", "text": prompt.text},
                                       elapsed_s=elapsed_s, frames=frames)
                continue
            if not guide.due(elapsed_s):
                continue
            depth_m = frame.depth.astype(np.float32) * unit_m
            guide.observe(elapsed_s, depth_m)
            if guide.complete:
                ended = "coverage complete"
            elif guide.instruction is not last:
                last = guide.instruction
                say(guide.instruction.text)
            now_seen = tuple(r for r in REGIONS
                             if guide.coverage.seen(r, guide.settings.frames_per_region))
            if now_seen != seen:
                seen = now_seen
                note(f"seen: {', '.join(seen)} ({len(seen)} of {len(REGIONS)} regions)")
            if screen:
                body = guide.estimate.subject
                screen.publish(preview_image(depth_m, body.mask if body else None,
                                             guide.settings.stride),
                               **_live_state(guide, elapsed_s, settings.duration_s, frames))
            if guide.complete:
                break
        if frames == 0 and ended == "stopped":
            raise CaptureError("the recording was stopped before its first frame")
        if frames == 0:
            raise DeviceError("the device delivered no frames")
    say(f"{protocol.DONE} ({frames} frames, {elapsed_s:.1f} s, {ended})")
    if screen:
        screen.publish(phase="done", instruction={"code": "done", "text": protocol.DONE},
                       elapsed_s=elapsed_s, frames=frames)
    return out
