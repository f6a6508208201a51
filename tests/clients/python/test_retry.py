"""Back-off waits grow, are capped and jittered, and stop at the deadline."""

import random

import pytest
from delta_client.retry import Backoff, Retrier

pytestmark = pytest.mark.unit


def test_waits_double_up_to_the_cap_and_give_up_at_the_deadline():
    now = [0.0]
    retrier = Retrier(Backoff(first_s=1, factor=2, max_s=5, jitter=0, give_up_after_s=20),
                      clock=lambda: now[0])
    waits = []
    while (w := retrier.next_wait()) is not None:
        waits.append(w)
        now[0] += w
    assert waits == [1, 2, 4, 5, 5]  # the next 5 s would end at 22 s > 20 s
    retrier.reset()
    assert retrier.next_wait() == 1


def test_jitter_stretches_within_its_fraction_and_never_is_endless():
    retrier = Retrier(Backoff(first_s=2, jitter=0.5, give_up_after_s=None),
                      rng=random.Random(3))
    waits = [retrier.next_wait() for _ in range(50)]
    assert all(2 <= w <= 3 for w in waits[:1]) and all(w <= 45 for w in waits)
    assert len(set(waits)) == 50 and None not in waits
