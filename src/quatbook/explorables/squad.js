// Chapter 7: SQUAD against piecewise slerp, through keys the reader drags. Each key is an orientation;
// its handle is where it points the object's nose, and dragging the handle turns the key by the
// shortest arc (the compiled formula shortest_arc) that takes the nose there. SQUAD (eq. 103, with the
// control points of eq. 101: the compiled formulas squad and squad_control_point) and piecewise slerp
// (eq. 98) are evaluated at u; the plot of |ω| beside the path follows u.
// LIMIT, BOX, FIN, FACES, COLOURS, NOSE and STEP (the step of u for |ω|) come from the Python class;
// the paths through the keys from key_paths.js.

/** |ω| at u in degrees per unit u: the angle turned over the next STEP of u (the last STEP at the end). */
function speedAt(path, u, last) {
  const [a, b] = u + STEP <= last ? [u, u + STEP] : [u - STEP, u];
  return degrees(rotation_angle(f, ...path(a), ...path(b))[0]) / STEP;
}

function describe(keys, u) {
  const last = keys.length - 1;
  const path = paths(keys);
  const i = Math.min(Math.floor(u), last - 1);
  const at = { squad: path.squad(u), slerp: path.slerp(u) };
  const speed = { squad: speedAt(path.squad, u, last), slerp: speedAt(path.slerp, u, last) };
  const lines = [`u = ${decimal(u, 2)}: from q${SUBSCRIPTS[i]} to q${SUBSCRIPTS[i + 1]}, t = ${decimal(u - i, 2)}`,
                 `SQUAD: ${quaternionText(at.squad)}`, `piecewise slerp: ${quaternionText(at.slerp)}`,
                 `|ω|: SQUAD ${decimal(speed.squad, 1)}°, piecewise slerp ${decimal(speed.slerp, 1)}° per unit u`];
  const notes = [];
  const key = Math.round(u);
  if (Math.abs(u - key) < 1e-9) {
    notes.push(`u = ${key}: both curves pass through the key q${SUBSCRIPTS[key]}.`);
    if (key > 0 && key < last) {
      const before = speedAt(path.slerp, key - STEP, last), after = speedAt(path.slerp, key, last);
      notes.push(`Piecewise slerp's |ω| jumps here, from ${decimal(before, 0)}° to ${decimal(after, 0)}° per unit u; SQUAD's does not.`);
    }
  } else {
    notes.push("Between two keys piecewise slerp turns at one speed about one axis, and changes both at the next key; "
               + "SQUAD bends through the keys with no jump in |ω|.");
  }
  return { lines, notes, path, at, summary: `u ${decimal(u, 2)}: SQUAD ${decimal(speed.squad, 0)}, slerp ${decimal(speed.slerp, 0)} degrees per unit u` };
}

function render({ model, el }) {
  addStyle();
  const keyCount = model.get("keyframes").length, last = keyCount - 1;
  const frame = figureFrame(el, {
    label: "A path through key orientations: SQUAD against piecewise slerp",
    caption: "The box is at SQUAD(u). Its nose traces the green path through the keys' noses (the handles), and piecewise "
             + "slerp's nose the orange dashed one. Drag a key's handle to turn that key (or Tab to it: the arrow keys turn "
             + "it, with Shift further), and set u with the slider or Play. The plot shows the angular speed |ω| of both "
             + "paths against u; its cursor follows u. All are computed in this page by the core's formulas.",
    wide: true,
  });
  const scene = sceneView(frame, { limit: LIMIT, title: "the path" });
  const object = turnedObject(scene);
  const trails = { squad: path3(scene, { tone: "green" }), slerp: path3(scene, { tone: "orange", dashed: true }) };
  const noses = { squad: arrow3(scene, { tone: "green", label: "SQUAD" }), slerp: arrow3(scene, { tone: "orange" }) };
  const chart = lineChart(frame, { title: "|ω| against u", x: [0, last], y: [0, 100], xLabel: "u", yLabel: "|ω| (° per unit u)",
                                   xTicks: Array.from({ length: keyCount }, (_, n) => n),
                                   yTicks: ([, top]) => [0, top / 2, top],
                                   series: [{ tone: "green", label: "SQUAD" }, { tone: "orange", label: "slerp", dashed: true }] });
  const radius = Math.hypot(...NOSE);
  const noseOf = (key) => unit_vector(f, ...rotated(f, ...unitKey(key), ...NOSE)).slice(0, 3);
  const turnKey = (n, direction) => {  // the shortest arc from the key's nose to `direction`, then the key
    const keys = model.get("keyframes").map((key) => [...key]);
    const turned = normalized(f, ...hamilton_product(f, ...shortest_arc(f, ...noseOf(keys[n]), ...direction), ...unitKey(keys[n])));
    keys[n] = turned.map((c) => Number(c.toFixed(4)));
    model.set("keyframes", keys); model.save_changes();
  };
  const handles = Array.from({ length: keyCount }, (_, n) => directionHandle(scene, frame, {
    tone: "purple", name: `the key q${SUBSCRIPTS[n]}`, radius, get: () => noseOf(model.get("keyframes")[n]), set: (unit) => turnKey(n, unit) }));
  const labels = Array.from({ length: keyCount }, (_, n) => arrow3(scene, { tone: "purple", label: `q${SUBSCRIPTS[n]}`, dashed: true, head: false }));
  const setU = (u) => { model.set("u", Number(u.toFixed(3))); model.save_changes(); };
  const slider = rangeControl(frame, { label: "u (key i at u = i)", min: 0, max: last, step: 0.01, get: () => model.get("u"), set: setU,
                                       format: (u) => `u = ${decimal(u, 2)}` });
  playControl(frame, { what: "u", advance: (seconds) => setU((model.get("u") + 0.5 * seconds) % last) });
  resetViewControl(frame, scene);

  const draw = () => {
    const keys = model.get("keyframes"), u = model.get("u");
    const { lines, notes, summary, path, at } = describe(keys, u);
    const samples = Array.from({ length: 40 * last + 1 }, (_, n) => n / 40);
    for (const name of ["squad", "slerp"]) {
      trails[name].update(samples.map((v) => rotated(f, ...path[name](v), ...NOSE)));
      noses[name].update([0, 0, 0], rotated(f, ...at[name], ...NOSE));
    }
    keys.forEach((key, n) => { const nose = noseOf(key); handles[n].update(nose); labels[n].update(nose.map((c) => radius * c), nose.map((c) => 1.12 * radius * c)); });  // a tick outward from the handle, and its name
    object.update(at.squad);
    // the plot: |ω| between neighbouring samples, at their midpoints, for both paths
    const speeds = ["squad", "slerp"].map((name) => samples.slice(1).map((v, n) =>
      [(v + samples[n]) / 2, degrees(rotation_angle(f, ...path[name](samples[n]), ...path[name](v))[0]) * 40]));
    const highest = Math.max(1, ...speeds.flat().map(([, speed]) => speed));
    const top = Math.ceil(highest / 50) * 50;
    chart.update(speeds, u, ["squad", "slerp"].map((name) => speedAt(path[name], u, last)), [0, top]);
    slider.update();
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ keyframes: keys, u });
  };
  scene.onRedraw(draw);
  for (const name of ["keyframes", "u"]) model.on(`change:${name}`, draw);
  scene.redraw();
}

export default { render };
