"""One logging setup for the gateway, the workers and the command line: text or JSON lines on
standard error, a level, and the request and job a line belongs to.

``configure_logging(fmt, level)`` installs one handler on the root logger (uvicorn's and
Celery's loggers propagate to it). Every record carries ``request_id`` and ``job_id``, taken
from context variables: the gateway's request middleware sets ``request_id`` for the time of a
request, ``bind(job_id=...)`` sets either for a block, and in a worker ``install_celery_context``
sets both for each task (the job id from the task's first argument, the request id from a
message header the gateway's publish added). A JSON line is one object:
``{"ts", "level", "logger", "message", "request_id", "job_id"}`` plus ``exc`` with a traceback.
"""

from __future__ import annotations

import contextlib
import contextvars
import json
import logging
import sys
from collections.abc import Iterator
from datetime import UTC, datetime
from typing import Literal

LogFormat = Literal["text", "json"]
LogLevel = Literal["DEBUG", "INFO", "WARNING", "ERROR"]

request_id_var: contextvars.ContextVar[str | None] = contextvars.ContextVar(
    "delta_request_id", default=None)
job_id_var: contextvars.ContextVar[str | None] = contextvars.ContextVar(
    "delta_job_id", default=None)

#: The Celery message header that carries the request id from the gateway to a worker.
REQUEST_ID_HEADER = "delta_request_id"
#: Loggers that log every request (uvicorn's access log).
ACCESS_LOGGERS = ("uvicorn.access",)
TEXT_FORMAT = "%(asctime)s %(levelname)s %(name)s%(context)s: %(message)s"


class ContextFilter(logging.Filter):
    """Adds ``request_id`` and ``job_id`` (None where unknown) and ``context`` (the two as
    `` [request_id=... job_id=...]`` for the text format) to every record."""

    def filter(self, record: logging.LogRecord) -> bool:
        record.request_id = getattr(record, "request_id", None) or request_id_var.get()
        record.job_id = getattr(record, "job_id", None) or job_id_var.get()
        parts = [f"{k}={v}" for k, v in (("request_id", record.request_id),
                                          ("job_id", record.job_id)) if v]
        record.context = f" [{' '.join(parts)}]" if parts else ""
        return True


class JsonFormatter(logging.Formatter):
    """One JSON object a line."""

    def format(self, record: logging.LogRecord) -> str:
        at = datetime.fromtimestamp(record.created, UTC)
        line = {"ts": at.isoformat(timespec="milliseconds"),
                "level": record.levelname, "logger": record.name,
                "message": record.getMessage(),
                "request_id": getattr(record, "request_id", None),
                "job_id": getattr(record, "job_id", None)}
        if record.exc_info:
            line["exc"] = self.formatException(record.exc_info)
        return json.dumps(line, ensure_ascii=False, default=str)


def make_handler(fmt: LogFormat = "text", stream=None) -> logging.Handler:
    handler = logging.StreamHandler(stream or sys.stderr)
    handler.addFilter(ContextFilter())
    handler.setFormatter(JsonFormatter() if fmt == "json" else logging.Formatter(TEXT_FORMAT))
    handler.set_name("delta")
    return handler


def configure_logging(fmt: LogFormat = "text", level: LogLevel | str = "INFO", *,
                      access_log: bool = True, stream=None) -> None:
    """Send every logger's records to one handler on the root logger, in ``fmt``, from
    ``level`` up; ``access_log=False`` silences the per-request access lines. Replaces a
    previous call's handler (idempotent)."""
    root = logging.getLogger()
    for old in [h for h in root.handlers if h.get_name() == "delta"]:
        root.removeHandler(old)
    root.addHandler(make_handler(fmt, stream))
    root.setLevel(level)
    for name in ("uvicorn", "uvicorn.error", "uvicorn.access", "celery"):
        logger = logging.getLogger(name)
        logger.handlers.clear()  # a previous dictConfig's own handlers: ours only
        logger.propagate = True
    for name in ACCESS_LOGGERS:
        logging.getLogger(name).setLevel(level if access_log else logging.WARNING)


@contextlib.contextmanager
def bind(*, request_id: str | None = None, job_id: str | None = None) -> Iterator[None]:
    """Log lines within the block carry ``request_id`` and/or ``job_id``."""
    tokens = [(var, var.set(value)) for var, value in ((request_id_var, request_id),
                                                       (job_id_var, job_id)) if value]
    try:
        yield
    finally:
        for var, token in reversed(tokens):
            var.reset(token)


def install_celery_context(fmt: LogFormat = "text", level: LogLevel | str = "INFO") -> None:
    """In a Celery process: our logging instead of Celery's, and each task's log lines tagged
    with its job id and the request id of the gateway request that queued it; a message
    published from a request carries that request's id (header ``delta_request_id``)."""
    from celery import signals

    def setup(**_: object) -> None:
        configure_logging(fmt, level)

    def prerun(task=None, args=None, kwargs=None, **_: object) -> None:
        job = (kwargs or {}).get("job_id") or (args[0] if args and isinstance(args[0], str)
                                               else None)
        rid = getattr(getattr(task, "request", None), REQUEST_ID_HEADER, None)
        request_id_var.set(rid if isinstance(rid, str) else None)
        job_id_var.set(job)

    def postrun(**_: object) -> None:
        request_id_var.set(None)
        job_id_var.set(None)

    signals.setup_logging.connect(setup, weak=False, dispatch_uid="delta-logs-setup")
    signals.task_prerun.connect(prerun, weak=False, dispatch_uid="delta-logs-prerun")
    signals.task_postrun.connect(postrun, weak=False, dispatch_uid="delta-logs-postrun")
    install_publish_context()


def install_publish_context() -> None:
    """Messages published while a request id is set carry it (header ``delta_request_id``)."""
    from celery import signals

    def before_publish(headers=None, **_: object) -> None:
        rid = request_id_var.get()
        if rid and headers is not None:
            headers.setdefault(REQUEST_ID_HEADER, rid)

    signals.before_task_publish.connect(before_publish, weak=False,
                                          dispatch_uid="delta-logs-publish")
