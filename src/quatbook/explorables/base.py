"""One explorable for the notebook and the HTML book: an anywidget whose page computes with the core.

An :class:`Explorable` is an `anywidget <https://anywidget.dev>`_ widget. Its state lives in traits
(``widget.z1``, ``widget.theta`` …), which a notebook cell can read or set, and its drawing is an ES
module (:func:`quatbook.explorables.javascript.explorable_module`): the core's formulas compiled
to JavaScript, the shared runtime and the figure's own file. A cell that shows it offers two things:

* the widget itself, which JupyterLab, Notebook 7, VS Code and Colab run, synced with the kernel;
* ``text/html``: the same module, started on a small model in the page from the widget's state, so
  that the HTML book (built with no kernel at reading time) shows the very same figure, live.

Each subclass names its file (``figure``) and gives :meth:`Explorable.describe`, the readout that
the page shows, computed here by the Python core: the browser tests compare the two.
"""

from __future__ import annotations

import html
import inspect
import itertools
import json
import math
from typing import ClassVar

import anywidget
import traitlets

from ..plots import scene
from .javascript import explorable_module

_page_ids = itertools.count()


class Explorable(anywidget.AnyWidget):
    """An explorable figure: traits for its state, an ES module for its drawing (see the module's text)."""

    #: The figure's JavaScript file beside this module, without ``.js``.
    figure: ClassVar[str] = ""
    #: Files that this figure shares with others, put before its own (``("gimbal_rings",)``).
    parts: ClassVar[tuple[str, ...]] = ()
    #: The largest |a| and |b| that the picture shows (a point set from Python must lie inside it).
    limit: ClassVar[float] = 3.0

    #: What help() and the API page show (a figure's own class lists its state by name, below).
    __signature__ = inspect.Signature([inspect.Parameter("state", inspect.Parameter.VAR_KEYWORD)])

    def __init__(self, **state):
        """Any trait by name sets where the figure starts, e.g. ``RotorExplorable(theta=90)``."""
        super().__init__(**state)

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        if "figure" in cls.__dict__:  # not in the subclasses that traitlets' add_traits makes
            cls._esm = explorable_module(cls.figure, cls.constants(), cls.parts)
            # the signature a reader sees (help(), the API page): the figure's state, by name
            cls.__signature__ = inspect.Signature([
                inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=trait.default())
                for name, trait in cls.__dict__.items() if isinstance(trait, traitlets.TraitType)])

    @classmethod
    def constants(cls) -> dict:
        """Numbers the figure's JavaScript needs, written into its module from here (one place for each)."""
        return {"LIMIT": cls.limit}

    @property
    def state(self) -> dict:
        """The figure's state: every synced trait that is not the widget's own machinery."""
        own = set(anywidget.AnyWidget.class_trait_names())
        return {name: getattr(self, name) for name in self.trait_names(sync=lambda v: v)
                if name not in own and not name.startswith("_")}

    def __repr__(self) -> str:
        return f"{type(self).__name__}({', '.join(f'{k}={v!r}' for k, v in self.state.items())})"

    def describe(self) -> list[str]:
        """The readout's lines at this state, computed by the Python core."""
        raise NotImplementedError(f"{type(self).__name__} must say what its figure reads out")

    def page_html(self) -> str:
        """The figure for a page with no kernel: a host element and the module, started on the state.

        The module runs as a classic script, inside a function of its own (so that two figures on a page
        keep their names apart), while the page is being read: the figure is drawn where it stands before
        the page is first shown, and nothing below it moves when it appears.
        """
        host = f"qb-explorable-{next(_page_ids)}"
        state = json.dumps(self.state, allow_nan=False).replace("</", "<\\/")
        module = self._esm.replace("</script", "<\\/script")
        script = module.replace("export function pageModel", "function pageModel").replace("export default { render };", "")
        return (f'<div class="qb-explorable-page" id="{host}" data-explorable="{html.escape(self.figure)}"></div>\n'
                f'<script>\n(() => {{\n{script}\n'
                f'render({{ model: pageModel({state}), el: document.getElementById("{host}") }});\n}})();\n</script>\n')

    def _repr_mimebundle_(self, **kwargs):
        """anywidget's (data, metadata), with the page's figure added to the data as ``text/html``."""
        data, metadata = super()._repr_mimebundle_(**kwargs)
        return {**data, "text/html": self.page_html()}, metadata


def turned_object(scale: float) -> dict:
    """The constants of the object that a 3D figure turns (runtime.js's turnedObject): the box and its
    fin of ``quatbook.plots.scene``, scaled, with their faces and colours."""
    return {"BOX": (scale * scene.BOX).tolist(), "FIN": (scale * scene.FIN).tolist(),
            "FACES": [list(face) for face in scene.BOX_FACES], "COLOURS": list(scene.FACE_COLOURS)}


def finite_angle(proposal) -> float:
    """An angle in degrees that is a finite number, or a ValueError that names it (a trait's validation)."""
    angle = proposal["value"]
    if not math.isfinite(angle):
        raise ValueError(f"{proposal['trait'].name} must be a finite angle in degrees; got {angle!r}.")
    return angle


def point_in_picture(proposal, limit: float) -> list[float]:
    """A point of the plane as two finite floats inside the picture, or a ValueError that names it
    (a trait's validation: the widget keeps its old value)."""
    what = proposal["trait"].name
    value = proposal["value"]
    try:
        a, b = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ValueError(f"{what} must be two numbers [a, b] (a + bi); got {value!r}.") from None
    if not (math.isfinite(a) and math.isfinite(b)):
        raise ValueError(f"{what} must be finite; got {value!r}.")
    if abs(a) > limit or abs(b) > limit:
        raise ValueError(f"{what} = {a:g} + {b:g}i lies outside the picture: its parts must lie in [−{limit:g}, {limit:g}].")
    return [a, b]


def vector_in_picture(proposal, limit: float, nonzero: bool = False) -> list[float]:
    """A vector of space as three finite floats inside the scene (and not 0, where it is a direction),
    or a ValueError that names it (a trait's validation: the widget keeps its old value)."""
    what, value = proposal["trait"].name, proposal["value"]
    try:
        vector = [float(v) for v in value]
    except (TypeError, ValueError):
        raise ValueError(f"{what} must be three numbers [x, y, z]; got {value!r}.") from None
    if len(vector) != 3:
        raise ValueError(f"{what} must be three numbers [x, y, z]; got {value!r}.")
    if not all(math.isfinite(v) for v in vector):
        raise ValueError(f"{what} must be finite; got {value!r}.")
    if nonzero and not any(vector):
        raise ValueError(f"{what} = [0, 0, 0] has no direction: an axis needs a non-zero vector.")
    if any(abs(v) > limit for v in vector):
        raise ValueError(f"{what} = {vector} lies outside the scene: its coordinates must lie in [−{limit:g}, {limit:g}].")
    return vector
