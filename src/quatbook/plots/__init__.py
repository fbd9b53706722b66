"""The presentation layer above the core: figures and sliders, one module per concept of the book.

Each chapter module (:mod:`plane`, :mod:`algebra`, :mod:`rotation`, :mod:`interpolation`,
:mod:`euler`, :mod:`hypersphere`) holds the matplotlib drawings, the ipywidgets sliders for live
notebooks and the plotly slider figures for the kernel-free HTML book of its chapters. They share
:mod:`interactive` (the two kinds of slider), :mod:`explorable` (the HTML book's figures),
:mod:`scene` (what the 3D figures have in common) and :mod:`style` (sizes for a phone). Every
number they draw comes from the core, through its public names (``from quatbook import ...``).

The registry of the book's sliders, gathered from the chapter modules, is what the tests and the
benchmarks run over:

* :data:`SLIDERS`: every live notebook slider, by name (a
  :class:`~quatbook.plots.interactive.LiveSlider`);
* :data:`HTML_SLIDERS`: every kernel-free figure of the HTML book, by name (the function that
  builds it; a live slider and its twin share a name).
"""

from . import algebra, euler, hypersphere, interpolation, plane, rotation

#: The chapter modules, in the book's order.
CHAPTER_MODULES = (plane, algebra, rotation, interpolation, euler, hypersphere)

#: Every live notebook slider of the book, by name.
SLIDERS = {name: slider for module in CHAPTER_MODULES for name, slider in module.SLIDERS.items()}
#: Every kernel-free figure of the HTML book, by name: the function that builds it with the book's steps.
HTML_SLIDERS = {name: build for module in CHAPTER_MODULES for name, build in module.HTML_SLIDERS.items()}
