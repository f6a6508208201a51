import os
import sys
from types import SimpleNamespace

import pytest
from celery.exceptions import Ignore

from services import jobs
from services.db import transaction
from services.models import Job, ScanSession, Tenant
from services.worker import runner, tasks

pytestmark = pytest.mark.unit


class _Broker:
    """A Celery app's sending side: records ``(task, args, queue)``, or raises ``down`` (a
    broker outage) while it is set."""

    def __init__(self):
        self.sent: list[tuple[str, tuple, str]] = []
        self.down: Exception | None = None
        self.conf = SimpleNamespace(task_publish_retry_policy={"max_retries": 1})

    def signature(self, name, args, immutable, queue):
        def apply_async(retry_policy=None):
            if self.down is not None:
                raise self.down
            self.sent.append((name, tuple(args), queue))

        return SimpleNamespace(apply_async=apply_async)


TASK = SimpleNamespace(request=SimpleNamespace(retries=0), app=_Broker())


@pytest.fixture()
def ctx(tmp_path, monkeypatch, recording_tar):
    monkeypatch.setenv("DELTA_DATA_DIR", str(tmp_path / "data"))
    monkeypatch.setenv("DELTA_ENV", "test")
    monkeypatch.setenv("DELTA_SECRET_KEY", "test-secret")
    runner.context.cache_clear()
    ctx = runner.context()
    with recording_tar.open("rb") as f:
        ctx.store.put_file("sessions/s1/recording.tar", f)
    with transaction(ctx.db) as db:
        db.add(Tenant(id="t1", name="t1"))
        db.flush()
        db.add(ScanSession(id="s1", state="finalised", recording_key="sessions/s1/recording.tar",
                           tenant_id="t1"))
        db.flush()
        db.add(Job(id="j1", session_id="s1", state="queued", stages={}, tenant_id="t1"))
    yield ctx
    runner.context.cache_clear()


def _job(ctx) -> Job:
    with ctx.db() as db:
        return db.get(Job, "j1")


def test_cancelled_job_is_skipped(ctx):
    with transaction(ctx.db) as db:
        jobs.cancel(db.get(Job, "j1"))
    with pytest.raises(Ignore):
        tasks.run_stage_task(TASK, "j1", "stage1")
    assert _job(ctx).stages == {}


def test_redelivered_finished_stage_is_harmless(ctx):
    with transaction(ctx.db) as db:
        job = db.get(Job, "j1")
        jobs.start_stage(job, "stage1")
        jobs.finish_stage(job, "stage1", 2.0, {"frames": 2})
    before = _job(ctx).stages
    assert tasks.run_stage_task(TASK, "j1", "stage1") is None
    assert _job(ctx).stages == before
    assert list(ctx.store.list("jobs")) == []


def test_missing_pipeline_fails_the_job_with_a_clear_message(ctx, monkeypatch):
    # a worker image without the fitting core: importing it fails
    import delta_core
    import delta_core.pipeline  # noqa: F401  (as in a full test run: imported before)

    monkeypatch.setitem(sys.modules, "delta_core.pipeline", None)
    monkeypatch.delattr(delta_core, "pipeline")
    with pytest.raises(Ignore):
        tasks.run_stage_task(TASK, "j1", "stage1")
    job = _job(ctx)
    assert job.state == "failed" and job.stages["stage1"]["state"] == "failed"
    assert "pipeline is not available" in job.error


def test_an_import_error_inside_the_pipeline_fails_the_job_as_a_bug(ctx, monkeypatch):
    def import_module(name):  # the pipeline is there, a module it imports is not
        raise ModuleNotFoundError("No module named 'jax'", name="jax")

    monkeypatch.setattr(runner, "import_module", import_module)
    with pytest.raises(ModuleNotFoundError):
        tasks.run_stage_task(TASK, "j1", "stage1")
    job = _job(ctx)
    assert job.state == "failed" and "internal error: ModuleNotFoundError" in job.error


def test_retention_task_deletes_what_is_due_now(ctx):
    from datetime import timedelta

    from services.models import utcnow

    with transaction(ctx.db) as db:
        db.get(Tenant, "t1").recording_retention_days = 1
        db.get(ScanSession, "s1").created_at = utcnow() - timedelta(days=2)
        db.get(Job, "j1").state = "succeeded"
    assert tasks.retention() == {"recordings": ["s1"], "avatars": [], "objects": 1,
                                 "orphans": 0}
    assert not ctx.store.exists("sessions/s1/recording.tar")


def test_a_job_whose_recording_was_deleted_fails_clearly(ctx):
    with transaction(ctx.db) as db:
        db.get(ScanSession, "s1").recording_key = None
    with pytest.raises(Ignore):
        tasks.run_stage_task(TASK, "j1", "stage1")
    job = _job(ctx)
    assert job.state == "failed" and "recording was deleted" in job.error


class _App:
    """What a task sends, instead of a broker."""

    def __init__(self):
        self.sent: list[tuple[str, tuple]] = []
        self.conf = SimpleNamespace(task_publish_retry_policy={"max_retries": 1})

    def signature(self, name, args, immutable, queue):
        assert immutable and queue == "stage2"
        return SimpleNamespace(apply_async=lambda retry_policy=None: self.sent.append(
            (name, tuple(args))))


def _worker(app: _App, name: str):
    return SimpleNamespace(request=SimpleNamespace(retries=0, hostname=name), app=app)


@pytest.fixture(autouse=True)
def outputs(monkeypatch) -> list[tuple[str, str | None]]:
    """The avatar a stage publishes (``write_outputs``: a job's stages before its plan's last
    publish one, #24), written as a tiny file; the calls' folder and stage."""
    from delta_core import pipeline

    calls = []

    def write_outputs(work, out, stage=None):
        calls.append((out.relative_to(work).as_posix(), stage))
        out.mkdir(parents=True)
        (out / "avatar.glb").write_bytes(b"glTF")
        (out / "avatar.json").write_text('{"stages": {"stage1": {}, "stage2": {}}, '
                                         '"measurements_m": {"height_m": 1.6}}')
        return {"glb": out / "avatar.glb", "json": out / "avatar.json"}

    monkeypatch.setattr(pipeline, "write_outputs", write_outputs)
    return calls


@pytest.fixture()
def in_parts(ctx, monkeypatch, outputs):
    """Stage 2 in parts of two frames (three frames, two rounds), stage 1 done; the fitting
    steps replaced by ones that write their files and count their calls."""
    from delta_core import pipeline

    calls = {"begin": 0, "part": [], "merge": [], "outputs": outputs}

    def begin(rec, work):
        calls["begin"] += 1
        (work / "stage2").mkdir()
        (work / "stage2" / "state_0.npz").write_bytes(b"state 0")
        return {"frames": 3, "rounds": 2}

    def part(rec, work, rnd, k, frame_ids):
        assert (work / "stage2" / f"state_{rnd}.npz").is_file()
        calls["part"].append((rnd, k, frame_ids))
        (work / "stage2" / f"part_{rnd}_{k}.npz").write_bytes(b"part")
        return {}

    def merge(rec, work, rnd, n_parts):
        assert all((work / "stage2" / f"part_{rnd}_{k}.npz").is_file() for k in range(n_parts))
        calls["merge"].append(rnd)
        if rnd == 0:
            (work / "stage2" / "state_1.npz").write_bytes(b"state 1")
            return None
        (work / "stage2.json").write_text("{}")
        return {"stage": "stage2", "frames_used": 3}

    monkeypatch.setattr(pipeline, "begin_stage2_steps", begin)
    monkeypatch.setattr(pipeline, "stage2_part", part)
    monkeypatch.setattr(pipeline, "stage2_merge", merge)
    sent_jobs = []
    monkeypatch.setattr("services.queue.send_job",
                        lambda app, job_id, stages, retry_policy=None: sent_jobs.append(
                            (job_id, stages)))
    ctx.settings.stage2_frames_per_part = 2
    with transaction(ctx.db) as db:
        job = db.get(Job, "j1")
        jobs.start_stage(job, "stage1")
        jobs.finish_stage(job, "stage1", 1.0, {})
    return calls, sent_jobs


def test_stage2_of_a_recording_without_colour_runs_whole_when_parts_are_set(ctx, in_parts,
                                                                           monkeypatch):
    """No frames to split (``begin_stage2_steps`` of a recording without colour: 0 frames):
    no parts are sent, the stage runs whole and the job goes on."""
    from delta_core import pipeline

    calls, sent_jobs = in_parts
    monkeypatch.setattr(pipeline, "begin_stage2_steps", lambda rec, work: {"frames": 0,
                                                                         "rounds": 0})
    ran = []

    def run_stage(stage, rec, work, **kwargs):
        ran.append(stage)
        (work / "stage2.json").write_text('{"textured": false}')
        return {"stage": "stage2", "textured": False, "frames_used": 3}

    monkeypatch.setattr(pipeline, "run_stage", run_stage)
    app = _App()
    tasks.run_stage_task(_worker(app, "worker-a"), "j1", "stage2")
    record = _job(ctx).stages["stage2"]
    assert app.sent == [] and ran == ["stage2"] and calls["part"] == []
    assert record["state"] == "done" and record["stats"]["textured"] is False
    assert "split" not in record


def test_stage2_in_parts_spreads_the_frames_and_the_last_merge_sends_the_rest(ctx, in_parts):
    calls, sent_jobs = in_parts
    app = _App()
    a, b = _worker(app, "worker-a"), _worker(app, "worker-b")
    with pytest.raises(Ignore):  # the chain stops here: the last merge sends the rest
        tasks.run_stage_task(a, "j1", "stage2")
    record = _job(ctx).stages["stage2"]
    assert record["state"] == "running" and record["split"] == [[0, 1], [2]]
    run = record["run"]
    assert app.sent == [("delta.stage2_part", ("j1", 0, 0, run)),
                        ("delta.stage2_part", ("j1", 0, 1, run))]
    app.sent.clear()
    tasks.run_stage2_part(b, "j1", 0, 1, run)
    assert app.sent == []                               # one part of two done
    tasks.run_stage2_part(a, "j1", 0, 0, run)
    assert app.sent == [("delta.stage2_merge", ("j1", 0, run))]
    tasks.run_stage2_part(a, "j1", 0, 0, run)             # delivered twice: not run again
    assert calls["part"] == [(0, 1, [2]), (0, 0, [0, 1])]
    app.sent.clear()
    tasks.run_stage2_merge(b, "j1", 0, run)
    assert app.sent == [("delta.stage2_part", ("j1", 1, 0, run)),
                        ("delta.stage2_part", ("j1", 1, 1, run))]
    prefix = "tenants/t1/jobs/j1/work/stage2"
    assert sorted(ctx.store.list(prefix)) == [f"{prefix}/state_1.npz"]  # round 0's are gone
    tasks.run_stage2_part(a, "j1", 0, 1, run)             # a late duplicate of a merged round
    assert len(calls["part"]) == 2
    assert 0.4 < _job(ctx).stages["stage2"]["progress"] < 0.6
    app.sent.clear()
    tasks.run_stage2_part(a, "j1", 1, 0, run)
    tasks.run_stage2_part(a, "j1", 1, 1, run)
    tasks.run_stage2_merge(b, "j1", 1, run)
    job = _job(ctx)
    stats = job.stages["stage2"]["stats"]
    assert job.stages["stage2"]["state"] == "done" and job.state == "running"
    pid = f" pid {os.getpid()}"
    assert stats["parts"]["workers"] == ["worker-a" + pid, "worker-b" + pid]
    assert [(s["round"], s["part"], s["worker"].removesuffix(pid))
            for s in stats["parts"]["steps"]] == [
        (-1, -1, "worker-a"), (0, -1, "worker-b"), (0, 0, "worker-a"), (0, 1, "worker-b"),
        (1, -1, "worker-b"), (1, 0, "worker-a"), (1, 1, "worker-a")]
    assert sent_jobs == [("j1", ["stage3", "export"])]
    assert list(ctx.store.list(prefix)) == []
    # not the plan's last stage: stage 2 published its avatar, the job's avatar now
    assert calls["outputs"] == [("avatar/stage2", "stage2")]
    assert stats["avatar"] == {"stage": "stage2", "glb_bytes": 4, "quality": None,
                               "measurements": {"height_m": 1.6}}
    assert job.avatar_id and ctx.store.exists("tenants/t1/jobs/j1/work/avatar/stage2/avatar.glb")
    assert ctx.store.exists("tenants/t1/jobs/j1/work/stage2.json")
    assert calls["merge"] == [0, 1] and calls["begin"] == 1
    tasks.run_stage2_merge(b, "j1", 1, run)               # the last merge delivered again
    assert calls["merge"] == [0, 1] and sent_jobs[-1] == ("j1", ["stage3", "export"])


def test_stage2_parts_of_a_cancelled_job_or_an_earlier_attempt_are_skipped(ctx, in_parts):
    calls, _ = in_parts
    app = _App()
    with pytest.raises(Ignore):
        tasks.run_stage_task(_worker(app, "a"), "j1", "stage2")
    run = _job(ctx).stages["stage2"]["run"]
    with pytest.raises(Ignore):                         # left over from an earlier run
        tasks.run_stage2_part(_worker(app, "a"), "j1", 0, 0, "earlier")
    with transaction(ctx.db) as db:
        jobs.cancel(db.get(Job, "j1"))
    with pytest.raises(Ignore):
        tasks.run_stage2_part(_worker(app, "a"), "j1", 0, 0, run)
    with pytest.raises(Ignore):
        tasks.run_stage2_merge(_worker(app, "a"), "j1", 0, run)
    assert calls["part"] == [] and calls["merge"] == []


# --- stage results and storage outages (#31, defect 9) --------------------------------------


class _Retrying:
    """A task whose retry is recorded: Celery's ``retries`` (every retry) and the arguments
    it is sent again with."""

    def __init__(self, retries: int = 0, transient: int = 0):
        self.request = SimpleNamespace(retries=retries, hostname="w",
                                       kwargs={"transient": transient} if transient else {})
        self.retried: dict | None = None
        self.app = _Broker()

    def retry(self, exc=None, countdown=None, kwargs=None, max_retries=5):
        from celery.exceptions import Retry

        self.retried = {"countdown": countdown, "kwargs": kwargs, "max_retries": max_retries}
        return Retry()


@pytest.fixture()
def fitting(ctx, monkeypatch):
    """Stage 1 replaced by a fit that writes its result and counts its runs; storage that is
    down for the next ``outage[0]`` writes; no waits between store tries."""
    from delta_core import pipeline
    from services.storage import StorageUnavailable

    fits = []

    def run_stage(stage, recording, work, sex=None, progress=None):
        fits.append(stage)
        (work / "stage1.npz").write_bytes(b"the fitted body")
        return {"stage": stage, "frames": 2}

    monkeypatch.setattr(pipeline, "run_stage", run_stage)
    monkeypatch.setattr(runner, "STORE_RETRY_S", (0.0, 0.0))
    outage = [0]
    put = ctx.store.put_file

    def put_file(key, src):
        if outage[0] > 0:
            outage[0] -= 1
            raise StorageUnavailable("storage (bucket 'delta') is not reachable: refused")
        return put(key, src)

    monkeypatch.setattr(ctx.store, "put_file", put_file)
    return fits, outage


RESULT = "tenants/t1/jobs/j1/work/stage1.npz"


def test_a_short_storage_outage_at_a_stages_end_is_ridden_out_by_store_retries(ctx, fitting):
    fits, outage = fitting
    outage[0] = 2  # two of the three tries fail
    tasks.run_stage_task(_Retrying(), "j1", "stage1")
    assert fits == ["stage1"]
    assert ctx.store.open(RESULT).read() == b"the fitted body"
    assert _job(ctx).stages["stage1"]["state"] == "done"


def test_a_long_storage_outage_keeps_the_fit_and_its_retry_stores_it_without_fitting_again(
        ctx, fitting):
    from celery.exceptions import Retry

    fits, outage = fitting
    outage[0] = 3  # every try of the first run fails
    first = _Retrying()
    with pytest.raises(Retry):
        tasks.run_stage_task(first, "j1", "stage1")
    assert first.retried["kwargs"] == {"transient": 1} and first.retried["max_retries"] is None
    assert not ctx.store.exists(RESULT)
    record = _job(ctx).stages["stage1"]
    assert record["state"] == "running" and record["retrying"]
    assert "unreachable" in record["message"]
    with ctx.db() as db:  # the lease sweeper waits for the retry
        assert jobs.lost_stages(db, runner.LEASE_S) == []
    kept = runner.kept_dir(ctx, "j1", "stage1")
    assert (kept / "work" / "stage1.npz").read_bytes() == b"the fitted body"
    # the retry, right away: the stage is not "busy" (no wait for the heartbeat to go stale)
    tasks.run_stage_task(_Retrying(retries=1, transient=1), "j1", "stage1")
    assert fits == ["stage1"]  # fitted once
    assert ctx.store.open(RESULT).read() == b"the fitted body"
    job = _job(ctx)
    assert job.stages["stage1"]["state"] == "done"
    stats = job.stages["stage1"]["stats"]  # with its published avatar, kept with the fit
    assert {k: stats[k] for k in ("stage", "frames")} == {"stage": "stage1", "frames": 2}
    assert stats["avatar"]["stage"] == "stage1" and job.avatar_id
    assert not kept.exists()


def test_waits_for_a_busy_stage_do_not_use_up_the_retries_of_storage_outages(ctx, fitting):
    from celery.exceptions import Retry

    fits, outage = fitting
    with transaction(ctx.db) as db:  # another worker runs stage 1 and beats
        jobs.start_stage(db.get(Job, "j1"), "stage1")
    waiting = _Retrying(retries=tasks.MAX_RETRIES + 3)
    with pytest.raises(Retry):
        tasks.run_stage_task(waiting, "j1", "stage1")
    assert waiting.retried["max_retries"] is None and waiting.retried["kwargs"] is None
    with transaction(ctx.db) as db:  # that worker is gone
        db.get(Job, "j1").stages = {"stage1": {"state": "running", "heartbeat": None}}
    outage[0] = 3
    after_waits = _Retrying(retries=tasks.MAX_RETRIES + 3)  # Celery counted every wait
    with pytest.raises(Retry):
        tasks.run_stage_task(after_waits, "j1", "stage1")
    assert after_waits.retried["kwargs"] == {"transient": 1}
    assert _job(ctx).state == "running"  # not failed: no storage retry was used before
    last = _Retrying(retries=20, transient=tasks.MAX_RETRIES)
    outage[0] = 3
    with pytest.raises(Ignore):
        tasks.run_stage_task(last, "j1", "stage1")
    assert _job(ctx).state == "failed" and "unreachable" in _job(ctx).error
    assert fits == ["stage1"]  # the kept fit was tried again, not refitted


# --- the next stage is queued through the outbox (#31: worker-side publishes) --------------


@pytest.fixture()
def one_stage_fit(ctx, monkeypatch):
    """Job j1 planned ``stage1, export``; stage 1 a fit that writes its result."""
    from delta_core import pipeline

    def run_stage(stage, recording, work, sex=None, progress=None):
        (work / "stage1.npz").write_bytes(b"the fitted body")
        return {"stage": stage, "frames": 2}

    monkeypatch.setattr(pipeline, "run_stage", run_stage)
    with transaction(ctx.db) as db:
        db.get(Job, "j1").plan = ["stage1", "export"]
    return ctx


def test_a_finished_stage_queues_the_next_one_through_the_outbox(one_stage_fit):
    from services import outbox
    from services.models import OutboxMessage

    task = SimpleNamespace(request=SimpleNamespace(retries=0, hostname="w"), app=_Broker())
    tasks.run_stage_task(task, "j1", "stage1")
    assert task.app.sent == [("delta.export", ("j1",), "export")]
    with one_stage_fit.db() as db:
        (message,) = db.query(OutboxMessage).all()
        assert message.job_id == "j1" and message.stages == ["export"]
        assert message.sent_at is not None and outbox.unsent_of(db, "j1") == []


def test_a_broker_outage_at_a_stages_end_leaves_the_next_stage_in_the_outbox(
        one_stage_fit, monkeypatch):
    """Redis down as stage 1 ends: the stage is done, the job still running (not failed) and
    the export's message waits in the outbox; the sweeper sends it once the broker is back."""
    from services import outbox
    from services.queue import sweep_outbox

    monkeypatch.setattr("services.queue.WORKER_RETRY", {"max_retries": 0})
    task = SimpleNamespace(request=SimpleNamespace(retries=0, hostname="w"), app=_Broker())
    task.app.down = ConnectionError("Error 111 connecting to 127.0.0.1:6379. Refused.")
    tasks.run_stage_task(task, "j1", "stage1")
    job = _job(one_stage_fit)
    assert job.state == "running" and job.error is None
    assert job.stages["stage1"]["state"] == "done" and task.app.sent == []
    with one_stage_fit.db() as db:
        (message,) = outbox.unsent_of(db, "j1")
        assert message.stages == ["export"] and "broker unreachable" in message.error
    assert sweep_outbox(one_stage_fit.db, task.app)["failed"] == 1  # still down: kept
    task.app.down = None
    assert sweep_outbox(one_stage_fit.db, task.app)["sent"] == 1
    assert task.app.sent == [("delta.export", ("j1",), "export")]
    assert sweep_outbox(one_stage_fit.db, task.app)["sent"] == 0  # once


def _task_messages(ctx) -> list[tuple[str, list, str, bool]]:
    """The outbox's task messages: ``(task, args, queue, sent)``, oldest first."""
    from sqlalchemy import select

    from services.models import OutboxMessage

    with ctx.db() as db:
        return [(m.task, m.args, m.queue, m.sent_at is not None) for m in db.scalars(
            select(OutboxMessage).where(OutboxMessage.task.is_not(None))
            .order_by(OutboxMessage.id))]


def test_stage2_parts_and_merges_are_sent_through_the_outbox(ctx, in_parts):
    """Each part and merge message is recorded in the outbox with the step that sends it,
    then sent (once) and marked sent."""
    from services.queue import sweep_outbox

    broker = _Broker()
    a = SimpleNamespace(request=SimpleNamespace(retries=0, hostname="a"), app=broker)
    with pytest.raises(Ignore):
        tasks.run_stage_task(a, "j1", "stage2")
    run = _job(ctx).stages["stage2"]["run"]
    parts = [("delta.stage2_part", ["j1", 0, k, run], "stage2", True) for k in (0, 1)]
    assert _task_messages(ctx) == parts
    assert broker.sent == [(name, tuple(args), q) for name, args, q, _ in parts]
    tasks.run_stage2_part(a, "j1", 0, 1, run)
    tasks.run_stage2_part(a, "j1", 0, 0, run)
    merge = ("delta.stage2_merge", ["j1", 0, run], "stage2", True)
    assert _task_messages(ctx) == [*parts, merge]
    assert broker.sent[-1] == ("delta.stage2_merge", ("j1", 0, run), "stage2")
    assert sweep_outbox(ctx.db, broker) == {"sent": 0, "dropped": 0, "failed": 0}


def test_a_broker_outage_during_stage2_parts_delays_the_job_and_never_fails_it(
        ctx, in_parts, monkeypatch):
    """Redis down as stage 2 splits, and again as a round's last part ends: the messages stay
    unsent in the outbox, the job runs on (not failed), and the sweeper sends each once the
    broker is back."""
    from services import outbox
    from services.queue import sweep_outbox

    monkeypatch.setattr("services.queue.WORKER_RETRY", {"max_retries": 0})
    broker = _Broker()
    a = SimpleNamespace(request=SimpleNamespace(retries=0, hostname="a"), app=broker)
    broker.down = ConnectionError("Error 111 connecting to 127.0.0.1:6379. Refused.")
    with pytest.raises(Ignore):
        tasks.run_stage_task(a, "j1", "stage2")
    job = _job(ctx)
    assert job.state == "running" and job.error is None and broker.sent == []
    run = job.stages["stage2"]["run"]
    with ctx.db() as db:
        first, second = outbox.unsent_of(db, "j1")
        assert "broker unreachable" in first.error and "not tried" in second.error
        assert first.claimed_until is None and second.claimed_until is None  # for the sweeper
    assert sweep_outbox(ctx.db, broker)["failed"] == 1  # still down: kept
    broker.down = None
    assert sweep_outbox(ctx.db, broker)["sent"] == 2
    assert broker.sent == [("delta.stage2_part", ("j1", 0, k, run), "stage2") for k in (0, 1)]
    assert sweep_outbox(ctx.db, broker)["sent"] == 0  # once
    broker.sent.clear()
    broker.down = ConnectionError("Connection refused")
    tasks.run_stage2_part(a, "j1", 0, 0, run)
    tasks.run_stage2_part(a, "j1", 0, 1, run)  # the round's last part: its merge is held
    job = _job(ctx)
    assert job.state == "running" and job.error is None and broker.sent == []
    with ctx.db() as db:
        (merge,) = outbox.unsent_of(db, "j1")
        assert (merge.task, merge.args) == ("delta.stage2_merge", ["j1", 0, run])
    broker.down = None
    assert sweep_outbox(ctx.db, broker)["sent"] == 1
    assert broker.sent == [("delta.stage2_merge", ("j1", 0, run), "stage2")]
    tasks.run_stage2_merge(a, "j1", 0, run)  # the next round's parts go out at once
    assert broker.sent[1:] == [("delta.stage2_part", ("j1", 1, k, run), "stage2")
                               for k in (0, 1)]


def test_a_part_message_of_a_cancelled_job_is_dropped_by_the_sweeper(ctx, in_parts,
                                                                     monkeypatch):
    """Broker down as stage 2 splits, then the job cancelled: the sweeper drops the parts."""
    from services.queue import sweep_outbox

    monkeypatch.setattr("services.queue.WORKER_RETRY", {"max_retries": 0})
    broker = _Broker()
    a = SimpleNamespace(request=SimpleNamespace(retries=0, hostname="a"), app=broker)
    broker.down = ConnectionError("Connection refused")
    with pytest.raises(Ignore):
        tasks.run_stage_task(a, "j1", "stage2")
    with transaction(ctx.db) as db:
        jobs.cancel(db.get(Job, "j1"))
    broker.down = None
    assert sweep_outbox(ctx.db, broker) == {"sent": 0, "dropped": 2, "failed": 0}
    assert broker.sent == []
