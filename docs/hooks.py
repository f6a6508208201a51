"""MkDocs hook: the Sphinx roles in the code's docstrings (``:func:`name```) as plain code.

mkdocstrings renders a docstring's ``:func:`rest_joints``` as the text ``:func:`` followed by
the code span; this drops the role's name so the page shows only ``rest_joints``.
"""

from __future__ import annotations

import re

_ROLE = re.compile(r":(?:py:)?(?:func|class|meth|mod|data|attr|exc|obj|const):(?=<code>)")


def on_page_content(html: str, **_: object) -> str:
    return _ROLE.sub("", html)
