"""The explorables (quatbook.explorables), used as readers use them: with a mouse, a finger and the keyboard.

Each figure runs on a page of its own, as the HTML book runs it (the widget's ``text/html``: the
module on a model in the page, no kernel). A test grabs a handle with Playwright's mouse, with touch
events (Chrome's DevTools protocol, as a phone sends them) or with the keyboard, then reads the
state the figure reached and checks that every number of its readout equals the Python core's at
that state (:meth:`Explorable.describe`), to the readout's last digit. Others check what every reader
needs: a caption, the drawing hidden from screen readers with its state as text, targets of 44 px,
figure text of at least 12 px on a phone, Play's name, no motion when reduced motion is asked for,
a live region that is quiet while playing, and no serious axe violation in light or dark.
"""

from __future__ import annotations

import json
import re
from importlib import resources

import pytest
from browser_support import axe_violations, in_chromium

from quatbook.explorables import (AxisAngleExplorable, ComplexOperations, HalfAngleExplorable, PowersOfI, ProductOrderExplorable,
                                  RotorExplorable, SlerpExplorable, SquadExplorable, GimbalExplorable, SameMotionExplorable,
                                  DoubleCoverExplorable, SlerpOnS3Explorable, SquadOnS3Explorable, FibreExplorable,
                                  TwoPlanesExplorable, SpinExplorable)

pytestmark = pytest.mark.book

EXPLORABLES = {"complex_operations": ComplexOperations, "powers_of_i": PowersOfI, "rotor": RotorExplorable,
               "product_order": ProductOrderExplorable, "half_angle": HalfAngleExplorable, "axis_angle": AxisAngleExplorable,
               "slerp": SlerpExplorable, "squad": SquadExplorable,
               "gimbal": GimbalExplorable, "same_motion": SameMotionExplorable, "double_cover": DoubleCoverExplorable,
               "slerp_on_s3": SlerpOnS3Explorable, "squad_on_s3": SquadOnS3Explorable, "fibre": FibreExplorable,
               "two_planes": TwoPlanesExplorable, "spin": SpinExplorable}
#: The handles of each figure, by the name the page gives them (the start of their aria-label).
HANDLES = {"complex_operations": ["z₁", "z₂"], "powers_of_i": ["z"], "rotor": ["the rotor q", "the point p"],
           "product_order": ["the axis of p", "the axis of q"], "half_angle": ["the axis v̂", "the vector p"], "axis_angle": ["the axis v̂", "the vector p"],
           "slerp": ["the axis of q₁", "the axis of q₂"], "squad": ["the key q₀", "the key q₂", "the key q₄"],
           "gimbal": ["the yaw ring", "the pitch ring", "the roll ring"],
           "same_motion": ["the yaw ring", "the pitch ring", "the yaw ring at pitch 90°"],
           "double_cover": ["the axis v̂", "the point q"], "slerp_on_s3": ["the short way's q", "the long way's q"],
           "squad_on_s3": ["SQUAD's q", "piecewise slerp's q"], "fibre": ["the direction w", "q(τ) on its circle"],
           "two_planes": ["the axis v̂", "the vector p"], "spin": ["the angular velocity ω"]}
PHONE = {"width": 390, "height": 844}
DESKTOP = {"width": 1280, "height": 900}
NUMBER = re.compile(r"[−-]?\d+(?:\.\d+)?")


def _page_html(widgets, theme="light") -> str:
    background, ink = ("#121212", "#e6edf3") if theme == "dark" else ("#ffffff", "#1f2328")
    body = "".join(w.page_html() for w in widgets)
    return (f'<!doctype html><html lang="en" data-theme="{theme}"><head><meta charset="utf-8">'
            f'<meta name="viewport" content="width=device-width, initial-scale=1"><title>Explorables</title>'
            f'<style>body {{ background: {background}; color: {ink}; font-family: sans-serif; margin: 1rem; }}</style>'
            f'</head><body><main><h1>Explorables</h1>{body}<p style="height: 1500px">End.</p></main></body></html>')


@pytest.fixture
def explorable_page(tmp_path):
    """``open(browser, name, viewport, theme, **context)``: a page with one explorable, loaded, with no page errors."""
    def open_page(browser, name, viewport=DESKTOP, theme="light", **context):
        path = tmp_path / f"{name}-{theme}.html"
        path.write_text(_page_html([EXPLORABLES[name]()], theme), encoding="utf-8")
        page = browser.new_page(viewport=viewport, **context)
        page.errors = []
        page.on("pageerror", lambda error: page.errors.append(str(error)))
        page.on("console", lambda message: page.errors.append(message.text) if message.type == "error" else None)
        page.goto(path.as_uri())
        page.wait_for_selector(".qb-explorable figcaption")
        return page
    return open_page


def _state(page) -> dict:
    return json.loads(page.eval_on_selector(".qb-explorable-page", "el => el.dataset.state"))


def _readout(page) -> list[str]:
    return page.eval_on_selector_all(".qb-state .qb-line", "lines => lines.map(l => l.textContent)")


def _assert_readout_is_the_cores(page, name):
    """The page's readout, line by line, is the Python core's at the state the page reached."""
    state = _state(page)
    expected = EXPLORABLES[name](**state).describe()
    shown = _readout(page)
    assert len(shown) == len(expected), (shown, expected)
    for got, want in zip(shown, expected):
        assert NUMBER.sub("#", got) == NUMBER.sub("#", want), (got, want)
        got_numbers = [float(n.replace("−", "-")) for n in NUMBER.findall(got)]
        want_numbers = [float(n.replace("−", "-")) for n in NUMBER.findall(want)]
        # equal to the last printed digit (JavaScript rounds a tie up, Python to even)
        assert all(abs(g - w) <= 1.0001e-3 for g, w in zip(got_numbers, want_numbers)), (got, want)
    assert "NaN" not in " ".join(shown) and "Infinity" not in " ".join(shown)
    return state


def _handle(page, label):
    return page.locator(f'.qb-handle[aria-label^="{label}:"]')


def _centre(locator):
    box = locator.locator(".qb-ring").bounding_box()
    return box["x"] + box["width"] / 2, box["y"] + box["height"] / 2


@pytest.mark.parametrize("name", EXPLORABLES)
def test_each_handle_follows_the_mouse(explorable_page, name):
    def work(browser):
        page = explorable_page(browser, name)
        for label in HANDLES[name]:
            before = _state(page)
            handle = _handle(page, label)
            handle.scroll_into_view_if_needed()
            x, y = _centre(handle)
            page.mouse.move(x, y)
            page.mouse.down()
            page.mouse.move(x - 37, y + 23, steps=5)
            page.mouse.up()
            assert _state(page) != before, f"{name}: dragging {label} changed nothing"
            _assert_readout_is_the_cores(page, name)
        assert page.errors == []
    in_chromium(work)


def _touch_drag(page, x, y, dx, dy):
    """A finger put down at (x, y), moved by (dx, dy) in five steps and lifted, as a phone sends it."""
    cdp = page.context.new_cdp_session(page)
    cdp.send("Input.dispatchTouchEvent", {"type": "touchStart", "touchPoints": [{"x": x, "y": y}]})
    for step in range(1, 6):
        cdp.send("Input.dispatchTouchEvent",
                 {"type": "touchMove", "touchPoints": [{"x": x + dx * step / 5, "y": y + dy * step / 5}]})
    cdp.send("Input.dispatchTouchEvent", {"type": "touchEnd", "touchPoints": []})


@pytest.mark.parametrize("name", EXPLORABLES)
def test_each_handle_follows_a_finger_on_a_phone(explorable_page, name):
    def work(browser):
        page = explorable_page(browser, name, viewport=PHONE, has_touch=True, is_mobile=True)
        for label in HANDLES[name]:
            before = _state(page)
            handle = _handle(page, label)
            handle.scroll_into_view_if_needed()
            x, y = _centre(handle)
            _touch_drag(page, x, y, 30, -20)
            assert _state(page) != before, f"{name}: a finger dragging {label} changed nothing"
            _assert_readout_is_the_cores(page, name)
        # only the handles take the touch: elsewhere on the drawing a finger scrolls the page
        touch = "els => els.map(e => getComputedStyle(e).touchAction)"
        drawings, handles = page.eval_on_selector_all(".qb-plane", touch), page.eval_on_selector_all(".qb-handle", touch)
        assert set(drawings) == {"auto"} and set(handles) == {"none"}, (drawings, handles)
        assert page.errors == []
    in_chromium(work)


@pytest.mark.parametrize("name", EXPLORABLES)
def test_each_handle_moves_with_the_keyboard(explorable_page, name):
    def work(browser):
        page = explorable_page(browser, name)
        for label in HANDLES[name]:
            for _ in range(40):  # Tab until the handle has the focus, as a keyboard user would
                page.keyboard.press("Tab")
                if page.evaluate("document.activeElement.getAttribute('aria-label') || ''").startswith(label + ":"):
                    break
            else:
                pytest.fail(f"{name}: Tab never reached {label}")
            before = _state(page)
            page.keyboard.press("ArrowRight")
            page.keyboard.press("ArrowRight")
            page.keyboard.press("Shift+ArrowUp")
            after = _state(page)
            assert after != before, f"{name}: the arrow keys did not move {label}"
            _assert_readout_is_the_cores(page, name)
            page.keyboard.press("Shift+Tab")
            page.evaluate("document.activeElement.blur()")
        assert page.errors == []
    in_chromium(work)


def test_the_rotor_handle_turns_by_one_degree_and_by_fifteen_with_shift(explorable_page):
    def work(browser):
        page = explorable_page(browser, "rotor")
        _handle(page, "the rotor q").focus()
        page.keyboard.press("ArrowRight")
        assert _state(page)["theta"] == 31
        page.keyboard.press("Shift+ArrowRight")
        assert _state(page)["theta"] == 46
        _assert_readout_is_the_cores(page, "rotor")
    in_chromium(work)


@pytest.mark.parametrize("name, state", [
    ("rotor", {"theta": 0.0}), ("rotor", {"theta": 360.0}), ("rotor", {"theta": 90.0, "p": [0.0, 0.0]}),
    ("complex_operations", {"operation": "quotient", "z2": [0.0, 0.0]}),
    ("complex_operations", {"operation": "product", "z1": [0.0, 0.0], "z2": [0.0, 0.0]}),
    ("complex_operations", {"operation": "product", "z1": [5.0, 5.0], "z2": [5.0, 5.0]}),
    ("powers_of_i", {"n": -8, "z": [0.0, 0.0]}), ("powers_of_i", {"n": 8, "z": [-3.0, 3.0]}),
    ("axis_angle", {"angle": 0.0}), ("axis_angle", {"angle": 360.0}), ("axis_angle", {"angle": 720.0, "p": [0.0, 0.0, 0.0]}),
    ("axis_angle", {"axis": [1e300, 1e300, 0.0], "angle": 90.0}), ("axis_angle", {"axis": [1e-300, 0.0, 0.0], "angle": 180.0}),
    ("axis_angle", {"axis": [0.0, 0.0, -1.0], "p": [0.0, 0.0, 2.0]}),
    ("product_order", {"alpha_p": 0.0, "alpha_q": 360.0}), ("product_order", {"axis_q": [-2.0, 0.0, 0.0]}),
    ("product_order", {"axis_p": [1e300, 1e300, 0.0], "axis_q": [0.0, 1e-300, 0.0], "alpha_p": 90.0, "alpha_q": 90.0}),
    ("slerp", {"t": 0.0}), ("slerp", {"t": 1.0, "way": "long"}), ("slerp", {"angle1": 0.0, "angle2": 0.0}),
    ("slerp", {"axis1": [1.0, 0.0, 0.0], "angle1": 0.0, "axis2": [1.0, 0.0, 0.0], "angle2": 360.0, "t": 0.5, "way": "long"}),
    ("slerp", {"axis2": [1e-300, 0.0, 0.0], "angle2": 180.0, "way": "long", "t": 0.75}),
    ("squad", {"u": 0.0}), ("squad", {"u": 4.0}), ("squad", {"u": 2.0}),
    ("squad", {"keyframes": [[1, 0, 0, 0]] * 5, "u": 1.0}),  # every key the same: no turn at all
    ("squad", {"keyframes": [[1, 0, 0, 0], [-1, 0, 0, 0], [1e-300, 1e-300, 0, 0], [0, 1e300, 0, 0], [0, 0, -1, 0]], "u": 2.5}),
    ("gimbal", {"pitch": 90.0}), ("gimbal", {"pitch": -90.0, "yaw": 180.0, "roll": -180.0}),
    ("gimbal", {"yaw": -180.0, "pitch": 0.0, "roll": 180.0}), ("gimbal", {"yaw": 0.0, "pitch": 0.0, "roll": 0.0}),
    ("same_motion", {"a": 0.0, "pitch": 90.0}), ("same_motion", {"a": 90.0, "pitch": -90.0}),
    ("double_cover", {"theta": 0.0}), ("double_cover", {"theta": 360.0}), ("double_cover", {"theta": 359.0}),
    ("double_cover", {"theta": 720.0}), ("double_cover", {"axis": [1e-300, 0.0, 0.0], "theta": 540.0}),
    ("slerp_on_s3", {"t": 0.0}), ("slerp_on_s3", {"t": 1.0, "way": "long"}), ("squad_on_s3", {"u": 0.0}), ("squad_on_s3", {"u": 4.0}),
    ("fibre", {"chi": 0.0, "tau": 0.0}), ("fibre", {"chi": 180.0, "tau": 720.0}), ("fibre", {"chi": 0.0, "tau": 360.0}),
    ("fibre", {"chi": 90.0, "xi": 360.0, "tau": 180.0}),
    ("half_angle", {"alpha": 0.0}), ("half_angle", {"alpha": 180.0}), ("half_angle", {"alpha": 360.0}),
    ("half_angle", {"alpha": 90.0, "p": [1.0, 0.0, 1.0]}), ("half_angle", {"alpha": 90.0, "p": [0.0, 0.0, 0.0]}),
    ("half_angle", {"axis": [1e-300, 0.0, 1e-300], "alpha": 30.0}),
    ("spin", {"omega": [0.0, 0.0, 0.0]}), ("spin", {"t": 0.0}), ("spin", {"t": 10.0}), ("spin", {"t": 10.0, "dt": 0.5, "omega": [0.0, 0.0, 2.5]}),
    ("spin", {"t": 10.0, "dt": 0.05, "omega": [-1.5, 2.0, 0.0]}), ("spin", {"omega": [0.0, 0.0, 0.0], "t": 10.0, "dt": 0.5}),
])
def test_the_extremes_read_out_numbers_not_nan(tmp_path, name, state):
    def work(browser):
        path = tmp_path / "extreme.html"
        path.write_text(_page_html([EXPLORABLES[name](**state)]), encoding="utf-8")
        page = browser.new_page()
        errors = []
        page.on("pageerror", lambda error: errors.append(str(error)))
        page.goto(path.as_uri())
        page.wait_for_selector(".qb-explorable figcaption")
        _assert_readout_is_the_cores(page, name)
        text = page.inner_text(".qb-explorable")
        assert "NaN" not in text and "undefined" not in text and errors == []
    in_chromium(work)


def test_a_typed_value_moves_the_point_and_bad_input_loses_nothing(explorable_page):
    def work(browser):
        page = explorable_page(browser, "complex_operations")
        real = page.locator(".qb-complex").first.locator("input").first
        real.fill("-2.5")
        real.press("Enter")
        assert _state(page)["z1"] == [-2.5, 1]
        real.fill("")
        real.press("Enter")
        assert _state(page)["z1"] == [-2.5, 1] and real.input_value() == "-2.5"
        real.fill("99")
        real.press("Enter")
        assert _state(page)["z1"] == [5, 1]  # kept inside the picture
        _assert_readout_is_the_cores(page, "complex_operations")
    in_chromium(work)


@pytest.mark.parametrize("name", EXPLORABLES)
def test_each_figure_is_described_for_every_reader(explorable_page, name):
    """A caption; the drawing hidden from screen readers; every control pointing to the state as text;
    targets of at least 44 px and figure text of at least 12 px on a phone."""
    def work(browser):
        page = explorable_page(browser, name, viewport=PHONE)
        facts = page.evaluate("""() => {
          const figure = document.querySelector('figure.qb-explorable');
          const state = figure.querySelector('.qb-state');
          const controls = [...figure.querySelectorAll('input, button, [tabindex="0"]')].filter(c => !c.hidden);
          const shown = (e) => { for (; e && e !== figure; e = e.parentElement) if (getComputedStyle(e).display === 'none') return false; return true; };
          return {
            caption: figure.querySelector('figcaption').textContent.trim(),
            // every part of the drawing but its handles (and a 3D scene's view, which turns) is hidden from screen readers
            hidden: [...figure.querySelectorAll('svg')].every(svg => [...svg.children].every(part =>
                      part.getAttribute('aria-hidden') === 'true' || part.querySelector('.qb-handle') || part.matches('.qb-view')
                      || part.childElementCount === 0)),  // an empty layer (a scene with no handles) says nothing
            handlesOnly: [...figure.querySelectorAll('svg .qb-handle')].every(h => [...h.children].every(
                                                                           c => c.getAttribute('aria-hidden') === 'true')),
            focusableInHidden: figure.querySelectorAll('[aria-hidden="true"] [tabindex], [aria-hidden="true"] input').length,
            described: controls.every(c => c.getAttribute('aria-describedby') === state.id || c.closest('[role=group]')),
            targets: [...figure.querySelectorAll('.qb-target')].map(t => t.getBoundingClientRect().width),
            controls: controls.filter(c => c.localName !== 'g').map(c => c.getBoundingClientRect().height),
            // (checkVisibility() says true for SVG text inside a group that is display: none)
            text: [...figure.querySelectorAll('svg text')].filter(t => t.textContent && shown(t))
                    .map(t => t.getBoundingClientRect().height),
            live: figure.querySelector('[aria-live]').getAttribute('aria-live'),
          };
        }""")
        assert len(facts["caption"]) > 40 and facts["hidden"] and facts["handlesOnly"], facts
        assert facts["focusableInHidden"] == 0, facts
        assert facts["described"] and facts["live"] == "polite", facts
        assert min(facts["targets"]) >= 44, facts["targets"]
        assert min(facts["controls"]) >= 24, facts["controls"]
        # a text box's height is about 1.2 times its font size: 12 px type is a box of 14 px or more
        assert min(facts["text"]) >= 14, facts["text"]
    in_chromium(work)


def test_play_names_its_state_is_quiet_while_playing_and_keeps_time(explorable_page):
    def work(browser):
        page = explorable_page(browser, "rotor")
        play = page.locator(".qb-play")
        assert play.get_attribute("aria-label").startswith("Play")
        page.wait_for_timeout(700)
        spoken = page.inner_text(".qb-live")
        start = _state(page)["theta"]
        # the page's own clock at each press of Play: how long it really played, however loaded the machine
        page.evaluate("window.qbPresses = []; document.querySelector('.qb-play')"
                      ".addEventListener('click', () => qbPresses.push(performance.now()), true)")
        play.click()
        assert play.get_attribute("aria-label").startswith("Pause") and play.inner_text() == "Pause"
        page.wait_for_timeout(1500)
        assert page.inner_text(".qb-live") == spoken, "the live region spoke while playing"
        play.click()
        turned = (_state(page)["theta"] - start) % 360
        seconds = page.evaluate("(qbPresses[1] - qbPresses[0]) / 1000")
        # by elapsed time, not frames: 60°/s for the time it played, less the wait for its first frame
        # (up to a quarter of a second on a loaded machine; counting frames lost a third there)
        assert 60 * (seconds - 0.25) <= turned <= 60 * seconds + 1, f"θ moved {turned}° in {seconds:.2f} s at 60°/s"
        assert play.get_attribute("aria-label").startswith("Play")
        page.wait_for_timeout(700)
        assert page.inner_text(".qb-live") != spoken and "θ" in page.inner_text(".qb-live") or "degrees" in page.inner_text(".qb-live")
        _assert_readout_is_the_cores(page, "rotor")
    in_chromium(work)


#: The figures that offer Play (the others have nothing to run through: a product, the gimbal's three angles).
PLAYING = [name for name in EXPLORABLES
           if "playControl(" in (resources.files("quatbook.explorables") / f"{name}.js").read_text(encoding="utf-8")]


@pytest.mark.parametrize("name", PLAYING)
def test_every_play_names_its_state_moves_and_is_quiet_while_playing(explorable_page, name):
    def work(browser):
        page = explorable_page(browser, name)
        play = page.locator(".qb-play")
        assert play.get_attribute("aria-label").startswith("Play")
        page.wait_for_timeout(700)
        spoken, start = page.inner_text(".qb-live"), _state(page)
        play.click()
        assert play.get_attribute("aria-label").startswith("Pause") and play.inner_text() == "Pause"
        page.wait_for_timeout(1200)
        assert page.inner_text(".qb-live") == spoken, "the live region spoke while playing"
        play.click()
        assert play.get_attribute("aria-label").startswith("Play") and _state(page) != start
        _assert_readout_is_the_cores(page, name)
    in_chromium(work)


@pytest.mark.parametrize("name", PLAYING)
def test_reduced_motion_offers_no_play_and_nothing_moves(explorable_page, name):
    def work(browser):
        page = explorable_page(browser, name, reduced_motion="reduce")
        assert page.locator(".qb-play").count() == 1 and not page.locator(".qb-play").is_visible()
        start = _state(page)
        page.wait_for_timeout(1000)
        assert _state(page) == start
    in_chromium(work)


def test_the_figures_without_play_are_the_ones_with_nothing_to_run_through():
    assert set(EXPLORABLES) - set(PLAYING) == {"complex_operations", "powers_of_i", "product_order", "gimbal"}


@pytest.mark.parametrize("theme", ["light", "dark"])
@pytest.mark.parametrize("viewport", [DESKTOP, PHONE], ids=["1280", "390"])
def test_no_serious_accessibility_violations(tmp_path, theme, viewport):
    def work(browser):
        path = tmp_path / f"all-{theme}.html"
        path.write_text(_page_html([cls() for cls in EXPLORABLES.values()], theme), encoding="utf-8")
        page = browser.new_page(viewport=viewport, color_scheme=theme)
        page.goto(path.as_uri())
        page.wait_for_selector(".qb-explorable figcaption")
        assert page.locator("figure.qb-explorable").count() == len(EXPLORABLES)  # one page holds them all
        assert axe_violations(page) == []
    in_chromium(work)


def test_the_figure_follows_the_books_mode_when_the_reader_switches_it(explorable_page):
    def work(browser):
        page = explorable_page(browser, "rotor")
        ink = "() => getComputedStyle(document.querySelector('.qb-tone-green line')).stroke"
        light = page.evaluate(ink)
        page.evaluate("document.documentElement.dataset.theme = 'dark'")
        dark = page.evaluate(ink)
        assert light != dark and dark == "rgb(63, 207, 164)", (light, dark)
    in_chromium(work)


def test_a_scene_turns_with_the_mouse_and_the_keyboard_and_comes_back_with_reset(explorable_page):
    """The view turns (the drawing changes, the state and readout do not), and Reset view brings it back."""
    def work(browser):
        page = explorable_page(browser, "axis_angle")
        view = page.locator(".qb-view")
        arrow = "() => document.querySelector('.qb-tone-green line').getAttribute('x2')"
        start, state, readout = page.evaluate(arrow), _state(page), _readout(page)
        name = view.get_attribute("aria-label")
        box = view.bounding_box()
        page.mouse.move(box["x"] + 30, box["y"] + box["height"] - 30)  # the background, away from the handles
        page.mouse.down()
        page.mouse.move(box["x"] + 90, box["y"] + box["height"] - 50, steps=4)
        page.mouse.up()
        assert page.evaluate(arrow) != start and _state(page) == state and _readout(page) == readout
        page.locator(".qb-reset").click()
        assert page.evaluate(arrow) == start
        view.focus()
        page.keyboard.press("ArrowLeft")
        assert page.evaluate(arrow) != start and view.get_attribute("aria-label") != name
        assert "azimuth −45°" in view.get_attribute("aria-label")
        page.keyboard.press("ArrowRight")
        assert page.evaluate(arrow) == start and _state(page) == state
    in_chromium(work)


def _open_state(browser, tmp_path, cls, **state):
    path = tmp_path / f"{cls.figure}-state.html"
    path.write_text(_page_html([cls(**state)]), encoding="utf-8")
    page = browser.new_page()
    page.goto(path.as_uri())
    page.wait_for_selector(".qb-explorable figcaption")
    return page


def test_the_rotor_turns_round_from_0_to_359_degrees_as_its_slider_does(tmp_path):
    def work(browser):
        page = _open_state(browser, tmp_path, RotorExplorable, theta=0.0)
        _handle(page, "the rotor q").focus()
        page.keyboard.press("ArrowLeft")
        assert _state(page)["theta"] == 359
        page.keyboard.press("Shift+ArrowRight")
        assert _state(page)["theta"] == 14  # 359° + 15°, once round
        _assert_readout_is_the_cores(page, "rotor")
    in_chromium(work)


@pytest.mark.parametrize("angle, note", [(720.0, "two full turns bring q itself back"), (0.0, "θ = 0°: q = [1, 0]"),
                                         (360.0, "yet q = [−1, 0]")])
def test_the_axis_angle_notes_name_the_turn_reached(tmp_path, angle, note):
    def work(browser):
        page = _open_state(browser, tmp_path, AxisAngleExplorable, angle=angle)
        assert note in page.inner_text(".qb-notes")
    in_chromium(work)


#: The figures with two scenes side by side (one camera for both).
PAIRED = [name for name in EXPLORABLES
          if (resources.files("quatbook.explorables") / f"{name}.js").read_text(encoding="utf-8").count("sceneView(frame") == 2]


def test_the_paired_figures_are_the_ones_with_two_views():
    assert set(PAIRED) == {"half_angle", "same_motion", "double_cover", "slerp_on_s3", "squad_on_s3", "fibre", "spin"}


@pytest.mark.parametrize("name", PAIRED)
def test_paired_scenes_share_one_camera(explorable_page, name):
    """Turning either of a figure's two scenes turns both, by the same angles; Reset turns both back."""
    def work(browser):
        page = explorable_page(browser, name)
        views = page.locator(".qb-view")
        assert views.count() == 2
        names = lambda: [views.nth(n).get_attribute("aria-label").split("; ", 1)[1] for n in range(2)]  # noqa: E731
        axes = "() => [...document.querySelectorAll('.qb-axis3')].map(l => l.getAttribute('x2'))"  # 3 axes a scene
        start = page.evaluate(axes)
        views.nth(1).focus()
        page.keyboard.press("Shift+ArrowLeft")
        assert names()[0] == names()[1] and "azimuth −35°" in names()[0], names()
        turned = page.evaluate(axes)
        assert turned[:3] != start[:3] and turned[3:] != start[3:]  # both scenes turned
        box = views.nth(0).bounding_box()
        page.mouse.move(box["x"] + 12, box["y"] + box["height"] - 12)
        page.mouse.down()
        page.mouse.move(box["x"] + 62, box["y"] + box["height"] - 32, steps=4)
        page.mouse.up()
        assert names()[0] == names()[1] and names()[0] != "azimuth −35°, elevation 20°"
        page.locator(".qb-reset").click()
        assert page.evaluate(axes) == start and "azimuth −50°, elevation 20°" in names()[1]
    in_chromium(work)


@pytest.mark.parametrize("alpha, note", [(45.0, "qp has left the circle"), (90.0, "half-way round, 180°"),
                                         (180.0, "q = −1, so qp = −p is pure again"), (0.0, "both products give p back")])
def test_the_half_angle_notes_name_the_state_reached(tmp_path, alpha, note):
    def work(browser):
        page = _open_state(browser, tmp_path, HalfAngleExplorable, alpha=alpha)
        assert note in page.inner_text(".qb-notes")
        _assert_readout_is_the_cores(page, "half_angle")
    in_chromium(work)


@pytest.mark.parametrize("state, note", [({}, "vector parts that differ by 2 a × b, of length 1.225"),
                                         ({}, "The axes are perpendicular"),
                                         ({"axis_q": [-1.0, 0.0, 0.0]}, "The axes are parallel (or opposite)"),
                                         ({"alpha_q": 180.0}, "q is real")])
def test_the_product_order_notes_name_the_state_reached(tmp_path, state, note):
    def work(browser):
        page = _open_state(browser, tmp_path, ProductOrderExplorable, **state)
        assert note in page.inner_text(".qb-notes")
        _assert_readout_is_the_cores(page, "product_order")
    in_chromium(work)


def test_the_product_order_bars_are_the_components_read_out(explorable_page):
    """The bars' heights are pq's and qp's components (the readout's numbers), at the start and after a drag."""
    def work(browser):
        page = explorable_page(browser, "product_order")
        heights = """() => [...document.querySelectorAll('.qb-bars rect.qb-bar')].map(r => {
            const zero = Number(document.querySelector('.qb-bar-zero').getAttribute('y1'));
            const y = Number(r.getAttribute('y')), h = Number(r.getAttribute('height'));
            return (y < zero - 1e-9 ? h : -h) / 2.3; })"""
        for _ in range(2):
            state = _state(page)
            widget = ProductOrderExplorable(**state)
            p, q = (widget.describe()[n].split("= ")[-1] for n in (2, 3))
            expected = [float(c.replace("−", "-")) for c in (p + q).replace("][", ", ").strip("[]").split(", ")]
            assert page.evaluate(heights) == pytest.approx(expected, abs=2e-3)
            _handle(page, "the axis of q").focus()
            page.keyboard.press("Shift+ArrowUp")
    in_chromium(work)


@pytest.mark.parametrize("state, note", [({}, "q₁·q₂ < 0: slerp takes −q₂, the same orientation, the short way: 90°"),
                                         ({"way": "long"}, "the long way round, 270° instead of 90°"),
                                         ({"way": "long", "t": 0.3}, "nlerp is behind slerp by"),
                                         ({"angle2": 90.0}, "q₁·q₂ ≥ 0: the arc to q₂ is already the short one"),
                                         ({}, "it has left the unit sphere")])
def test_the_slerp_notes_name_the_state_reached(tmp_path, state, note):
    def work(browser):
        page = _open_state(browser, tmp_path, SlerpExplorable, **state)
        assert note in page.inner_text(".qb-notes")
        _assert_readout_is_the_cores(page, "slerp")
    in_chromium(work)


def test_the_slerp_plot_follows_t_and_its_way(explorable_page):
    """The cursor of the plot beside the path moves with t (slider keys, as a keyboard user moves it), and the
    way buttons change the path and the readout, which stays the core's."""
    def work(browser):
        page = explorable_page(browser, "slerp")
        cursor = "() => Number(document.querySelector('.qb-cursor').getAttribute('x1'))"
        trail = "() => document.querySelector('.qb-tone-grey.qb-dashed').getAttribute('d')"
        start, path = page.evaluate(cursor), page.evaluate(trail)
        t = page.locator(".qb-range", has=page.locator(".qb-range-label", has_text="t")).locator("input").last
        t.focus()
        page.keyboard.press("PageUp")  # a tenth of the range
        assert _state(page)["t"] > 0.25 and page.evaluate(cursor) > start
        _assert_readout_is_the_cores(page, "slerp")
        page.get_by_role("button", name="eq. 98 as written").click()
        assert _state(page)["way"] == "long" and page.evaluate(trail) != path
        assert page.get_by_role("button", name="eq. 98 as written").get_attribute("aria-pressed") == "true"
        _assert_readout_is_the_cores(page, "slerp")
    in_chromium(work)


@pytest.mark.parametrize("u, note", [(2.0, "u = 2: both curves pass through the key q₂"), (2.0, "Piecewise slerp's |ω| jumps here"),
                                     (1.5, "SQUAD bends through the keys with no jump in |ω|"), (0.0, "the key q₀")])
def test_the_squad_notes_name_the_state_reached(tmp_path, u, note):
    def work(browser):
        page = _open_state(browser, tmp_path, SquadExplorable, u=u)
        assert note in page.inner_text(".qb-notes")
        _assert_readout_is_the_cores(page, "squad")
    in_chromium(work)


def test_the_squad_speed_plot_follows_u_and_the_keys(explorable_page):
    """The |ω| plot is linked to the path: its cursor moves with u, and its curves change when a key is dragged."""
    def work(browser):
        page = explorable_page(browser, "squad")
        cursor = "() => Number(document.querySelector('.qb-cursor').getAttribute('x1'))"
        curve = "() => document.querySelector('.qb-chart path.qb-tone-green').getAttribute('d')"
        start, speeds = page.evaluate(cursor), page.evaluate(curve)
        page.locator(".qb-range input").focus()
        page.keyboard.press("End")  # the last key
        assert _state(page)["u"] == 4 and page.evaluate(cursor) > start
        _assert_readout_is_the_cores(page, "squad")
        _handle(page, "the key q₂").focus()
        page.keyboard.press("Shift+ArrowLeft")
        assert page.evaluate(curve) != speeds
        _assert_readout_is_the_cores(page, "squad")
    in_chromium(work)


@pytest.mark.parametrize("state, note", [({"pitch": 90.0}, "pitch = 90°: gimbal lock. The roll axis is the yaw axis reversed"),
                                         ({"pitch": -90.0}, "only ψ + φ counts"), ({"pitch": 90.0}, "No angle turns the object about the lost direction"),
                                         ({"pitch": 80.0}, "The roll axis is 10° from the line of the yaw axis"),
                                         ({}, "Three independent axes")])
def test_the_gimbal_notes_name_the_state_reached(tmp_path, state, note):
    def work(browser):
        page = _open_state(browser, tmp_path, GimbalExplorable, **state)
        assert note in page.inner_text(".qb-notes")
        _assert_readout_is_the_cores(page, "gimbal")
    in_chromium(work)


def test_turning_the_pitch_ring_to_the_lock_shows_the_lost_direction(explorable_page):
    """With the keyboard only: Tab to the pitch ring, Shift+arrows until it stops at 90°; the lost direction appears."""
    def work(browser):
        page = explorable_page(browser, "gimbal")
        lost = "() => getComputedStyle(document.querySelector('.qb-tone-purple.qb-dashed, .qb-tone-purple line.qb-dashed')" \
               ".closest('g')).display"
        assert page.evaluate(lost) == "none"
        _handle(page, "the pitch ring").focus()
        for _ in range(5):
            page.keyboard.press("Shift+ArrowUp")
        assert _state(page)["pitch"] == 90, _state(page)
        assert page.evaluate(lost) != "none" and "gimbal lock" in page.inner_text(".qb-notes")
        _assert_readout_is_the_cores(page, "gimbal")
    in_chromium(work)


def test_at_the_lock_moving_yaw_and_roll_together_moves_nothing(explorable_page):
    def work(browser):
        page = explorable_page(browser, "same_motion")
        locked = lambda: _readout(page)[2]  # noqa: E731
        free = lambda: _readout(page)[1]  # noqa: E731
        before = (locked(), free())
        _handle(page, "the yaw ring at pitch 90°").focus()
        page.keyboard.press("Shift+ArrowRight")
        assert _state(page)["a"] == 45 and locked() == before[0] and free() != before[1]
        _assert_readout_is_the_cores(page, "same_motion")
    in_chromium(work)


@pytest.mark.parametrize("name, state, note", [
    ("double_cover", {"theta": 360.0}, "q = −1, the pole: its image is at infinity"),
    ("double_cover", {"theta": 180.0}, "a half turn"), ("double_cover", {"theta": 720.0}, "two turns for one loop"),
    ("fibre", {"chi": 0.0}, "the z axis, out to infinity"), ("fibre", {"chi": 180.0}, "the unit circle of that plane"),
    ("slerp_on_s3", {"t": 1.0}, "antipodes of S³"), ("squad_on_s3", {"u": 2.0}, "piecewise slerp turns a corner here"),
])
def test_the_3_sphere_notes_name_the_state_reached(tmp_path, name, state, note):
    def work(browser):
        page = _open_state(browser, tmp_path, EXPLORABLES[name], **state)
        assert note in page.inner_text(".qb-notes")
        _assert_readout_is_the_cores(page, name)
    in_chromium(work)


@pytest.mark.parametrize("state, note", [
    ({}, "the two turns cancel, α − α = 0"), ({"alpha": 90.0}, "q = v̂ is pure"),
    ({"alpha": 180.0}, "q = −1, so qp = pq⁻¹ = −p"), ({"alpha": 0.0}, "none of the three maps moves anything"),
    ({"p": [0.3, 0.2, 1.0]}, "p lies along v̂"),
])
def test_the_two_planes_notes_name_the_state_reached(tmp_path, state, note):
    def work(browser):
        page = _open_state(browser, tmp_path, TwoPlanesExplorable, **state)
        assert note in page.inner_text(".qb-notes")
        _assert_readout_is_the_cores(page, "two_planes")
    in_chromium(work)


def test_turning_q_turns_the_planes_by_alpha_and_the_sandwich_by_two_alpha(explorable_page):
    """With the keyboard: the slider's arrow key adds 1° to α; the page's measured turns follow, and the
    sandwich's turn of the plane of 1 and v̂ stays 0 at every α tried."""
    def work(browser):
        page = explorable_page(browser, "two_planes")
        slider = page.get_by_role("slider")
        for _ in range(3):
            slider.press("PageUp")
            alpha = _state(page)["alpha"]
            lines = _readout(page)
            left, right, sandwich = ([float(v.replace("−", "-")) for v in re.findall(r"([+−]?\d+\.\d)°", line)]
                                     for line in lines[2:5])
            assert left == pytest.approx([alpha, alpha], abs=0.05)
            assert right == pytest.approx([-alpha, alpha], abs=0.05)
            assert sandwich == pytest.approx([0, ((2 * alpha + 180) % 360) - 180], abs=0.05)
        _assert_readout_is_the_cores(page, "two_planes")
    in_chromium(work)


def test_dragging_q_in_the_projection_turns_the_object(explorable_page):
    """The linked views, the reverse way: move q in the projected S³ and the object (its box) turns to it."""
    def work(browser):
        page = explorable_page(browser, "double_cover")
        box = "() => [...document.querySelectorAll('.qb-solid polygon')].map(p => p.getAttribute('points')).join(' ')"
        before, state = page.evaluate(box), _state(page)
        _handle(page, "the point q").focus()
        page.keyboard.press("Shift+ArrowRight")
        after = _state(page)
        assert after["axis"] != state["axis"] and page.evaluate(box) != before
        _assert_readout_is_the_cores(page, "double_cover")
    in_chromium(work)


@pytest.mark.parametrize("state, note", [
    ({"omega": [0.0, 0.0, 0.0]}, "ω = 0: nothing turns. q stays 1, and every method is exact"),
    ({}, "each step multiplies |q| by √(1 + (|ω| dt/2)²) = 1.0515, so after n = 12 steps |qₙ| = 1.0515¹² = 1.827"),
    ({}, "Euler's fall behind"),
    ({"t": 0.0}, "t = 0: every method starts at q₀ = 1"),
    ({"t": 8.0, "dt": 0.5, "omega": [0.0, 0.0, 2.4]}, "|ω| dt = 1.20 rad per step: the step is too coarse"),
])
def test_the_spin_notes_name_the_state_reached(tmp_path, state, note):
    def work(browser):
        page = _open_state(browser, tmp_path, SpinExplorable, **state)
        assert note in page.inner_text(".qb-notes")
        _assert_readout_is_the_cores(page, "spin")
    in_chromium(work)


def test_scrubbing_t_euler_drifts_more_and_more_while_rk4_stays_below_it(explorable_page):
    """With the keyboard: Page Up on the t slider moves t on by a tenth of its range; Euler's |qₙ| − 1 in the
    readout grows at every press (each step multiplies |q| by √(1 + (|ω| dt/2)²)), and RK4's stays below it."""
    def work(browser):
        page = explorable_page(browser, "spin")
        slider = page.get_by_role("slider")
        slider.press("Home")
        assert _state(page)["t"] == 0
        drift = lambda name: float(next(line for line in _readout(page) if line.startswith(name + ":"))  # noqa: E731
                                   .rsplit("= ", 1)[1].replace("−", "-"))
        euler = [drift("Euler")]
        for _ in range(10):
            slider.press("PageUp")
            euler.append(drift("Euler"))
            assert abs(drift("RK4")) < euler[-1], _readout(page)
            _assert_readout_is_the_cores(page, "spin")
        assert _state(page)["t"] == 10
        assert euler[0] == 0 and all(b > a for a, b in zip(euler, euler[1:])), euler
    in_chromium(work)


def test_the_spin_step_buttons_set_dt_and_a_finer_step_errs_less(explorable_page):
    """The dt buttons (a group, one pressed) set the step; at a finer step Euler's error and drift at the same t are smaller."""
    def work(browser):
        page = explorable_page(browser, "spin")
        euler = lambda: [float(n.replace("−", "-")) for n in re.findall(r"off by ([−\d.]+)°, \|qₙ\| − 1 = ([−\d.]+)",  # noqa: E731
                                                                        _readout(page)[3])[0]]
        coarse = euler()
        page.get_by_role("button", name="dt = 0.05 s").click()
        assert _state(page)["dt"] == 0.05
        assert page.get_by_role("button", name="dt = 0.05 s").get_attribute("aria-pressed") == "true"
        assert page.get_by_role("button", name="dt = 0.5 s").get_attribute("aria-pressed") == "false"
        fine = euler()
        assert fine[0] < coarse[0] and fine[1] < coarse[1], (coarse, fine)
        _assert_readout_is_the_cores(page, "spin")
    in_chromium(work)
