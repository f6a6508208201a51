"""What a worker does for one step of a job, Celery aside: a temporary copy of the job's work
folder and its recording, the pipeline call (a stage, or stage 2's preparation, part or
merge), its progress and a heartbeat while it runs. The bookkeeping is ``services.jobs``.

The work folder lives in storage between steps (``jobs/<job_id>/work/`` of its tenant): it is
downloaded before a step and what the step wrote or changed is uploaded after it, under the
same keys, so a re-run overwrites instead of duplicating. Storing is tried again with bounded
back-off (``STORE_RETRY_S``) while storage is unreachable; after that a finished stage's
results are kept on the worker (``data_dir/kept/<job>/<stage>``) and its retry stores them
instead of fitting again.
"""

from __future__ import annotations

import json
import logging
import shutil
import tempfile
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from functools import cache
from importlib import import_module
from pathlib import Path, PurePosixPath
from types import ModuleType

from sqlalchemy.exc import OperationalError
from sqlalchemy.orm import Session, sessionmaker

from services import jobs
from services.db import init_db, make_engine, session_factory, transaction
from services.storage import (
    ObjectStore,
    Snapshot,
    StorageUnavailable,
    download_prefix,
    fetch_object,
    open_storage,
    upload_changed,
)
from services.worker.settings import WorkerSettings

log = logging.getLogger(__name__)
#: The fitting core: heavy, imported in the worker only, on first use.
PIPELINE = "delta_core.pipeline"
PROGRESS_EVERY_S = 0.5
#: A running stage's worker writes a heartbeat this often; one silent for STALE_S is dead.
HEARTBEAT_S = 5.0
STALE_S = 20.0
#: ``delta.reclaim`` sends a stage again once its heartbeat is this old (its worker is lost:
#: killed, or its machine gone), at most MAX_WORKER_LOST times; then the job fails.
LEASE_S = 60.0
MAX_WORKER_LOST = 3


class JobCancelled(Exception):
    """The job was cancelled (or deleted) while its stage ran."""


class PipelineMissing(Exception):
    """This worker has no reconstruction pipeline (``delta_core.pipeline`` is not there)."""


@dataclass(frozen=True)
class WorkerContext:
    settings: WorkerSettings
    db: sessionmaker[Session]
    store: ObjectStore


@cache
def context() -> WorkerContext:
    """This worker process's settings, database and storage (made on first use)."""
    settings = WorkerSettings()
    engine = make_engine(settings.database_url)
    init_db(engine)
    return WorkerContext(settings, session_factory(engine), open_storage(settings))


def load_pipeline() -> ModuleType:
    """The pipeline module, its compilation cache on; ``PipelineMissing`` when the module is
    not there. Any other import error (a module it imports) is a bug and propagates."""
    try:
        module = import_module(PIPELINE)
    except ModuleNotFoundError as exc:
        if exc.name != PIPELINE:
            raise
        raise PipelineMissing(str(exc)) from None
    from delta_core.io.jax_cache import enable_compilation_cache
    from delta_core.settings import CoreSettings

    enable_compilation_cache(CoreSettings().jax_cache_dir)  # compiled solvers outlive the process
    return module


def progress_reporter(ctx: WorkerContext, job_id: str, stage: str
                      ) -> Callable[[float, str], None]:
    """A ``progress(fraction, message)`` callback recording at most every
    ``PROGRESS_EVERY_S``; raises ``JobCancelled`` once the job is cancelled or gone."""
    last = [0.0]

    def report(fraction: float, message: str = "") -> None:
        now = time.monotonic()
        if now - last[0] < PROGRESS_EVERY_S and fraction < 1.0:
            return
        last[0] = now
        with transaction(ctx.db) as db:
            if not jobs.record_progress(db, job_id, stage, fraction, message):
                raise JobCancelled(job_id)

    return report


@contextmanager
def heartbeat(ctx: WorkerContext, job_id: str, stage: str) -> Iterator[None]:
    """Beat every ``HEARTBEAT_S`` while the block runs, from a thread: the stage itself may
    report no progress for a long while."""
    stop = threading.Event()

    def beat() -> None:
        while not stop.wait(HEARTBEAT_S):
            try:
                with transaction(ctx.db) as db:
                    jobs.record_heartbeat(db, job_id, stage)
            except OperationalError as exc:  # a locked or unreachable database: next beat
                log.warning("heartbeat of job %s failed: %s", job_id, exc)

    thread = threading.Thread(target=beat, name=f"heartbeat-{job_id}", daemon=True)
    thread.start()
    try:
        yield
    finally:
        stop.set()
        thread.join()


#: Waits between tries to store a step's results (seconds): about 1.5 minutes in all, while
#: the heartbeat goes on; then the results are kept on this worker (``keep_results``).
STORE_RETRY_S = (1.0, 2.0, 4.0, 8.0, 15.0, 30.0, 30.0)


def kept_dir(ctx: WorkerContext, job_id: str, step: str) -> Path:
    """Where a step's finished results wait on this worker while storage is unreachable."""
    return ctx.settings.data_dir / "kept" / job_id / step


def store_results(ctx: WorkerContext, prefix: str, work: Path, before: Snapshot) -> None:
    """``upload_changed``, tried again after each of ``STORE_RETRY_S`` while storage is
    unreachable (``StorageUnavailable``); raises the last such error after the last try.
    Keys are overwritten whole, so a try that stopped halfway is simply repeated."""
    for wait in (*STORE_RETRY_S, None):
        try:
            upload_changed(ctx.store, prefix, work, before)
            return
        except StorageUnavailable as exc:
            if wait is None:
                raise
            log.warning("storing %s failed (%s); again in %.0f s", prefix, exc, wait)
            time.sleep(wait)


def keep_results(ctx: WorkerContext, job_id: str, step: str, prefix: str, work: Path,
                 before: Snapshot, note: dict) -> Path:
    """Move a finished step's work folder out of its temporary place to ``kept_dir``, with
    what storing it needs (``kept.json``: the prefix, the snapshot before, ``note``)."""
    folder = kept_dir(ctx, job_id, step)
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    shutil.move(str(work), folder / "work")
    (folder / "kept.json").write_text(json.dumps({"prefix": prefix, "before": before,
                                                  "note": note}))
    return folder


def store_kept(ctx: WorkerContext, job_id: str, step: str) -> dict | None:
    """Store the results kept for ``step`` (``keep_results``) and remove them; returns their
    ``note``, or None when none are kept here. Raises ``StorageUnavailable`` (they stay kept)
    while storage is still unreachable."""
    folder = kept_dir(ctx, job_id, step)
    if not (folder / "kept.json").is_file():
        return None
    kept = json.loads((folder / "kept.json").read_text())
    before = {k: tuple(v) for k, v in kept["before"].items()}
    store_results(ctx, kept["prefix"], folder / "work", before)
    shutil.rmtree(folder, ignore_errors=True)
    log.info("job %s: %s results kept on this worker are stored now", job_id, step)
    return kept["note"]


def drop_kept(ctx: WorkerContext, job_id: str) -> None:
    """Remove whatever this worker keeps for the job (it is final or gone)."""
    shutil.rmtree(ctx.settings.data_dir / "kept" / job_id, ignore_errors=True)


@contextmanager
def workspace(ctx: WorkerContext, job_id: str, step: str, prefix: str,
              recording_key: str | None, note: dict | None = None
              ) -> Iterator[tuple[Path, Path | None]]:
    """A temporary copy of the job's work folder and its opened recording (None without a
    key); what the block writes or changes there is stored after it (``store_results``).
    With ``note`` (which the block may fill, say with the step's statistics), results that
    cannot be stored are kept on this worker (``keep_results``) before the error is raised:
    the step's retry stores them (``store_kept``) instead of running it again."""
    from delta_core.io.recording import open_recording

    with tempfile.TemporaryDirectory(prefix=f"delta-{job_id}-{step}-") as tmp:
        work = Path(tmp) / "work"
        before = download_prefix(ctx.store, prefix, work)
        if recording_key is None:
            yield work, None
        else:
            archive = fetch_object(ctx.store, recording_key, Path(tmp) / "recording.archive")
            with open_recording(archive, workdir=Path(tmp)) as rec:
                yield work, rec.root
        try:
            store_results(ctx, prefix, work, before)
        except StorageUnavailable:
            if note is not None:
                keep_results(ctx, job_id, step, prefix, work, before, note)
            raise


def run_stage(ctx: WorkerContext, job_id: str, stage: str, claim: jobs.Claim) -> dict:
    """Run ``stage`` of the claimed job whole; returns its statistics. Results of an earlier
    run that this worker kept (storage was unreachable) are stored instead of running it
    again."""
    kept = store_kept(ctx, job_id, stage)
    if kept is not None:
        return kept["stats"]
    core = load_pipeline()
    report = progress_reporter(ctx, job_id, stage)
    recording_key = None if stage == "export" else claim.recording_key
    note: dict = {}
    with workspace(ctx, job_id, stage, claim.work_prefix, recording_key,
                   note) as (work, recording):
        if stage == "export":  # avatar/{avatar.glb, avatar.json, poses.json}
            note["stats"] = published(core, work, "avatar")
        else:
            note["stats"] = core.run_stage(stage, recording, work, sex=claim.sex,
                                           progress=report)
            if claim.publish:
                note["stats"]["avatar"] = published(core, work, f"avatar/{stage}", stage)
    return note["stats"]


def published(core: ModuleType, work: Path, folder: str, stage: str | None = None) -> dict:
    """Write the avatar of ``stage`` (None: the latest) into ``work/<folder>`` (``avatar.glb``,
    ``avatar.json``, ``poses.json``); returns what the job records of it: ``glb_bytes``,
    ``measurements``, ``quality`` and the ``stage`` it comes from."""
    paths = core.write_outputs(work, work / folder, stage)
    doc = json.loads(paths["json"].read_text())
    return {"stage": stage or list(doc["stages"])[-1],
            "glb_bytes": paths["glb"].stat().st_size,
            "measurements": doc.get("measurements_m", {}), "quality": doc.get("quality")}


def export_file(ctx: WorkerContext, work_prefix: str, fmt: str, options: dict, key: str) -> int:
    """Make an avatar export (``fmt`` with export ``options``) from the job's work folder and
    store it under ``key``; returns its size in bytes."""
    core = load_pipeline()
    with tempfile.TemporaryDirectory(prefix="delta-export-") as tmp:
        work = Path(tmp) / "work"
        download_prefix(ctx.store, work_prefix, work)
        out = Path(tmp) / "out"
        out.write_bytes(core.export_avatar(work, fmt, **options))
        with out.open("rb") as f:
            return ctx.store.put_file(key, f)


# --- stage 2 in parts ---------------------------------------------------------------------


def begin_stage2(ctx: WorkerContext, job_id: str, prefix: str, recording_key: str
                 ) -> tuple[list[list[int]], int]:
    """Prepare stage 2's round 0 (an earlier run's steps removed); returns the split of its
    frames into parts of ``stage2_frames_per_part`` and the number of rounds."""
    core = load_pipeline()
    drop_steps(ctx, prefix)
    with workspace(ctx, job_id, "stage2-begin", prefix, recording_key) as (work, rec):
        info = core.begin_stage2_steps(rec, work)
    return core.stage2_split(info["frames"], ctx.settings.stage2_frames_per_part), info["rounds"]


def run_stage2_part(ctx: WorkerContext, job_id: str, parts: jobs.Parts, rnd: int,
                    part: int) -> None:
    """Round ``rnd``'s alignments and poses of the frames of ``part``."""
    core = load_pipeline()
    with workspace(ctx, job_id, f"stage2-{rnd}-{part}", parts.work_prefix,
                   parts.recording_key) as (work, rec):
        core.stage2_part(rec, work, rnd, part, parts.record["split"][part])


def run_stage2_merge(ctx: WorkerContext, job_id: str, parts: jobs.Parts, rnd: int
                     ) -> dict | None:
    """Round ``rnd``'s step over all frames; the stage's statistics after the last round
    (with its avatar published when ``parts.publish``, as ``run_stage`` does)."""
    core = load_pipeline()
    with workspace(ctx, job_id, f"stage2-{rnd}-merge", parts.work_prefix,
                   parts.recording_key) as (work, rec):
        stats = core.stage2_merge(rec, work, rnd, len(parts.record["split"]))
        if stats is not None and parts.publish:
            stats["avatar"] = published(core, work, "avatar/stage2", "stage2")
        return stats


def drop_round(ctx: WorkerContext, prefix: str, rnd: int, n_parts: int) -> None:
    """Remove round ``rnd``'s state and parts, merged into the next round's state."""
    core, folder = load_pipeline(), PurePosixPath(prefix)
    for path in [core.Stage2RoundState.path(folder, rnd),
                 *(core.Stage2Part.path(folder, rnd, k) for k in range(n_parts))]:
        ctx.store.delete(path.as_posix())


def drop_steps(ctx: WorkerContext, prefix: str) -> None:
    """Remove what stage 2's steps keep between them (before a run, and once it is done)."""
    ctx.store.delete_prefix(f"{prefix}/stage2")
