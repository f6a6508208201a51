"""The fault suite (#31): a real gateway, Celery workers and beat, Redis and SeaweedFS; one of
them fails — a worker SIGKILLed, Redis stopped, SeaweedFS stopped — during an upload, a
finalise, a stage's end or an export. Every job must end ``succeeded`` exactly once (one
avatar, each stage recorded done once) or ``failed`` with a reason; nothing lost (the recording
is kept while its session lives) and nothing orphaned (every stored object belongs to a session
or job of the database, no outbox message left unsent).

The service is under test here, not the fit: the workers run a stand-in for
``delta_core.pipeline`` whose stages take a moment, or wait while the test holds them (a file),
so that a fault falls exactly at the moment it names. The lease, heartbeat, store-retry and
beat intervals are shortened in the test's processes (see ``LAUNCH``) so that a lost worker is
found in seconds. The real pipeline under faults is in ``test_end_to_end.py`` (workers killed
mid-stage, stage 2 in parts) and ``test_reclaim.py``.

``OUTCOMES`` is what each case asserts; ``docs/operations/reliability.md`` shows it as a table
(``outcome_table``; ``test_the_reliability_page_shows_the_outcome_table`` keeps it current).
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import httpx
import pytest

from tests.conftest import TEST_DATABASE, migrated_database
from tests.services.conftest import REPO, RedisServer, SeaweedFS, Service, write_recording

pytestmark = [pytest.mark.integration, pytest.mark.slow]

FAULTS = ("worker SIGKILL", "Redis stopped", "SeaweedFS stopped")
MOMENTS = ("upload", "finalise", "stage end", "export")
PAGE = REPO / "docs" / "operations" / "reliability.md"


@dataclass(frozen=True)
class Outcome:
    """What a case asserts: the answer a client gets during the fault, the job's end, how
    often stage 1 and the plan's export stage ran (the stand-in logs every run)."""

    during: str
    job: str
    stage1_runs: str
    export_runs: str


#: (fault, moment) -> what the test of that case asserts.
OUTCOMES: dict[tuple[str, str], Outcome] = {
    ("worker SIGKILL", "upload"): Outcome(
        "uploads and finalise answer as usual (no worker takes part); the job waits `queued`",
        "succeeded once a worker runs", "1", "1"),
    ("worker SIGKILL", "finalise"): Outcome(
        "finalise 202; the job stays `queued` while no worker runs (its message waits in Redis)",
        "succeeded once a worker runs", "1", "1"),
    ("worker SIGKILL", "stage end"): Outcome(
        "killed as stage 1's fit returns, before or while its results are stored",
        "succeeded (the lease sweeper sends the stage again when its end was not recorded)",
        "1 or 2", "1"),
    ("worker SIGKILL", "export"): Outcome(
        "killed during the plan's export stage; the stage records `worker_lost_at`",
        "succeeded, one avatar", "1", "2"),
    ("Redis stopped", "upload"): Outcome(
        "`PUT` recording and tus chunks succeed (uploads need no broker)",
        "succeeded once Redis is back", "1", "1"),
    ("Redis stopped", "finalise"): Outcome(
        "finalise 202 with the job `queued` and no error (the outbox holds its message); "
        "`/readyz` 503", "succeeded once Redis is back, attempt 1", "1", "1"),
    ("Redis stopped", "stage end"): Outcome(
        "stage 1 done, the job `running`, the export's message unsent in the outbox",
        "succeeded once Redis is back (the outbox sweeper sends the export)", "1", "1"),
    ("Redis stopped", "export"): Outcome(
        "a new download format answers 503 JSON with `Retry-After`",
        "stays succeeded; the download is made once Redis is back", "1", "1"),
    ("SeaweedFS stopped", "upload"): Outcome(
        "`PUT` recording answers 503 JSON with `Retry-After`; nothing is stored",
        "succeeded after the upload is repeated", "1", "1"),
    ("SeaweedFS stopped", "finalise"): Outcome(
        "finalise answers 503 JSON with `Retry-After`; the session stays `uploaded`",
        "succeeded after finalise is repeated", "1", "1"),
    ("SeaweedFS stopped", "stage end"): Outcome(
        "stage 1's results wait on the worker while storing is retried",
        "succeeded once SeaweedFS is back, the fit not repeated", "1", "1"),
    ("SeaweedFS stopped", "export"): Outcome(
        "a new download format answers 503 JSON with `Retry-After`",
        "stays succeeded; the download is made once SeaweedFS is back", "1", "1"),
}


def outcome_table() -> str:
    """``OUTCOMES`` as the Markdown table of the reliability page."""
    rows = ["| Fault | Moment | During the fault | The job | Stage 1 runs | Export runs |",
            "| --- | --- | --- | --- | --- | --- |"]
    for (fault, moment), o in OUTCOMES.items():
        rows.append(f"| {fault} | {moment} | {o.during} | {o.job} | {o.stage1_runs} | "
                    f"{o.export_runs} |")
    return "\n".join(rows) + "\n"


@pytest.mark.unit
def test_the_reliability_page_shows_the_outcome_table():
    assert set(OUTCOMES) == {(f, m) for f in FAULTS for m in MOMENTS}
    page = PAGE.read_text()
    assert outcome_table() in page, (
        f"{PAGE} is not current; put this table in it:\n{outcome_table()}")


# --- the stand-in pipeline and the processes running it ------------------------------------

FAKE_PIPELINE = '''
"""A stand-in for delta_core.pipeline: every run is logged ("start|end <stage> <job>");
a stage waits while the file FAKE_GATE/hold-<stage> exists."""
import json
import os
import time
from pathlib import Path

GATE = Path(os.environ["FAKE_GATE"])


def _job(work):
    return Path(work).parent.name.split("-")[1]  # the worker's "delta-<job>-<step>-..." folder


def _log(line):
    with open(GATE / "runs.log", "a") as f:
        f.write(line + "\\n")


def _held(stage, progress=None):
    while (GATE / f"hold-{stage}").exists():
        if progress is not None:
            progress(0.5, "held by the test")
        time.sleep(0.1)


def run_stage(stage, recording, work, sex=None, progress=None):
    _log(f"start {stage} {_job(work)}")
    time.sleep(0.2)
    _held(stage, progress)
    (work / f"{stage}.npz").write_bytes(b"the fitted body")
    _log(f"end {stage} {_job(work)}")
    return {"frames": 2, "frames_used": 2}


def write_outputs(work, out, stage=None):
    _log(f"start export {_job(work)}")
    _held("export")
    out.mkdir(parents=True, exist_ok=True)
    (out / "avatar.glb").write_bytes(b"glTF fake")
    (out / "poses.json").write_text(json.dumps({"frames": [{}, {}]}))
    (out / "avatar.json").write_text(json.dumps({"stages": {"stage1": {}},
                                                 "measurements_m": {"height_m": 1.7}}))
    _log(f"end export {_job(work)}")
    return {"glb": out / "avatar.glb", "json": out / "avatar.json",
            "poses": out / "poses.json"}


def export_avatar(work, fmt, **options):
    _log(f"file {fmt} {_job(work)}")
    return b"ply fake " + fmt.encode()
'''

#: Runs a worker (``worker NAME``) or beat (``beat``) on the stand-in pipeline, with the lease
#: and retry intervals shortened so that a case takes seconds.
LAUNCH = '''
import importlib
import sys

from services import queue
from services.worker import runner

runner.load_pipeline = lambda: importlib.import_module("fake_pipeline")
runner.HEARTBEAT_S, runner.STALE_S, runner.LEASE_S = 1.0, 4.0, 6.0
runner.STORE_RETRY_S = (1.0, 1.0, 2.0, 2.0, 4.0, 4.0, 8.0, 8.0, 8.0)
queue.RECLAIM_EVERY_S, queue.OUTBOX_EVERY_S = 2.0, 2.0
from services.worker.settings import WorkerSettings  # noqa: E402

celery = queue.create_celery(WorkerSettings())
if sys.argv[1] == "beat":
    celery.Beat(loglevel="INFO", schedule=sys.argv[2]).run()
else:
    celery.worker_main(["worker", "--loglevel=INFO", "-Q", "stage1,export", "--concurrency=1",
                        "--pool=prefork", "--without-gossip", "--without-mingle",
                        "-n", sys.argv[2] + "@%h"])
'''


class Stack:
    """The service under test: gateway (no embedded worker), Redis, SeaweedFS, beat and the
    workers, all on the stand-in pipeline; ``gate`` holds its hold files and run log."""

    def __init__(self, folder: Path, env: dict[str, str]):
        self.folder, self.gate = folder, folder / "gate"
        self.gate.mkdir(parents=True)
        (self.gate / "runs.log").touch()
        (self.gate / "fake_pipeline.py").write_text(FAKE_PIPELINE)
        (self.gate / "launch.py").write_text(LAUNCH)
        self.redis = RedisServer(folder / "redis")
        self.s3 = SeaweedFS(folder / "seaweedfs")
        self.env = {**env, **self.s3.env(), "DELTA_BROKER_URL": self.redis.url,
                    "DELTA_EMBEDDED_WORKER": "false", "FAKE_GATE": str(self.gate),
                    "PYTHONPATH": os.pathsep.join([str(REPO), str(self.gate)])}
        self.svc = Service(self.env, folder / "svc")
        self.workers: list[subprocess.Popen] = []
        self.recording = write_recording(folder / "rec")
        self._names = 0

    def start(self) -> None:
        self.redis.start()
        self.s3.start()
        self.svc.serve()
        self.svc.procs.append(self._launch("beat", "beat", str(self.folder / "beat-schedule")))
        self.worker()
        self.upload_key, self.read_key = self.svc.key("upload", "read"), self.svc.key("read")

    def _launch(self, name: str, *args: str) -> subprocess.Popen:
        log = (self.svc.folder / f"{name}.log").open("a")
        return subprocess.Popen([sys.executable, str(self.gate / "launch.py"), *args],
                                env=self.env, stdout=log, stderr=subprocess.STDOUT, cwd=REPO,
                                start_new_session=True)

    def worker(self) -> subprocess.Popen:
        self._names += 1
        proc = self._launch(f"worker{self._names}", "worker", f"w{self._names}")
        self.workers.append(proc)
        self.svc.procs.append(proc)
        return proc

    def kill_workers(self) -> None:
        for proc in self.workers:
            if proc.poll() is None:
                self.svc.kill(proc)
        self.workers.clear()

    def stop(self) -> None:
        with contextlib.suppress(Exception):
            self.svc.stop()
        self.s3.stop()
        self.redis.stop()

    # --- the client's side

    def h(self, key: str | None = None) -> dict[str, str]:
        return {"X-API-Key": key or self.upload_key}

    def session(self) -> str:
        r = httpx.post(self.svc.base + "/v1/sessions", json={"label": "fault"}, headers=self.h())
        assert r.status_code == 201, r.text
        return r.json()["id"]

    def archive(self) -> bytes:
        from delta_core.io.recording import pack_recording

        path = self.folder / "recording.tar"
        if not path.exists():
            pack_recording(self.recording, path)
        return path.read_bytes()

    def put(self, sid: str) -> httpx.Response:
        return httpx.put(f"{self.svc.base}/v1/sessions/{sid}/recording", content=self.archive(),
                         headers=self.h(), timeout=60)

    def tus(self, sid: str) -> None:
        from tests.services.test_end_to_end import tus_upload

        path = self.folder / "recording.tar"
        self.archive()
        tus_upload(self.svc.base, self.upload_key, sid, path, chunk=max(1 << 14,
                                                                       path.stat().st_size // 3))

    def finalise(self, sid: str) -> httpx.Response:
        return httpx.post(f"{self.svc.base}/v1/sessions/{sid}/finalise", headers=self.h(),
                          timeout=60)

    def job(self, job_id: str) -> dict:
        return httpx.get(f"{self.svc.base}/v1/jobs/{job_id}", headers=self.h(self.read_key),
                         timeout=30).json()

    def wait(self, check: Callable[[], bool], what: str, timeout_s: float = 120) -> None:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            with contextlib.suppress(httpx.HTTPError):
                if check():
                    return
            time.sleep(0.2)
        raise AssertionError(f"{what} not within {timeout_s} s\n{self.runs()}\n"
                             f"{self.svc.logs()}")

    def wait_final(self, job_id: str, timeout_s: float = 120) -> dict:
        self.wait(lambda: self.job(job_id)["state"] in ("succeeded", "failed", "cancelled"),
                  f"job {job_id}'s end", timeout_s)
        return self.job(job_id)

    def runs(self, job_id: str | None = None) -> list[str]:
        lines = (self.gate / "runs.log").read_text().splitlines()
        return [line for line in lines if job_id is None or line.endswith(f" {job_id}")]

    def count(self, job_id: str, what: str) -> int:
        return self.runs(job_id).count(f"{what} {job_id}")

    def ran(self, job_id: str, what: str) -> bool:
        return f"{what} {job_id}" in self.runs(job_id)

    def hold(self, stage: str) -> Path:
        path = self.gate / f"hold-{stage}"
        path.touch()
        return path

    def database(self):
        from services.db import make_engine, session_factory

        url = self.env.get("DELTA_DATABASE_URL") or \
            f"sqlite:///{Path(self.env['DELTA_DATA_DIR']) / 'delta.sqlite'}"
        return session_factory(make_engine(url))

    # --- what every case checks at its end

    def check(self, job_id: str, sid: str, case: tuple[str, str]) -> dict:
        """The job succeeded exactly once (one avatar, every stage done), ran its stages as
        often as ``OUTCOMES`` says (runs begun), kept its recording, and left nothing orphaned."""
        from services import outbox
        from services.models import Avatar, Job, ScanSession

        expected = OUTCOMES[case]
        job = self.wait_final(job_id)
        assert job["state"] == "succeeded", (job, self.runs(job_id), self.svc.logs())
        assert job["error"] is None and job["progress"] == 1.0
        assert all(job["stages"][s]["state"] == "done" for s in job["plan"]), job
        assert str(self.count(job_id, "start stage1")) in expected.stage1_runs.split(" or ")
        assert str(self.count(job_id, "start export")) in expected.export_runs.split(" or ")
        glb = httpx.get(f"{self.svc.base}/v1/avatars/{job['avatar_id']}.glb",
                        headers=self.h(self.read_key), follow_redirects=True, timeout=60)
        assert glb.status_code == 200 and glb.content == b"glTF fake", glb.text
        factory = self.database()
        with factory() as db:
            assert [a.id for a in db.query(Avatar).filter_by(job_id=job_id)] == [
                job["avatar_id"]]
            assert outbox.unsent_of(db, job_id) == []
            session = db.get(ScanSession, sid)
            assert session.state == "finalised" and session.recording_key
            sessions = {s.id for s in db.query(ScanSession)}
            jobs = {j.id for j in db.query(Job)}
        keys = self.s3.objects()
        assert f"delta/{session.recording_key}" in keys  # the recording is kept
        for key in keys:  # every object belongs to a session or job that exists
            parts = key.split("/")
            assert parts[1] == "tenants" and parts[3] in ("sessions", "jobs", "avatars"), key
            owner = sessions if parts[3] == "sessions" else jobs
            assert parts[3] == "avatars" or parts[4] in owner, f"orphaned object {key}"
        return job


@pytest.fixture(scope="module")
def stack(tmp_path_factory, request) -> Iterator[Stack]:
    from tests.services.conftest import _service_env

    folder = tmp_path_factory.mktemp("faults")
    env = _service_env(folder)
    if TEST_DATABASE == "postgresql":
        env["DELTA_DATABASE_URL"] = migrated_database(request.getfixturevalue("postgres_server"))
    for tool in ("redis-server",):
        if subprocess.run(["which", tool], capture_output=True).returncode:
            pytest.skip(f"{tool} is not installed (deploy/setup.sh test installs it)")
    stack = Stack(folder, env)
    try:
        stack.start()
        yield stack
    finally:
        stack.stop()


@pytest.fixture()
def fresh(stack: Stack) -> Iterator[Stack]:
    """The stack with every server up, one worker, nothing held; after a case too."""
    yield stack
    for hold in stack.gate.glob("hold-*"):
        hold.unlink()
    if stack.redis.proc is None or stack.redis.proc.poll() is not None:
        stack.redis.start()
    if stack.s3.proc is None or stack.s3.proc.poll() is not None:
        stack.s3.start()
    if not any(w.poll() is None for w in stack.workers):
        stack.worker()


def _uploaded(stack: Stack) -> str:
    sid = stack.session()
    r = stack.put(sid)
    assert r.status_code == 200, r.text
    return sid


def _finalised(stack: Stack) -> tuple[str, str]:
    sid = _uploaded(stack)
    r = stack.finalise(sid)
    assert r.status_code == 202, r.text
    return sid, r.json()["id"]


def _unavailable(r: httpx.Response) -> None:
    """A storage or broker outage as the API promises it: 503, JSON, ``Retry-After``."""
    assert r.status_code == 503, r.text
    assert r.headers["content-type"].startswith(("application/json",
                                                 "application/problem+json")), r.headers
    assert int(r.headers["retry-after"]) > 0 and r.json()["detail"], r.text


def _made(stack: Stack, url: str, within_s: float = 60) -> httpx.Response:
    deadline = time.monotonic() + within_s
    while True:
        r = httpx.get(url, headers=stack.h(), timeout=60, follow_redirects=True)
        if r.status_code != 202 or time.monotonic() > deadline:
            return r
        time.sleep(min(float(r.headers.get("retry-after", 1)), 1.0))


# --- the cases -----------------------------------------------------------------------------


def test_worker_sigkill_at_upload_and_finalise(fresh: Stack):
    """No worker running while a recording is uploaded and finalised (all SIGKILLed): the
    job waits ``queued``; a new worker runs it."""
    fresh.kill_workers()
    sid = fresh.session()
    fresh.tus(sid)
    r = fresh.finalise(sid)
    assert r.status_code == 202, r.text
    job_id = r.json()["id"]
    time.sleep(2)
    assert fresh.job(job_id)["state"] == "queued"
    fresh.worker()
    fresh.check(job_id, sid, ("worker SIGKILL", "upload"))
    fresh.check(job_id, sid, ("worker SIGKILL", "finalise"))


def test_worker_sigkill_at_a_stages_end(fresh: Stack):
    hold = fresh.hold("stage1")
    sid, job_id = _finalised(fresh)
    fresh.wait(lambda: fresh.ran(job_id, "start stage1"), "stage 1 started")
    hold.unlink()
    fresh.wait(lambda: fresh.ran(job_id, "end stage1"), "stage 1's fit returned", 30)
    fresh.kill_workers()  # while its results are stored, or as its end is recorded
    fresh.worker()
    fresh.check(job_id, sid, ("worker SIGKILL", "stage end"))


def test_worker_sigkill_during_the_export_stage(fresh: Stack):
    hold = fresh.hold("export")
    sid, job_id = _finalised(fresh)
    fresh.wait(lambda: fresh.ran(job_id, "start export"), "the export stage started")
    fresh.kill_workers()
    hold.unlink()
    fresh.worker()
    job = fresh.check(job_id, sid, ("worker SIGKILL", "export"))
    assert len(job["stages"]["export"]["stats"]["worker_lost_at"]) == 1, job


def test_redis_stopped_during_upload(fresh: Stack):
    fresh.redis.stop()
    sid = fresh.session()
    r = fresh.put(sid)
    assert r.status_code == 200, r.text
    other = fresh.session()
    fresh.tus(other)  # tus chunks too
    fresh.redis.start()
    r = fresh.finalise(sid)
    assert r.status_code == 202, r.text
    fresh.check(r.json()["id"], sid, ("Redis stopped", "upload"))


def test_redis_stopped_at_finalise(fresh: Stack):
    """Moved here from the end-to-end tests: finalise answers 202 with the job queued (the
    transactional outbox holds its message) and /readyz 503; once Redis is back (same data),
    beat's outbox sweep sends it and the worker, which reconnected by itself, runs it."""
    sid = _uploaded(fresh)
    fresh.redis.stop()
    r = fresh.finalise(sid)
    assert r.status_code == 202, r.text
    down = r.json()
    assert down["state"] == "queued" and down["error"] is None, down
    assert httpx.get(fresh.svc.base + "/readyz").status_code == 503
    fresh.redis.start()
    job = fresh.check(down["id"], sid, ("Redis stopped", "finalise"))
    assert job["attempts"] == 1, job


def test_redis_stopped_at_a_stages_end(fresh: Stack):
    """The worker's publish of the next stage goes through the outbox: with Redis down as
    stage 1 ends, the stage is recorded done and the export's message waits in the outbox;
    the job finishes once Redis is back."""
    from services import outbox

    hold = fresh.hold("stage1")
    sid, job_id = _finalised(fresh)
    fresh.wait(lambda: fresh.ran(job_id, "start stage1"), "stage 1 started")
    fresh.redis.stop()
    hold.unlink()
    fresh.wait(lambda: fresh.job(job_id)["stages"]["stage1"]["state"] == "done",
               "stage 1 recorded done", 60)
    factory = fresh.database()

    def waiting() -> bool:
        with factory() as db:
            return [m.stages for m in outbox.unsent_of(db, job_id)] == [["export"]]

    fresh.wait(waiting, "the export's message in the outbox", 30)
    job = fresh.job(job_id)
    assert job["state"] == "running" and job["error"] is None, job
    time.sleep(3)  # beat's outbox sweeps meanwhile find Redis down: nothing lost
    assert waiting() and not fresh.ran(job_id, "start export")
    fresh.redis.start()
    fresh.check(job_id, sid, ("Redis stopped", "stage end"))


def _export_during(fresh: Stack, stop: Callable[[], None], start: Callable[[], None],
                   case: tuple[str, str]) -> None:
    sid, job_id = _finalised(fresh)
    job = fresh.check(job_id, sid, case)
    url = f"{fresh.svc.base}/v1/avatars/{job['avatar_id']}.ply"
    stop()
    _unavailable(httpx.get(url, headers=fresh.h(), timeout=60))
    start()
    r = _made(fresh, url)
    assert r.status_code == 200 and r.content == b"ply fake ply", r.text
    assert fresh.job(job_id)["state"] == "succeeded"
    fresh.check(job_id, sid, case)


def test_redis_stopped_during_an_export(fresh: Stack):
    _export_during(fresh, fresh.redis.stop, fresh.redis.start, ("Redis stopped", "export"))


def test_seaweedfs_stopped_during_upload(fresh: Stack):
    sid = fresh.session()
    fresh.s3.stop()
    _unavailable(fresh.put(sid))
    fresh.s3.start()
    assert not [k for k in fresh.s3.objects() if f"/sessions/{sid}/" in k]
    r = fresh.put(sid)
    assert r.status_code == 200, r.text
    r = fresh.finalise(sid)
    assert r.status_code == 202, r.text
    fresh.check(r.json()["id"], sid, ("SeaweedFS stopped", "upload"))


def test_seaweedfs_stopped_at_finalise(fresh: Stack):
    sid = _uploaded(fresh)
    fresh.s3.stop()
    _unavailable(fresh.finalise(sid))
    session = httpx.get(f"{fresh.svc.base}/v1/sessions/{sid}", headers=fresh.h()).json()
    assert session["state"] == "uploaded", session
    fresh.s3.start()
    r = fresh.finalise(sid)
    assert r.status_code == 202, r.text
    fresh.check(r.json()["id"], sid, ("SeaweedFS stopped", "finalise"))


def test_seaweedfs_stopped_at_a_stages_end(fresh: Stack):
    hold = fresh.hold("stage1")
    sid, job_id = _finalised(fresh)
    fresh.wait(lambda: fresh.ran(job_id, "start stage1"), "stage 1 started")
    fresh.s3.stop()
    hold.unlink()
    fresh.wait(lambda: fresh.ran(job_id, "end stage1"), "stage 1's fit returned", 30)
    time.sleep(2)  # storing is tried again meanwhile
    assert fresh.job(job_id)["stages"]["stage1"]["state"] == "running"
    fresh.s3.start()
    fresh.check(job_id, sid, ("SeaweedFS stopped", "stage end"))


def test_seaweedfs_stopped_during_an_export(fresh: Stack):
    _export_during(fresh, fresh.s3.stop, fresh.s3.start, ("SeaweedFS stopped", "export"))

