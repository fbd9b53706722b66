"""The posters of the explorable figures (book/_ext/figure_posters.py): where they go, how they are named.

The browser tests check the built book: every figure shows its poster until it is drawn, on a
desktop and a phone, light and dark, and a 3D figure prints it.
"""

from __future__ import annotations

import figure_posters  # book/_ext, on pytest's pythonpath

from quatbook.plots.explorable import pack_spec


def _figure(figure_id: str, data: dict) -> str:
    return (f'<figure class="quatbook-explorable" id="{figure_id}-box"><div class="quatbook-controls"></div>'
            f'<div id="{figure_id}" class="quatbook-plotly" data-quatbook-bundle="gl3d" style="height:450px"></div>'
            f'<div class="quatbook-readouts"></div><script type="text/plain" class="quatbook-spec" data-encoding="zlib base64">{pack_spec(data)}</script>'
            f'<script>quatbookExplorable(document.getElementById("{figure_id}"));</script></figure>')


PAGE = "<p>text</p>" + _figure("fig-a", {"steps": 1}) + "<p>more</p>" + _figure("fig-b", {"steps": 2})


def test_each_figure_gets_light_and_dark_posters_for_a_desktop_and_a_phone_inside_its_plot_box():
    page = figure_posters.with_posters(PAGE, "../_images/posters")
    for figure_id in ("fig-a", "fig-b"):
        box = page.index(f'<div id="{figure_id}" class="quatbook-plotly"')
        end = page.index("</div>", box)
        inside = page[box:end]
        assert inside.count("<img ") == 4 and inside.count('alt=""') == 4, inside
        for screen in ("wide", "narrow"):
            for mode in ("light", "dark"):
                assert f'class="quatbook-poster quatbook-poster-{mode} quatbook-poster-{screen}" src="../_images/posters/' in inside
        assert inside.count('loading="lazy"') == 3  # all but the wide light one, which also prints
    assert page.startswith("<p>text</p>") and page.endswith("</figure>")


def test_posters_are_added_once():
    once = figure_posters.with_posters(PAGE, "p")
    assert figure_posters.with_posters(once, "p") == once
    assert figure_posters.figures_of(once) == [] and len(figure_posters.figures_of(PAGE)) == 2


def test_a_poster_is_named_by_the_figure_and_mode_not_by_its_random_id():
    same, other = _figure("id-1", {"steps": 1}), _figure("id-2", {"steps": 1})
    name = figure_posters.poster_name
    assert name(same, "wide", "light") == name(other, "wide", "light")
    assert len({name(same, screen, mode) for screen in ("wide", "narrow") for mode in ("light", "dark")}) == 4
    assert name(same, "wide", "light") != name(_figure("id-1", {"steps": 2}), "wide", "light")
