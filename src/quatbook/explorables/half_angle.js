// Chapter 5: the half-angle discovery. q = [cos α, sin α v̂] is the rotor's direct analogue (eq. 71,
// no half angle yet). Left, qp (eq. 82): it leaves the circle of true rotations of p. Right, the
// sandwich q p q⁻¹ (eq. 86): it stays on the circle, stays pure, and turns p by 2α. The two scenes
// share one camera: turn either, and both turn.
// LIMIT (the scene's extent) and AXIS_LENGTH (where the axis's handle sits) come from the Python class.

/** The angle in degrees, in [0, 360), by which `after` is turned from `before` about the unit axis u
 *  (the twin of quatbook.plots.rotation.turned_about: both projected on the plane perpendicular to u). */
function turnedAbout(u, before, after) {
  const perpendicular = (v) => { const along = u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; return v.map((c, n) => c - along * u[n]); };
  const a = perpendicular(before), b = perpendicular(after);
  if (Math.hypot(...a) < 1e-12 || Math.hypot(...b) < 1e-12) return 0;
  const cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const angle = ((degrees(Math.atan2(u[0] * cross[0] + u[1] * cross[1] + u[2] * cross[2], a[0] * b[0] + a[1] * b[1] + a[2] * b[2])) % 360) + 360) % 360;
  return Math.abs(angle - 360) <= 1e-5 * 360 + 1e-8 ? 0 : angle;  // numpy's isclose(angle, 360)
}

function describe(axis, alpha, p) {
  const [ux, uy, uz] = unit_vector(f, ...axis);
  const unit = [ux, uy, uz];
  // [cos α, sin α v̂] is eq. 88's quaternion for the angle 2α: the rotor's analogue, with no half angle
  const q = axis_angle_quaternion(f, ux, uy, uz, 2 * radians(alpha));
  const product = hamilton_product(f, ...q, 0, ...p);                                         // qp (eq. 82)
  const sandwich = hamilton_product(f, ...hamilton_product(f, ...q, 0, ...p), ...inverse(f, ...q));  // q p q⁻¹ (eq. 86)
  const facts = [product, sandwich].map((r) => ({ real: r[0], length: unit_vector(f, r[1], r[2], r[3])[3],
                                                 turned: turnedAbout(unit, p, r.slice(1)) }));
  const line = (name, { real, length, turned }) =>
    `${name}: real part ${decimal(real)}, |vector part| ${decimal(length)}, turned about v̂ ${decimal(turned, 1)}°`;
  const lines = [`α = ${decimal(alpha, 1)}° about v̂ = ${vectorText(unit)}`,
                 `q = [cos α, sin α v̂] = ${quaternionText(q)}`, `p = ${vectorText(p)}`,
                 line("qp", facts[0]), line("q p q⁻¹", facts[1])];
  const [, , , length] = unit_vector(f, ...p);
  const along = ux * p[0] + uy * p[1] + uz * p[2];
  const notes = [];
  const near = (value) => Math.abs(alpha - value) < 0.05;
  if (length === 0) notes.push("p = 0: both products are 0.");
  else if (near(0) || near(360)) notes.push(`α = ${decimal(alpha, 0)}°: q = ${near(0) ? "1" : "1 again"}, and both products give p back.`);
  else if (Math.abs(Math.abs(along) - length) < 1e-3 * length) {
    notes.push("p lies along v̂: q p q⁻¹ leaves it where it is, yet qp still has a real part.");
  } else {
    if (near(180)) notes.push("α = 180°: q = −1, so qp = −p is pure again, but −p is not on the circle; q p q⁻¹ is back at p, a whole turn.");
    else if (Math.abs(along) < 1e-3 * length) notes.push("p is perpendicular to v̂: qp stays pure and on the circle, the one case where the rotor idea works alone.");
    else notes.push(`qp has left the circle: its real part is ${decimal(facts[0].real)}, and its vector part is shorter than p.`);
    if (near(90)) notes.push("α = 90°: q p q⁻¹ has gone half-way round, 180°: the sandwich turns by 2α.");
    else if (!near(180)) notes.push(`q p q⁻¹ stays pure, on the circle, with p's length; it has turned by 2α = ${decimal((2 * alpha) % 360, 1)}°.`);
  }
  return { lines, notes, unit, product, sandwich,
           summary: `α ${decimal(alpha, 0)} degrees: qp real part ${decimal(facts[0].real, 2)}, q p q⁻¹ turned ${decimal(facts[1].turned, 0)} degrees` };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "qp next to q p q⁻¹, for q = [cos α, sin α v̂]",
    caption: "Two views of one scene, turned together: qp in the first, in orange, and q p q⁻¹ in the second, in green. "
             + "The dashed circle is where true rotations of p about v̂ take it. Drag the axis's handle over its sphere "
             + "and the tip of p (or Tab to them: the arrow keys move them, with Shift further), and set α with the "
             + "slider or Play. Drag either background with a mouse, or Tab to a scene and use the arrow keys, to turn both.",
    wide: true,
  });
  const left = sceneView(frame, { limit: LIMIT, title: "qp (eq. 82)" });
  const right = sceneView(frame, { limit: LIMIT, title: "q p q⁻¹ (eq. 86)", camera: left.camera });
  const parts = [[left, "orange", "qp"], [right, "green", "qpq⁻¹"]].map(([scene, tone, label]) => ({
    circle: path3(scene, { tone: "grey", dashed: true }),
    axis: arrow3(scene, { tone: "purple", label: "v̂", dashed: true }),
    p: arrow3(scene, { tone: "blue", label: "p" }),
    result: arrow3(scene, { tone, label }),
  }));
  sphereOutline(left, { tone: "grey", radius: AXIS_LENGTH });
  const save = (name, value) => { model.set(name, value.map((v) => Number(v.toFixed(3)))); model.save_changes(); };
  const axisHandle = directionHandle(left, frame, { tone: "purple", name: "the axis v̂", radius: AXIS_LENGTH,
                                                get: () => model.get("axis"), set: (unit) => save("axis", unit) });
  const pHandle = handle(left, frame, { tone: "blue", name: "the vector p",
    moveTo: (point) => save("p", point.map((v) => Math.max(-LIMIT, Math.min(LIMIT, v)))) });
  const setAlpha = (alpha) => { model.set("alpha", Number(alpha.toFixed(1))); model.save_changes(); };
  const slider = rangeControl(frame, { label: "α, the angle inside q (degrees)", min: 0, max: 360, step: 1,
                                       get: () => model.get("alpha"), set: setAlpha, format: (alpha) => `α = ${decimal(alpha, 0)}°` });
  playControl(frame, { what: "α", advance: (seconds) => setAlpha((model.get("alpha") + 45 * seconds) % 360) });
  resetViewControl(frame, left);

  const draw = () => {
    const axis = model.get("axis"), alpha = model.get("alpha"), p = model.get("p");
    const { lines, notes, summary, unit, product, sandwich } = describe(axis, alpha, p);
    // the circle of true rotations of p about v̂, by the compiled formulas of eq. 88 and eq. 86
    const circle = Array.from({ length: 49 }, (_, n) => rotated(f, ...axis_angle_quaternion(f, ...unit, (n / 48) * 2 * Math.PI), ...p));
    parts.forEach((part, n) => {
      part.circle.update(circle);
      part.axis.update(unit.map((c) => -AXIS_LENGTH * c), unit.map((c) => AXIS_LENGTH * c));
      part.p.update([0, 0, 0], p);
      part.result.update([0, 0, 0], (n === 0 ? product : sandwich).slice(1));
    });
    axisHandle.update(unit);
    pHandle.update(p, vectorText(p, 2));
    slider.update();
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ alpha, axis, p });
  };
  left.onRedraw(draw);
  for (const name of ["axis", "alpha", "p"]) model.on(`change:${name}`, draw);
  left.redraw();
  right.redraw();
}

export default { render };
