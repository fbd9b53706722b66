// Chapter 8: gimbal lock, by turning the rings. Drag a ring's handle round it (or Tab to it and use
// the arrow keys) to set yaw, pitch or roll; at pitch ±90° the roll ring lands on the yaw ring, and
// the direction that no angle can turn about any more is drawn as "lost". The rings are drawn by
// gimbal_rings.js; q and the angles read back come from the compiled formulas euler_quaternion and
// euler_angles (the core's from_euler and to_euler).

function describe(yaw, pitch, roll) {
  const turns = gimbalTurns(yaw, pitch, roll);
  const back = euler_angles(f, ...turns.q, 0, 1, 2, 1, 1e-6).map(degrees);  // to_euler(q, atol=1e-6), z-y′-x″
  const lines = [`yaw ψ = ${decimal(yaw, 0)}°, pitch β = ${decimal(pitch, 0)}°, roll φ = ${decimal(roll, 0)}°`,
                 `q = from_euler(ψ, β, φ) = ${quaternionText(turns.q)}`,
                 `angle between the yaw axis and the roll axis: ${decimal(turns.between, 1)}°`,
                 `to_euler(q) gives back (${back.map((angle) => `${decimal(angle, 1)}°`).join(", ")})`];
  const notes = [];
  if (turns.locked) {
    notes.push(pitch > 0
      ? "pitch = 90°: gimbal lock. The roll axis is the yaw axis reversed: yaw and roll now turn about one line, and only ψ − φ counts."
      : "pitch = −90°: gimbal lock. The roll axis is the yaw axis: yaw and roll now turn about one line, and only ψ + φ counts.");
    notes.push(`No angle turns the object about the lost direction ${vectorText(turns.lost, 2)}; to_euler sets roll to 0 and gives yaw the whole turn.`);
  } else if (Math.abs(pitch) >= 75) {
    notes.push(`The roll axis is ${decimal(turns.between, 0)}° from the line of the yaw axis: at pitch ±90° they meet.`);
  } else {
    notes.push("Three independent axes: each ring turns the object in its own direction.");
  }
  return { lines, notes, summary: turns.locked ? `pitch ${decimal(pitch, 0)} degrees: gimbal lock` : `yaw ${decimal(yaw, 0)}, pitch ${decimal(pitch, 0)}, roll ${decimal(roll, 0)} degrees` };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "Yaw, pitch and roll as three rings, and gimbal lock",
    caption: "Each ring is the path along which one turn moves things, about that turn's axis (dashed) in the world frame: "
             + "yaw in blue, pitch in green, roll in orange. Drag a ring's handle round it (or Tab to it: the arrow keys turn "
             + "it by 1°, with Shift by 15°), or use the sliders. Drag the background, or Tab to the scene and use the arrow "
             + "keys, to see it from another side. q and the angles read back are computed in this page by the core's formulas.",
  });
  const scene = sceneView(frame, { limit: LIMIT, title: "" });
  const set = (name, value) => { model.set(name, gimbalAngle(name, value)); model.save_changes(); };
  const rings = gimbalRings(scene, { frame, set });
  const sliders = [["yaw", "yaw ψ", -180, 180], ["pitch", "pitch β", -90, 90], ["roll", "roll φ", -180, 180]].map(([name, label, min, max]) =>
    rangeControl(frame, { label: `${label} (degrees)`, min, max, step: 1, get: () => model.get(name),
                          set: (value) => { model.set(name, value); model.save_changes(); }, format: (value) => `${label} = ${decimal(value, 0)}°` }));
  resetViewControl(frame, scene);

  const draw = () => {
    const yaw = model.get("yaw"), pitch = model.get("pitch"), roll = model.get("roll");
    rings.update(yaw, pitch, roll);
    const { lines, notes, summary } = describe(yaw, pitch, roll);
    sliders.forEach((slider) => slider.update());
    frame.figure.classList.toggle("qb-alert", Math.abs(Math.cos(radians(pitch))) <= 1e-6);
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ yaw, pitch, roll });
  };
  scene.onRedraw(draw);
  for (const name of ["yaw", "pitch", "roll"]) model.on(`change:${name}`, draw);
  scene.redraw();
}

export default { render };
