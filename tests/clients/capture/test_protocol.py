"""The guided prompts follow the paper's protocol in order over the capture."""

import pytest
from delta_capture.protocol import PROTOCOL, prompt_at

pytestmark = pytest.mark.unit


def test_prompts_come_in_protocol_order_and_cover_the_capture():
    seen = []
    for k in range(0, 301):
        p = prompt_at(k / 10, 30.0)
        if not seen or seen[-1] is not p:
            seen.append(p)
    assert seen == list(PROTOCOL)
    words = " ".join(p.text for p in seen).lower()
    assert words.index("turn") < words.index("closer") < words.index("walk") \
        < words.index("bend")
    assert prompt_at(31.0, 30.0) is PROTOCOL[-1]
    assert prompt_at(0.0, 0.0) is PROTOCOL[-1]
