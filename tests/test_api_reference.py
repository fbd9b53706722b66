"""The API reference in the book (``book/api/``, ``book/_ext/api_reference.py``).

The first tests read only the sources: every core module has its page in ``_toc.yml``, every
equation a docstring names is labelled in a chapter, docstring text becomes the reST it should, and
each chapter links the first use of each core name to its entry. The last ones read the built
book (``_build/html``, built first when stale, as the browser tests do): every entry's source is
one click away, on a page the book serves itself, and every equation link lands on the equation.
"""

from __future__ import annotations

import functools
import importlib
import inspect
import pkgutil
import re
from html.parser import HTMLParser
from pathlib import Path

import pytest
import yaml

import quatbook

REPO = Path(__file__).resolve().parents[1]
import api_reference  # the book's extension, book/_ext/api_reference.py (book/_ext is on pytest's pythonpath)

API = REPO / "book" / "api"
#: The modules above the core, which draw and present (no page in the API reference).
PRESENTATION = {"quatbook.plots", "quatbook.exercises"}
AUTOMODULE = re.compile(r"^\.\. automodule:: (\S+)", re.MULTILINE)
LABEL = re.compile(r"^\$\$ *\((eq-\d+)\)", re.MULTILINE)


def documented_modules() -> dict[str, Path]:
    """Each module that an API page documents with ``automodule``, and its page."""
    found = {}
    for page in sorted(API.glob("*.md")):
        for name in AUTOMODULE.findall(page.read_text(encoding="utf-8")):
            found[name] = page
    return found


def core_modules() -> list[str]:
    """The package and its public top-level modules, less the presentation modules."""
    names = [info.name for info in pkgutil.iter_modules(quatbook.__path__, prefix="quatbook.")]
    return ["quatbook"] + sorted(n for n in names if n not in PRESENTATION and not n.rsplit(".", 1)[1].startswith("_"))


def toc_files() -> list[str]:
    toc = yaml.safe_load((REPO / "_toc.yml").read_text(encoding="utf-8"))
    return re.findall(r"'file': '([^']+)'", str(toc))


def chapter_labels() -> set[str]:
    return {label for page in (REPO / "book").glob("*.md") for label in LABEL.findall(page.read_text(encoding="utf-8"))}


# ------------------------------------------------------------------ the pages
def test_every_core_module_has_a_page_in_the_api_part():
    documented = documented_modules()
    missing = [name for name in core_modules() if name not in documented]
    assert not missing, "modules without an API page: " + ", ".join(
        f"add book/api/{name.rsplit('.', 1)[-1]}.md (a title and `.. automodule:: {name}` in an eval-rst block, "
        f"like book/api/rotation.md) and its line under the API reference in _toc.yml" for name in missing)


def test_every_api_page_is_in_the_toc_and_documents_a_module_that_exists():
    files = toc_files()
    for name, page in documented_modules().items():
        assert f"book/api/{page.stem}" in files, f"{page.relative_to(REPO)} is not in _toc.yml"
        importlib.import_module(name)
    assert "book/api/index" in files


# ------------------------------------------------------------------ equations
def _docstrings(module):
    """(where, text) of the module's docstring, of everything it defines and of its #: comments."""
    from sphinx.pycode import ModuleAnalyzer

    yield module.__name__, inspect.getdoc(module) or ""
    for name, obj in vars(module).items():
        if getattr(obj, "__module__", None) != module.__name__ or not (inspect.isclass(obj) or inspect.isroutine(obj)):
            continue
        yield f"{module.__name__}.{name}", inspect.getdoc(obj) or ""
        if inspect.isclass(obj):
            for attr, member in vars(obj).items():
                doc = inspect.getdoc(member.fget if isinstance(member, property) else member)
                if doc and doc != inspect.getdoc(type(member)):
                    yield f"{module.__name__}.{name}.{attr}", doc
    for (_, name), lines in ModuleAnalyzer.for_module(module.__name__).find_attr_docs().items():
        yield f"{module.__name__}.{name}", "\n".join(lines)


@pytest.mark.parametrize("name", sorted(documented_modules()))
def test_every_equation_a_docstring_names_is_labelled_in_a_chapter(name):
    """The build warns too (api_reference.resolve_reference); this says it in a second."""
    labels, wrong = chapter_labels(), []
    for where, text in _docstrings(importlib.import_module(name)):
        for match in api_reference.EQUATION.finditer(text):
            for number in filter(None, (match.group(2), match.group(4))):
                if f"eq-{number}" not in labels:
                    wrong.append(f"{where}: eq. {number}")
    assert not wrong, "docstrings name equations that no chapter labels ($$ … $$ (eq-N)): " + "; ".join(wrong)


def test_an_equation_becomes_a_link_with_its_text_as_written():
    line = api_reference.prose_line
    assert line("q = [cos θ/2, sin θ/2 v̂] (eq. 88).") == "q = [cos θ/2, sin θ/2 v̂] (:article-eq:`eq. 88 <eq-88>`)."
    assert line("Eq. 98 is slerp") == ":article-eq:`Eq. 98 <eq-98>` is slerp"
    assert line("(eq. 86–88)") == "(:article-eq:`eq. 86 <eq-86>`\\ –\\ :article-eq:`88 <eq-88>`)"
    assert line("eq. 14 and eq. 15") == ":article-eq:`eq. 14 <eq-14>` and :article-eq:`eq. 15 <eq-15>`"
    assert line("eq. 23a, freq. 5, eq. x") == "eq. 23a, freq. 5, eq. x"  # not an equation number


def test_norms_are_escaped_but_literals_and_roles_are_left_alone():
    line = api_reference.prose_line
    assert line("|q|² = q q* (eq. 57)") == "\\|q\\|² = q q* (:article-eq:`eq. 57 <eq-57>`)"
    assert line("``abs(q) | 1`` for eq. 5") == "``abs(q) | 1`` for :article-eq:`eq. 5 <eq-5>`"
    assert line(":func:`eq. 5 <f>`") == ":func:`eq. 5 <f>`"


def test_examples_and_literal_blocks_are_left_alone():
    lines = [">>> abs(q)  # |q| of eq. 5", "... eq. 5", "As code::", "", "    |q| (eq. 5)", "", "Back: eq. 6"]
    out = api_reference.link_equations(lines)
    assert out[:6] == lines[:6] and out[6] == "Back: :article-eq:`eq. 6 <eq-6>`"


# ------------------------------------------------------------------ the names readers type
def test_a_name_readers_type_leads_to_the_module_that_defines_it():
    first = lambda target: (api_reference.defining_names(target) or [None])[0]  # noqa: E731
    assert first("quatbook.slerp") == "quatbook.interpolation.slerp"
    assert first("quatbook.rotate") == "quatbook.rotation.rotate"
    assert first("quatbook.Quaternion.rotate") == "quatbook.quaternion.Quaternion.rotate"
    assert "quatbook.quaternion.I" in api_reference.defining_names("quatbook.I")
    assert api_reference.defining_names("quatbook.interpolation.slerp") == []  # already where it is defined
    assert api_reference.defining_names("quatbook.no_such_name") == [] == api_reference.defining_names("numpy.dot")


def test_every_public_name_is_documented_on_a_module_page():
    documented = documented_modules()
    for name in quatbook.__all__:
        obj = getattr(quatbook, name)
        if inspect.ismodule(obj):
            assert obj.__name__ in documented, f"quatbook.{name} has no page"
            continue
        homes = [target.rsplit(".", 1)[0] for target in api_reference.defining_names(f"quatbook.{name}")]
        assert any(home in documented for home in homes), f"quatbook.{name}: none of {homes} has a page"


def test_the_package_page_summarises_each_name_in_one_sentence():
    assert api_reference.summary_of("from_axis_angle") == \
        "The rotation quaternion q = [cos θ/2, sin θ/2 v̂] (:article-eq:`eq. 88 <eq-88>`)."
    assert api_reference.summary_of("ONE").startswith("The quaternion units of :article-eq:`eq. 32 <eq-32>`")
    assert api_reference.summary_of("I") == f"``{quatbook.I!r}``"  # no comment of its own: its value


# ------------------------------------------------------------------ the chapters' links
CHAPTERS = sorted(p for p in (REPO / "book").glob("*.md") if re.match(r"\d\d-|intro\.md$", p.name))
_HIDDEN = [
    re.compile(r"^(`{3,}|:{3,})\{code-cell\}.*?^\1\s*$", re.S | re.M),             # code cells
    re.compile(r"^(`{3,})\{solution-start\}.*?^\1\{solution-end\}.*?$", re.S | re.M),  # solutions
    re.compile(r"^(`{3,}|:{3,})\{solution\}.*?^\1\s*$", re.S | re.M),
    re.compile(r"^(:{3,}|`{3,})\{[\w-]+\}[^\n]*\n(?::[^\n]*\n)*?:class:[^\n]*teacher-only.*?^\1\s*$", re.S | re.M),
]
#: A mention of a name: a role {py:…}`text <target>` / {py:…}`target`, or a code span `text`.
_MENTION = re.compile(r"\{py:\w+\}`(?P<role>[^`]+)`|(?<![`}\w])`(?P<code>[^`\n]+)`")
_NAME = re.compile(r"^~?(?:[A-Za-z_]\w*\.)*([A-Za-z_]\w*)(?:\(.*\))?$")
#: Code spans that name something else: numpy's dot, sympy's I, …
_OTHER = re.compile(r"^(?:sympy|np|numpy|scipy|math)\.")


def core_names() -> set[str]:
    """The names a chapter might use in its prose: functions and classes of the core modules,
    the Quaternion's methods and properties, and the constant units."""
    names = {"ONE", "I", "J", "K"}
    for module_name in documented_modules():
        module = importlib.import_module(module_name)
        names |= {n for n, o in vars(module).items() if not n.startswith("_") and getattr(o, "__module__", None) == module_name
                  and (inspect.isfunction(o) or inspect.isclass(o))}
    return names | {n for n in vars(quatbook.Quaternion) if not n.startswith("_")}


def unlinked_first_uses(text: str, names: set[str]) -> list[str]:
    """The core names whose first mention in the prose every edition shows is not a link."""
    hidden = [(m.start(), m.end()) for pattern in _HIDDEN for m in pattern.finditer(text)]
    seen, unlinked = set(), []
    for m in _MENTION.finditer(text):
        if any(a <= m.start() < b for a, b in hidden):
            continue
        line = text[text.rfind("\n", 0, m.start()) + 1:text.find("\n", m.start())]
        if line.lstrip().startswith(("#", "|")):  # headings and tables
            continue
        span = m["role"] or m["code"]
        shown = re.sub(r"\s*<([^>]*)>$", "", span) if m["role"] else span
        target = re.search(r"<([^>]*)>$", span)[1] if m["role"] and "<" in span else shown
        found = _NAME.match(target.strip())
        if not found or _OTHER.match(target) or "numpy's `dot`" in text[m.start() - 8:m.end()]:
            continue
        name = found[1]
        if name in names and name not in seen:
            seen.add(name)
            if not m["role"]:
                unlinked.append(f"`{span}` (line {text.count(chr(10), 0, m.start()) + 1})")
    return unlinked


@pytest.mark.parametrize("chapter", CHAPTERS, ids=[p.stem for p in CHAPTERS])
def test_each_chapter_links_the_first_use_of_each_core_name(chapter):
    unlinked = unlinked_first_uses(chapter.read_text(encoding="utf-8"), core_names())
    assert not unlinked, (f"{chapter.name}: link the first use of each to its API entry, e.g. "
                          "{py:func}`slerp <quatbook.slerp>`: " + ", ".join(unlinked))


def test_the_first_use_check_sees_what_is_hidden_and_what_is_linked():
    names = {"slerp", "rotate", "dot"}
    text = ("```{code-cell} ipython3\nslerp(q1, q2, 0.5)\n```\n\n"
            ":::{admonition} For the teacher\n:class: tip dropdown teacher-only\n`rotate` first\n:::\n\n"
            "The core's {py:func}`slerp <quatbook.slerp>`, then `slerp` again, numpy's `dot`; `q.rotate(p)`.\n")
    assert unlinked_first_uses(text, names) == ["`q.rotate(p)` (line 10)"]


# ------------------------------------------------------------------ the built pages
class _Links(HTMLParser):
    """The ids of a page, its entries' signatures and the links in each."""

    def __init__(self):
        super().__init__()
        self.ids, self.entries, self.links, self._entry = set(), [], [], None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if "id" in attrs:
            self.ids.add(attrs["id"])
        if tag == "dt" and "sig-object" in (attrs.get("class") or ""):
            self._entry = [attrs.get("id"), []]
            self.entries.append(self._entry)
        if tag == "a" and attrs.get("href"):
            self.links.append(attrs["href"])
            if self._entry is not None:
                self._entry[1].append(attrs["href"])

    def handle_endtag(self, tag):
        if tag == "dt":
            self._entry = None


@functools.lru_cache(maxsize=None)
def _parse(path: Path) -> _Links:
    parser = _Links()
    parser.feed(path.read_text(encoding="utf-8"))
    return parser


@pytest.fixture(scope="module")
def book_build():
    from browser_support import ensure_build

    return ensure_build(REPO)


@pytest.fixture(scope="module")
def html(book_build):
    return book_build.html


def _api_pages(html: Path) -> list[Path]:
    return sorted((html / "book" / "api").glob("*.html"))


def _is_lambda_property(entry: str) -> bool:
    """A property made of a lambda (``s = property(lambda self: ...)``): no def for viewcode to show."""
    parts = entry.split(".")
    for split in range(len(parts) - 1, 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:split]))
        except ImportError:
            continue
        for part in parts[split:]:
            obj = inspect.getattr_static(obj, part, None)
        return isinstance(obj, property) and getattr(obj.fget, "__name__", "") == "<lambda>"
    return False


@pytest.mark.book
def test_every_function_class_and_method_has_its_source_one_click_away(html):
    """Each entry of a function, class, method or property has a "[source]" link to the book's own
    page of the module's source (viewcode), and that page has the entry's anchor."""
    pages = _api_pages(html)
    assert {p.stem for p in pages} >= {p.stem for p in API.glob("*.md")}
    checked = 0
    for page in pages:
        text = page.read_text(encoding="utf-8")
        kinds = {entry: kind for kind, entry in re.findall(r'<dl class="py (\w+)">\s*<dt class="sig sig-object py" id="([^"]+)"', text)}
        for entry, links in _parse(page).entries:
            if kinds.get(entry) not in ("function", "class", "method", "property") or _is_lambda_property(entry):
                continue
            source = [href for href in links if "_modules/" in href]
            assert source, f"{page.name}: {entry} has no [source] link"
            file, _, anchor = source[0].partition("#")
            target = (page.parent / file).resolve()
            assert target.is_file() and anchor in _parse(target).ids, f"{page.name}: {entry} → {source[0]}"
            checked += 1
    assert checked > 100


@pytest.mark.book
def test_every_equation_link_lands_on_its_equation(html):
    links = 0
    for page in _api_pages(html):
        for href in _parse(page).links:
            if "#equation-eq-" not in href:
                continue
            file, _, anchor = href.partition("#")
            target = (page.parent / file).resolve()
            assert target.is_file() and anchor in _parse(target).ids, f"{page.name}: {href}"
            assert target.parent.name == "book" and re.match(r"\d\d-|intro", target.name), f"{href}: not a chapter"
            links += 1
    assert links > 50


@pytest.mark.book
def test_the_api_pages_doctrees_do_not_carry_the_build_environment(html):
    """Nodes from an {eval-rst} block belong to the page (api_reference.adopt_nodes): before, each
    API page's saved doctree held a copy of the whole build environment, 4.5 MB."""
    import pickle

    from docutils import nodes

    doctrees = sorted((REPO / "_build" / ".doctrees" / "book" / "api").glob("*.doctree"))
    if html != REPO / "_build" / "html" or not doctrees:
        pytest.skip("no doctrees of the repository's own build")
    for path in doctrees:
        assert path.stat().st_size < 1_000_000, f"{path.name}: {path.stat().st_size} bytes"
        doctree = pickle.loads(path.read_bytes())
        strangers = [n for n in doctree.findall(nodes.Node) if vars(n).get("_document") not in (None, doctree)]
        assert not strangers, f"{path.name}: {len(strangers)} nodes belong to another document"
