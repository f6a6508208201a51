"""Issue #31, defect 2: a cancel right after finalise must not be lost.

A worker thread runs a job's stages with the real bookkeeping (``jobs.claim_stage``,
``jobs.complete_stage``, as ``services.worker.tasks.run_stage_task`` does) while a gateway
thread calls the real cancel route at once, on one database (a SQLite file; PostgreSQL when
installed). Each job must end either cancelled without an avatar (the cancel answered 200) or
succeeded with the cancel answered 409: never "cancelled" answered and the job succeeded.
"""

from __future__ import annotations

import random
import threading
from types import SimpleNamespace

import pytest

from services import jobs
from services.api.routes.jobs import cancel_job
from services.db import transaction
from services.errors import Conflict
from services.models import Avatar, Job
from tests.services.conftest import job_database

pytestmark = pytest.mark.integration
ROUNDS = 60
PLAN = ["stage1", "export"]


def _worker(factory, job_id: str, go: threading.Barrier, rng: random.Random) -> None:
    go.wait()
    for stage in PLAN:
        with transaction(factory) as db:
            claim = jobs.claim_stage(db, job_id, stage, 20.0)
        if claim.outcome != "run":
            return
        if rng.random() < 0.5:
            threading.Event().wait(rng.random() * 0.002)  # the stage's work
        with transaction(factory) as db:
            if not jobs.complete_stage(db, job_id, stage, 0.01,
                                       {"measurements": {"height_m": 1.7}}):
                return


def _gateway(factory, job_id: str, go: threading.Barrier, rng: random.Random,
             answers: dict) -> None:
    go.wait()
    threading.Event().wait(rng.random() * 0.004)
    db = factory()
    try:
        cancel_job(job_id, db, SimpleNamespace(tenant_id="t1"))
        answers[job_id] = 200
    except Conflict:  # the gateway answers it 409 (services.api.app)
        answers[job_id] = 409
    finally:
        db.close()


def _race(factory, rounds: int = ROUNDS) -> dict[str, int]:
    rng = random.Random(31)
    answers: dict[str, int] = {}
    for i in range(rounds):
        job_id = f"j{i:04d}"
        with transaction(factory) as s:  # finalise: the job is queued
            s.add(Job(id=job_id, session_id="s1", tenant_id="t1", state="queued",
                      plan=PLAN, stages={}))
        go = threading.Barrier(2)
        threads = [threading.Thread(target=_worker, args=(factory, job_id, go, rng)),
                   threading.Thread(target=_gateway, args=(factory, job_id, go, rng, answers))]
        for t in threads:
            t.start()
        for t in threads:
            t.join(60)
    outcomes = {"cancelled": 0, "late": 0}
    lost = []
    with factory() as s:
        for job_id, answer in answers.items():
            job = s.get(Job, job_id)
            avatar = s.query(Avatar).filter_by(job_id=job_id).one_or_none()
            if answer == 200 and job.state == "cancelled" and avatar is None \
                    and job.avatar_id is None:
                outcomes["cancelled"] += 1
            elif answer == 409 and job.state == "succeeded" and avatar is not None:
                outcomes["late"] += 1
            else:
                lost.append((job_id, answer, job.state, avatar is not None))
    assert len(answers) == rounds
    assert not lost, f"{len(lost)} of {rounds} cancels lost (job, answer, state, avatar): {lost}"
    return outcomes


def test_a_cancel_racing_the_worker_is_never_lost_sqlite(tmp_path):
    outcomes = _race(job_database(f"sqlite:///{tmp_path / 'race.sqlite'}"))
    assert outcomes["cancelled"] > 0


def test_a_cancel_racing_the_worker_is_never_lost_postgresql(postgres_server):
    from tests.conftest import fresh_database

    outcomes = _race(job_database(fresh_database(postgres_server)))
    assert outcomes["cancelled"] > 0
