// Chapter 9: the circle of rotations that take z to a direction w (eq. fibre): q(τ) = q₀ [cos τ/2, sin τ/2 ẑ],
// with q₀ the shortest (the compiled formula shortest_arc, the core's rotation_between). First scene:
// z, w and the object turned by q(τ), whose z axis lands on w for every τ. Second scene: that circle,
// projected, among six grey circles for directions on the equator (every two are linked: the Hopf
// fibration). Drag w over its sphere, or q(τ) along its circle. s3_view.js draws the projection.

const Z = [0, 0, 1];
const towards = (chi, xi) => [Math.sin(radians(chi)) * Math.cos(radians(xi)), Math.sin(radians(chi)) * Math.sin(radians(xi)), Math.cos(radians(chi))];
/** q(τ) for the direction w, τ in degrees (eq. fibre: the core's rotations_taking(z, w, τ)). */
const taking = (w, tau) => hamilton_product(f, ...shortest_arc(f, ...Z, ...w), ...axis_angle_quaternion(f, ...Z, radians(tau)));
const TAUS = Array.from({ length: 241 }, (_, n) => 3 * n);  // once round the circle: τ from 0° to 720°

function describe(chi, xi, tau) {
  const w = towards(chi, xi);
  const q0 = taking(w, 0), q = taking(w, tau);
  const where = projectedPoint(q);
  const lines = [`w = ${vectorText(w)}: χ = ${decimal(chi, 1)}° from z, ξ = ${decimal(xi, 1)}°`,
                 `q₀ = rotation_between(z, w) = ${quaternionText(q0)}`,
                 `τ = ${decimal(tau, 1)}°: q(τ) = q₀ [cos τ/2, sin τ/2 ẑ] = ${quaternionText(q)}`,
                 `q(τ) z q(τ)* = ${vectorText(rotated(f, ...q, ...Z))}`, projectedText(where)];
  const notes = [];
  if (chi < 0.05) notes.push("χ = 0°: w = z, and the circle is the rotations about z, through 1 and −1: in projection, the z axis, out to infinity.");
  else if (chi > 179.95) notes.push("χ = 180°: w = −z, and the circle is the half turns about the axes of the xy plane: the unit circle of that plane.");
  else notes.push("Every point of the purple circle turns z onto w: τ only twists the object about w. It is linked once with each grey circle.");
  if (Math.abs(tau - 360) < 0.05) notes.push("τ = 360°: q(τ) = −q₀, the same rotation as q₀, at the antipode.");
  return { lines, notes, w, q, where, summary: `chi ${decimal(chi, 0)} degrees, tau ${decimal(tau, 0)} degrees` };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "The circle of rotations that take z to a direction w, on the 3-sphere in projection",
    caption: "First scene: z (grey), the direction w (purple) and the object turned by q(τ), whose z axis is drawn in green. "
             + "Second scene: every rotation that takes z to w, projected (the purple circle), with q(τ) on it and six grey "
             + "circles for directions on the equator. Drag w over its sphere, or q(τ) along its circle (or Tab to them: the "
             + "arrow keys move them), or use the sliders or Play. The two scenes turn together.",
    wide: true,
  });
  const left = sceneView(frame, { limit: 1.6, title: "z, w and the object" });
  const right = sceneView(frame, { limit: SHOWN, title: "every q with q z q* = w, projected", camera: left.camera });
  sphereOutline(left, { tone: "grey", radius: 1 });
  arrow3(left, { tone: "grey", label: "z" }).update([0, 0, 0], [0, 0, 1.2]);
  const object = turnedObject(left, { opacity: 0.45, fin: false });
  const bodyZ = arrow3(left, { tone: "green", label: "" });
  const wLine = arrow3(left, { tone: "purple", label: "w", dashed: true, head: false });
  for (let xi = 0; xi < 360; xi += 60) curveInPicture(right, { tone: "grey" }).update(TAUS.map((tau) => taking(towards(90, xi), tau)));
  const circle = curveInPicture(right, { tone: "purple" });
  const save = (values) => { for (const [name, value] of Object.entries(values)) model.set(name, Number(value.toFixed(1))); model.save_changes(); };
  const wHandle = directionHandle(left, frame, { tone: "purple", name: "the direction w", radius: 1,
    get: () => towards(model.get("chi"), model.get("xi")),
    set: ([x, y, z]) => save({ chi: degrees(Math.acos(Math.max(-1, Math.min(1, z)))), xi: ((degrees(Math.atan2(y, x)) % 360) + 360) % 360 }) });
  const qHandle = handle(right, frame, { tone: "orange", name: "q(τ) on its circle", step: 5, bigStep: 30,
    dragTo: (event) => TAUS[nearestOnScreen(right, event, TAUS.map((tau) => projectedPoint(taking(towards(model.get("chi"), model.get("xi")), tau)).shown),
                                            Math.round(model.get("tau") / 3), 10)],
    moveTo: (tau) => save({ tau }), keys: ([dx, dy], size) => save({ tau: (((model.get("tau") + (dx || dy) * size) % 720) + 720) % 720 }) });
  const sliders = [["chi", "χ, the angle of w from z (degrees)", 180, "χ"], ["xi", "ξ, w turned about z (degrees)", 360, "ξ"],
                   ["tau", "τ, the twist about z (degrees)", 720, "τ"]].map(([name, label, max, symbol]) =>
    rangeControl(frame, { label, min: 0, max, step: 1, get: () => model.get(name), set: (value) => save({ [name]: value }),
                          format: (value) => `${symbol} = ${decimal(value, 0)}°` }));
  playControl(frame, { what: "τ", advance: (seconds) => save({ tau: (model.get("tau") + 90 * seconds) % 720 }) });
  resetViewControl(frame, left);

  const draw = () => {
    const chi = model.get("chi"), xi = model.get("xi"), tau = model.get("tau");
    const { lines, notes, summary, w, q, where } = describe(chi, xi, tau);
    wLine.update([0, 0, 0], w);
    wHandle.update(w);
    object.update(q);
    bodyZ.update([0, 0, 0], rotated(f, ...q, 0, 0, 1.35));
    circle.update(TAUS.map((t) => taking(w, t)));
    qHandle.update(where.shown, `τ = ${decimal(tau, 0)}°`);
    sliders.forEach((slider) => slider.update());
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ chi, xi, tau });
  };
  left.onRedraw(draw);
  for (const name of ["chi", "xi", "tau"]) model.on(`change:${name}`, draw);
  left.redraw();
  right.redraw();
}

export default { render };
