import pytest

from services.queue import QUEUES, create_celery, declare_queues, stage_signature
from services.settings import ServiceSettings

pytestmark = pytest.mark.unit


def test_each_stage_reaches_its_own_queue_only(tmp_path):
    celery = create_celery(ServiceSettings(data_dir=tmp_path))
    bindings = {(q.exchange.name, q.routing_key) for q in celery.amqp.queues.values()}
    assert bindings == {(q, q) for q in QUEUES}
    sig = stage_signature(celery, "stage2", "job1")
    assert sig.options["queue"] == "stage2" and sig.args == ("job1",) and sig.immutable
    assert celery.conf.task_acks_late and celery.conf.task_reject_on_worker_lost


def test_redis_broker_gets_the_visibility_timeout(tmp_path):
    celery = create_celery(ServiceSettings(data_dir=tmp_path, broker_url="redis://h:1/0",
                                           visibility_timeout_s=42))
    assert celery.conf.broker_transport_options == {"visibility_timeout": 42}
    local = create_celery(ServiceSettings(data_dir=tmp_path))
    assert "visibility_timeout" not in (local.conf.broker_transport_options or {})


def test_beat_sends_the_retention_task_to_the_export_queue(tmp_path):
    celery = create_celery(ServiceSettings(data_dir=tmp_path, retention_interval_s=600))
    entry = celery.conf.beat_schedule["retention"]
    assert entry["task"] == "delta.retention" and entry["schedule"] == 600.0
    assert entry["options"]["queue"] == "export"
    assert celery.conf.task_routes["delta.retention"] == {"queue": "export"}


def test_declared_queues_exist_on_the_embedded_broker_before_any_use(tmp_path):
    """Two processes creating the same SQLite queue row at once collide: serve declares first."""
    import sqlite3

    settings = ServiceSettings(data_dir=tmp_path)
    declare_queues(create_celery(settings))
    declare_queues(create_celery(settings))  # again: an existing queue is not inserted twice
    path = settings.broker_url.removeprefix("sqla+sqlite:///")
    with sqlite3.connect(path) as db:
        names = sorted(n for (n,) in db.execute("select name from kombu_queue"))
    assert names == sorted(QUEUES)


def test_beat_sends_the_lease_sweeper_to_the_export_queue(tmp_path):
    from services.queue import RECLAIM_EVERY_S

    celery = create_celery(ServiceSettings(data_dir=tmp_path))
    entry = celery.conf.beat_schedule["reclaim"]
    assert entry["task"] == "delta.reclaim" and entry["schedule"] == RECLAIM_EVERY_S <= 60
    assert entry["options"] == {"queue": "export", "expires": RECLAIM_EVERY_S}
    assert celery.conf.task_routes["delta.reclaim"] == {"queue": "export"}


def test_beat_sends_the_outbox_sweeper_to_the_export_queue(tmp_path):
    from services.queue import OUTBOX_EVERY_S

    celery = create_celery(ServiceSettings(data_dir=tmp_path))
    entry = celery.conf.beat_schedule["outbox"]
    assert entry["task"] == "delta.outbox" and entry["schedule"] == OUTBOX_EVERY_S <= 30
    assert entry["options"] == {"queue": "export", "expires": OUTBOX_EVERY_S}
    assert celery.conf.task_routes["delta.outbox"] == {"queue": "export"}
