"""The format's one error: a recording, or one being written, that breaks the format."""


class RecordingFormatError(ValueError):
    """Names the file or field and the rule it breaks, in one line."""
