// Chapter 4: pq next to qp. p = [cos α_p, sin α_p â] and q = [cos α_q, sin α_q b̂] are built like the
// rotor of chapter 3, with any axes â and b̂. Their products (eq. 31, the compiled formula
// hamilton_product) share the scalar part s_p s_q − a·b and differ by pq − qp = [0, 2 a × b] (eq. 38).
// LIMIT (the scene's extent) comes from the Python class.

/** [cos α, sin α û] for an angle α in degrees and a unit û: eq. 88's quaternion for the angle 2α. */
const polar = (alpha, unit) => axis_angle_quaternion(f, ...unit, 2 * radians(alpha));

function describe(axisP, alphaP, axisQ, alphaQ) {
  const a = unit_vector(f, ...axisP).slice(0, 3), b = unit_vector(f, ...axisQ).slice(0, 3);
  const p = polar(alphaP, a), q = polar(alphaQ, b);
  const pq = hamilton_product(f, ...p, ...q), qp = hamilton_product(f, ...q, ...p);
  const difference = quaternion_difference(f, ...pq, ...qp);
  const lines = [`p = [cos α_p, sin α_p â] = ${quaternionText(p)}`, `q = [cos α_q, sin α_q b̂] = ${quaternionText(q)}`,
                 `pq = ${quaternionText(pq)}`, `qp = ${quaternionText(qp)}`, `pq − qp = [0, 2 a × b] = ${quaternionText(difference)}`];
  const notes = [];
  const [, , , gap] = unit_vector(f, ...difference.slice(1));
  const sine = (alpha) => Math.abs(Math.sin(radians(alpha)));
  const crossing = unit_vector(f, a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])[3];
  if (sine(alphaP) < 1e-9 || sine(alphaQ) < 1e-9) {
    notes.push(`${sine(alphaP) < 1e-9 ? "p" : "q"} is real (its angle is a multiple of 180°), and a real number commutes with everything: pq = qp.`);
  } else if (crossing < 1e-3) {
    notes.push("The axes are parallel (or opposite): a × b = 0, so pq = qp, as for complex numbers.");
  } else {
    notes.push(`pq and qp have the same scalar part, ${decimal(pq[0])}, and vector parts that differ by 2 a × b, of length ${decimal(gap)}.`);
    if (Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) < 1e-3) notes.push("The axes are perpendicular: a·b = 0, so the scalar part is cos α_p cos α_q.");
  }
  return { lines, notes, a, b, p, q, pq, qp,
           summary: `pq ${quaternionText(pq, 2)}, qp ${quaternionText(qp, 2)}` };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "The products pq and qp of two quaternions p and q",
    caption: "The scene shows the axes â (blue) and b̂ (orange) of p and q, their vector parts a and b, and the vector "
             + "parts of pq (green) and qp (purple); the bars show the four components of pq and of qp, side by side. Drag the ends of "
             + "the axes over their sphere (or Tab to them: the arrow keys turn them, with Shift further), and set the "
             + "angles with the sliders. Drag the scene's background, or Tab to it and use the arrow keys, to turn it.",
    wide: true,
  });
  const scene = sceneView(frame, { limit: LIMIT, title: "the vector parts" });
  sphereOutline(scene, { tone: "grey", radius: 1 });
  const lines = {
    a: arrow3(scene, { tone: "blue", label: "a" }), b: arrow3(scene, { tone: "orange", label: "b" }),
    axisA: arrow3(scene, { tone: "blue", dashed: true, head: false }), axisB: arrow3(scene, { tone: "orange", dashed: true, head: false }),
    pq: arrow3(scene, { tone: "green", label: "pq" }), qp: arrow3(scene, { tone: "purple", label: "qp" }),
  };
  const bars = barChart(frame, { groups: ["s", "i", "j", "k"], title: "the components",
                                 series: [{ tone: "green", label: "pq" }, { tone: "purple", label: "qp" }] });
  const save = (name, value) => { model.set(name, value.map((v) => Number(v.toFixed(3)))); model.save_changes(); };
  const handles = ["p", "q"].map((name, n) => directionHandle(scene, frame, {
    tone: n ? "orange" : "blue", name: `the axis of ${name}`, radius: 1,
    get: () => model.get(`axis_${name}`), set: (unit) => save(`axis_${name}`, unit) }));
  const sliders = ["p", "q"].map((name) => rangeControl(frame, {
    label: `α_${name}, the angle inside ${name} (degrees)`, min: 0, max: 360, step: 1, get: () => model.get(`alpha_${name}`),
    set: (value) => { model.set(`alpha_${name}`, value); model.save_changes(); }, format: (value) => `α_${name} = ${decimal(value, 0)}°` }));
  resetViewControl(frame, scene);

  const draw = () => {
    const state = { alpha_p: model.get("alpha_p"), axis_p: model.get("axis_p"), alpha_q: model.get("alpha_q"), axis_q: model.get("axis_q") };
    const { lines: text, notes, summary, a, b, p, q, pq, qp } = describe(state.axis_p, state.alpha_p, state.axis_q, state.alpha_q);
    lines.axisA.update([0, 0, 0], a); lines.axisB.update([0, 0, 0], b);
    lines.a.update([0, 0, 0], p.slice(1)); lines.b.update([0, 0, 0], q.slice(1));
    lines.pq.update([0, 0, 0], pq.slice(1)); lines.qp.update([0, 0, 0], qp.slice(1));
    handles[0].update(a); handles[1].update(b);
    bars.update([pq, qp]);
    sliders.forEach((slider) => slider.update());
    frame.show(text, notes, summary);
    el.dataset.state = JSON.stringify(state);
  };
  scene.onRedraw(draw);
  for (const name of ["alpha_p", "axis_p", "alpha_q", "axis_q"]) model.on(`change:${name}`, draw);
  scene.redraw();
}

export default { render };
