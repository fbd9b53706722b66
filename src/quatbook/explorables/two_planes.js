// Chapter 10: why the half angle, seen in four dimensions. For q = [cos α, sin α v̂], left
// multiplication p ↦ qp turns two perpendicular planes of ℝ⁴ by α each: the plane of 1 and v̂, and
// the plane of space perpendicular to v̂. Right multiplication p ↦ pq⁻¹ turns them by −α and +α. The
// sandwich q p q⁻¹ is the two together: 0 in the first plane, 2α in the second, a turn of space by 2α.
// Each turn is measured from the compiled formulas left_multiplication_matrix and
// right_multiplication_matrix, as the Python readout measures it from quatbook.four_dimensions.
// LIMIT, AXIS_LENGTH and the object to turn (BOX, FIN, FACES, COLOURS) come from the Python class.

const cross3 = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
/** The 4×4 matrix (16 entries, row by row) times a column of 4. */
const times = (m, v) => [0, 1, 2, 3].map((r) => m[4 * r] * v[0] + m[4 * r + 1] * v[1] + m[4 * r + 2] * v[2] + m[4 * r + 3] * v[3]);
/** The product of two 4×4 matrices, row by row. */
const product = (a, b) => Array.from({ length: 16 }, (_, n) => {
  const r = Math.floor(n / 4), c = n % 4;
  return a[4 * r] * b[c] + a[4 * r + 1] * b[4 + c] + a[4 * r + 2] * b[8 + c] + a[4 * r + 3] * b[12 + c];
});

/** u and u′ = v̂ × u spanning the plane ⊥ v̂: u along p's part perpendicular to v̂ (the twin of plane_basis). */
function planeBasis(unit, p) {
  const along = dot3(p, unit);
  let perpendicular = p.map((c, n) => c - along * unit[n]);
  let length = Math.hypot(...perpendicular);
  const fromP = length > 1e-9 * Math.max(1, Math.hypot(...p));
  if (!fromP) {
    const least = [0, 1, 2].reduce((best, n) => (Math.abs(unit[n]) < Math.abs(unit[best]) ? n : best), 0);
    perpendicular = cross3(unit, [0, 1, 2].map((n) => (n === least ? 1 : 0)));
    length = Math.hypot(...perpendicular);
  }
  const u = perpendicular.map((c) => c / length);
  return { u, w: cross3(unit, u), fromP };
}

/** A turn in (−180°, 180°] as the page writes it: "+40.0°", "−40.0°", "0.0°" (the twin of signed_degrees). */
function signedDegrees(angle) {
  const text = decimal(degrees(angle), 1);
  return (Number(text.replace("−", "-")) > 0 ? "+" : "") + text + "°";
}

function describe(axis, alpha, p) {
  const [ux, uy, uz] = unit_vector(f, ...axis);
  const unit = [ux, uy, uz];
  const a = radians(alpha);
  const q = [Math.cos(a), ...unit.map((c) => Math.sin(a) * c)];   // [cos α, sin α v̂] (eq. 71)
  const { u, w, fromP } = planeBasis(unit, p);
  const left = left_multiplication_matrix(f, ...q), right = right_multiplication_matrix(f, ...inverse(f, ...q));
  const sandwich = product(left, right);
  // where each map sends 1 (in the plane of 1 and v̂) and u (in the plane ⊥ v̂), in those planes' coordinates
  const planes = [left, right, sandwich].map((m) => {
    const one = times(m, [1, 0, 0, 0]), image = times(m, [0, ...u]).slice(1);
    return { one: [one[0], dot3(one.slice(1), unit)], u: [dot3(image, u), dot3(image, w)] };
  });
  const turns = planes.map(({ one, u: image }) => [Math.atan2(one[1], one[0]), Math.atan2(image[1], image[0])]);
  const [t1, t2, t3] = turns.map(([first, second]) => [signedDegrees(first), signedDegrees(second)]);
  const turned = rotated(f, ...q, ...p);
  const lines = [`α = ${decimal(alpha, 1)}° about v̂ = ${vectorText(unit)}`, `q = [cos α, sin α v̂] = ${quaternionText(q)}`,
                 `p ↦ qp turns the plane of 1 and v̂ by ${t1[0]}, the plane ⊥ v̂ by ${t1[1]}`,
                 `p ↦ pq⁻¹ turns them by ${t2[0]} and ${t2[1]}`, `p ↦ q p q⁻¹ turns them by ${t3[0]} and ${t3[1]}`,
                 `p = ${vectorText(p)}, p′ = q p q⁻¹ = ${vectorText(turned)}`];
  const notes = [];
  const turn = ((alpha % 360) + 360) % 360;
  const near = (value) => Math.abs(turn - value) < 0.05 || Math.abs(turn - value - 360) < 0.05;
  if (near(0)) notes.push("α = 0°: q = 1, and none of the three maps moves anything.");
  else if (near(180)) notes.push("α = 180°: q = −1, so qp = pq⁻¹ = −p, a half turn of both planes; the sandwich moves nothing.");
  else {
    if (near(90)) notes.push("α = 90°: q = v̂ is pure; qp turns both planes by a right angle.");
    notes.push(`In the plane of 1 and v̂ the two turns cancel, α − α = 0: a pure p stays pure, and v̂ stays put. `
               + `In the plane ⊥ v̂ they add, α + α = 2α: the sandwich turns space by ${decimal((2 * turn) % 360, 1)}°.`);
  }
  if (!fromP) notes.push("p lies along v̂ (or is 0), so u is chosen perpendicular to v̂ on its own; the sandwich leaves p where it is.");
  return { lines, notes, q, unit, u, w, planes, turned,
           summary: `α ${decimal(alpha, 0)} degrees: q p q⁻¹ turns the plane of 1 and v̂ by ${t3[0]}, the plane perpendicular to v̂ by ${t3[1]}` };
}

/** A label just outside the unit circle, beyond the arrow's tip, on the side away from the centre
 *  (below the axis for a tip on it, where the axis's own label is above). */
function placeOnCircle(view, text, [a, b]) {
  const angle = Math.atan2(b, a);
  const [x, y] = view.at([1.2 * Math.cos(angle), 1.2 * Math.sin(angle)]);
  if (Math.abs(b) < 0.2) {
    // on the axis: below it, ending at the tip (so that a long label such as "qpq⁻¹ = 1" stays inside the picture)
    const [tip] = view.at([Math.sign(a || 1), 0]);
    text.setAttribute("x", tip - Math.sign(a || 1) * 0.1);
    text.setAttribute("y", y + 0.36);
    text.setAttribute("text-anchor", a >= 0 ? "end" : "start");
    return;
  }
  text.setAttribute("x", x);
  text.setAttribute("y", y + 0.08);
  text.setAttribute("text-anchor", a > 0.3 ? "start" : a < -0.3 ? "end" : "middle");
}

/** One plane's view: the unit circle, the reference vector and its images under the three maps, with their turns. */
function planeOfTurns(frame, { title, labels, reference }) {
  const view = planeView(frame, { limit: 2, ticks: 10, tickLabels: false, axisLabels: labels, title });
  planeCircle(view, { tone: "grey", dashed: true });
  const arcs = [planeArc(view, { tone: "orange" }), planeArc(view, { tone: "grey", dashed: true }), planeArc(view, { tone: "green" })];
  const start = arrow(view, { tone: "blue", label: reference });
  const names = ["qp", "pq⁻¹", "qpq⁻¹"];
  const images = [arrow(view, { tone: "orange", label: "" }), arrow(view, { tone: "grey", label: "", dashed: true }),
                  arrow(view, { tone: "green", label: "" })];
  const same = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]) < 1e-3;
  return {
    update(points) {
      start.update([0, 0], [1, 0]);
      // images that coincide share one label ("qp = pq⁻¹"), and one on the reference says so ("qpq⁻¹ = 1")
      let onReference = false;
      points.forEach((point, n) => {
        const first = points.findIndex((other) => same(other, point)) === n;
        const label = names.filter((_, m) => same(points[m], point)).join(" = ");
        const atReference = same(point, [1, 0]);
        onReference = onReference || atReference;
        images[n].text.textContent = first ? label + (atReference ? ` = ${reference}` : "") : "";
      });
      start.text.textContent = onReference ? "" : reference;
      points.forEach((point, n) => {
        images[n].update([0, 0], point);
        placeOnCircle(view, images[n].text, point);
        const angle = Math.atan2(point[1], point[0]);
        // each arc runs from the reference the short way to the image (clockwise for a negative turn)
        arcs[n].update(0.35 + 0.15 * n, Math.min(0, angle), Math.max(0, angle));
      });
    },
  };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "The two planes of four dimensions turned by qp, by pq⁻¹ and by q p q⁻¹",
    caption: "Top: space, with the axis v̂, the vector p and the box, turned by q p q⁻¹ (p′ in green). Below: two planes "
             + "of the four dimensions of quaternions, the plane of 1 and v̂, and the plane of space perpendicular to v̂ "
             + "(u along p's part perpendicular to v̂, u′ = v̂ × u). In each, where qp (orange), pq⁻¹ (grey, dashed) and "
             + "q p q⁻¹ (green) take the blue reference vector. Drag the axis's handle and the tip of p (or Tab to them: the "
             + "arrow keys move them, with Shift further), and set α with the slider or Play.",
    wide: true,
  });
  const scene = sceneView(frame, { limit: LIMIT, title: "space: q p q⁻¹ turns by 2α", span: true });
  sphereOutline(scene, { tone: "grey", radius: AXIS_LENGTH });
  const object = turnedObject(scene);
  const axisLine = arrow3(scene, { tone: "purple", label: "v̂", dashed: true });
  const circle = path3(scene, { tone: "green", dashed: true });
  const arrows = { p: arrow3(scene, { tone: "blue", label: "p" }), turned: arrow3(scene, { tone: "green", label: "p′" }) };
  const planeA = planeOfTurns(frame, { title: "the plane of 1 and v̂", labels: ["1", "v̂"], reference: "1" });
  const planeB = planeOfTurns(frame, { title: "the plane ⊥ v̂", labels: ["u", "u′ = v̂ × u"], reference: "u" });
  const save = (name, value) => { model.set(name, value.map((v) => Number(v.toFixed(3)))); model.save_changes(); };
  const axisHandle = directionHandle(scene, frame, { tone: "purple", name: "the axis v̂", radius: AXIS_LENGTH,
                                                get: () => model.get("axis"), set: (unit) => save("axis", unit) });
  const pHandle = handle(scene, frame, { tone: "blue", name: "the vector p",
    moveTo: (point) => save("p", point.map((v) => Math.max(-LIMIT, Math.min(LIMIT, v)))) });
  const setAlpha = (alpha) => { model.set("alpha", Number(alpha.toFixed(1))); model.save_changes(); };
  const slider = rangeControl(frame, { label: "α, the angle inside q (degrees)", min: 0, max: 360, step: 1,
                                       get: () => model.get("alpha"), set: setAlpha, format: (alpha) => `α = ${decimal(alpha, 0)}°` });
  playControl(frame, { what: "α", advance: (seconds) => setAlpha((model.get("alpha") + 30 * seconds) % 360) });
  resetViewControl(frame, scene);

  const draw = () => {
    const axis = model.get("axis"), alpha = model.get("alpha"), p = model.get("p");
    const { lines, notes, summary, q, unit, planes, turned } = describe(axis, alpha, p);
    axisLine.update(unit.map((c) => -AXIS_LENGTH * c), unit.map((c) => AXIS_LENGTH * c));
    arrows.p.update([0, 0, 0], p);
    arrows.turned.update([0, 0, 0], turned);
    circle.update(Array.from({ length: 49 }, (_, n) => rotated(f, ...axis_angle_quaternion(f, ...unit, (n / 48) * 2 * Math.PI), ...p)));
    object.update(q);
    planeA.update(planes.map((plane) => plane.one));
    planeB.update(planes.map((plane) => plane.u));
    axisHandle.update(unit);
    pHandle.update(p, vectorText(p, 2));
    slider.update();
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ axis, alpha, p });
  };
  scene.onRedraw(draw);
  for (const name of ["axis", "alpha", "p"]) model.on(`change:${name}`, draw);
  scene.redraw();
}

export default { render };
