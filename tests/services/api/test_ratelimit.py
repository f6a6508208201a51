import asyncio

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
