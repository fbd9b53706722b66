// Chapter 9: the double cover. An object turned by θ about v̂ (left), and its quaternion
// q = [cos θ/2, sin θ/2 v̂] projected (right): the point runs out along v̂ to infinity at 360° (q = −1)
// and comes back from the other side by 720°. The views are linked both ways: drag the object's axis,
// or drag q itself anywhere in the projected S³ (the compiled formula inverse_stereographic_projection
// lifts it back, axis_and_angle reads its axis and angle), and the other follows. The two scenes share
// one camera. s3_view.js draws the projection.

function describe(axis, theta) {
  const unit = unit_vector(f, ...axis).slice(0, 3);
  const q = axis_angle_quaternion(f, ...unit, radians(theta));
  const where = projectedPoint(q);
  const lines = [`θ = ${decimal(theta, 1)}° about v̂ = ${vectorText(unit)} (${decimal(theta / 360, 2)} turns)`,
                 `q = [cos θ/2, sin θ/2 v̂] = ${quaternionText(q)}`, projectedText(where)];
  const notes = [];
  const near = (value) => Math.abs(theta - value) < 0.05;
  if (near(0)) notes.push("θ = 0°: q = 1, at the origin.");
  else if (near(180) || near(540)) notes.push(`θ = ${decimal(theta, 0)}°: a half turn. q = ${near(180) ? "" : "−"}v̂ is pure, on the unit sphere; `
                                              + `${near(180) ? "540°" : "180°"} gives the same half turn at the antipode.`);
  else if (near(360)) notes.push("θ = 360°: the object is back where it started, but q = −1, the pole: its image is at infinity.");
  else if (near(720)) notes.push("θ = 720°: q = 1 again, at the origin. The path has closed: two turns for one loop.");
  else if (where.distance > SHOWN) notes.push("q is near −1: its image is off the picture, drawn on its edge.");
  if (!notes.length) notes.push(theta < 360 ? "The first turn: q runs out along v̂ towards infinity." : "The second turn: q comes back from the far side, along −v̂.");
  return { lines, notes, q, unit, where, summary: `θ ${decimal(theta, 0)} degrees: ${projectedText(where)}` };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "An object turned by θ, and its quaternion on the 3-sphere in projection",
    caption: "First scene: the object, turned by θ about the axis v̂. Second scene: its quaternion q, projected, with the "
             + "unit sphere's great circles dashed; the purple line is where q goes as θ runs. Drag the axis's handle, or "
             + "drag q itself anywhere in the second scene (or Tab to them: the arrow keys move them), and set θ with the "
             + "slider or Play. The two scenes turn together.",
    wide: true,
  });
  const left = sceneView(frame, { limit: 1.8, title: "the object" });
  const right = sceneView(frame, { limit: SHOWN, title: "q, projected", camera: left.camera });
  const object = turnedObject(left);
  const axisLine = arrow3(left, { tone: "purple", label: "v̂", dashed: true });
  unitCircles(right);
  const track = arrow3(right, { tone: "purple", dashed: true, head: false });
  const save = (axis, theta) => {
    model.set("axis", axis.map((c) => Number(c.toFixed(3))));
    model.set("theta", Number(theta.toFixed(1)));
    model.save_changes();
  };
  const axisHandle = directionHandle(left, frame, { tone: "purple", name: "the axis v̂", radius: 1.5,
    get: () => model.get("axis"), set: (unit) => save(unit, model.get("theta")) });
  const lift = (point) => {  // q from its image: its axis and angle (θ in [0°, 360°]; at 1 the axis stays)
    const [x, y, z, angle] = axis_and_angle(f, ...inverse_stereographic_projection(f, ...point));
    save(angle === 0 ? model.get("axis") : [x, y, z], degrees(angle));
  };
  const qHandle = handle(right, frame, { tone: "orange", name: "the point q", step: 0.05, bigStep: 0.25,
    moveTo: (point) => lift(point.map((c) => Math.max(-SHOWN, Math.min(SHOWN, c)))) });
  const slider = rangeControl(frame, { label: "θ (degrees)", min: 0, max: 720, step: 1, get: () => model.get("theta"),
                                       set: (theta) => save(model.get("axis"), theta), format: (theta) => `θ = ${decimal(theta, 0)}°` });
  playControl(frame, { what: "θ", advance: (seconds) => save(model.get("axis"), (model.get("theta") + 90 * seconds) % 720) });
  resetViewControl(frame, left);

  const draw = () => {
    const axis = model.get("axis"), theta = model.get("theta");
    const { lines, notes, summary, q, unit, where } = describe(axis, theta);
    axisLine.update(unit.map((c) => -1.5 * c), unit.map((c) => 1.5 * c));
    axisHandle.update(unit);
    object.update(q);
    track.update(unit.map((c) => -SHOWN * c), unit.map((c) => SHOWN * c));
    qHandle.update(where.shown, where.p ? vectorText(where.p, 2) : "at infinity");
    slider.update();
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ axis, theta });
  };
  left.onRedraw(draw);
  for (const name of ["axis", "theta"]) model.on(`change:${name}`, draw);
  left.redraw();
  right.redraw();
}

export default { render };
