// Chapter 6: slerp against nlerp and lerp. q₁ and q₂ are orientations, each an axis and an angle
// (eq. 88). At t, slerp (eq. 98, the compiled formulas slerp and shortest_slerp) turns the object at
// constant speed; nlerp (the normalised lerp) follows the same great circle at another pace, and lerp
// itself leaves the unit sphere. The short way takes −q₂ when q₁·q₂ < 0 (§7.1.4); "eq. 98 as written"
// does not. The plot beside the scene follows t.
// LIMIT, AXIS_LENGTH, BOX, FIN, FACES, COLOURS and NOSE come from the Python class.

const degreesTurned = (from, to) => 2 * degrees(angle_between(f, ...from, ...to)[0]);

/** The three interpolations at t, the way chosen, and how far each has turned. */
function interpolate(q1, q2, t, short) {
  const flip = short ? f.sign(dot(f, ...q1, ...q2)[0]) : 1;
  const target = q2.map((c) => flip * c);
  const slerped = short ? shortest_slerp(f, ...q1, ...q2, t) : slerp(f, ...q1, ...q2, t);
  const lerped = lerp(f, ...q1, ...target, t);
  const stuck = through_zero(f, ...q1, ...target, t)[0];  // (1 − t) q₁ + t q₂ = 0: nlerp has no direction
  const nlerped = stuck ? null : (short ? shortest_nlerp(f, ...q1, ...q2, t) : nlerp(f, ...q1, ...q2, t));
  return { target, slerped, nlerped, lerped, norm: norm(f, ...lerped)[0],
           slerpTurned: degreesTurned(q1, slerped), nlerpTurned: nlerped && degreesTurned(q1, nlerped), total: degreesTurned(q1, target) };
}

function describe(state) {
  const keys = [[state.axis1, state.angle1], [state.axis2, state.angle2]].map(([axis, angle]) => {
    const unit = unit_vector(f, ...axis).slice(0, 3);
    return { unit, q: axis_angle_quaternion(f, ...unit, radians(angle)), angle };
  });
  const [q1, q2] = keys.map((key) => key.q);
  const short = state.way === "short";
  const at = interpolate(q1, q2, state.t, short);
  const cosine = dot(f, ...q1, ...q2)[0];
  const of = `of ${decimal(at.total, 1)}°`;
  const lines = [...keys.map(({ unit, q, angle }, n) => `q${"₁₂"[n]} = ${decimal(angle, 1)}° about ${vectorText(unit)} = ${quaternionText(q)}`),
                 `q₁·q₂ = ${decimal(cosine)}; t = ${decimal(state.t, 2)}`,
                 `slerp: ${quaternionText(at.slerped)}, turned ${decimal(at.slerpTurned, 1)}° ${of}`,
                 at.nlerped ? `nlerp: ${quaternionText(at.nlerped)}, turned ${decimal(at.nlerpTurned, 1)}° ${of}`
                            : "nlerp: none, since (1 − t) q₁ + t q₂ = 0 has no direction",
                 `lerp: ${quaternionText(at.lerped)}, |lerp| = ${decimal(at.norm)}`];
  const notes = [];
  if (cosine < 0 && short) notes.push(`q₁·q₂ < 0: slerp takes −q₂, the same orientation, the short way: ${decimal(at.total, 0)}°.`);
  else if (cosine < 0) notes.push(`q₁·q₂ < 0, and eq. 98 as written goes to q₂ itself: the long way round, ${decimal(at.total, 0)}° `
                                  + `instead of ${decimal(360 - at.total, 0)}°.`);
  else notes.push("q₁·q₂ ≥ 0: the arc to q₂ is already the short one; both ways agree.");
  if (!at.nlerped) notes.push("q₂ = −q₁ and t = ½: lerp passes through 0, and nlerp cannot normalise it.");
  else if (Math.abs(at.nlerpTurned - at.slerpTurned) >= 0.5) {
    notes.push(`nlerp is ${at.nlerpTurned < at.slerpTurned ? "behind" : "ahead of"} slerp by ${decimal(Math.abs(at.nlerpTurned - at.slerpTurned), 1)}°: `
               + "on the same arc, it is slow near the ends and fast in the middle.");
  }
  if (at.norm < 0.999) notes.push(`lerp's quaternion has length ${decimal(at.norm)}: it has left the unit sphere.`);
  return { lines, notes, keys, at, q1, q2, summary: `t ${decimal(state.t, 2)}: slerp turned ${decimal(at.slerpTurned, 0)} degrees of ${decimal(at.total, 0)}` };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "An object turned from q₁ to q₂ by slerp, with nlerp and lerp beside it",
    caption: "The box is at slerp(q₁, q₂, t); its nose traces the dashed path from q₁ to q₂, with the nose under nlerp "
             + "in orange. Drag the axes of q₁ and q₂ over their sphere (or Tab to them: the arrow keys turn them, with "
             + "Shift further), set their angles, t and the way with the controls. The plot shows the share of the turn "
             + "done by slerp and nlerp, and the length of lerp's quaternion, against t. All are computed in this page "
             + "by the core's formulas.",
    wide: true,
  });
  const scene = sceneView(frame, { limit: LIMIT, title: "the object" });
  const object = turnedObject(scene);
  const trail = path3(scene, { tone: "grey", dashed: true });
  const marks = {
    axis1: arrow3(scene, { tone: "blue", dashed: true, head: false }), axis2: arrow3(scene, { tone: "purple", dashed: true, head: false }),
    nose1: arrow3(scene, { tone: "blue", label: "q₁" }), nose2: arrow3(scene, { tone: "purple", label: "q₂" }),
    slerp: arrow3(scene, { tone: "green", label: "slerp" }), nlerp: arrow3(scene, { tone: "orange" }),  // beside slerp's: one label
  };
  const chart = lineChart(frame, { title: "against t", x: [0, 1], y: [0, 1], xLabel: "t", yLabel: "share of the turn; |lerp|",
                                   xTicks: [0, 0.5, 1], yTicks: [0, 0.5, 1],
                                   series: [{ tone: "green", label: "slerp" }, { tone: "orange", label: "nlerp", dashed: true },
                                            { tone: "purple", label: "|lerp|" }] });
  const save = (name, value) => { model.set(name, value.map((v) => Number(v.toFixed(3)))); model.save_changes(); };
  const handles = [1, 2].map((n) => directionHandle(scene, frame, {
    tone: n === 1 ? "blue" : "purple", name: `the axis of q${"₁₂"[n - 1]}`, radius: AXIS_LENGTH,
    get: () => model.get(`axis${n}`), set: (unit) => save(`axis${n}`, unit) }));
  const setNumber = (name, digits) => (value) => { model.set(name, Number(value.toFixed(digits))); model.save_changes(); };
  const sliders = [
    ...[1, 2].map((n) => rangeControl(frame, { label: `the angle of q${"₁₂"[n - 1]} (degrees)`, min: 0, max: 360, step: 1,
      get: () => model.get(`angle${n}`), set: setNumber(`angle${n}`, 1), format: (value) => `${decimal(value, 0)}°` })),
    rangeControl(frame, { label: "t", min: 0, max: 1, step: 0.01, get: () => model.get("t"), set: setNumber("t", 3),
                          format: (value) => `t = ${decimal(value, 2)}` }),
  ];
  playControl(frame, { what: "t", advance: (seconds) => setNumber("t", 3)((model.get("t") + 0.25 * seconds) % 1) });
  const choice = element("div", { class: "qb-choice", role: "group", "aria-label": "The way round" }, frame.controls);
  const ways = [["short", "the short way (−q₂ if q₁·q₂ < 0)"], ["long", "eq. 98 as written"]].map(([key, text]) => {
    const button = element("button", { type: "button", "aria-describedby": frame.stateId }, choice, text);
    button.addEventListener("click", () => { model.set("way", key); model.save_changes(); });
    return [key, button];
  });
  resetViewControl(frame, scene);

  const draw = () => {
    const state = Object.fromEntries(["axis1", "angle1", "axis2", "angle2", "t", "way"].map((name) => [name, model.get(name)]));
    const { lines, notes, summary, keys, at, q1, q2 } = describe(state);
    const short = state.way === "short";
    trail.update(Array.from({ length: 49 }, (_, n) => rotated(f, ...interpolate(q1, q2, n / 48, short).slerped, ...NOSE)));
    keys.forEach(({ unit }, n) => { marks[`axis${n + 1}`].update([0, 0, 0], unit.map((c) => AXIS_LENGTH * c)); handles[n].update(unit); });
    marks.nose1.update([0, 0, 0], rotated(f, ...q1, ...NOSE));
    marks.nose2.update([0, 0, 0], rotated(f, ...q2, ...NOSE));
    marks.slerp.update([0, 0, 0], rotated(f, ...at.slerped, ...NOSE));
    marks.nlerp.group.style.display = at.nlerped ? "" : "none";
    if (at.nlerped) marks.nlerp.update([0, 0, 0], rotated(f, ...at.nlerped, ...NOSE));
    object.update(at.slerped);
    // the plot: the share of the turn done (turned / total; t itself where there is no turn) and |lerp|
    const share = (turned, t) => (at.total > 1e-9 ? turned / at.total : t);
    const samples = Array.from({ length: 41 }, (_, n) => [n / 40, interpolate(q1, q2, n / 40, short)]);
    chart.update([samples.map(([t, s]) => [t, share(s.slerpTurned, t)]),
                  samples.filter(([, s]) => s.nlerped).map(([t, s]) => [t, share(s.nlerpTurned, t)]),
                  samples.map(([t, s]) => [t, s.norm])], state.t,
                 [share(at.slerpTurned, state.t), at.nlerped ? share(at.nlerpTurned, state.t) : null, at.norm]);
    sliders.forEach((slider) => slider.update());
    for (const [key, button] of ways) button.setAttribute("aria-pressed", String(key === state.way));
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify(state);
  };
  scene.onRedraw(draw);
  for (const name of ["axis1", "angle1", "axis2", "angle2", "t", "way"]) model.on(`change:${name}`, draw);
  scene.redraw();
}

export default { render };
