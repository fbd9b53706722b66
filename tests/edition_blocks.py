"""The blocks of a chapter's MyST source that belong to one edition only, read straight from the source
(not with book/_ext's own parser), for the tests that check each edition leaves out the other's."""

from __future__ import annotations

import re
from pathlib import Path

#: A block kept in one edition only: its opening line with the class, up to its closing fence.
_EDITION_ONLY = re.compile(r"^(?P<fence>:{3,}|`{3,})\{(?P<name>[\w-]+)\}(?P<arg>[^\n]*)\n(?P<body>.*?)^(?P=fence)\s*$", re.S | re.M)


def edition_only_words(source: Path, cls: str) -> list[str]:
    """The first line of words of each block of the chapter with the class ``cls`` (``teacher-only`` or
    ``student-only``): what must not show in the other edition's notebook."""
    found = []
    for block in _EDITION_ONLY.finditer(source.read_text(encoding="utf-8")):
        options = re.findall(r"^:class:(.*)$", block["body"], re.M)
        classes = " ".join(options) + (block["arg"] if block["name"] == "div" else "")
        if cls in classes.split():
            words = [line for line in block["body"].split("\n") if line.strip() and not line.startswith(":")]
            found.append(block["arg"].strip() if block["name"] == "admonition" else words[0].strip())
    return found
