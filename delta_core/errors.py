"""Domain errors. Lower layers raise these; the CLI prints them as one line and the API maps
them to HTTP 4xx responses. Anything else escaping is a bug."""


class DeltaError(Exception):
    """Base class: a problem the user can act on, described in one line."""


class ConfigError(DeltaError):
    """A setting is missing, malformed or unsafe."""


class AssetError(DeltaError):
    """Body-model source assets or built model files are missing or corrupt."""


class RecordingError(DeltaError):
    """A recording breaks the format (``docs/recording-format.md``); names file and rule."""


class FitError(DeltaError):
    """A reconstruction stage cannot proceed on the given data."""


class SubjectError(FitError):
    """The recording cannot give the subject's avatar: no person found, several and none
    clearly the subject, or a body outside the supported adults; the reason in one line."""
