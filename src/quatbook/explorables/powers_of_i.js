// Chapter 2: step n through the powers of i, and drag z to see i·z, a quarter turn (eq. 14–17).
// iⁿ is found as the core's power_of_i finds it: n multiplications by i (or by i⁻¹ = −i for n < 0),
// each by the compiled formula complex_product (eq. 8).

// LIMIT, the largest |a| and |b| the picture shows, comes from the Python class (javascript.py)

function powerOfI(n) {
  const step = n >= 0 ? [0, 1] : [0, -1];
  let power = [1, 0];
  for (let count = 0; count < ((Math.abs(n) % 4) + 4) % 4; count++) power = complex_product(f, ...power, ...step);
  return power;
}

function describe(n, z) {
  const power = powerOfI(n);
  const iz = complex_product(f, 0, 1, ...z);
  const powerZ = complex_product(f, ...power, ...z);
  const lines = [`i${superscript(n)} = ${complexText(...power, 0)}`, `z = ${complexText(...z)}`,
                 `i·z = ${complexText(...iz)}`, `iⁿ·z = ${complexText(...powerZ)}`];
  const remainder = ((n % 4) + 4) % 4;
  const notes = [`n = ${decimal(n, 0)} leaves the remainder ${remainder} on division by 4, so iⁿ = i${superscript(remainder)}: the powers repeat every four steps.`];
  if (n < 0) notes.push("A negative power multiplies by i⁻¹ = −i: quarter turns the other way (eq. 15).");
  const [length] = complex_absolute(f, ...z);
  if (length > 0) notes.push(`i·z is z turned a quarter turn counter-clockwise: it keeps the length ${decimal(length)}.`);
  return { lines, notes, summary: `i to the ${decimal(n, 0)} is ${complexText(...power, 0)}; iⁿ·z = ${complexText(...powerZ)}`,
           power, iz, powerZ };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "The powers of i on the unit circle, and z with i·z",
    caption: "Choose n with the slider to see where iⁿ lands: 1, i, −1 or −i. Drag z (or Tab to it and use the "
             + "arrow keys): i·z, in orange, is always z turned by a quarter turn, and iⁿ·z, in green, by n of them.",
  });
  const view = planeView(frame, { limit: LIMIT, tickLabels: false });
  planeCircle(view, { tone: "grey", dashed: true });
  for (const [point, label] of [[[1, 0], "1"], [[0, 1], "i"], [[-1, 0], "−1"], [[0, -1], "−i"]]) {
    pointMark(view, { tone: "grey", label }).update(point);
  }
  const marker = pointMark(view, { tone: "purple", label: "iⁿ" });
  // iⁿ·z first, so that where it lies on i·z or on z, their arrows are drawn over it
  const powerZ = arrow(view, { tone: "green", label: "iⁿ·z" });
  const arrows = { z: arrow(view, { tone: "blue", label: "z" }), iz: arrow(view, { tone: "orange", label: "i·z" }), powerZ };
  const labels = Object.fromEntries(Object.entries(arrows).map(([key, a]) => [key, a.group.querySelector("text")]));
  const zHandle = handle(view, frame, { tone: "blue", name: "z", moveTo: (point) => {
    model.set("z", point.map((v) => Number(snap(v).toFixed(2)))); model.save_changes(); } });
  const slider = rangeControl(frame, { label: "n", min: -8, max: 8, step: 1, get: () => model.get("n"),
    set: (n) => { model.set("n", n); model.save_changes(); }, format: (n) => `n = ${decimal(n, 0)}` });
  const fields = complexControl(frame, { label: "z", limit: LIMIT, get: () => model.get("z"),
    set: (z) => { model.set("z", z); model.save_changes(); } });

  const draw = () => {
    const n = model.get("n"), z = model.get("z");
    const { lines, notes, summary, power, iz, powerZ } = describe(n, z);
    marker.update(power);
    arrows.z.update([0, 0], z); arrows.iz.update([0, 0], iz); arrows.powerZ.update([0, 0], powerZ);
    // where iⁿ·z lies on z (n = 4k) or on i·z (n = 4k + 1), one label names both
    const remainder = ((n % 4) + 4) % 4;
    labels.z.textContent = remainder === 0 ? "z = iⁿ·z" : "z";
    labels.iz.textContent = remainder === 1 ? "i·z = iⁿ·z" : "i·z";
    labels.powerZ.textContent = remainder <= 1 ? "" : "iⁿ·z";
    zHandle.update(z, complexText(...z, 2));
    slider.update(); fields.update();
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ n, z });
  };
  model.on("change:n", draw); model.on("change:z", draw);
  draw();
}

export default { render };
