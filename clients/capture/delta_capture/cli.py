"""``delta-capture``: record a person with a depth sensor (or replay a recording), queue the
recording locally and send it to a Delta service; optionally wait for the avatar's GLB.

Exit status: 0 done, 1 an error (one line on stderr), 75 the server stayed unreachable and
the recordings wait in the queue for the next run (``--upload-only`` sends them).
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import uuid
from collections.abc import Callable
from pathlib import Path

EX_TEMPFAIL = 75


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="delta-capture", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("source", nargs="?", help="replay: a recording folder; openni2: a device "
                   "URI or an .oni file; libfreenect2: a serial number (default: the first "
                   "device)")
    p.add_argument("--device", choices=("openni2", "libfreenect2", "replay"), default="openni2")
    p.add_argument("--server", default=os.environ.get("DELTA_SERVER", "http://127.0.0.1:8000"),
                   help="the service's base URL ($DELTA_SERVER)")
    p.add_argument("--api-key", default=os.environ.get("DELTA_API_KEY"),
                   help="an API key with the upload scope ($DELTA_API_KEY)")
    p.add_argument("--spool", type=Path, default=Path(os.environ.get(
        "DELTA_CAPTURE_SPOOL", Path.home() / ".cache" / "delta-capture")),
        help="the local queue of recordings ($DELTA_CAPTURE_SPOOL)")
    g = p.add_argument_group("capture")
    g.add_argument("--duration", type=float, default=40.0, help="seconds of capture at most "
                   "(live guidance stops sooner, once every body region has been seen)")
    g.add_argument("--guidance", choices=("live", "timed"), default="live",
                   help="live: instructions from the depth as the person turns, stopping when "
                   "the coverage is complete; timed: the protocol's prompts by the time")
    g.add_argument("--kiosk-port", type=int, metavar="PORT",
                   help="serve the kiosk screen (live depth, coverage, instruction, stop and "
                   "restart buttons) on this port (0: any free one)")
    g.add_argument("--kiosk-host", default="127.0.0.1",
                   help="the address the kiosk screen listens on")
    g.add_argument("--step-out", type=float, default=5.0,
                   help="seconds for the subject to leave before the background shot")
    g.add_argument("--countdown", type=int, default=3, help="seconds counted down")
    g.add_argument("--sex", choices=("female", "male"), help="the subject's (body model)")
    g.add_argument("--label", help="the scan session's label, e.g. the kiosk's name")
    g.add_argument("--png", action="store_true", help="colour images as PNG, not JPEG")
    g.add_argument("--speak", action="store_true", help="speak the prompts (espeak-ng)")
    c = p.add_argument_group("checks before upload")
    c.add_argument("--accept-warnings", action="store_true",
                   help="send a recording the checks only warn about (cut off, other people, no "
                   "background shot, a region never seen)")
    c.add_argument("--no-checks", action="store_true",
                   help="send the recording without checking it")
    u = p.add_argument_group("upload")
    u.add_argument("--check", action="store_true", help="only open the device and describe it")
    u.add_argument("--upload-only", action="store_true", help="send the queued recordings, "
                   "record nothing")
    u.add_argument("--no-upload", action="store_true", help="record and queue only")
    u.add_argument("--chunk-kib", type=int, default=4096, help="upload chunk size")
    u.add_argument("--limit-rate", type=float, metavar="KIB_PER_S",
                   help="cap the upload rate")
    u.add_argument("--give-up-after", type=float, default=600.0, metavar="S",
                   help="stop retrying an unreachable server after S seconds (0: never)")
    u.add_argument("--wait", action="store_true",
                   help="wait for each job and download its avatar's GLB")
    u.add_argument("--out", type=Path, default=Path("."), help="where --wait puts GLB files")
    u.add_argument("--wait-timeout", type=float, default=3600.0, metavar="S")
    return p


def _speaker(speak: bool) -> Callable[[str], None]:
    if not speak:
        return lambda text: print(text, flush=True)
    from delta_capture.errors import CaptureError

    tool = next((t for t in ("espeak-ng", "espeak", "spd-say") if shutil.which(t)), None)
    if tool is None:
        raise CaptureError("--speak needs a speech synthesiser: apt-get install espeak-ng")

    def say(text: str) -> None:
        print(text, flush=True)
        subprocess.Popen([tool, text], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    return say


def _progress_bars():
    from tqdm import tqdm

    def make(entry):
        bar = tqdm(total=entry.size, unit="B", unit_scale=True, desc=f"upload {entry.id}",
                   leave=True, dynamic_ncols=True)

        def update(offset: int, length: int) -> None:
            bar.total = length
            bar.update(offset - bar.n)
            if offset >= length:
                bar.close()

        return update

    return make


def _check(args, spool, folder: Path, entry, say, screen) -> None:
    """The checks before upload: a refused recording (or one with warnings, unless accepted)
    moves to the queue's ``refused/`` with the reasons and raises; warnings are said."""
    from delta_capture.checks import check_recording
    from delta_capture.errors import CaptureError

    report = check_recording(folder)
    for line in report.lines():
        say(line)
    if not report.blocks(args.accept_warnings):
        return
    reasons = "; ".join(f.reason for f in report.refusals or report.warnings)
    where = spool.mark_refused(entry, "\n".join(report.lines()))
    if screen:
        screen.publish(phase="refused", instruction={"code": "refused",
                                                     "text": f"Please record again: {reasons}"})
    hint = "" if report.refusals else " (or pass --accept-warnings to send it)"
    raise CaptureError(f"recording {entry.id} not sent: {reasons}; kept in {where}; record "
                       f"again{hint}")


def _record(args, spool, say) -> None:
    from contextlib import ExitStack

    from delta_capture.controls import Controls, TerminalKeys
    from delta_capture.devices import open_device
    from delta_capture.kiosk import CaptureSettings, capture, describe
    from delta_capture.screen import KioskScreen

    device = open_device(args.device, args.source)
    with ExitStack() as stack:
        stack.callback(device.close)
        if args.check:
            say(f"device: {describe(device)}")
            return
        sex = args.sex or getattr(device, "subject_sex", None)
        settings = CaptureSettings(duration_s=args.duration, step_out_s=args.step_out,
                                   countdown_s=args.countdown, sex=sex,
                                   color_suffix=".png" if args.png else ".jpg",
                                   guidance=args.guidance)
        controls = Controls()
        screen = None
        if args.kiosk_port is not None:
            screen = stack.enter_context(KioskScreen(controls, args.kiosk_host,
                                                     args.kiosk_port))
            print(f"kiosk screen: {screen.url}", flush=True)
        if stack.enter_context(TerminalKeys(controls)).active:
            print("keys: s stops the recording (it is kept), r records again", flush=True)
        folder = spool.root / "incoming" / f"recording-{uuid.uuid4().hex[:8]}"
        try:
            capture(device, folder, settings, say=say, controls=controls, screen=screen,
                    note=lambda line: print(line, flush=True))
            entry = spool.add(folder, label=args.label, subject_sex=sex)
            if not args.no_checks:
                _check(args, spool, folder, entry, say, screen)
        finally:
            shutil.rmtree(folder, ignore_errors=True)
        say(f"recording {entry.id} queued ({entry.size / 1e6:.1f} MB)")
        if screen:
            screen.publish(phase="queued", instruction={"code": "queued",
                                                        "text": "Thank you. Recorded."})


def _job_line(job) -> str:
    stage = job.stages.get(job.current_stage) if job.current_stage else None
    doing = f", {job.current_stage} {100 * stage.progress:.0f} %" if stage else ""
    return f"job {job.id}: {job.state}{doing}"


def _changes(say: Callable[[str], None]) -> Callable[[str], None]:
    """``say`` for lines that differ from the one before."""
    last: list[str] = []

    def say_changed(line: str) -> None:
        if not last or last[0] != line:
            say(line)
            last[:] = [line]

    return say_changed


def _send(args, spool, say) -> int:
    from delta_client import Backoff, DeltaClient, DeltaClientError, JobFailed

    from delta_capture.errors import CaptureError
    from delta_capture.uploader import send_pending

    if not args.api_key:
        raise CaptureError("no API key: pass --api-key or set DELTA_API_KEY (recordings stay "
                           f"queued in {spool.root})")
    backoff = Backoff(give_up_after_s=args.give_up_after or None)
    with DeltaClient(args.server, args.api_key, timeout_s=120.0) as client:
        try:
            sent = send_pending(client, spool, backoff=backoff, chunk_bytes=args.chunk_kib << 10,
                                say=say, progress=_progress_bars(),
                                max_bytes_per_s=args.limit_rate * 1024 if args.limit_rate
                                else None)
        except DeltaClientError as exc:
            if not exc.retryable:
                raise
            say(f"{exc.detail}; {len(spool.pending())} recording(s) stay queued in "
                f"{spool.root} (delta-capture --upload-only sends them)")
            return EX_TEMPFAIL
        if not args.wait:
            return 0
        args.out.mkdir(parents=True, exist_ok=True)
        for entry in sent:
            say(f"waiting for job {entry.job_id}")
            progress = _changes(say)
            try:
                job = client.wait(entry.job_id, timeout_s=args.wait_timeout, events=True,
                                  on_update=lambda j: progress(_job_line(j)))  # noqa: B023
            except JobFailed as exc:
                raise CaptureError(str(exc)) from None
            glb = client.download_avatar(job.avatar_id, args.out / f"avatar-{job.avatar_id}.glb")
            say(f"avatar: {glb}")
    return 0


def main(argv: list[str] | None = None) -> int:
    from delta_client import DeltaClientError

    from delta_capture.errors import CaptureError
    from delta_capture.spool import Spool

    args = _parser().parse_args(argv)
    try:
        say = _speaker(args.speak)
        spool = Spool(args.spool)
        if not args.upload_only:
            _record(args, spool, say)
            if args.check:
                return 0
        if args.no_upload:
            return 0
        return _send(args, spool, say)
    except (CaptureError, DeltaClientError, OSError, ValueError) as exc:
        print(f"delta-capture: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("delta-capture: interrupted; queued recordings are sent by the next run",
              file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
