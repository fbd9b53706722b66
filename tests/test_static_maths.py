"""The build-time maths (book/_ext/static_maths.py): what it finds in a page, what it puts there.

These run MathJax in Node on small pages (``make install`` installs it); the browser tests check
the built book's pages.
"""

from __future__ import annotations

from pathlib import Path

import pytest

import static_maths

REPO = Path(__file__).resolve().parents[1]

# A page as Sphinx writes it: an inline formula, a numbered display formula (its number is
# outside the TeX), a text/latex cell output, and TeX-looking text in code, which is not maths.
PAGE = """<html><head><title>t</title></head><body>
<p>A rotor <span class="math notranslate nohighlight">\\(q = a &amp; b &lt; c\\)</span> turns.</p>
<div class="math notranslate nohighlight" id="equation-eq-1">
<span class="eqno">(1)<a class="headerlink" href="#equation-eq-1">#</a></span>\\[p' = q p q^{-1}\\]</div>
<div class="output text_latex math notranslate nohighlight">
\\[\\begin{split}\\displaystyle \\left[\\begin{matrix}1 &amp; 0\\end{matrix}\\right]\\end{split}\\]</div>
<pre>print("\\(not maths\\)")</pre>
</body></html>"""

def test_formulas_are_found_in_order_with_their_tex_unescaped():
    assert static_maths.formulas_of(PAGE) == [
        {"tex": "q = a & b < c", "display": False},
        {"tex": "p' = q p q^{-1}", "display": True},
        {"tex": "\\begin{split}\\displaystyle \\left[\\begin{matrix}1 & 0\\end{matrix}\\right]\\end{split}", "display": True},
    ]


def test_each_formula_is_replaced_in_place_and_the_rest_is_left_alone():
    page = static_maths.with_typeset_maths(PAGE, ["<m1/>", "<m2/>", "<m3/>"], "mjx-c { }")
    assert 'nohighlight">A' not in page and "<m1/>" in page and "\\(q" not in page
    assert page.index("<m1/>") < page.index('<span class="eqno">(1)') < page.index("<m2/>") < page.index("<m3/>")
    assert '<pre>print("\\(not maths\\)")</pre>' in page
    assert page.index('<style id="MJX-CHTML-styles">\nmjx-c { }</style>') < page.index("</head>")


@pytest.mark.book
def test_mathjax_typesets_with_mathml_for_screen_readers_and_reports_tex_errors():
    [result] = static_maths.typeset([[{"tex": "q p q^{-1}", "display": False}, {"tex": "\\boldsymbol{v} \\undefinedmacro", "display": True}]])
    good, bad = result["html"]
    assert good.startswith('<mjx-container class="MathJax" jax="CHTML"') and "<mjx-assistive-mml" in good and "<msup>" in good
    assert 'display="true"' in bad and "mjx-merror" in bad
    assert result["errors"] == ["Undefined control sequence \\undefinedmacro in: \\boldsymbol{v} \\undefinedmacro"]
    # The style sheet holds the characters used, and asks for fonts at a URL the caller sets.
    assert "mjx-c.mjx-c1D45E" in result["css"] and static_maths.FONT_URL_PLACEHOLDER in result["css"]


@pytest.mark.book
def test_pages_are_typeset_apart():
    """Each page gets the style sheet of its own characters only."""
    first, second = static_maths.typeset([[{"tex": "q", "display": False}], [{"tex": "\\theta", "display": False}]])
    assert "mjx-c1D45E" in first["css"] and "mjx-c1D45E" not in second["css"]
    assert "mjx-c1D703" in second["css"] and "mjx-c1D703" not in first["css"]


def test_the_book_uses_no_mathjax_in_the_browser():
    config = (REPO / "_config.yml").read_text(encoding="utf-8")
    assert f"html_math_renderer: {static_maths.RENDERER}" in config and "mathjax_path" not in config
