"""The presentation layer above the core: the book's static figures, one module per concept.

Each chapter module (:mod:`plane`, :mod:`algebra`, :mod:`rotation`, :mod:`interpolation`,
:mod:`euler`, :mod:`hypersphere`) holds the matplotlib drawings of its chapters and what their
tables and explorables measure; :mod:`scene` holds what the 3D pictures share (the object to turn)
and :mod:`style` the sizes for a phone. Every number they draw comes from the core, through its
public names (``from quatbook import ...``). The figures a reader grabs are the explorables,
:mod:`quatbook.explorables`.
"""

from . import algebra, euler, hypersphere, interpolation, plane, rotation

#: The chapter modules, in the book's order.
CHAPTER_MODULES = (plane, algebra, rotation, interpolation, euler, hypersphere)
