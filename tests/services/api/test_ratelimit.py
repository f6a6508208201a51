import asyncio
import time

import pytest

from services.api.ratelimit import MemoryBuckets

pytestmark = pytest.mark.unit


def test_bucket_allows_burst_then_refills(monkeypatch):
    def allow(key: str) -> bool:
        return bool(asyncio.run(buckets.allow(key)))

    now = [100.0]
    monkeypatch.setattr("services.api.ratelimit.time.monotonic", lambda: now[0])
    buckets = MemoryBuckets(rate_per_s=2.0, burst=3)
    assert [allow("k") for _ in range(4)] == [True, True, True, False]
    assert allow("other")
    now[0] += 0.5  # one token back
    assert allow("k") and not allow("k")
    now[0] += 60  # never more than the burst
    assert [allow("k") for _ in range(4)] == [True, True, True, False]


def test_a_decision_says_what_is_left_and_when_to_come_back():
    from services.api.ratelimit import Decision

    allowed = Decision(True, burst=10, rate_per_s=2.0, tokens=6.5)
    assert allowed.headers() == {"RateLimit-Limit": "10", "RateLimit-Remaining": "6",
                                 "RateLimit-Reset": "2", "RateLimit-Policy": "10;w=5"}
    refused = Decision(False, burst=10, rate_per_s=2.0, tokens=0.2)
    assert refused.headers()["Retry-After"] == "1" and refused.retry_after_s == 1
    assert Decision(False, burst=10, rate_per_s=0.1, tokens=0.0).retry_after_s == 10
    assert Decision(True, burst=10, rate_per_s=2.0, tokens=None).headers() == {}  # Redis down


def test_redis_buckets_hold_under_concurrent_requests(redis_server):
    """Many requests at once never drain a generous bucket (Redis's clock, not the callers'
    reordered ones) and a small bucket allows exactly its burst."""
    from services.api.ratelimit import RedisBuckets

    async def burst(buckets, key: str, n: int) -> list:
        return await asyncio.gather(*(buckets.allow(key) for _ in range(n)))

    generous = RedisBuckets(redis_server.url, rate_per_s=1000.0, burst=1000)
    decisions = asyncio.run(burst(generous, "k1", 200))
    assert all(decisions) and min(d.tokens for d in decisions if d.tokens is not None) >= 700
    small = RedisBuckets(redis_server.url, rate_per_s=0.001, burst=5)
    decisions = asyncio.run(burst(small, "k2", 12))
    assert sum(map(bool, decisions)) == 5
    refused = next(d for d in decisions if not d)
    assert refused.headers()["RateLimit-Remaining"] == "0" and refused.retry_after_s >= 999


def test_a_dashboard_wall_polling_200_jobs_a_second_with_one_key_is_never_refused(monkeypatch):
    """The default limit (200 a second, burst 1,000): 200 conditional polls a second answered
    304 for ten minutes all pass; fetching every answer whole at 300 a second is refused once
    the burst is spent."""
    from services.api.ratelimit import NOT_MODIFIED_COST
    from services.api.settings import ApiSettings

    defaults = ApiSettings.model_fields
    now = [0.0]
    monkeypatch.setattr("services.api.ratelimit.time.monotonic", lambda: now[0])

    def poll(buckets, per_s: float, seconds: float, cost: float) -> list[bool]:
        async def run() -> list[bool]:
            out = []
            for _ in range(int(per_s * seconds)):
                now[0] += 1 / per_s
                out.append(bool(await buckets.allow("wall", cost)))
            return out

        return asyncio.run(run())

    def fresh() -> MemoryBuckets:
        return MemoryBuckets(defaults["rate_limit_per_s"].default,
                             defaults["rate_limit_burst"].default)

    assert all(poll(fresh(), 200, 600, NOT_MODIFIED_COST))
    whole = poll(fresh(), 300, 20, 1.0)
    assert all(whole[:2000]) and not all(whole[-100:])


def test_gateway_processes_settle_with_redis_now_and_then_and_share_the_limit(redis_server):
    """Two processes (two RedisBuckets) on one key admit the burst and at most one allowance
    each beyond it; a busy key costs a round trip per settlement, not per request."""
    import redis

    from services.api.ratelimit import RedisBuckets

    async def alternate(a, b, n: int, key: str) -> list:
        return [await (a if i % 2 else b).allow(key) for i in range(n)]

    a = RedisBuckets(redis_server.url, rate_per_s=0.001, burst=20)
    b = RedisBuckets(redis_server.url, rate_per_s=0.001, burst=20)
    admitted = sum(map(bool, asyncio.run(alternate(a, b, 60, "shared"))))
    assert 20 <= admitted <= 20 + a.allowance + b.allowance

    def round_trips() -> int:
        stats = redis.Redis.from_url(redis_server.url).info("commandstats")
        return sum(v["calls"] for k, v in stats.items() if k.startswith("cmdstat_eval"))

    busy = RedisBuckets(redis_server.url, rate_per_s=1000.0, burst=1000)
    before, t0 = round_trips(), time.monotonic()
    decisions = asyncio.run(alternate(busy, busy, 400, "busy"))
    elapsed = time.monotonic() - t0
    assert all(decisions)
    assert round_trips() - before <= 400 / busy.allowance + elapsed / busy.SETTLE_S + 2
