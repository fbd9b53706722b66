// Kinematics: a body turning at a constant angular velocity ω (world frame), from q₀ = 1. Its exact
// orientation is q(t) = exp(½ ω t) (eq. 92; the compiled formula exponential_step with the step t),
// and beside it three integrators of q̇ = ½ ω q step along with the step dt, not normalised (the
// compiled formulas euler_step, midpoint_step and rk4_step, in a loop of at most T_MAX/dt steps), to
// the step nearest t. Left: space, with ω (drag its tip), the body turned by the exact q(t), and the
// body's x axis under each method. Right: q on the 3-sphere in projection (s3_view.js): the exact
// path of q(s) for 0 ≤ s ≤ t, and each method's points q̂ₖ = qₖ/|qₖ|. The two scenes share one camera.
// LIMIT (the largest |ω|, the left scene's extent), T_MAX, DT_CHOICES, COARSE and the object come
// from the Python class (quatbook.explorables.kinematics).

const METHODS = [
  { name: "Euler", step: euler_step, tone: "orange", radius: 0.075 },
  { name: "midpoint", step: midpoint_step, tone: "grey", radius: 0.058 },
  { name: "RK4", step: rk4_step, tone: "blue", radius: 0.042 },
];
const X_LENGTH = 1.7;  // the body's x axis, drawn this long

/** The number of steps of length dt nearest t, a tie going up (the twin of kinematics.steps_to). */
const stepsTo = (t, dt) => Math.floor(t / dt + 0.5 + 1e-9);
/** q(t) = exp(½ ω t) q₀ with q₀ = 1: one exact step of length t (world frame, not normalised: it is unit). */
const exactAt = (omega, t) => exponential_step(f, 1, 0, 0, 0, ...omega, t, 0, 0);

function describe(omega, t, dt) {
  const speed = unit_vector(f, ...omega)[3];
  const n = stepsTo(t, dt);
  const exact = exactAt(omega, t), exactStep = exactAt(omega, n * dt);
  const runs = METHODS.map((method) => {
    const qs = [[1, 0, 0, 0]];
    for (let k = 0; k < n; k++) qs.push(method.step(f, ...qs[k], ...omega, dt, 0, 0));
    const q = qs[n];
    return { ...method, qs, q, error: degrees(rotation_angle(f, ...normalized(f, ...q), ...exactStep)[0]),
             drift: norm(f, ...q)[0] - 1 };
  });
  const lines = [`ω = ${vectorText(omega)} rad/s, |ω| = ${decimal(speed)} rad/s`,
                 `t = ${decimal(t, 2)} s: q(t) = exp(½ ω t) = ${quaternionText(exact)}`,
                 `dt = ${decimal(dt, 2)} s: n = ${n} ${n === 1 ? "step" : "steps"}, to n dt = ${decimal(n * dt, 2)} s`,
                 ...runs.map(({ name, q, error, drift }) => `${name}: qₙ = ${quaternionText(q)}, off by ${decimal(error, 2)}°, `
                                                         + `|qₙ| − 1 = ${decimal(drift)}`)];
  const notes = [];
  const [euler, , rk4] = runs;
  if (speed === 0) notes.push("ω = 0: nothing turns. q stays 1, and every method is exact: no error and no drift.");
  else if (n === 0) {
    notes.push(t === 0 ? "t = 0: every method starts at q₀ = 1, on the unit sphere, and so does the exact q."
                       : `t = ${decimal(t, 2)} s is nearer 0 than one step: no step is taken yet, every method is still at q₀ = 1.`);
  } else {
    const factor = Math.sqrt(1 + (speed * dt / 2) ** 2);
    notes.push(`Euler's drift: each step multiplies |q| by √(1 + (|ω| dt/2)²) = ${decimal(factor, 4)}, so after n = ${n} steps `
               + `|qₙ| = ${decimal(factor, 4)}${superscript(n)} = ${decimal(euler.drift + 1)}: the readout's |qₙ| − 1 = ${decimal(euler.drift)}.`);
    notes.push("For a constant ω each step turns about ω̂ and scales, so the points q̂ₖ stay on the exact path: Euler's fall behind, "
               + "by 2 atan(|ω| dt/2) instead of |ω| dt a step.");
  }
  if (speed * dt > COARSE) notes.push(`|ω| dt = ${decimal(speed * dt, 2)} rad per step: the step is too coarse. `
                                      + `Even RK4 is ${decimal(rk4.error, 2)}° off, and Euler ${decimal(euler.error, 2)}°.`);
  const summary = `t ${decimal(t, 1)} seconds: Euler ${decimal(euler.error, 1)} degrees off, drift ${decimal(euler.drift)}; `
                  + `RK4 ${decimal(rk4.error, 1)} degrees off`;
  return { lines, notes, summary, exact, runs, speed, n };
}

/** Dots at points of a projected scene (quaternions, normalised for the projection), as one path of circles. */
function dots3(scene, { tone, radius }) {
  const path = element("svg:path", { class: `qb-tone-${tone}`, style: "fill: currentColor; stroke: none" }, scene.layers.drawn);
  return {
    update(quaternions) {
      path.setAttribute("d", quaternions.map((q) => {
        const [x, y] = scene.at(projectedPoint(normalized(f, ...q)).shown);
        return `M${x - radius},${y} a${radius},${radius} 0 1 0 ${2 * radius},0 a${radius},${radius} 0 1 0 ${-2 * radius},0`;
      }).join(" "));
    },
  };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "A body turning at a constant angular velocity, and three integrators beside the exact turn",
    caption: "First scene: space, with the angular velocity ω (purple) and the body turned by the exact q(t) = exp(½ ω t); "
             + "its x axis in green, and where Euler's method (orange), the midpoint rule (grey) and RK4 (blue) put it. "
             + "Second scene: q on the 3-sphere in projection, the exact path of q in green up to t (a ring: q now), and "
             + "each method's points q̂ₖ after every step, in its tone. Drag the tip of ω (or Tab to it: the arrow keys move "
             + "it, with Shift further), set t with the slider or Play, and choose the step dt. The two scenes turn together.",
    wide: true,
  });
  const left = sceneView(frame, { limit: LIMIT + 0.3, title: "space: ω and the body" });
  const right = sceneView(frame, { limit: SHOWN, title: "q, projected", camera: left.camera });
  const object = turnedObject(left);
  const omegaArrow = arrow3(left, { tone: "purple", label: "ω" });
  const trail = path3(left, { tone: "green", dashed: true });
  // the methods' x axes first, the exact one last, on top: a method that keeps to it is hidden under it
  const methodArrows = METHODS.map(({ tone }) => arrow3(left, { tone }));
  const exactArrow = arrow3(left, { tone: "green", label: "x" });
  // a key in the scene's corner, fixed on the screen (the arrows' tips are too close to name each)
  const key = element("svg:g", { class: "qb-key" }, left.layers.drawn);
  [["green", "exact"], ...METHODS.map(({ tone, name }) => [tone, name])].forEach(([tone, text], m) => {
    const row = element("svg:g", { class: `qb-tone-${tone}` }, key);
    element("svg:line", { x1: -2.9, x2: -2.55, y1: -2.82 + 0.3 * m, y2: -2.82 + 0.3 * m }, row);
    element("svg:text", { x: -2.45, y: -2.74 + 0.3 * m, class: "qb-label" }, row, text);
  });
  unitCircles(right);
  const path = curveInPicture(right, { tone: "green" });
  const points = METHODS.map((method) => dots3(right, method));
  const now = element("svg:circle", { r: 0.13, class: "qb-tone-green", style: "fill: none; stroke: currentColor; stroke-width: 0.035" },
                      right.layers.drawn);

  const save = (name, value) => { model.set(name, value); model.save_changes(); };
  const within = (point) => {  // |ω| ≤ LIMIT after rounding to the keyboard's grid
    const length = Math.hypot(...point);
    const scaled = length > LIMIT ? point.map((c) => (c * (LIMIT - 0.001)) / length) : point;
    return scaled.map((c) => Number(c.toFixed(3)));
  };
  const omegaHandle = handle(left, frame, { tone: "purple", name: "the angular velocity ω", step: 0.05, bigStep: 0.25,
                                            moveTo: (point) => save("omega", within(point)) });
  const setT = (t) => save("t", Number(Math.max(0, Math.min(T_MAX, t)).toFixed(2)));
  const slider = rangeControl(frame, { label: "t (seconds)", min: 0, max: T_MAX, step: 0.01, get: () => model.get("t"),
                                       set: setT, format: (t) => `t = ${decimal(t, 2)} s` });
  playControl(frame, { what: "t", advance: (seconds) => setT((model.get("t") + seconds) % T_MAX) });
  const choice = element("div", { class: "qb-choice", role: "group", "aria-label": "The integrators' step dt" }, frame.controls);
  const steps = DT_CHOICES.map((dt) => {
    const button = element("button", { type: "button", "aria-describedby": frame.stateId }, choice, `dt = ${dt} s`);
    button.addEventListener("click", () => save("dt", dt));
    return [dt, button];
  });
  resetViewControl(frame, left);

  const draw = () => {
    const omega = model.get("omega"), t = model.get("t"), dt = model.get("dt");
    const { lines, notes, summary, exact, runs, speed } = describe(omega, t, dt);
    omegaArrow.update([0, 0, 0], omega);
    omegaHandle.update(omega, `${vectorText(omega, 2)} rad/s`);
    object.update(exact);
    const samples = Math.max(2, Math.min(400, Math.ceil((speed * t) / 0.05)));
    const along = Array.from({ length: samples + 1 }, (_, m) => exactAt(omega, (t * m) / samples));
    trail.update(along.map((q) => rotated(f, ...q, X_LENGTH, 0, 0)));
    // the x axis under the exact q, and under each method's (normalised)
    exactArrow.update([0, 0, 0], rotated(f, ...exact, X_LENGTH, 0, 0));
    runs.forEach((run, m) => methodArrows[m].update([0, 0, 0], rotated(f, ...normalized(f, ...run.q), X_LENGTH, 0, 0)));
    path.update(along);
    const [x, y] = right.at(projectedPoint(exact).shown);
    now.setAttribute("cx", x); now.setAttribute("cy", y);
    runs.forEach((run, m) => points[m].update(run.qs));
    slider.update();
    for (const [value, button] of steps) button.setAttribute("aria-pressed", String(value === dt));
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ omega, t, dt });
  };
  left.onRedraw(draw);
  for (const name of ["omega", "t", "dt"]) model.on(`change:${name}`, draw);
  left.redraw();
  right.redraw();
}

export default { render };
