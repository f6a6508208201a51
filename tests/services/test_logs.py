"""One logging setup: JSON or text lines carrying the request id and job id, a level, the
access log on or off; Celery tasks tagged with their job and the request that queued them."""

from __future__ import annotations

import io
import json
import logging
from types import SimpleNamespace

import pytest

from services.logs import (
    REQUEST_ID_HEADER,
    bind,
    configure_logging,
    install_celery_context,
    job_id_var,
    request_id_var,
)

pytestmark = pytest.mark.unit


@pytest.fixture()
def restore_root():
    root = logging.getLogger()
    handlers, level = list(root.handlers), root.level
    yield
    for h in [h for h in root.handlers if h.get_name() == "delta"]:
        root.removeHandler(h)
    for h in handlers:
        if h not in root.handlers:
            root.addHandler(h)
    root.setLevel(level)
    logging.getLogger("uvicorn.access").setLevel(logging.NOTSET)


def test_json_lines_carry_the_request_and_job_ids(restore_root):
    out = io.StringIO()
    configure_logging("json", "INFO", stream=out)
    configure_logging("json", "INFO", stream=out)  # again: still one handler
    log = logging.getLogger("delta.test")
    with bind(request_id="r-1"), bind(job_id="j-1"):
        log.info("stage %s started", "stage1")
    log.debug("not at INFO")
    try:
        raise ValueError("bad")
    except ValueError:
        log.exception("it failed")
    lines = [json.loads(line) for line in out.getvalue().splitlines()]
    assert len(lines) == 2
    assert lines[0]["message"] == "stage stage1 started" and lines[0]["level"] == "INFO"
    assert lines[0]["request_id"] == "r-1" and lines[0]["job_id"] == "j-1"
    assert lines[0]["logger"] == "delta.test" and lines[0]["ts"].endswith("+00:00")
    assert lines[1]["request_id"] is None and "ValueError: bad" in lines[1]["exc"]


def test_text_lines_and_the_access_log_switch(restore_root):
    out = io.StringIO()
    configure_logging("text", "INFO", access_log=False, stream=out)
    with bind(request_id="r-2"):
        logging.getLogger("uvicorn.access").info("GET /v1/jobs 200")
        logging.getLogger("uvicorn.error").info("Application startup complete.")
    text = out.getvalue()
    assert "GET /v1/jobs" not in text
    assert "INFO uvicorn.error [request_id=r-2]: Application startup complete." in text


def test_a_task_is_tagged_with_its_job_and_the_request_that_queued_it(restore_root):
    from celery import signals

    install_celery_context("json", "INFO")
    headers: dict[str, str] = {}
    with bind(request_id="r-3"):
        signals.before_task_publish.send(sender="delta.stage", headers=headers, body=())
    assert headers == {REQUEST_ID_HEADER: "r-3"}
    task = SimpleNamespace(request=SimpleNamespace(**headers))
    signals.task_prerun.send(sender=None, task_id="t", task=task, args=("job-9", "stage1"),
                             kwargs={})
    assert (request_id_var.get(), job_id_var.get()) == ("r-3", "job-9")
    signals.task_postrun.send(sender=None, task_id="t", task=task)
    assert (request_id_var.get(), job_id_var.get()) == (None, None)
