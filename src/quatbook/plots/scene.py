"""The object that the book's 3D figures turn: a flat box with a fin, whose orientation is easy to read.

The explorables (:mod:`quatbook.explorables`) turn it in the page with the core's compiled
formulas; :func:`object_vertices` turns it with the core's ``q.rotate``.
"""

from __future__ import annotations

import numpy as np

from quatbook import Quaternion


# ------------------------------------------------------------ the object to turn
#: A flat box, longer along x, with a fin on top: its orientation is easy to read.
BOX = np.array(
    [[x, y, z] for x in (-1.0, 1.0) for y in (-0.5, 0.5) for z in (-0.2, 0.2)]
)
FIN = np.array([[-1.0, 0.0, 0.2], [-0.2, 0.0, 0.2], [-1.0, 0.0, 0.8]])
BOX_FACES = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
FACE_COLOURS = ["#4c72b0", "#4c72b0", "#dd8452", "#dd8452", "#55a868", "#c44e52"]


def object_vertices(q, scale: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """The box's and the fin's vertices, scaled, then turned by the quaternion q (via ``q.rotate``)."""
    q = q if isinstance(q, Quaternion) else Quaternion.from_array(q)
    return q.rotate(scale * BOX), q.rotate(scale * FIN)
