"""Sphinx extension: the search page works when the book is opened from disk (file://) too.

Sphinx's search page lists the results, then fetches each result's page to show an excerpt
around the words found. Browsers refuse fetch() on file:// addresses, so a book opened from
disk got an uncaught "Failed to fetch" (and a console error) for every result. From disk the
page now lists the results' titles without excerpts; served over http(s) it shows the excerpts
as before. The search field on every page sends the reader to this page either way.
"""

from __future__ import annotations

from sphinx.application import Sphinx

#: Runs before the search does (Sphinx's searchtools.js starts it once the page has loaded).
_NO_EXCERPTS_FROM_DISK = 'if (location.protocol === "file:") DOCUMENTATION_OPTIONS.SHOW_SEARCH_SUMMARY = false;'


def search_page(app: Sphinx, pagename: str, templatename: str, context: dict, doctree) -> None:
    if pagename == "search" and app.builder is not None and app.builder.format == "html":
        app.add_js_file(None, body=_NO_EXCERPTS_FROM_DISK)


def setup(app: Sphinx) -> dict:
    app.connect("html-page-context", search_page)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
