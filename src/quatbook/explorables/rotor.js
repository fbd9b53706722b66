// Chapter 3: the rotor q = cos θ + i sin θ on the unit circle (eq. 21), and the point p it turns, p q
// (eq. 22). Drag q round the circle, or p anywhere; the compiled formulas rotor and complex_rotated compute.

// LIMIT, the largest |a| and |b| the picture shows, comes from the Python class (javascript.py)

function describe(theta, p) {
  const q = rotor(f, radians(theta));
  const turned = complex_rotated(f, ...p, radians(theta));
  const lines = [`θ = ${decimal(theta, 1)}°`, `q = cos θ + i sin θ = ${complexText(...q)}`,
                 `p = ${complexText(...p)}`, `p q = ${complexText(...turned)}`];
  const notes = [];
  const turn = ((theta % 360) + 360) % 360;
  const near = (angle) => Math.abs(turn - angle) < 0.05 || Math.abs(turn - angle - 360) < 0.05;
  if (near(0)) notes.push("θ = 0° (or 360°): q = 1, and nothing turns.");
  if (near(90)) notes.push("θ = 90°: q = i, so p q = p i, the quarter turn of chapter 2 (eq. 17).");
  if (near(180)) notes.push("θ = 180°: q = −1, so p q = −p, a half turn.");
  if (near(270)) notes.push("θ = 270°: q = −i, a quarter turn clockwise.");
  const [length] = complex_absolute(f, ...p), [turnedLength] = complex_absolute(f, ...turned);
  if (length === 0) notes.push("p = 0: turning leaves it at 0.");
  else notes.push(`|p q| = ${decimal(turnedLength)} = |p|: a rotor has length 1, so it turns p without stretching it.`);
  return { lines, notes, summary: `θ ${decimal(theta, 0)} degrees: p q = ${complexText(...turned)}`, q, turned, length };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "The rotor q on the unit circle and the point p turned by it",
    caption: "Drag the rotor q round the unit circle (or Tab to it: the arrow keys turn it by 1°, with Shift by 15°), "
             + "or drag the point p. The green arrow is p q, p turned by θ, computed in this page by the core's formulas.",
  });
  const view = planeView(frame, { limit: LIMIT });
  planeCircle(view, { tone: "grey", dashed: true });
  const angleArc = planeArc(view, { tone: "purple" }), turnArc = planeArc(view, { tone: "green", dashed: true });
  const arrows = { q: arrow(view, { tone: "purple", label: "q" }), p: arrow(view, { tone: "blue", label: "p" }),
                   turned: arrow(view, { tone: "green", label: "p q" }) };
  const setTheta = (theta) => { model.set("theta", Number(theta.toFixed(1))); model.save_changes(); };
  const qHandle = handle(view, frame, { tone: "purple", name: "the rotor q",
    moveTo: ([a, b]) => { if (a !== 0 || b !== 0) setTheta(((degrees(Math.atan2(b, a)) % 360) + 360) % 360); },
    keys: ([dx, dy], size) => setTheta((((model.get("theta") + (dx + dy) * size) % 360) + 360) % 360), step: 1, bigStep: 15 });
  const pHandle = handle(view, frame, { tone: "blue", name: "the point p", moveTo: (point) => {
    model.set("p", point.map((v) => Number(snap(v).toFixed(2)))); model.save_changes(); } });
  const slider = rangeControl(frame, { label: "θ (degrees)", min: 0, max: 360, step: 1, get: () => model.get("theta"),
    set: setTheta, format: (theta) => `θ = ${decimal(theta, 0)}°` });
  const fields = complexControl(frame, { label: "p", limit: LIMIT, get: () => model.get("p"),
    set: (p) => { model.set("p", p); model.save_changes(); } });
  const DEGREES_PER_SECOND = 60;
  playControl(frame, { what: "θ", advance: (seconds) => setTheta((model.get("theta") + DEGREES_PER_SECOND * seconds) % 360) });

  const draw = () => {
    const theta = model.get("theta"), p = model.get("p");
    const { lines, notes, summary, q, turned } = describe(theta, p);
    arrows.q.update([0, 0], q); arrows.p.update([0, 0], p); arrows.turned.update([0, 0], turned);
    angleArc.update(0.45, 0, radians(theta));  // θ, from the real axis to q
    turnArc.update(Math.hypot(...p), Math.atan2(p[1], p[0]), Math.atan2(turned[1], turned[0]));  // p's path to p q
    qHandle.update(q, `θ = ${decimal(theta, 1)}°`);
    pHandle.update(p, complexText(...p, 2));
    slider.update(); fields.update();
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ theta, p });
  };
  model.on("change:theta", draw); model.on("change:p", draw);
  draw();
}

export default { render };
