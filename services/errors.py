"""Errors of the service layer. Lower layers raise these; the gateway answers each with its HTTP
status (``services.api.app``), the command line prints it as one line."""

from delta_core.errors import DeltaError


class NotFound(DeltaError):
    """A row is missing, or belongs to another tenant (the same answer)."""


class Conflict(DeltaError):
    """The request clashes with the state of a row (a finalised session, a final job)."""


class Unavailable(DeltaError):
    """A service behind this one (the broker) cannot be reached now; try again later."""
