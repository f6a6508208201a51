"""Python SDK of the Delta service (``/v1`` API): :class:`DeltaClient`."""

from delta_client.client import DeltaClient, DeltaClientError, JobFailed

__all__ = ["DeltaClient", "DeltaClientError", "JobFailed"]
