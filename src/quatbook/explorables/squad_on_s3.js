// Chapter 9: SQUAD and piecewise slerp on S³. Through chapter 7's five keys (KEYS, from the Python
// class), both paths in projection: piecewise slerp is a chain of great-circle arcs meeting at corners,
// SQUAD one smooth curve. The object (first scene) is at SQUAD(u); drag either moving point along its
// path, or set u. key_paths.js computes the paths, s3_view.js draws the projection.

function describe(u) {
  const path = paths(KEYS);
  const last = KEYS.length - 1, i = Math.min(Math.floor(u), last - 1);
  const on = { squad: path.squad(u), slerp: path.slerp(u) };
  const lines = [`u = ${decimal(u, 2)}: from q${SUBSCRIPTS[i]} to q${SUBSCRIPTS[i + 1]}`,
                 `SQUAD: q = ${quaternionText(on.squad)}, ${projectedText(projectedPoint(on.squad))}`,
                 `piecewise slerp: q = ${quaternionText(on.slerp)}, ${projectedText(projectedPoint(on.slerp))}`];
  const key = Math.round(u);
  const notes = [Math.abs(u - key) < 1e-9
    ? `u = ${key}: both paths pass through the key q${SUBSCRIPTS[key]}${key > 0 && key < last ? "; piecewise slerp turns a corner here, SQUAD does not" : ""}.`
    : "Piecewise slerp runs along arcs of great circles, which project to arcs of circles; SQUAD bends smoothly through the keys."];
  return { lines, notes, path, on, summary: `u ${decimal(u, 2)}` };
}

function render({ model, el }) {
  addStyle();
  const last = KEYS.length - 1;
  const frame = figureFrame(el, {
    label: "SQUAD and piecewise slerp through five keys, on the 3-sphere in projection",
    caption: "First scene: the object at SQUAD(u). Second scene: the keys and both paths through them, projected: SQUAD in "
             + "green, piecewise slerp in orange, dashed, with the unit sphere's great circles for scale. Drag either moving "
             + "point along its path (or Tab to it: the arrow keys move it), or set u with the slider or Play. The two scenes "
             + "turn together.",
    wide: true,
  });
  const left = sceneView(frame, { limit: 1.8, title: "the object" });
  const right = sceneView(frame, { limit: SHOWN, title: "q, projected", camera: left.camera });
  const object = turnedObject(left);
  unitCircles(right);
  const path = paths(KEYS);
  const us = Array.from({ length: 40 * last + 1 }, (_, n) => n / 40);
  curveInPicture(right, { tone: "green" }).update(us.map(path.squad));
  curveInPicture(right, { tone: "orange", dashed: true }).update(us.map(path.slerp));
  continuous(KEYS).forEach((key, n) => {
    const { shown } = projectedPoint(key);
    arrow3(right, { tone: "purple", label: `q${SUBSCRIPTS[n]}`, head: false }).update(shown.map((c) => 0.98 * c), shown);
  });
  const setU = (u) => { model.set("u", Number(u.toFixed(3))); model.save_changes(); };
  const handles = ["squad", "slerp"].map((name) => handle(right, frame, { tone: name === "squad" ? "green" : "orange",
    name: name === "squad" ? "SQUAD's q" : "piecewise slerp's q",
    dragTo: (event) => us[nearestOnScreen(right, event, us.map((u) => projectedPoint(path[name](u)).shown), Math.round(model.get("u") * 40), 10)],
    moveTo: setU, keys: ([dx, dy], size) => setU(Math.max(0, Math.min(last, model.get("u") + (dx || dy) * size))), step: 0.05, bigStep: 0.25 }));
  const slider = rangeControl(frame, { label: "u (key i at u = i)", min: 0, max: last, step: 0.01, get: () => model.get("u"), set: setU,
                                       format: (u) => `u = ${decimal(u, 2)}` });
  playControl(frame, { what: "u", advance: (seconds) => setU((model.get("u") + 0.5 * seconds) % last) });
  resetViewControl(frame, left);

  const draw = () => {
    const u = model.get("u");
    const { lines, notes, summary, on } = describe(u);
    object.update(on.squad);
    handles.forEach((control, n) => control.update(projectedPoint(on[n ? "slerp" : "squad"]).shown, `u = ${decimal(u, 2)}`));
    slider.update();
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ u });
  };
  left.onRedraw(draw);
  model.on("change:u", draw);
  left.redraw();
  right.redraw();
}

export default { render };
