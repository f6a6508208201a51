"""The main job, shown on a fresh machine: ``delta serve --demo`` makes a short recording with
``delta synth``, uploads it through the API as a kiosk would, follows the job and prints where
the finished avatar can be downloaded."""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import httpx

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
    h = {"X-API-Key": key}
    with tempfile.TemporaryDirectory(prefix="delta-demo-") as tmp:
        archive = Path(tmp) / "demo.tar.zst"
        say(f"demo: making a sample recording (delta synth {' '.join(SYNTH_ARGS)})")
        synth = subprocess.run([sys.executable, "-m", "delta_core", "synth", *SYNTH_ARGS,
                                str(archive)], capture_output=True, text=True)
        if synth.returncode != 0:
            say(f"demo: failed: {synth.stderr.strip().splitlines()[-1:]}")
            return None
        with httpx.Client(base_url=base, headers=h, timeout=600) as api:
            sid = api.post("/v1/sessions", json={"label": "demo"}).raise_for_status().json()["id"]
            with archive.open("rb") as f:
                api.put(f"/v1/sessions/{sid}/recording", content=f).raise_for_status()
            job = api.post(f"/v1/sessions/{sid}/finalise").raise_for_status().json()
            say(f"demo: uploaded session {sid}; job {job['id']} queued")
            deadline, seen = time.monotonic() + timeout_s, None
            while job["state"] not in ("succeeded", "failed", "cancelled"):
                if time.monotonic() > deadline:
                    say(f"demo: job {job['id']} not finished after {timeout_s:.0f} s")
                    return None
                time.sleep(1)
                job = api.get(f"/v1/jobs/{job['id']}").raise_for_status().json()
                if job["current_stage"] != seen and job["current_stage"]:
                    seen = job["current_stage"]
                    say(f"demo: job {job['id']}: {seen} running")
    if job["state"] != "succeeded":
        say(f"demo: job {job['id']} {job['state']}: {job['error']}")
        return None
    avatar = job["avatar_id"]
    say(f"demo: avatar ready: curl -H 'X-API-Key: {key}' -o avatar.glb "
        f"{base}/v1/avatars/{avatar}.glb (view it in any glTF viewer)")
    return avatar
