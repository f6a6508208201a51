"""The operator's stop and restart, from a key in the terminal or a button on the kiosk page,
handed to the capture loop through one thread-safe queue."""

from __future__ import annotations

import os
import queue
import select
import sys
import threading
from typing import TextIO

STOP, RESTART = "stop", "restart"
ACTIONS = (STOP, RESTART)
#: Terminal keys -> actions.
KEYS = {"s": STOP, "r": RESTART}


class Controls:
    """Actions requested by the operator, taken by the capture loop in order."""

    def __init__(self) -> None:
        self._queue: queue.SimpleQueue[str] = queue.SimpleQueue()

    def request(self, action: str) -> None:
        if action not in ACTIONS:
            raise ValueError(f"unknown action {action!r} (use {', '.join(ACTIONS)})")
        self._queue.put(action)

    def poll(self) -> str | None:
        """The next requested action, or None."""
        try:
            return self._queue.get_nowait()
        except queue.Empty:
            return None


class TerminalKeys:
    """While open, single key presses on a terminal ``stream`` (default stdin) request
    actions (``KEYS``): the terminal is put in cbreak mode and restored on close. Nothing
    happens when the stream is not a terminal."""

    def __init__(self, controls: Controls, stream: TextIO | None = None):
        self.controls = controls
        self.stream = sys.stdin if stream is None else stream
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._saved = None

    @property
    def active(self) -> bool:
        """Whether keys are being read (the stream is a terminal)."""
        return self._thread is not None

    def __enter__(self) -> TerminalKeys:
        try:
            if not self.stream.isatty():
                return self
            import termios
            import tty

            fd = self.stream.fileno()
            self._saved = termios.tcgetattr(fd)
            tty.setcbreak(fd)
        except (OSError, ValueError, ImportError, AttributeError):
            return self
        self._thread = threading.Thread(target=self._read, name="delta-capture-keys",
                                        daemon=True)
        self._thread.start()
        return self

    def _read(self) -> None:
        fd = self.stream.fileno()
        while not self._stop.is_set():
            ready, _, _ = select.select([fd], [], [], 0.1)
            if not ready:
                continue
            try:
                keys = os.read(fd, 64)  # from the descriptor: the stream's buffer would hide
            except OSError:  # keys from select
                return
            if not keys:
                return  # end of input
            for key in keys.decode(errors="ignore").lower():
                if key in KEYS:
                    self.controls.request(KEYS[key])

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(1.0)
        if self._saved is not None:
            import termios

            termios.tcsetattr(self.stream.fileno(), termios.TCSADRAIN, self._saved)
