"""The operator's keys: single presses on a terminal stop or restart the capture; the
terminal's mode is restored afterwards; nothing is read from a stream that is no terminal."""

from __future__ import annotations

import io
import os
import termios
import time

import pytest
from delta_capture.controls import RESTART, STOP, Controls, TerminalKeys

pytestmark = pytest.mark.unit


def _wait(controls: Controls, timeout_s: float = 5.0) -> str | None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        action = controls.poll()
        if action is not None:
            return action
        time.sleep(0.02)
    return None


def test_keys_on_a_terminal_request_stop_and_restart_and_the_mode_is_restored():
    master, slave = os.openpty()
    stream = os.fdopen(slave, "r", buffering=1)
    try:
        before = termios.tcgetattr(slave)
        controls = Controls()
        with TerminalKeys(controls, stream) as keys:
            assert keys.active
            assert not termios.tcgetattr(slave)[3] & termios.ICANON  # one key at a time
            os.write(master, b"x")  # not a key of ours
            os.write(master, b"r")
            assert _wait(controls) == RESTART
            os.write(master, b"S")
            assert _wait(controls) == STOP
        assert termios.tcgetattr(slave) == before
    finally:
        stream.close()
        os.close(master)


def test_a_stream_that_is_no_terminal_is_left_alone():
    with TerminalKeys(Controls(), io.StringIO("s")) as keys:
        assert not keys.active
