// Chapter 5: turning by an axis and an angle. Drag the axis v̂ on its sphere, the vector p, and the
// angle θ; q = [cos θ/2, sin θ/2 v̂] (eq. 88, the compiled formula axis_angle_quaternion) turns p to
// p′ = q p q⁻¹ (eq. 86, the compiled formula rotated), and turns the box with it.
// LIMIT (the scene's extent), AXIS_LENGTH (where the axis's handle sits), BOX, FIN and FACES (the
// object to turn, from quatbook.plots.scene) come from the Python class (javascript.py).

function describe(axis, angle, p) {
  // v̂ first (unit_vector scales by the largest component, as the Python boundary does), so that an
  // axis set from a notebook as (1e300, 1e300, 0) or (1e-300, 0, 0) neither overflows nor underflows
  const [ux, uy, uz] = unit_vector(f, ...axis);
  const q = axis_angle_quaternion(f, ux, uy, uz, radians(angle));
  const turned = rotated(f, ...q, ...p);
  const lines = [`θ = ${decimal(angle, 1)}° about v̂ = ${vectorText([ux, uy, uz])}`,
                 `q = [cos θ/2, sin θ/2 v̂] = ${quaternionText(q)}`,
                 `p = ${vectorText(p)}`, `p′ = q p q⁻¹ = ${vectorText(turned)}`];
  const notes = [];
  const turn = ((angle % 720) + 720) % 720;
  const near = (value) => Math.abs(turn - value) < 0.05;
  if (Math.abs(angle - 720) < 0.05) notes.push("θ = 720°: two full turns bring q itself back to [1, 0].");
  else if (near(0)) notes.push("θ = 0°: q = [1, 0], whatever the axis, and nothing turns.");
  if (near(180) || near(540)) notes.push("A half turn: the scalar part cos θ/2 is 0, so q is a pure quaternion.");
  if (near(360)) notes.push("θ = 360°: everything is back where it started, yet q = [−1, 0] = −[1, 0]. Turn on to 720° to bring q back.");
  const [, , , length] = unit_vector(f, ...p);
  const along = Math.abs(ux * p[0] + uy * p[1] + uz * p[2]);
  if (length === 0) notes.push("p = 0 stays at 0.");
  else if (Math.abs(along - length) < 1e-3 * length) notes.push("p lies on the axis: the rotation leaves it where it is.");
  else notes.push(`p′ keeps p's length, ${decimal(length)}, and its height along the axis, ${decimal(ux * p[0] + uy * p[1] + uz * p[2])}: it moves on a circle about v̂.`);
  return { lines, notes, q, turned, unit: [ux, uy, uz], summary: `θ ${decimal(angle, 0)} degrees: p′ = ${vectorText(turned, 2)}` };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "A vector p and a box turned about an axis v̂ by an angle θ",
    caption: "Drag the axis's handle over its sphere and the tip of p (or Tab to them: the arrow keys move them, "
             + "with Shift further), and set θ with the slider or Play. p′ = q p q⁻¹, in green, and the turned box "
             + "are computed in this page by the core's formulas. Drag the background with a mouse, or Tab to the "
             + "scene and use the arrow keys, to see it from another side.",
  });
  const scene = sceneView(frame, { limit: LIMIT, title: "" });
  sphereOutline(scene, { tone: "grey", radius: AXIS_LENGTH });
  const object = turnedObject(scene);
  const axisLine = arrow3(scene, { tone: "purple", label: "v̂", dashed: true });
  const circle = path3(scene, { tone: "green", dashed: true });
  const arrows = { p: arrow3(scene, { tone: "blue", label: "p" }), turned: arrow3(scene, { tone: "green", label: "p′" }) };
  const save = (name, value) => { model.set(name, value.map((v) => Number(v.toFixed(3)))); model.save_changes(); };
  const axisHandle = directionHandle(scene, frame, { tone: "purple", name: "the axis v̂", radius: AXIS_LENGTH,
                                                get: () => model.get("axis"), set: (unit) => save("axis", unit) });
  const pHandle = handle(scene, frame, { tone: "blue", name: "the vector p",
    moveTo: (point) => save("p", point.map((v) => Math.max(-LIMIT, Math.min(LIMIT, v)))) });
  const setAngle = (angle) => { model.set("angle", Number(angle.toFixed(1))); model.save_changes(); };
  const slider = rangeControl(frame, { label: "θ (degrees)", min: 0, max: 720, step: 1, get: () => model.get("angle"),
                                       set: setAngle, format: (angle) => `θ = ${decimal(angle, 0)}°` });
  playControl(frame, { what: "θ", advance: (seconds) => setAngle((model.get("angle") + 60 * seconds) % 720) });
  resetViewControl(frame, scene);

  const draw = () => {
    const axis = model.get("axis"), angle = model.get("angle"), p = model.get("p");
    const { lines, notes, summary, q, turned, unit } = describe(axis, angle, p);
    axisLine.update(unit.map((c) => -AXIS_LENGTH * c), unit.map((c) => AXIS_LENGTH * c));
    arrows.p.update([0, 0, 0], p);
    arrows.turned.update([0, 0, 0], turned);
    // the circle p travels about the axis: p turned by every angle, by the same compiled formulas
    circle.update(Array.from({ length: 49 }, (_, n) => rotated(f, ...axis_angle_quaternion(f, ...unit, (n / 48) * 2 * Math.PI), ...p)));
    object.update(q);
    axisHandle.update(unit);
    pHandle.update(p, vectorText(p, 2));
    slider.update();
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ axis, angle, p });
  };
  scene.onRedraw(draw);
  for (const name of ["axis", "angle", "p"]) model.on(`change:${name}`, draw);
  scene.redraw();
}

export default { render };
