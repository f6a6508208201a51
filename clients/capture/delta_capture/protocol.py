"""The guided capture: prompts following the paper's Seq. 1 protocol (Bogo et al. 2015,
Sec. 6): the subject turns slowly at two distances, walks towards the sensor and bends down
so that the face comes close, within a capture of configurable length."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Prompt:
    """What to say from ``start`` (a fraction of the capture's duration) on."""

    start: float
    text: str


PROTOCOL = (
    Prompt(0.00, "Stand about 2 metres from the sensor, arms a little away from your body, "
                 "and turn slowly on the spot, once all the way round."),
    Prompt(0.40, "Step closer, to about 1.5 metres, and turn slowly all the way round again."),
    Prompt(0.75, "Now walk slowly towards the sensor."),
    Prompt(0.88, "Bend down so that your face comes close to the sensor."),
)
STEP_OUT = "Please step out of view: the sensor records the empty scene."
DONE = "Done, thank you. You can step away."


def prompt_at(elapsed_s: float, duration_s: float,
              protocol: tuple[Prompt, ...] = PROTOCOL) -> Prompt:
    """The prompt due ``elapsed_s`` seconds into a capture of ``duration_s`` seconds."""
    fraction = elapsed_s / duration_s if duration_s > 0 else 1.0
    due = [p for p in protocol if p.start <= fraction]
    return due[-1] if due else protocol[0]
