// Chapter 8: the same motion at two pitches. Yaw and roll move together, ψ = φ = a. At the pitch
// on the left (60° as it starts) the object turns; at pitch 90° (right), gimbal lock, it does not
// move at all, since there only ψ − φ counts. Both scenes share one camera. The rings are drawn by
// gimbal_rings.js; q comes from the compiled formula euler_quaternion (the core's from_euler).

function describe(a, pitch) {
  const [free, locked] = [pitch, 90].map((beta) => gimbalTurns(a, beta, a));
  const lines = [`yaw = roll = a = ${decimal(a, 0)}°`,
                 `pitch ${decimal(pitch, 0)}°: q = ${quaternionText(free.q)}`,
                 `pitch 90°: q = ${quaternionText(locked.q)}`];
  const notes = [];
  if (free.locked) notes.push(`At pitch ${decimal(pitch, 0)}° the left-hand object is locked too: ${pitch > 0 ? "it does not move either" : "yaw and roll add, and it turns twice as fast"}.`);
  else notes.push(`At pitch ${decimal(pitch, 0)}° yaw and roll turn about different axes, and the object turns as a changes.`);
  notes.push("At pitch 90° the roll axis is the yaw axis reversed: moving both by a undoes itself, and q stays as it is.");
  return { lines, notes, summary: `a ${decimal(a, 0)} degrees: pitch ${decimal(pitch, 0)}, q ${quaternionText(free.q, 2)}` };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "Yaw and roll moved together, at a free pitch and at the lock",
    caption: "Two objects, with yaw = roll = a: at the pitch you choose in the first scene, at pitch 90° in the second. "
             + "Drag the yaw ring's handle in either scene (or Tab to it: the arrow keys move a), or the first scene's pitch "
             + "handle, or use the sliders. The scenes turn together: drag either background, or Tab to a scene and use "
             + "the arrow keys.",
    wide: true,
  });
  const left = sceneView(frame, { limit: LIMIT, title: "the pitch you choose" });
  const right = sceneView(frame, { limit: LIMIT, title: "pitch 90°: gimbal lock", camera: left.camera });
  const setA = (value) => { model.set("a", Math.max(0, Math.min(90, Math.round(value)))); model.save_changes(); };
  const set = (name, value) => (name === "pitch" ? (model.set("pitch", gimbalAngle("pitch", value)), model.save_changes()) : setA(value));
  const rings = [gimbalRings(left, { frame, set, names: ["yaw", "pitch"] }), gimbalRings(right, { frame, set, names: ["yaw"], where: " at pitch 90°" })];
  const sliders = [
    rangeControl(frame, { label: "a = yaw = roll (degrees)", min: 0, max: 90, step: 1, get: () => model.get("a"), set: setA,
                          format: (value) => `a = ${decimal(value, 0)}°` }),
    rangeControl(frame, { label: "the first scene's pitch (degrees)", min: -90, max: 90, step: 1, get: () => model.get("pitch"),
                          set: (value) => { model.set("pitch", value); model.save_changes(); }, format: (value) => `pitch = ${decimal(value, 0)}°` }),
  ];
  playControl(frame, { what: "a", advance: (seconds) => { model.set("a", (model.get("a") + 30 * seconds) % 90); model.save_changes(); } });
  resetViewControl(frame, left);

  const draw = () => {
    const a = model.get("a"), pitch = model.get("pitch");
    rings[0].update(a, pitch, a);
    rings[1].update(a, 90, a);
    const { lines, notes, summary } = describe(a, pitch);
    sliders.forEach((slider) => slider.update());
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ a, pitch });
  };
  left.onRedraw(draw);
  for (const name of ["a", "pitch"]) model.on(`change:${name}`, draw);
  left.redraw();
  right.redraw();
}

export default { render };
