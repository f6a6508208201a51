"""The ``delta`` command line.

Each sub-command lives in its own module of this package, which exposes
``register(subparsers)`` and sets ``func`` on its parser; heavy imports (JAX, open3d, the
services) happen inside the handlers so that ``delta --help`` stays fast. Errors are printed
as one line (``delta: error: ...``) with a non-zero exit code; ``DELTA_DEBUG=1`` shows the
traceback of unexpected ones. A bad setting names its environment variable and the form its
value should have (:mod:`delta_cli.common`), whichever command read it. Every command logs
through one setup (:func:`configure_logging`: ``DELTA_LOG_FORMAT``, ``DELTA_LOG_LEVEL``).
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence

from delta_core import __version__
from delta_core.errors import DeltaError

#: Sub-command modules, in the order ``delta --help`` lists them.
COMMAND_MODULES: tuple[str, ...] = (
    "setup",
    "assets",
    "db",
    "serve",
    "worker",
    "beat",
    "model",
    "keys",
    "tenants",
    "webhooks",
    "synth",
    "inspect",
    "reconstruct",
    "export",
    "evaluate",
)


class OneLineParser(argparse.ArgumentParser):
    """An ``ArgumentParser`` whose usage errors are a single line."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message} (see `{self.prog} --help`)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        prog="delta",
        description="Detailed, textured, rigged avatars from RGB-D recordings.",
    )
    parser.add_argument("--version", action="version", version=f"delta {__version__}")
    sub = parser.add_subparsers(title="commands", metavar="COMMAND", parser_class=OneLineParser)
    for name in COMMAND_MODULES:
        importlib.import_module(f"{__name__}.{name}").register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not hasattr(args, "func"):
        parser.print_help()
        return 2
    try:
        configure_logging()
        return int(args.func(args) or 0)
    except DeltaError as exc:
        print(f"delta: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("delta: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader of stdout went away (`delta ... | head`): quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except Exception as exc:
        line = _settings_error(exc)
        if line is not None:
            print(f"delta: error: {line}", file=sys.stderr)
            return 1
        if os.environ.get("DELTA_DEBUG"):  # a bug: one line unless asked for the traceback
            raise
        print(f"delta: internal error: {type(exc).__name__}: {exc} (DELTA_DEBUG=1 shows the "
              "traceback)", file=sys.stderr)
        return 70


def configure_logging() -> None:
    """Every command logs through ``services.logs``: text or JSON lines on standard error
    (``DELTA_LOG_FORMAT``) from ``DELTA_LOG_LEVEL`` up (unset: WARNING, the commands print
    what they have to say); a bad value is a one-line error naming the variable. ``delta
    serve``, ``worker`` and ``beat`` set it up again from their own settings (the same two,
    INFO by default, and the access log)."""
    from pydantic_settings import BaseSettings

    from delta_cli.common import load_settings
    from services import logs
    from services.settings import ServiceSettings

    class LogSettings(BaseSettings):  # the two fields of ServiceSettings, read alone
        model_config = ServiceSettings.model_config
        log_format: logs.LogFormat = ServiceSettings.model_fields["log_format"]
        log_level: logs.LogLevel = ServiceSettings.model_fields["log_level"]

    settings = load_settings(LogSettings)
    # a command's own output is its prints: libraries' notes only when asked for
    level = settings.log_level if "log_level" in settings.model_fields_set else "WARNING"
    logs.configure_logging(settings.log_format, level)


def _settings_error(exc: Exception) -> str | None:
    """The one line of a settings class's validation error (a command that read its settings
    without :func:`delta_cli.common.load_settings`), or None for any other exception."""
    from pydantic import ValidationError
    from pydantic_settings import SettingsError

    from delta_cli import common

    if isinstance(exc, ValidationError):
        cls = common.settings_class(exc.title)
        return None if cls is None else common.describe_validation_error(cls, exc)
    if isinstance(exc, SettingsError):
        return common.describe_settings_error(None, exc)
    return None


if __name__ == "__main__":
    sys.exit(main())
