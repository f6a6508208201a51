"""Per-key rate limits: a token bucket of ``burst`` requests refilled at ``rate_per_s``.

Shared by every gateway process in Redis (one atomic Lua script) when the broker is Redis,
kept in this process's memory otherwise. A Redis outage lets requests through.
"""

from __future__ import annotations

import logging
import threading
import time

log = logging.getLogger(__name__)

_LUA = """
local rate, burst, now = tonumber(ARGV[1]), tonumber(ARGV[2]), tonumber(ARGV[3])
local t = redis.call('HMGET', KEYS[1], 'tokens', 'ts')
local tokens = math.min(burst, (tonumber(t[1]) or burst) + (now - (tonumber(t[2]) or now)) * rate)
local allowed = 0
if tokens >= 1 then tokens = tokens - 1; allowed = 1 end
redis.call('HSET', KEYS[1], 'tokens', tokens, 'ts', now)
redis.call('EXPIRE', KEYS[1], math.ceil(burst / rate) + 1)
return allowed
"""


class MemoryBuckets:
    """Token buckets in this process (``allow`` is async only to match ``RedisBuckets``)."""

    def __init__(self, rate_per_s: float, burst: int):
        self.rate, self.burst = rate_per_s, burst
        self._buckets: dict[str, tuple[float, float]] = {}
        self._lock = threading.Lock()

    async def allow(self, key: str) -> bool:
        now = time.monotonic()
        with self._lock:
            tokens, ts = self._buckets.get(key, (float(self.burst), now))
            tokens = min(self.burst, tokens + (now - ts) * self.rate)
            allowed = tokens >= 1
            self._buckets[key] = (tokens - 1 if allowed else tokens, now)
        return allowed


class RedisBuckets:
    """Token buckets in Redis, shared by all gateway processes."""

    def __init__(self, redis_url: str, rate_per_s: float, burst: int):
        import redis.asyncio

        self.rate, self.burst = rate_per_s, burst
        self._redis = redis.asyncio.Redis.from_url(redis_url, socket_timeout=0.5,
                                                   socket_connect_timeout=0.5)
        self._script = self._redis.register_script(_LUA)

    async def allow(self, key: str) -> bool:
        import redis

        try:
            return bool(await self._script(keys=[f"delta:ratelimit:{key}"],
                                           args=[self.rate, self.burst, time.time()]))
        except redis.RedisError as exc:
            log.warning("rate limit not enforced, Redis unreachable: %s", exc)
            return True


def make_buckets(broker_url: str, rate_per_s: float, burst: int) -> MemoryBuckets | RedisBuckets:
    if broker_url.startswith(("redis://", "rediss://")):
        return RedisBuckets(broker_url, rate_per_s, burst)
    return MemoryBuckets(rate_per_s, burst)
