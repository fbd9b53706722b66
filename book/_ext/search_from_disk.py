"""Sphinx extension: the search page works when the book is opened from disk (file://) too, and
downloads only what it shows.

Sphinx's search page lists the results, then fetches each result's page to show an excerpt
around the words found. Browsers refuse fetch() on file:// addresses, so a book opened from
disk got an uncaught "Failed to fetch" (and a console error) for every result. From disk the
page now lists the results' titles without excerpts. Served over http(s) it shows the excerpts
of the first :data:`EXCERPTS` results, the ones a reader reads: a search for "slerp" fetched
every result's whole page, 4.7 MB on a phone, for excerpts below the fold. The search field on
every page sends the reader to this page either way.
"""

from __future__ import annotations

from sphinx.application import Sphinx

#: How many results show an excerpt (each is a fetch of the result's whole page).
EXCERPTS = 8

#: Runs before the search does (Sphinx's searchtools.js starts it once the page has loaded). Sphinx
#: 7's searchtools.js reads SHOW_SEARCH_SUMMARY once for each result it shows, best first.
_EXCERPTS_FOR_THE_FIRST_RESULTS = (
    "{ let asked = 0; Object.defineProperty(DOCUMENTATION_OPTIONS, 'SHOW_SEARCH_SUMMARY', "
    f"{{ get: () => location.protocol !== 'file:' && ++asked <= {EXCERPTS}, configurable: true }}); }}"
)


def search_page(app: Sphinx, pagename: str, templatename: str, context: dict, doctree) -> None:
    if pagename == "search" and app.builder is not None and app.builder.format == "html":
        app.add_js_file(None, body=_EXCERPTS_FOR_THE_FIRST_RESULTS)


def setup(app: Sphinx) -> dict:
    app.connect("html-page-context", search_page)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
