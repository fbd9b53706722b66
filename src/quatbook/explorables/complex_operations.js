// Chapter 1: drag z₁ and z₂ on the plane; their sum, difference, product or quotient follows
// (eq. 5, 6, 8 and 13, computed by the compiled formulas complex_sum … complex_quotient).

const OPERATIONS = {
  sum: { symbol: "z₁ + z₂", formula: complex_sum },
  difference: { symbol: "z₁ − z₂", formula: complex_difference },
  product: { symbol: "z₁z₂", formula: complex_product },
  quotient: { symbol: "z₁/z₂", formula: complex_quotient },
};
// LIMIT, the largest |a| and |b| the picture shows, comes from the Python class (javascript.py)

/** What the figure says at this state: lines of the readout, notes, and a short summary. */
function describe(z1, z2, operation) {
  const [a1, b1] = z1, [a2, b2] = z2;
  const [length1] = complex_absolute(f, a1, b1), [length2] = complex_absolute(f, a2, b2);
  const lines = [`z₁ = ${complexText(a1, b1)}, |z₁| = ${decimal(length1)}`,
                 `z₂ = ${complexText(a2, b2)}, |z₂| = ${decimal(length2)}`];
  const notes = [];
  const { symbol, formula } = OPERATIONS[operation];
  if (operation === "quotient" && a2 === 0 && b2 === 0) {
    lines.push(`${symbol}: none, since z₂ = 0`);
    notes.push("z₂ = 0: there is no quotient; the denominator a₂² + b₂² of eq. 13 is 0.");
    return { lines, notes, summary: "z₂ is 0: no quotient.", result: null };
  }
  const result = formula(f, a1, b1, a2, b2);
  lines.push(`${symbol} = ${complexText(...result)}`);
  const angle1 = degrees(f.atan2(b1, a1)), angle2 = degrees(f.atan2(b2, a2));
  if (operation === "sum") notes.push("The sum is the diagonal of the parallelogram that z₁ and z₂ span.");
  if (operation === "difference") notes.push("z₁ − z₂ is the arrow from the tip of z₂ to the tip of z₁, moved to 0.");
  if (operation === "product" && length1 > 0 && length2 > 0) {
    notes.push(`Lengths multiply, ${decimal(length1)} × ${decimal(length2)} = ${decimal(length1 * length2)}, `
               + `and angles add, ${decimal(angle1, 1)}° + ${decimal(angle2, 1)}°.`);
    if (Math.abs(length2 - 1) < 5e-4) notes.push("|z₂| = 1: multiplying by z₂ only turns z₁.");
    if (Math.abs(result[1]) < 5e-4 && b2 !== 0) notes.push("The product is real: z₂ points along z₁*, the conjugate's direction.");
  }
  if (operation === "quotient" && length1 > 0) {
    notes.push(`Lengths divide, ${decimal(length1)} / ${decimal(length2)} = ${decimal(length1 / length2)}, `
               + `and angles subtract, ${decimal(angle1, 1)}° − ${decimal(angle2, 1)}°.`);
  }
  if (Math.abs(result[0]) > LIMIT || Math.abs(result[1]) > LIMIT) notes.push(`${symbol} lies outside the picture.`);
  return { lines, notes, summary: `${symbol} = ${complexText(...result)}`, result };
}

function render({ model, el }) {
  addStyle();
  const frame = figureFrame(el, {
    label: "The complex plane with z₁, z₂ and the result of an operation on them",
    caption: "Drag z₁ and z₂ (or Tab to them and use the arrow keys; Shift for larger steps), or type their "
             + "parts. The result of the chosen operation is drawn in green, computed in this page by the "
             + "core's own formulas, compiled from Python.",
  });
  const view = planeView(frame, { limit: LIMIT });
  const sides = [arrow(view, { tone: "grey", label: "", dashed: true }), arrow(view, { tone: "grey", label: "", dashed: true })];
  const arrows = { z1: arrow(view, { tone: "blue", label: "z₁" }), z2: arrow(view, { tone: "orange", label: "z₂" }),
                   result: arrow(view, { tone: "green", label: "" }) };
  const resultLabel = arrows.result.group.querySelector("text");
  const move = (name) => (point) => { model.set(name, point.map((v) => Number(snap(v).toFixed(2)))); model.save_changes(); };
  const handles = { z1: handle(view, frame, { tone: "blue", name: "z₁", moveTo: move("z1") }),
                    z2: handle(view, frame, { tone: "orange", name: "z₂", moveTo: move("z2") }) };
  const choice = element("div", { class: "qb-choice", role: "group", "aria-label": "Operation" }, frame.controls);
  const buttons = Object.entries(OPERATIONS).map(([key, { symbol }]) => {
    const button = element("button", { type: "button", "aria-describedby": frame.stateId }, choice, symbol);
    button.addEventListener("click", () => { model.set("operation", key); model.save_changes(); });
    return [key, button];
  });
  const fields = ["z1", "z2"].map((name) => complexControl(frame, {
    label: name === "z1" ? "z₁" : "z₂", limit: LIMIT, get: () => model.get(name),
    set: (z) => { model.set(name, z); model.save_changes(); } }));

  const draw = () => {
    const z1 = model.get("z1"), z2 = model.get("z2"), operation = model.get("operation");
    const { lines, notes, summary, result } = describe(z1, z2, operation);
    arrows.z1.update([0, 0], z1);
    arrows.z2.update([0, 0], z2);
    handles.z1.update(z1, complexText(...z1, 2));
    handles.z2.update(z2, complexText(...z2, 2));
    const parallelogram = operation === "sum";
    sides[0].group.style.display = sides[1].group.style.display = parallelogram ? "" : "none";
    if (parallelogram) { sides[0].update(z1, result); sides[1].update(z2, result); }
    if (operation === "difference") { sides[0].group.style.display = ""; sides[0].update(z2, z1); }
    if (result) arrows.result.update([0, 0], result); else arrows.result.group.style.display = "none";
    resultLabel.textContent = OPERATIONS[operation].symbol;
    for (const [key, button] of buttons) button.setAttribute("aria-pressed", String(key === operation));
    fields.forEach((field) => field.update());
    frame.show(lines, notes, summary);
    el.dataset.state = JSON.stringify({ z1, z2, operation });
  };
  for (const name of ["z1", "z2", "operation"]) model.on(`change:${name}`, draw);
  draw();
}

export default { render };
