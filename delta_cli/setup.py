"""``delta setup``: prepare this machine's data directory, idempotently.

Steps: fetch and unpack the body-model assets, then every later step registered in
``SETUP_STEPS`` (building the model files, ...). Each step is skipped when its output exists.
"""

from __future__ import annotations

import argparse
import importlib

#: ``(label, "module:function")``; each function takes ``CoreSettings`` and returns a message.
SETUP_STEPS: tuple[tuple[str, str], ...] = (
    ("assets", "delta_core.io.assets:setup_step"),
    ("models", "delta_core.io.model_file:setup_step"),
)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("setup", help="fetch assets and build model files (idempotent)")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from delta_core.settings import CoreSettings

    settings = CoreSettings()
    for label, target in SETUP_STEPS:
        module, func = target.split(":")
        message = getattr(importlib.import_module(module), func)(settings)
        print(f"setup: {label}: {message}", flush=True)
    return 0
