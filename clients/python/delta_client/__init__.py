"""Python SDK of the Delta service (``/v1`` API): :class:`DeltaClient` and its typed results."""

from delta_client.client import DeltaClient
from delta_client.errors import DeltaClientError, JobFailed, ServerUnreachable
from delta_client.models import Avatar, Job, JobList, Session, Stage, UploadResult
from delta_client.retry import Backoff
from delta_client.tus import UploadJournal

__all__ = ["Avatar", "Backoff", "DeltaClient", "DeltaClientError", "Job", "JobFailed",
           "JobList", "ServerUnreachable", "Session", "Stage", "UploadJournal", "UploadResult"]
