"""What the sub-commands share: settings loaded with one-line errors that name the variable,
and JSON documents on stdout.

A bad setting is reported as ``DELTA_PORT: expected an integer, got 'abc'``: the environment
variable (the settings class's ``env_prefix`` and the field's name, or its alias) and the form
its value should have, derived from the field's type. Secret values are never echoed.
"""

from __future__ import annotations

import enum
import json
import math
import os
import re
import sys
import types
import typing
from datetime import date, datetime
from pathlib import Path
from typing import Any, TypeVar

S = TypeVar("S")

#: How a constraint error's context key reads.
_BOUNDS = {"gt": ">", "ge": ">=", "lt": "<", "le": "<="}

#: Pydantic error types that mean "not of the field's type": the message is the field's form.
_TYPE_ERRORS = ("_parsing", "_type", "int_from_float", "literal_error", "enum")


def load_settings(cls: type[S]) -> S:
    """``cls()`` (a pydantic-settings class), its validation errors as one
    :class:`~delta_core.errors.ConfigError` line that names each bad variable."""
    from pydantic import ValidationError
    from pydantic_settings import SettingsError

    from delta_core.errors import ConfigError

    try:
        return cls()
    except ValidationError as exc:
        raise ConfigError(describe_validation_error(cls, exc)) from None
    except SettingsError as exc:
        raise ConfigError(describe_settings_error(cls, exc)) from None


def settings_class(title: str | None = None, field: str | None = None) -> type | None:
    """The pydantic-settings class named ``title`` (a ValidationError's title) or the first
    with ``field``, or None."""
    from pydantic_settings import BaseSettings

    todo = list(BaseSettings.__subclasses__())
    while todo:
        cls = todo.pop(0)
        if (title is None or cls.__name__ == title) and \
                (field is None or field in cls.model_fields):
            return cls
        todo.extend(cls.__subclasses__())
    return None


def _alias(info: Any) -> str | None:
    return next((a for a in (info.validation_alias, info.alias) if isinstance(a, str)), None)


def field_name(cls: type, key: str) -> str:
    """The field of ``cls`` that an error's first location ``key`` (its name or alias) is."""
    fields = getattr(cls, "model_fields", {})
    if key in fields:
        return key
    return next((name for name, info in fields.items() if _alias(info) == key), key)


def env_name(cls: type, field: str) -> str:
    """The environment variable that sets ``field`` of settings class ``cls`` (its alias if it
    has one, else ``env_prefix`` and its name)."""
    config = getattr(cls, "model_config", {})
    info = getattr(cls, "model_fields", {}).get(field)
    alias = _alias(info) if info is not None else None
    name = alias or f"{config.get('env_prefix', '')}{field}"
    return name if config.get("case_sensitive") else name.upper()


def form(annotation: Any) -> str:
    """How a value of type ``annotation`` is written in an environment variable."""
    origin = typing.get_origin(annotation)
    args = [a for a in typing.get_args(annotation) if a is not type(None)]
    if origin is typing.Annotated:
        return form(args[0])
    if origin is typing.Literal:
        return "one of " + ", ".join(repr(a) for a in typing.get_args(annotation))
    if origin in (typing.Union, types.UnionType):
        return " or ".join(dict.fromkeys(form(a) for a in args)) if args else "empty"
    if origin in (list, tuple, set, frozenset) or annotation in (list, tuple, set, frozenset):
        return "a JSON list" + (f" of {_plural(form(args[0]))}" if args else "")
    if origin is dict or annotation is dict:
        return "a JSON object"
    if isinstance(annotation, type):
        if issubclass(annotation, bool):
            return "a boolean (true/false, 1/0, yes/no, on/off)"
        if issubclass(annotation, int):
            return "an integer"
        if issubclass(annotation, float):
            return "a number"
        if issubclass(annotation, enum.Enum):
            return "one of " + ", ".join(repr(m.value) for m in annotation)
        if issubclass(annotation, Path):
            return "a path"
        if issubclass(annotation, datetime):
            return "an ISO 8601 date and time"
        if issubclass(annotation, date):
            return "an ISO 8601 date"
        if hasattr(annotation, "model_fields"):
            return "a JSON object"
    return "a string"


def _plural(text: str) -> str:
    for one, many in (("an integer", "integers"), ("a number", "numbers"),
                      ("a string", "strings"), ("a path", "paths"),
                      ("a JSON object", "JSON objects"), ("a JSON list", "JSON lists")):
        if text.startswith(one):
            return many + text[len(one):]
    return text


def _annotation(cls: type, loc: tuple) -> Any:
    """The type at ``loc`` inside ``cls`` (nested models and containers followed)."""
    annotation: Any = cls
    for part in loc:
        fields = getattr(annotation, "model_fields", None)
        if isinstance(part, str) and fields and part in fields:
            annotation = fields[part].annotation
            continue
        args = [a for a in typing.get_args(annotation) if a is not type(None)]
        if not args:
            return None
        annotation = args[-1]  # list[X] -> X, dict[K, V] -> V, X | None -> X
    return annotation


def _is_secret(annotation: Any) -> bool:
    from pydantic import SecretBytes, SecretStr

    if annotation in (SecretStr, SecretBytes):
        return True
    return any(_is_secret(a) for a in typing.get_args(annotation))


def _got(value: Any, secret: bool) -> str:
    if secret:
        return ""
    text = repr(value)
    return f", got {text if len(text) <= 60 else text[:57] + '...'}"


def describe_validation_error(cls: type, exc: Any) -> str:
    """One line for a pydantic ``ValidationError`` of settings class ``cls``."""
    parts = []
    for error in exc.errors():
        loc = tuple(error.get("loc", ()))
        message = re.sub(r"^(Value|Assertion) error, ", "", error["msg"])
        if not loc:  # a model validator: its message names the variables itself
            parts.append(message)
            continue
        loc = (field_name(cls, str(loc[0])), *loc[1:])
        name = env_name(cls, loc[0])
        if len(loc) > 1:
            nested = getattr(cls, "model_config", {}).get("env_nested_delimiter")
            if nested and all(isinstance(p, str) for p in loc[1:]):
                name += "".join(f"{nested}{p}".upper() for p in loc[1:])
            else:
                name += "".join(f"[{p}]" for p in loc[1:])
        annotation = _annotation(cls, loc)
        kind = error.get("type", "")
        ctx = error.get("ctx") or {}
        bounds = [f"{_BOUNDS[k]} {ctx[k]}" for k in _BOUNDS if k in ctx]
        bounds += [f"of length {op} {ctx[k]}" for k, op in (("min_length", ">="),
                                                             ("max_length", "<="))
                   if k in ctx]
        if "pattern" in ctx:
            bounds.append(f"matching {ctx['pattern']}")
        if bounds:
            expected = f"{form(annotation)} {' and '.join(bounds)}"
        elif kind == "missing":
            expected = f"a value ({form(annotation)})"
        elif any(t in kind for t in _TYPE_ERRORS) and annotation is not None:
            expected = form(annotation)
        elif message.startswith("Input should be "):
            expected = message.removeprefix("Input should be ")
        else:
            expected = f"{form(annotation)} ({message[:1].lower()}{message[1:]})"
        got = "" if kind == "missing" else _got(error.get("input"), _is_secret(annotation))
        parts.append(f"{name}: expected {expected}{got}")
    return "; ".join(parts)


def describe_settings_error(cls: type | None, exc: Exception) -> str:
    """One line for pydantic-settings' ``SettingsError`` (a complex value that is not JSON);
    ``cls`` None: the settings class that has the field it names."""
    found = re.search(r'field "([^"]+)"', str(exc))
    if not found:
        return str(exc)
    field = found.group(1)
    cls = cls or settings_class(field=field)
    if cls is None:
        return str(exc)
    name = env_name(cls, field)
    info = getattr(cls, "model_fields", {}).get(field)
    annotation = info.annotation if info is not None else None
    value = next((v for k, v in os.environ.items() if k.upper() == name.upper()), None)
    got = "" if value is None else _got(value, _is_secret(annotation))
    return f"{name}: expected {form(annotation)}{got}"


def iso(moment: datetime | None) -> str | None:
    """ISO 8601 of an aware (or UTC-naive) time, with its offset; None stays None."""
    if moment is None:
        return None
    if moment.tzinfo is None:
        from datetime import UTC

        moment = moment.replace(tzinfo=UTC)
    return moment.isoformat()


def _plain(value: Any) -> Any:
    """``value`` as JSON can hold it: NaN and infinities become null, times ISO 8601."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, datetime):
        return iso(value)
    if isinstance(value, Path):
        return str(value)
    if hasattr(value, "item") and callable(value.item):  # a numpy scalar
        return _plain(value.item())
    if hasattr(value, "tolist"):  # a numpy array
        return _plain(value.tolist())
    return value


def print_json(document: Any) -> None:
    """Write ``document`` to stdout as one JSON document (and nothing else)."""
    sys.stdout.write(json.dumps(_plain(document), indent=2, ensure_ascii=False,
                                allow_nan=False) + "\n")
    sys.stdout.flush()


def note(text: str) -> None:
    """A line for the person at the terminal: stderr, never mixed with the output."""
    print(text, file=sys.stderr)


def add_json_flag(parser: Any, what: str) -> None:
    """``--json``: ``what`` as one JSON document on stdout instead of text."""
    parser.add_argument("--json", action="store_true",
                        help=f"print {what} as one JSON document on stdout (notes go to "
                        "stderr)")
