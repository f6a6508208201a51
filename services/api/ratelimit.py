"""Per-key rate limits: a token bucket of ``burst`` requests refilled at ``rate_per_s``.

Shared by every gateway process in Redis (one atomic Lua script, timed by Redis's own clock,
so that requests that reach Redis out of order or from gateways whose clocks differ never
drain a bucket) when the broker is Redis, kept in this process's memory otherwise. A Redis
outage lets requests through.

Each decision says what the client may do next, sent as the IETF draft's
(draft-ietf-httpapi-ratelimit-headers) separate fields on every response of a rate-limited
route: ``RateLimit-Limit`` (the burst: requests the key may make at once),
``RateLimit-Remaining`` (requests left now) and ``RateLimit-Reset`` (seconds until the bucket
is full again), with ``RateLimit-Policy: <burst>;w=<seconds to refill it>``; a refusal (429)
adds ``Retry-After``, the seconds until the next request is allowed.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from dataclasses import dataclass

log = logging.getLogger(__name__)

_LUA = """
local rate, burst = tonumber(ARGV[1]), tonumber(ARGV[2])
local clock = redis.call('TIME')
local now = tonumber(clock[1]) + tonumber(clock[2]) / 1e6
local t = redis.call('HMGET', KEYS[1], 'tokens', 'ts')
local last = math.min(now, tonumber(t[2]) or now)
local tokens = math.min(burst, (tonumber(t[1]) or burst) + (now - last) * rate)
local allowed = 0
if tokens >= 1 then tokens = tokens - 1; allowed = 1 end
redis.call('HSET', KEYS[1], 'tokens', string.format('%.6f', tokens),
           'ts', string.format('%.6f', now))
redis.call('EXPIRE', KEYS[1], math.ceil(burst / rate) + 1)
return {allowed, string.format('%.6f', tokens)}
"""


@dataclass(frozen=True)
class Decision:
    """One request's verdict; true when allowed. ``tokens`` is what the bucket holds after
    it (None: not known, Redis unreachable)."""

    allowed: bool
    burst: int
    rate_per_s: float
    tokens: float | None

    def __bool__(self) -> bool:
        return self.allowed

    @property
    def retry_after_s(self) -> int:
        """Whole seconds until the bucket holds a token again (at least 1)."""
        missing = 1.0 - (self.tokens or 0.0)
        return max(1, math.ceil(missing / self.rate_per_s))

    def headers(self) -> dict[str, str]:
        """The RateLimit fields (and Retry-After when refused); none when not known."""
        if self.tokens is None:
            return {}
        window = math.ceil(self.burst / self.rate_per_s)
        out = {"RateLimit-Limit": str(self.burst),
               "RateLimit-Remaining": str(max(0, math.floor(self.tokens))),
               "RateLimit-Reset": str(math.ceil(max(0.0, self.burst - self.tokens)
                                                / self.rate_per_s)),
               "RateLimit-Policy": f"{self.burst};w={window}"}
        if not self.allowed:
            out["Retry-After"] = str(self.retry_after_s)
        return out


#: The response headers a rate-limited route declares (``services.api.app``).
HEADERS = {
    "RateLimit-Limit": "Requests this API key may make at once (the bucket's size).",
    "RateLimit-Remaining": "Requests left to this API key now.",
    "RateLimit-Reset": "Seconds until the key's bucket is full again.",
    "RateLimit-Policy": "The policy: <limit>;w=<seconds to refill the bucket from empty>.",
}


class MemoryBuckets:
    """Token buckets in this process (``allow`` is async only to match ``RedisBuckets``)."""

    def __init__(self, rate_per_s: float, burst: int):
        self.rate, self.burst = rate_per_s, burst
        self._buckets: dict[str, tuple[float, float]] = {}
        self._lock = threading.Lock()

    async def allow(self, key: str) -> Decision:
        now = time.monotonic()
        with self._lock:
            tokens, ts = self._buckets.get(key, (float(self.burst), now))
            tokens = min(self.burst, tokens + (now - ts) * self.rate)
            allowed = tokens >= 1
            tokens = tokens - 1 if allowed else tokens
            self._buckets[key] = (tokens, now)
        return Decision(allowed, self.burst, self.rate, tokens)


class RedisBuckets:
    """Token buckets in Redis, shared by all gateway processes."""

    def __init__(self, redis_url: str, rate_per_s: float, burst: int):
        import redis.asyncio

        self.rate, self.burst = rate_per_s, burst
        # a bounded pool that waits for a free connection (up to the socket timeout) rather
        # than failing (and letting the request through) when many requests come at once
        pool = redis.asyncio.BlockingConnectionPool.from_url(
            redis_url, max_connections=64, timeout=0.5, socket_timeout=0.5,
            socket_connect_timeout=0.5)
        self._redis = redis.asyncio.Redis(connection_pool=pool)
        self._script = self._redis.register_script(_LUA)

    async def allow(self, key: str) -> Decision:
        import redis

        try:
            allowed, tokens = await self._script(keys=[f"delta:ratelimit:{key}"],
                                                 args=[self.rate, self.burst])
        except redis.RedisError as exc:
            log.warning("rate limit not enforced, Redis unreachable: %s", exc)
            return Decision(True, self.burst, self.rate, None)
        return Decision(bool(allowed), self.burst, self.rate, float(tokens))


def make_buckets(broker_url: str, rate_per_s: float, burst: int) -> MemoryBuckets | RedisBuckets:
    if broker_url.startswith(("redis://", "rediss://")):
        return RedisBuckets(broker_url, rate_per_s, burst)
    return MemoryBuckets(rate_per_s, burst)
