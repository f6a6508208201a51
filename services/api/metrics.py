"""Prometheus metrics of the gateway (``GET /metrics``): requests by route and status, their
latency, and jobs by state read from the database at scrape time.

Routes are labelled by their template (``/v1/jobs/{job_id}``), never by the raw path, so that
ids do not blow up the number of series. Each app has its own registry.
"""

from __future__ import annotations

import time

from prometheus_client import CollectorRegistry, Counter, Histogram
from prometheus_client.core import GaugeMetricFamily
from sqlalchemy import func, select
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from services.models import JOB_STATES, Job


class JobStates:
    """A collector: ``delta_jobs{state}``, counted in the database when scraped."""

    def __init__(self, factory):
        self.factory = factory

    def collect(self):
        gauge = GaugeMetricFamily("delta_jobs", "Jobs in the database by state.",
                                  labels=["state"])
        with self.factory() as db:
            counts = dict(db.execute(select(Job.state, func.count()).group_by(Job.state)).all())
        for state in JOB_STATES:
            gauge.add_metric([state], counts.get(state, 0))
        yield gauge


class Metrics:
    """The registry and the request metrics of one app."""

    def __init__(self, factory):
        self.registry = CollectorRegistry()
        self.requests = Counter("delta_http_requests", "HTTP requests answered.",
                                ["method", "route", "status"], registry=self.registry)
        self.latency = Histogram("delta_http_request_duration_seconds",
                                 "Time to the response's first byte.", ["method", "route"],
                                 registry=self.registry,
                                 buckets=(.002, .005, .01, .025, .05, .1, .25, .5, 1, 2.5, 10))
        self.registry.register(JobStates(factory))


class MetricsMiddleware:
    """Pure ASGI middleware (streams pass through untouched) that counts and times requests."""

    def __init__(self, app: ASGIApp, metrics: Metrics):
        self.app, self.metrics = app, metrics

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        t0, status = time.perf_counter(), [500]

        async def send_timed(message: Message) -> None:
            if message["type"] == "http.response.start":
                status[0] = message["status"]
                route = getattr(scope.get("route"), "path", "unmatched")
                self.metrics.latency.labels(scope["method"], route).observe(
                    time.perf_counter() - t0)
            await send(message)

        try:
            await self.app(scope, receive, send_timed)
        finally:
            route = getattr(scope.get("route"), "path", "unmatched")
            self.metrics.requests.labels(scope["method"], route, str(status[0])).inc()
