"""Sphinx extension: the book's API reference (the "API" part, ``book/api/``).

Each page of that part is one short file, a title and an ``automodule`` directive::

    # quatbook.rotation

    ```{eval-rst}
    .. automodule:: quatbook.rotation
    ```

(plus its line in ``_toc.yml``). Sphinx's autodoc writes the entries from the docstrings,
numpydoc reads their sections (Parameters, Returns, Raises, Notes, Examples) and viewcode
puts a "[source]" link beside each entry, to a page of the module's highlighted source that
the book serves itself (``_modules/``). The settings are in ``_config.yml``. This module adds
three things:

* **Equation links.** A docstring names the article's equation it implements ("eq. 88",
  "eq. 86–88", "Eq. 98"). Each number becomes a link to the chapter's equation, the label
  ``eq-88`` of ``$$ … $$ (eq-88)``, with the text left as written. A docstring that names an
  equation no chapter labels is a build warning (an error under ``-W``). Examples (``>>>``
  lines), literal blocks and ``inline literals`` are left alone.
* **The names readers type.** Chapters and docstrings may refer to a function by the name a
  reader calls it with, ``quatbook.slerp`` or ``quatbook.Quaternion.rotate``: such a reference
  goes to the entry of the module that defines it (``quatbook.interpolation.slerp``), found by
  importing the name.
* **The package's index.** ``{quatbook-names}`` lists every name of ``quatbook.__all__`` with its
  one-line summary, each linked to its entry (an autosummary table, without stub pages).
"""

from __future__ import annotations

import importlib
import inspect
import re
import sys

from docutils import nodes
from docutils.statemachine import StringList
from sphinx.application import Sphinx
from sphinx.ext.autosummary import Autosummary
from sphinx.roles import XRefRole
from sphinx.pycode import ModuleAnalyzer
from sphinx.util import logging
from sphinx.util.nodes import make_refnode

logger = logging.getLogger(__name__)

#: The role that links one equation number: :article-eq:`eq. 88 <eq-88>`.
ROLE = "article-eq"
#: "eq. 88", "Eq. 98", "eq. 86–88" (an en dash or a hyphen): a number, or a range of two.
EQUATION = re.compile(r"\b([Ee]q\.\s)(\d+)(?:(\s?[–-]\s?)(\d+))?(?![\w–-])")
#: The parts of a line of reST that are markup already: inline literals and roles.
_INLINE_LITERAL = re.compile(r"``.+?``|:[\w:-]+:`[^`]*`")


def _link(text: str, number: str) -> str:
    return f":{ROLE}:`{text}{number} <eq-{number}>`"


def prose_line(line: str) -> str:
    """One line of a docstring's running text as reST: each "eq. N" (and "eq. N–M") made into links
    to the labels eq-N (eq-M), and each "|" escaped, since the docstrings write |q| for a norm (in
    reST, |q| would be a substitution)."""

    def replace(match: re.Match) -> str:
        prefix, first, dash, last = match.groups()
        out = _link(prefix, first)
        return out + (f"\\ {dash.strip()}\\ {_link('', last)}" if last else "")

    parts = _INLINE_LITERAL.split(line)
    literals = _INLINE_LITERAL.findall(line)
    linked = [EQUATION.sub(replace, part).replace("|", "\\|") for part in parts]
    return "".join(text + (literals[i] if i < len(literals) else "") for i, text in enumerate(linked))


def link_equations(lines: list[str]) -> list[str]:
    """The docstring's lines as reST (see :func:`prose_line`), except in examples and literal blocks."""
    out, literal_indent = [], None
    for line in lines:
        stripped, indent = line.strip(), len(line) - len(line.lstrip())
        if literal_indent is not None:
            if stripped and indent <= literal_indent:
                literal_indent = None  # the literal block ended
            else:
                out.append(line)
                continue
        if stripped.startswith((">>>", "...")) or stripped.startswith(".. code") or stripped.startswith(".. math"):
            out.append(line)
            if not stripped.startswith((">>>", "...")):
                literal_indent = indent
            continue
        out.append(prose_line(line))
        if stripped.endswith("::"):
            literal_indent = indent
    return out


def on_docstring(app: Sphinx, what: str, name: str, obj, options, lines: list[str]) -> None:
    """autodoc-process-docstring: link the equations the docstring names (after numpydoc has run)."""
    lines[:] = link_equations(lines)


class EquationRole(XRefRole):
    """:article-eq:`eq. 88 <eq-88>`: a link to the equation labelled eq-88, with the text as written."""

    def result_nodes(self, document, env, node, is_ref):
        node["refdomain"] = ""  # resolved by resolve_reference below
        return [node], []


def _equation_target(env, label: str):
    """(docname, anchor) of a chapter's equation label, or None."""
    found = env.get_domain("math").equations.get(label)
    if not found:
        return None
    return found[0], f"equation-{label}"


def _public(name: str):
    """The object ``quatbook.<name>`` when ``name`` is in ``quatbook.__all__`` and is not a module, else None."""
    try:
        package = importlib.import_module("quatbook")
    except ImportError:
        return None
    if name not in getattr(package, "__all__", ()):
        return None
    obj = getattr(package, name, None)
    return None if obj is None or inspect.ismodule(obj) else obj


def defining_names(target: str) -> list[str]:
    """Where ``quatbook.<name>...`` is documented, most likely first: ``quatbook.slerp`` →
    ``quatbook.interpolation.slerp``; ``quatbook.Quaternion.rotate`` → ``quatbook.quaternion.Quaternion.rotate``;
    ``quatbook.I`` (a constant) → ``quatbook.quaternion.I``, the module that binds that very object.
    Empty when the target is not such a name."""
    parts = target.split(".")
    obj = _public(parts[1]) if len(parts) >= 2 and parts[0] == "quatbook" else None
    if obj is None:
        return []
    found = []
    module, qualname = getattr(obj, "__module__", None), getattr(obj, "__qualname__", None)
    if isinstance(module, str) and isinstance(qualname, str) and module.startswith("quatbook."):
        found.append(".".join([module, qualname, *parts[2:]]))
    for name, submodule in sorted(sys.modules.items()):
        if name.startswith("quatbook.") and getattr(submodule, parts[1], None) is obj:
            found.append(".".join([name, *parts[1:]]))
    return [name for name in dict.fromkeys(found) if name != target]


def _documented(env, names: list[str]) -> str | None:
    objects = env.get_domain("py").objects
    return next((name for name in names if name in objects), None)


def summary_of(name: str) -> str:
    """The first sentence of the docstring of ``quatbook.<name>`` (or of its ``#:`` comment, for a
    constant, else its value), as reST: autosummary's own cut stops at the period of "eq. 88"."""
    obj = _public(name)
    doc = inspect.getdoc(obj) if inspect.isclass(obj) or inspect.isroutine(obj) else None
    if doc is None:
        for module_name in defining_names(f"quatbook.{name}"):
            module_name = module_name.rsplit(".", 1)[0]
            try:
                comments = ModuleAnalyzer.for_module(module_name).find_attr_docs()
            except Exception:  # noqa: BLE001 - a module without source: no comment
                continue
            if ("", name) in comments:
                doc = "\n".join(comments[("", name)])
                break
    if doc is None and len(repr(obj)) <= 60:  # a constant with no comment of its own: its value
        return f"``{obj!r}``"
    paragraph = " ".join((doc or "").strip().split("\n\n")[0].split())
    first = _SENTENCE_END.split(paragraph, maxsplit=1)[0]
    return prose_line(first if first.endswith(".") else first + ".") if first else ""


#: The end of a sentence: a period and a space, but not that of "eq.", "e.g.", "i.e." or "et al.".
_SENTENCE_END = re.compile(r"(?<=\.)(?<![Ee]q\.)(?<!e\.g\.)(?<!i\.e\.)(?<!al\.)\s")


def resolve_reference(app: Sphinx, env, node, contnode):
    """missing-reference: equation links, and references by the names readers type (see the module's text)."""
    if node.get("reftype") == ROLE:
        label = node["reftarget"]
        found = _equation_target(env, label)
        if found is None:
            number = label.removeprefix("eq-")
            logger.warning(
                f"a docstring names eq. {number}, but no chapter labels that equation "
                f"(no `$$ … $$ ({label})` in book/*.md): correct the number, or label the equation in its chapter",
                location=node, type="api_reference", subtype="equation",
            )
            return contnode
        docname, anchor = found
        return make_refnode(app.builder, node["refdoc"], docname, anchor, contnode, f"equation {label}")
    if node.get("refdomain") == "py":
        target, module = node["reftarget"], node.get("py:module")
        for name in (target, f"{module}.{target}") if module and not target.startswith("quatbook.") else (target,):
            real = _documented(env, defining_names(name))
            if real:
                return env.get_domain("py").resolve_xref(env, node["refdoc"], app.builder, node["reftype"], real, node, contnode)
    return None


def adopt_nodes(app: Sphinx, doctree: nodes.document) -> None:
    """doctree-read: make every node belong to the page's own document.

    MyST parses an ``{eval-rst}`` block into a document of its own, which shares the page's
    settings, and moves its nodes into the page; they keep pointing at that document, and through
    its settings at the whole build environment. Sphinx drops the environment from the page's
    settings when it saves the page's doctree, but not from that second document: each API page's
    doctree held a copy of the environment, the chapters' outputs included (4.5 MB a page instead of
    some 100 kB), and every build spent seconds loading them (it reads every doctree to number the
    figures)."""
    for node in doctree.findall():
        if getattr(node, "_document", None) not in (None, doctree):
            node.document = doctree


def source_of_property(app: Sphinx, modname: str, fullname: str) -> str | None:
    """viewcode-follow-imported: the module of a property's getter, so that a property's entry gets
    its "[source]" link too (viewcode looks for the ``__module__`` of the property, which has none)."""
    if not modname or not modname.startswith("quatbook"):
        return None
    try:
        obj = importlib.import_module(modname)
    except ImportError:
        return None
    for part in fullname.split("."):
        obj = inspect.getattr_static(obj, part, None)
        if obj is None:
            return None
    getter = obj.fget if isinstance(obj, property) else None
    return getattr(getter, "__module__", None)


def settings(app: Sphinx, config) -> None:
    """config-inited: settings that _config.yml cannot give (a tuple, a set or its string form,
    which Jupyter Book's overrides refuse), then :func:`without_remote_type_links`."""
    config.nitpick_ignore = [tuple(entry) for entry in config.nitpick_ignore]
    # Types in Parameters/Returns: every word that is not an alias (_config.yml) stays plain text.
    config.numpydoc_xref_ignore = "all"
    without_remote_type_links(app, config)


def without_remote_type_links(app: Sphinx, config) -> None:
    """config-inited, before numpydoc's: numpydoc links the words of a parameter's type to Python's
    and NumPy's documentation (``ndarray`` → numpy.ndarray, ``bool`` → python's, through intersphinx).
    The book is built without a network, so there is no inventory to link to: each of those words
    stays plain text, and only the aliases in ``_config.yml`` (the book's own classes) link."""
    from numpydoc.xref import DEFAULT_LINKS

    config.numpydoc_xref_aliases = {**{word: word for word in DEFAULT_LINKS}, **config.numpydoc_xref_aliases}


class PackageNames(Autosummary):
    """{quatbook-names}: an autosummary table of every name in ``quatbook.__all__`` (functions and
    classes; the submodules have their own pages), linked to their entries on the module pages."""

    required_arguments = 0
    optional_arguments = 1  # the package, quatbook by default

    def run(self):
        package_name = self.arguments[0] if self.arguments else "quatbook"
        package = importlib.import_module(package_name)
        names = [name for name in package.__all__ if not inspect.ismodule(getattr(package, name))]
        self.arguments = []
        self.content = StringList([name for name in names], source="quatbook-names")
        return super().run()

    def get_items(self, names):
        """autosummary's rows, with the docstring's first sentence (links and all: see
        :func:`summary_of`). Each links to ``quatbook.<name>``, which :func:`resolve_reference`
        takes to the name's entry on its module's page."""
        return [(display, signature, summary_of(real.rsplit(".", 1)[-1]), real)
                for display, signature, _, real in super().get_items(names)]


def skip_borrowed(app, what, name, obj, skip, options):
    """Leave out a class's members that are another library's functions (the kinds' namespaces hold
    ``math.hypot``, ``numpy.where`` ...): the reference documents the core's own code, and their
    docstrings are written for their own sites. Leave out a member that is a function defined elsewhere
    or under another name too: it is documented there, where its source link is."""
    module = getattr(obj, "__module__", None) or ""
    if what == "class" and callable(obj) and not inspect.isclass(obj) and not module.startswith("quatbook"):
        return True
    if what == "class" and inspect.isfunction(obj) and not obj.__qualname__.endswith("." + name):
        return True  # defined elsewhere, or under another name (cancellation_sign = sign, decide = staticmethod(decide))
    return None


def setup(app: Sphinx) -> dict:
    app.setup_extension("sphinx.ext.autodoc")
    app.setup_extension("sphinx.ext.autosummary")
    app.setup_extension("sphinx.ext.viewcode")
    app.add_role(ROLE, EquationRole(innernodeclass=nodes.inline, warn_dangling=True))
    app.connect("autodoc-process-docstring", on_docstring, priority=600)  # after numpydoc's (500)
    app.connect("missing-reference", resolve_reference)
    app.connect("config-inited", settings, priority=400)  # before numpydoc reads its settings (500)
    app.add_directive("quatbook-names", PackageNames)
    app.connect("viewcode-follow-imported", source_of_property)
    app.connect("doctree-read", adopt_nodes)
    app.connect("autodoc-skip-member", skip_borrowed)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
