"""Exponential back-off with jitter for requests that may succeed later."""

from __future__ import annotations

import random
import time
from collections.abc import Callable
from dataclasses import dataclass


@dataclass(frozen=True)
class Backoff:
    """Waits of ``first_s`` · ``factor``^k seconds, capped at ``max_s``, each stretched by up to
    ``jitter`` (a fraction) so that many kiosks do not retry in step; retrying stops once
    ``give_up_after_s`` seconds have passed since the last success (``None``: never)."""

    first_s: float = 0.5
    factor: float = 2.0
    max_s: float = 30.0
    jitter: float = 0.2
    give_up_after_s: float | None = 300.0


DEFAULT_BACKOFF = Backoff()


class Retrier:
    """The waits of one :class:`Backoff` since the last :meth:`reset` (a success)."""

    def __init__(self, backoff: Backoff, *, clock: Callable[[], float] = time.monotonic,
                 rng: random.Random | None = None):
        self.backoff, self.clock, self.rng = backoff, clock, rng or random.Random()
        self.reset()

    def reset(self) -> None:
        self._since, self._tries = self.clock(), 0

    def next_wait(self) -> float | None:
        """Seconds to wait before the next try, or ``None`` when it is time to give up."""
        b = self.backoff
        wait = min(b.first_s * b.factor ** self._tries, b.max_s)
        wait *= 1.0 + b.jitter * self.rng.random()
        if b.give_up_after_s is not None and self.clock() + wait - self._since > b.give_up_after_s:
            return None
        self._tries += 1
        return wait
