"""Per-key rate limits: a token bucket of ``burst`` requests refilled at ``rate_per_s``.

Shared by every gateway process in Redis (one atomic Lua script, timed by Redis's own clock,
so that requests that reach Redis out of order or from gateways whose clocks differ never
drain a bucket) when the broker is Redis, kept in this process's memory otherwise. A process
settles a key with Redis every ``RedisBuckets.SETTLE_S`` (50 ms) or 50 ms worth of the rate,
whichever comes first, and decides the requests in between alone, so a busy key costs a round
trip per 50 ms, not per request. A Redis outage lets requests through.

Each decision says what the client may do next, sent as the IETF draft's
(draft-ietf-httpapi-ratelimit-headers) separate fields on every response of a rate-limited
route: ``RateLimit-Limit`` (the burst: requests the key may make at once),
``RateLimit-Remaining`` (requests left now) and ``RateLimit-Reset`` (seconds until the bucket
is full again), with ``RateLimit-Policy: <burst>;w=<seconds to refill it>``; a refusal (429)
adds ``Retry-After``, the seconds until the next request is allowed.

A request costs one token, except a conditional poll of a job answered 304 Not Modified, which
costs ``NOT_MODIFIED_COST`` (a tenth): a dashboard wall that polls its jobs with
``If-None-Match`` under one key is counted ten times more lightly than one that fetches every
answer whole, so with the default 200 a second and a burst of 1,000 it may poll 2,000 jobs a
second, and the limit still bounds what one key can make the gateway do.
"""

from __future__ import annotations

import asyncio
import logging
import math
import threading
import time
from dataclasses import dataclass

log = logging.getLogger(__name__)

_LUA = """
local rate, burst = tonumber(ARGV[1]), tonumber(ARGV[2])
local cost, debt = tonumber(ARGV[3]), tonumber(ARGV[4])
local clock = redis.call('TIME')
local now = tonumber(clock[1]) + tonumber(clock[2]) / 1e6
local t = redis.call('HMGET', KEYS[1], 'tokens', 'ts')
local last = math.min(now, tonumber(t[2]) or now)
local tokens = math.min(burst, (tonumber(t[1]) or burst) + (now - last) * rate) - debt
local allowed = 0
if tokens + 1e-9 >= cost then tokens = tokens - cost; allowed = 1 end
redis.call('HSET', KEYS[1], 'tokens', string.format('%.6f', tokens),
           'ts', string.format('%.6f', now))
redis.call('EXPIRE', KEYS[1], math.ceil((burst - tokens) / rate) + 1)
return {allowed, string.format('%.6f', tokens)}
"""


#: Tokens a poll answered 304 Not Modified costs (one for any other request).
NOT_MODIFIED_COST = 0.1
#: Tenths added up are not quite whole: a bucket holding this much less than a cost suffices.
_EPS = 1e-9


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

    async def allow(self, key: str, cost: float = 1.0) -> Decision:
        now = time.monotonic()
        with self._lock:
            tokens, ts = self._buckets.get(key, (float(self.burst), now))
            tokens = min(self.burst, tokens + (now - ts) * self.rate)
            allowed = tokens + _EPS >= cost
            tokens = tokens - cost if allowed else tokens
            self._buckets[key] = (tokens, now)
        return Decision(allowed, self.burst, self.rate, tokens)


@dataclass
class _Seen:
    """A key's bucket as this process knows it: what Redis held at ``at`` (monotonic), the
    cost admitted here since and not yet sent to Redis (``pending``), and the cost on its way
    there in round trips not yet answered (``sent``, ``settling`` of them)."""

    tokens: float
    at: float
    pending: float = 0.0
    sent: float = 0.0
    settling: int = 0


class RedisBuckets:
    """Token buckets in Redis, shared by all gateway processes.

    A process settles a key with Redis (one round trip that charges what it admitted since)
    when its view is older than ``SETTLE_S`` seconds or it has admitted ``allowance`` tokens
    since (the rate's worth of ``SETTLE_S``, at least one); in between it decides alone, from
    the bucket as Redis last held it, refilled since, less what it admitted. A busy key costs
    a round trip per ``SETTLE_S`` (or per ``allowance``) rather than per request, and N
    gateway processes together admit at most about N x ``allowance`` beyond the limit."""

    #: Seconds a process decides a key's requests alone before asking Redis again.
    SETTLE_S = 0.05

    def __init__(self, redis_url: str, rate_per_s: float, burst: int):
        import redis.asyncio

        self.rate, self.burst = rate_per_s, burst
        self.allowance = max(1.0, rate_per_s * self.SETTLE_S)
        # a bounded pool that waits for a free connection (up to the socket timeout) rather
        # than failing (and letting the request through) when many requests come at once
        pool = redis.asyncio.BlockingConnectionPool.from_url(
            redis_url, max_connections=64, timeout=0.5, socket_timeout=0.5,
            socket_connect_timeout=0.5)
        self._redis = redis.asyncio.Redis(connection_pool=pool)
        self._script = self._redis.register_script(_LUA)
        self._seen: dict[str, _Seen] = {}
        self._first: dict[str, asyncio.Future] = {}  # a key's first round trip, awaited

    async def allow(self, key: str, cost: float = 1.0) -> Decision:
        seen = self._seen.get(key)
        if seen is None and key in self._first:
            await asyncio.shield(self._first[key])
            seen = self._seen.get(key)
        now = time.monotonic()
        if (seen is not None and seen.pending + cost <= self.allowance
                and (now - seen.at < self.SETTLE_S or seen.settling)):
            tokens = (min(self.burst, seen.tokens + (now - seen.at) * self.rate)
                      - seen.pending - seen.sent)
            allowed = tokens + _EPS >= cost
            if allowed:
                seen.pending += cost
                tokens -= cost
            return Decision(allowed, self.burst, self.rate, tokens)
        return await self._settle(key, cost, seen)

    async def _settle(self, key: str, cost: float, seen: _Seen | None) -> Decision:
        import redis

        first = None
        if seen is None:
            first = self._first[key] = asyncio.get_running_loop().create_future()
            seen = _Seen(float(self.burst), time.monotonic())
        debt, seen.pending = seen.pending, 0.0
        seen.sent += debt + cost
        seen.settling += 1
        try:
            allowed, tokens = await self._script(keys=[f"delta:ratelimit:{key}"],
                                                 args=[self.rate, self.burst, cost, debt])
        except BaseException as exc:
            seen.pending += debt  # charged at the next settlement
            if not isinstance(exc, redis.RedisError):
                raise
            log.warning("rate limit not enforced, Redis unreachable: %s", exc)
            return Decision(True, self.burst, self.rate, None)
        else:
            seen.tokens, seen.at = float(tokens), time.monotonic()
            if first is not None:
                if len(self._seen) > 10_000:
                    self._seen.clear()
                self._seen[key] = seen
        finally:
            seen.sent -= debt + cost
            seen.settling -= 1
            if first is not None:
                del self._first[key]
                first.set_result(None)
        return Decision(bool(allowed), self.burst, self.rate, float(tokens))


def make_buckets(broker_url: str, rate_per_s: float, burst: int) -> MemoryBuckets | RedisBuckets:
    if broker_url.startswith(("redis://", "rediss://")):
        return RedisBuckets(broker_url, rate_per_s, burst)
    return MemoryBuckets(rate_per_s, burst)
