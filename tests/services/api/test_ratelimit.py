import asyncio

import pytest

from services.api.ratelimit import MemoryBuckets

pytestmark = pytest.mark.unit


def test_bucket_allows_burst_then_refills(monkeypatch):
    def allow(key: str) -> bool:
        return asyncio.run(buckets.allow(key))

    now = [100.0]
    monkeypatch.setattr("services.api.ratelimit.time.monotonic", lambda: now[0])
    buckets = MemoryBuckets(rate_per_s=2.0, burst=3)
    assert [allow("k") for _ in range(4)] == [True, True, True, False]
    assert allow("other")
    now[0] += 0.5  # one token back
    assert allow("k") and not allow("k")
    now[0] += 60  # never more than the burst
    assert [allow("k") for _ in range(4)] == [True, True, True, False]
