// Chapter 9: slerp's two ways on S³. Between chapter 6's q₁ and q₂ (q₁·q₂ < 0), the short way (to −q₂,
// the compiled formula shortest_slerp) and eq. 98 as written (to q₂, slerp) are two arcs of one great
// circle, which projects to a circle. The object (first scene) is at the way chosen; its quaternion moves
// on the arcs (second scene). Drag either point along its arc, or set t. Q1 and Q2 come from the Python
// class, with OMEGA, the angle in degrees between them on S³; s3_view.js draws the projection.

const SAMPLES = 121;
const along = (short, t) => (short ? shortest_slerp(f, ...Q1, ...Q2, t) : slerp(f, ...Q1, ...Q2, t));

function describe(t, way) {
  const short = along(true, t), long = along(false, t);
  const lines = [`t = ${decimal(t, 2)}; the object takes ${way === "short" ? "the short way" : "the long way"}`,
                 `short way: q = ${quaternionText(short)}, ${projectedText(projectedPoint(short))}`,
                 `long way: q = ${quaternionText(long)}, ${projectedText(projectedPoint(long))}`];
  const notes = [];
  if (t === 1) notes.push("t = 1: the two ways end at q₂ and −q₂, antipodes of S³ and the same orientation of the object.");
  else if (t === 0) notes.push("t = 0: both ways start at q₁, and leave it in opposite directions along one great circle.");
  else notes.push("Both ways run on the one great circle through q₁ and q₂; the short way covers a quarter of what the long way does.");
  return { lines, notes, short, long, summary: `t ${decimal(t, 2)}` };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "Slerp's short and long ways, as arcs of a great circle of S³ in projection",
    caption: "First scene: the object, turned by slerp the way chosen. Second scene: the great circle through q₁ and q₂, "
             + "projected (grey), the short way in green and the long way in orange, dashed. Drag either moving point along "
             + "its arc (or Tab to it: the arrow keys move it), or set t with the slider or Play. The two scenes turn together.",
    wide: true,
  });
  const left = sceneView(frame, { limit: 1.8, title: "the object" });
  const right = sceneView(frame, { limit: SHOWN, title: "q, projected", camera: left.camera });
  const object = turnedObject(left);
  unitCircles(right);
  // the whole great circle: slerp as written, run on past t = 1 until it has gone once round (tΩ = 360°)
  curveInPicture(right, { tone: "grey" }).update(Array.from({ length: 361 }, (_, n) => along(false, (n / 360) * (360 / OMEGA))));
  const arcs = { short: curveInPicture(right, { tone: "green" }), long: curveInPicture(right, { tone: "orange", dashed: true }) };
  const ts = Array.from({ length: SAMPLES }, (_, n) => n / (SAMPLES - 1));
  arcs.short.update(ts.map((t) => along(true, t)));
  arcs.long.update(ts.map((t) => along(false, t)));
  for (const [q, label] of [[Q1, "q₁"], [Q2, "q₂"], [Q2.map((c) => -c), "−q₂"]]) {
    const { shown } = projectedPoint(q);
    arrow3(right, { tone: "grey", label, head: false }).update(shown.map((c) => 0.97 * c), shown);
  }
  const setT = (t, way = model.get("way")) => { model.set("way", way); model.set("t", Number(t.toFixed(3))); model.save_changes(); };
  const handles = ["short", "long"].map((way) => handle(right, frame, { tone: way === "short" ? "green" : "orange", name: `the ${way} way's q`,
    dragTo: (event) => ts[nearestOnScreen(right, event, ts.map((t) => projectedPoint(along(way === "short", t)).shown),
                                          Math.round(model.get("t") * (SAMPLES - 1)), 12)],
    moveTo: (t) => setT(t, way),
    keys: ([dx, dy], size) => setT(Math.max(0, Math.min(1, model.get("t") + (dx || dy) * size)), way), step: 0.01, bigStep: 0.1 }));
  const slider = rangeControl(frame, { label: "t", min: 0, max: 1, step: 0.01, get: () => model.get("t"), set: (t) => setT(t),
                                       format: (t) => `t = ${decimal(t, 2)}` });
  playControl(frame, { what: "t", advance: (seconds) => setT((model.get("t") + 0.25 * seconds) % 1) });
  const choice = element("div", { class: "qb-choice", role: "group", "aria-label": "The object's way" }, frame.controls);
  const ways = [["short", "the object: the short way"], ["long", "the object: the long way"]].map(([key, text]) => {
    const button = element("button", { type: "button", "aria-describedby": frame.stateId }, choice, text);
    button.addEventListener("click", () => setT(model.get("t"), key));
    return [key, button];
  });
  resetViewControl(frame, left);

  const draw = () => {
    const t = model.get("t"), way = model.get("way");
    const { lines, notes, summary, short, long } = describe(t, way);
    const q = way === "short" ? short : long;
    object.update(q);
    handles[0].update(projectedPoint(short).shown, `t = ${decimal(t, 2)}`);
    handles[1].update(projectedPoint(long).shown, `t = ${decimal(t, 2)}`);
    slider.update();
    for (const [key, button] of ways) button.setAttribute("aria-pressed", String(key === way));
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ t, way });
  };
  left.onRedraw(draw);
  for (const name of ["t", "way"]) model.on(`change:${name}`, draw);
  left.redraw();
  right.redraw();
}

export default { render };
