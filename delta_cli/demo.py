"""The main job, shown on a fresh machine: ``delta serve --demo`` makes a short recording with
``delta synth``, uploads it through the API as a kiosk would, follows the job and prints where
the finished avatar can be downloaded."""

from __future__ import annotations

import subprocess
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

from delta_client import DeltaClient, JobFailed

from services.db import init_db, make_engine, session_factory, transaction
from services.keys import create_key
from services.settings import ServiceSettings

SYNTH_ARGS = ("--motion", "static8", "--frames", "8", "--color-size", "480x270")


def run_demo(base: str, settings: ServiceSettings, say: Callable[[str], None] = print,
             timeout_s: float = 3600) -> str | None:
    """Drive one recording through the service at ``base``; returns the avatar id, or None
    when the job did not succeed (its error is said)."""
    engine = make_engine(settings.database_url)
    init_db(engine)
    with transaction(session_factory(engine)) as db:
        _, key = create_key(db, "demo", ["upload", "read"])
    with tempfile.TemporaryDirectory(prefix="delta-demo-") as tmp:
        archive = Path(tmp) / "demo.tar.zst"
        say(f"demo: making a sample recording (delta synth {' '.join(SYNTH_ARGS)})")
        synth = subprocess.run([sys.executable, "-m", "delta_cli", "synth", *SYNTH_ARGS,
                                str(archive)], capture_output=True, text=True)
        if synth.returncode != 0:
            say(f"demo: failed: {synth.stderr.strip().splitlines()[-1:]}")
            return None
        seen: list[str] = []

        def on_update(job: dict) -> None:
            if job["current_stage"] and job["current_stage"] not in seen:
                seen.append(job["current_stage"])
                say(f"demo: job {job['id']}: {job['current_stage']} running")

        with DeltaClient(base, key) as api:
            sid = api.create_session("demo")
            api.upload_recording(sid, archive)
            job = api.finalise(sid)
            say(f"demo: uploaded session {sid}; job {job['id']} queued")
            try:
                job = api.wait(job["id"], timeout_s=timeout_s, on_update=on_update)
            except (JobFailed, TimeoutError) as exc:
                say(f"demo: {exc}")
                return None
    avatar = job["avatar_id"]
    say(f"demo: avatar ready: curl -H 'X-API-Key: {key}' -o avatar.glb "
        f"{base}/v1/avatars/{avatar}.glb (view it in any glTF viewer)")
    return avatar
