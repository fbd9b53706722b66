// Chapter 9's picture of the 3-sphere, shared by its figures: unit quaternions seen by stereographic
// projection (the compiled formula stereographic_projection, p = v/(1 + s)), with the unit sphere's
// three great circles for scale. A point farther out than SHOWN is drawn on the edge of that ball and
// its readout says how far it really is; AT_INFINITY and SHOWN come from quatbook.plots.hypersphere.

/** Where q projects: p, the point drawn (p, or on the edge of the picture), and |p| (Infinity at the pole −1). */
function projectedPoint(q) {
  if (at_the_pole(f, ...q)[0]) return { p: null, shown: [0, 0, SHOWN], distance: Infinity };
  const p = stereographic_projection(f, ...q);
  const [ux, uy, uz, distance] = unit_vector(f, ...p);
  if (distance > AT_INFINITY) return { p: null, shown: [ux, uy, uz].map((c) => SHOWN * c), distance: Infinity };
  return { p, shown: distance > SHOWN ? [ux, uy, uz].map((c) => SHOWN * c) : p, distance };
}

/** How far a projected point is, in words (the twin of quatbook.plots.hypersphere.distance_text). */
function distanceText(distance) {
  if (distance === Infinity) return "at infinity";
  return `${decimal(distance)} from the origin${distance > SHOWN ? " (off the picture)" : ""}`;
}

/** The line of a projected point for the readout. */
const projectedText = ({ p, distance }) => (p ? `p = ${vectorText(p)}, ${distanceText(distance)}` : "p: at infinity (q = −1, the pole)");

/** The unit sphere's great circles in the coordinate planes: where the pure unit quaternions project. */
function unitCircles(scene) {
  for (const plane of [[0, 1], [0, 2], [1, 2]]) {
    path3(scene, { tone: "grey", dashed: true }).update(Array.from({ length: 73 }, (_, n) => {
      const point = [0, 0, 0], angle = (n / 72) * 2 * Math.PI;
      point[plane[0]] = Math.cos(angle); point[plane[1]] = Math.sin(angle);
      return point;
    }));
  }
}

/** A projected curve (quaternions along it), drawn only where it is inside the picture: a path that
 *  runs off to infinity is broken there, not joined across the picture. */
function curveInPicture(scene, { tone, dashed = false }) {
  const path = element("svg:path", { class: `qb-curve qb-tone-${tone}${dashed ? " qb-dashed" : ""}` }, scene.layers.drawn);
  return {
    update(quaternions) {
      let pen = "M", d = "";
      for (const q of quaternions) {
        const { p, distance } = projectedPoint(q);
        if (!p || distance > SHOWN) { pen = "M"; continue; }
        const [x, y] = scene.at(p);
        d += `${pen}${x},${y} `;
        pen = "L";
      }
      path.setAttribute("d", d);
    },
  };
}

/** The index of the point (of space) nearest to a pointer on the screen, among those within `reach`
 *  indices of `from` (where the drag is now): a point dragged along a path follows it, and does not
 *  jump to another part of the path that passes nearby in the picture. */
function nearestOnScreen(scene, event, points, from, reach) {
  const pointer = new DOMPoint(event.clientX, event.clientY).matrixTransform(scene.svg.getScreenCTM().inverse());
  let best = from, bestDistance = Infinity;
  for (let n = Math.max(0, from - reach); n <= Math.min(points.length - 1, from + reach); n++) {
    const [x, y] = scene.at(points[n]);
    const distance = Math.hypot(x - pointer.x, y - pointer.y);
    if (distance < bestDistance) { best = n; bestDistance = distance; }
  }
  return best;
}
