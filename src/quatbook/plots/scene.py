"""What the 3D figures of the chapters share: fixed axes, 3D scenes, the object that turns, the readout of q.

:mod:`~quatbook.plots.rotation` (§6), :mod:`~quatbook.plots.interpolation` (§7),
:mod:`~quatbook.plots.euler` (§8) and :mod:`~quatbook.plots.hypersphere` (chapter 9) all turn the
same object and draw it in the same kind of scene, in matplotlib for the live notebook sliders
(:func:`setup_axes3d`, :func:`draw_object`) and in plotly for the kernel-free HTML figures
(:func:`scene_layout`, :func:`object_traces`). The object is turned by the core's ``q.rotate``.
"""

from __future__ import annotations

import numpy as np

from quatbook import Quaternion

from .interactive import quaternion_readout


def readout(q) -> str:
    """The quaternion readout of :func:`quatbook.plots.interactive.quaternion_readout`, without "−0.000"."""
    return quaternion_readout(Quaternion(*(np.round(np.asarray(c, dtype=float), 9) + 0.0 for c in q.components)))


# ------------------------------------------------------------ the axes: matplotlib and plotly
def setup_axes3d(ax, title, limit=2.2, tick_labels=True):
    """Fixed, equal limits, three ticks per axis; ``tick_labels=False`` leaves the numbers off.

    Text is most of what a render costs (every glyph is rasterised again on each move),
    so scenes shown side by side go without tick numbers, like their plotly twins.
    """
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_zlim(-limit, limit)
    ticks = [-int(limit), 0, int(limit)]  # few ticks: 3D tick layout is most of a redraw's cost
    labels = None if tick_labels else []
    ax.set_xticks(ticks, labels)
    ax.set_yticks(ticks, labels)
    ax.set_zticks(ticks, labels)
    ax.set_xlabel("x (i)")
    ax.set_ylabel("y (j)")
    ax.set_zlabel("z (k)")
    ax.set_title(title, fontsize=10)
    ax.view_init(elev=22, azim=-60)


def scene_layout(domain_x, limit=2.2, domain_y=(0.12, 1.0), ticks=True):
    """A 3D scene with fixed, equal axes (so that nothing rescales as the slider moves)."""
    axis = {"range": [-limit, limit], "autorange": False, "showticklabels": ticks, "tickfont": {"size": 9}}
    return {
        "domain": {"x": list(domain_x), "y": list(domain_y)},
        "xaxis": dict(axis, title={"text": "x"}),
        "yaxis": dict(axis, title={"text": "y"}),
        "zaxis": dict(axis, title={"text": "z"}),
        "aspectmode": "cube",
        "camera": {"eye": {"x": 1.4, "y": -1.6, "z": 0.8}},
        "annotations": [],
    }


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


def _triangles():
    """The box faces split into triangles, for plotly's mesh3d (i, j, k) and their colours."""
    i, j, k, colours = [], [], [], []
    for face, colour in zip(BOX_FACES, FACE_COLOURS):
        a, b, c, d = face
        i += [a, a]
        j += [b, c]
        k += [c, d]
        colours += [colour, colour]
    return i, j, k, colours


def object_traces(q, scene="scene", offset=(0.0, 0.0, 0.0), opacity=1.0, name="object", scale=1.0):
    """The object turned by q as two plotly traces (plain dicts, as slider steps take them): a box (mesh3d) and its fin."""
    box, fin = object_vertices(q, scale)
    box = box + np.asarray(offset)
    fin = fin + np.asarray(offset)
    i, j, k, colours = _triangles()
    return [
        dict(type="mesh3d", x=box[:, 0], y=box[:, 1], z=box[:, 2], i=i, j=j, k=k, facecolor=colours, flatshading=True,
             opacity=opacity, scene=scene, name=name, hoverinfo="skip"),
        dict(type="scatter3d", x=list(fin[:, 0]) + [fin[0, 0]], y=list(fin[:, 1]) + [fin[0, 1]],
             z=list(fin[:, 2]) + [fin[0, 2]], mode="lines", line={"color": "black", "width": 5}, scene=scene,
             showlegend=False, hoverinfo="skip"),
    ]


def draw_object(ax, q, alpha=0.85, scale=1.0):
    """Draw the object turned by q into a matplotlib 3D axes."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    box, fin = object_vertices(q, scale)
    polygons = [box[list(face)] for face in BOX_FACES]
    ax.add_collection3d(Poly3DCollection(polygons, facecolors=FACE_COLOURS, edgecolors="k", linewidths=0.5, alpha=alpha))
    ax.add_collection3d(Poly3DCollection([fin], facecolors="0.2", edgecolors="k", alpha=alpha))
