"""The kiosk flow: check the device, record the background shot, count down, guide the
subject through the capture, write the recording folder."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from delta_recording import RecordingWriter

from delta_capture import protocol
from delta_capture.devices import Device
from delta_capture.errors import DeviceError

#: JPEG quality of the kiosk's colour images: smaller uploads than the format's default 95
#: (a Kinect v2 frame is 0.47 MB at 92, 0.68 MB at 95).
JPEG_QUALITY = 92


@dataclass(frozen=True)
class CaptureSettings:
    """Seconds to capture (``duration_s``; a replay may end sooner), to let the subject step
    out before the background shot and to count down before the capture; the subject's sex
    for the manifest (None: unknown); colour images as ``.jpg`` or ``.png``."""

    duration_s: float = 30.0
    step_out_s: float = 5.0
    countdown_s: int = 3
    sex: str | None = None
    color_suffix: str = ".jpg"


def describe(device: Device) -> str:
    """One line on the device: kind, driver, serial, stream sizes and rate."""
    i, c = device.info, device.info.calibration
    return (f"{i.kind} ({i.driver}{', ' + i.serial if i.serial else ''}): depth "
            f"{c.depth_size[0]}x{c.depth_size[1]}, colour {c.color_size[0]}x{c.color_size[1]}, "
            f"{i.fps:g} fps")


def capture(device: Device, out: Path, settings: CaptureSettings,
            say: Callable[[str], None] = print,
            sleep: Callable[[float], None] = time.sleep) -> Path:
    """Run the guided capture on ``device`` into the new folder ``out``; returns it.

    Prompts change with the frames' time stamps (device time), so a replay is guided like a
    live subject."""
    say(f"device: {describe(device)}")
    say(protocol.STEP_OUT)
    sleep(settings.step_out_s)
    head = device.info.manifest_head(settings.sex)
    frames = 0
    with RecordingWriter(out, head, color_suffix=settings.color_suffix,
                         jpeg_quality=JPEG_QUALITY) as writer:
        bg = device.background()
        writer.add_background(bg.depth, bg.color)
        say("background recorded; step in front of the sensor")
        for k in range(settings.countdown_s, 0, -1):
            say(f"starting in {k}")
            sleep(1.0)
        last: protocol.Prompt | None = None
        t0: float | None = None
        elapsed_s = 0.0
        for frame in device.frames():
            t0 = frame.t_ms if t0 is None else t0
            elapsed_s = (frame.t_ms - t0) / 1000.0
            if elapsed_s > settings.duration_s:
                break
            prompt = protocol.prompt_at(elapsed_s, settings.duration_s)
            if prompt is not last:
                say(prompt.text)
                last = prompt
            writer.add_frame(frame.t_ms - t0, frame.depth, frame.color)
            frames += 1
        if frames == 0:
            raise DeviceError("the device delivered no frames")
    say(f"{protocol.DONE} ({frames} frames, {elapsed_s:.1f} s)")
    return out
