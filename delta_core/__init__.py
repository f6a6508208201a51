"""Delta's fitting core: body model, recordings, the three reconstruction stages, avatar export.

Numerical modules (``model``, ``stages``, ``objectives``) are pure JAX functions over
frozen pytrees; file and network I/O lives in ``delta_core.io``; the ``delta`` command
line is ``delta_cli``.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("delta-avatar")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0.0.0+unknown"
