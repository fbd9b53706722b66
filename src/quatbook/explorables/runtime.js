// The explorables' shared runtime: the figure frame, the plane, the handles, the readouts, Play.
// It comes after the compiled formulas (javascript.py) and before the figure's own file.
//
// Every explorable is an anywidget module: render({ model, el }) draws into el and reads and writes
// its state through model.get / model.set / model.save_changes. In a notebook that model is
// anywidget's, synced with the kernel's traits; in the HTML book it is pageModel(state), below.

const SVG = "http://www.w3.org/2000/svg";
const QUIET_MS = 500; // the live region speaks this long after the last input

/** anywidget's model API on a plain object, for the HTML book (no kernel). */
export function pageModel(state) {
  const listeners = {};
  return {
    get: (name) => state[name],
    set(name, value) {
      state[name] = value;
      (listeners[`change:${name}`] || []).forEach((callback) => callback());
    },
    save_changes() {},
    on(event, callback) { (listeners[event] = listeners[event] || []).push(callback); },
    off(event, callback) { listeners[event] = (listeners[event] || []).filter((c) => c !== callback); },
    send() {},
  };
}

let counter = 0;
const uniqueId = (stem) => `${stem}-${Date.now().toString(36)}-${(counter++).toString(36)}`;

function element(tag, attributes = {}, parent = null, text = null) {
  const node = tag.startsWith("svg:") ? document.createElementNS(SVG, tag.slice(4)) : document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, value);
  if (text !== null) node.textContent = text;
  if (parent) parent.appendChild(node);
  return node;
}

// ---------------------------------------------------------------- numbers as text
/** x with `digits` decimals and a true minus sign; −0.000 reads 0.000. */
function decimal(x, digits = 3) {
  const text = x.toFixed(digits);
  return Number(text) === 0 ? (0).toFixed(digits) : text.replace("-", "−");
}

/** a + bi as the book writes it: "3.000 + 1.000i", "0.500 − 0.866i". */
function complexText(a, b, digits = 3) {
  const imaginary = decimal(Math.abs(b), digits);
  const negative = b < 0 && Number(imaginary) !== 0;
  return `${decimal(a, digits)} ${negative ? "−" : "+"} ${imaginary}i`;
}

/** n as a superscript, for iⁿ: 3 → ³, −2 → ⁻². */
const superscript = (n) => String(n).replace(/[-0-9]/g, (c) => "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"["-0123456789".indexOf(c)]);

const degrees = (radians) => (radians * 180) / Math.PI;
const radians = (deg) => (deg * Math.PI) / 180;

// ---------------------------------------------------------------- the frame
/**
 * A <figure> with a caption, a drawing hidden from screen readers, controls, the state as text
 * (which every control points to with aria-describedby), notes that follow the state, and a
 * live region that speaks a short summary once input pauses (and never while playing).
 */
function figureFrame(el, { caption, label, wide = false }) {
  el.classList.add("qb-explorable-host");
  // data-lm-suppress-shortcuts: in JupyterLab and Notebook 7, the arrow keys move the figure's handles,
  // not the notebook's cells
  const figure = element("figure", { class: wide ? "qb-explorable qb-wide" : "qb-explorable", "aria-label": label, "data-lm-suppress-shortcuts": "true" }, el);
  const drawing = element("div", { class: "qb-drawing" }, figure);
  const controls = element("div", { class: "qb-controls" }, figure);
  const stateId = uniqueId("qb-state");
  const state = element("div", { class: "qb-state", id: stateId }, figure);
  const notes = element("p", { class: "qb-notes" }, figure);
  const live = element("p", { class: "qb-live", "aria-live": "polite" }, figure);
  element("figcaption", {}, figure, caption);
  let timer = null;
  const frame = {
    figure, drawing, controls, state, notes, stateId, playing: false,
    /** The state as lines of text; notes are the sentences for the state reached. */
    show(lines, noteLines, summary) {
      state.replaceChildren(...lines.map((line) => element("span", { class: "qb-line" }, null, line)));
      notes.replaceChildren(...noteLines.map((line) => element("span", { class: "qb-note" }, null, line)));
      clearTimeout(timer);
      if (frame.playing) return;
      timer = setTimeout(() => { live.textContent = summary; }, QUIET_MS);
    },
  };
  return frame;
}

// ---------------------------------------------------------------- controls
/** A labelled <input type="range">: exact values from the keyboard (arrows, Page Up/Down, Home, End). */
function rangeControl(frame, { label, min, max, step, get, set, format }) {
  const wrapper = element("label", { class: "qb-range" }, frame.controls);
  element("span", { class: "qb-range-label" }, wrapper, label);
  const input = element("input", { type: "range", min, max, step, "aria-describedby": frame.stateId }, wrapper);
  const output = element("output", { "aria-hidden": "true" }, wrapper);
  const update = () => {
    input.value = get();
    input.setAttribute("aria-valuetext", format(get()));
    output.textContent = format(get());
  };
  input.addEventListener("input", () => set(Number(input.value)));
  return { input, update };
}

/** Two number fields for a + bi, for exact values. */
function complexControl(frame, { label, get, set, step = 0.1, limit }) {
  const group = element("fieldset", { class: "qb-complex" }, frame.controls);
  element("legend", {}, group, label);
  const fields = ["real part", "imaginary part"].map((part, n) => {
    const wrapper = element("label", {}, group);
    element("span", {}, wrapper, part);
    const input = element("input", { type: "number", step, min: -limit, max: limit, inputmode: "decimal",
                                     "aria-describedby": frame.stateId }, wrapper);
    input.addEventListener("change", () => {
      const value = Number(input.value);
      if (input.value === "" || !Number.isFinite(value)) { // bad input: the point stays, and the field says where
        input.value = Number(get()[n].toFixed(3));
        return;
      }
      const z = [...get()];
      z[n] = Math.max(-limit, Math.min(limit, value));
      set(z);
    });
    return input;
  });
  const update = () => fields.forEach((input, n) => {
    if (document.activeElement !== input) input.value = Number(get()[n].toFixed(3));
  });
  return { update };
}

/**
 * Play: moves a value by elapsed time (not by frame count), so its speed is the same on a slow
 * machine; its name follows its state; it is not offered when the reader asks for reduced motion.
 */
function playControl(frame, { what, advance }) {
  const button = element("button", { type: "button", class: "qb-play", "aria-describedby": frame.stateId }, frame.controls);
  const reduced = window.matchMedia && window.matchMedia("(prefers-reduced-motion: reduce)");
  let last = null;
  const name = () => {
    button.textContent = frame.playing ? "Pause" : "Play";
    button.setAttribute("aria-label", frame.playing ? `Pause: stop moving ${what}` : `Play: move ${what} through its range`);
  };
  const step = (now) => {
    if (!frame.playing) return;
    if (last !== null) advance((now - last) / 1000);
    last = now;
    requestAnimationFrame(step);
  };
  const stop = () => { frame.playing = false; last = null; name(); };
  button.addEventListener("click", () => {
    if (frame.playing) { stop(); advance(0); return; }
    frame.playing = true; name();
    requestAnimationFrame(step);
  });
  const offer = () => {
    button.hidden = Boolean(reduced && reduced.matches);
    if (button.hidden && frame.playing) stop();
  };
  if (reduced) reduced.addEventListener("change", offer);
  offer(); name();
  return { button, stop };
}

/**
 * The arrowheads of a drawing, one marker per tone, made when first asked for: `head(tone)` is the
 * value of an arrow's marker-end. (A marker's fill cannot follow the line that uses it in every
 * browser, so each tone has its own, coloured by the tone's class.)
 */
function arrowheads(svg) {
  const defs = element("svg:defs", { "aria-hidden": "true" }, svg);
  const made = {};
  return (tone) => {
    if (!made[tone]) {
      made[tone] = uniqueId(`qb-head-${tone}`);
      const marker = element("svg:marker", { id: made[tone], viewBox: "0 0 10 10", refX: 9, refY: 5, markerWidth: 5,
                                             markerHeight: 5, orient: "auto-start-reverse" }, defs);
      element("svg:path", { d: "M0,0 L10,5 L0,10 z", class: `qb-tone-${tone}`, fill: "currentColor" }, marker);
    }
    return `url(#${made[tone]})`;
  };
}

// ---------------------------------------------------------------- the plane
/**
 * An SVG of the complex plane, x and y in [−limit, limit]; the drawing is hidden from screen readers.
 * The picture is always 6 units across (view.at maps a point of the plane to it), so that text,
 * strokes and the handles' 44 px targets keep their size whatever the limit.
 */
function planeView(frame, { limit, ticks = 1, tickLabels = true, axisLabels = ["real", "imaginary"], title = "" }) {
  const k = 3 / limit;
  const at = ([a, b]) => [k * a, -k * b];
  // With a title, the plane sits in a titled box as a 3D scene does (a figure with several views).
  let parent = frame.drawing;
  if (title) {
    parent = element("div", { class: "qb-scene" }, frame.drawing);
    element("p", { class: "qb-scene-title", "aria-hidden": "true" }, parent, title);
  }
  // The drawing is hidden from screen readers, all but its handles, whose names and values are read
  // out (the state itself is the text that every control points to).
  const svg = element("svg:svg", { viewBox: "-3 -3 6 6", class: "qb-plane", role: "group",
                                   "aria-label": title ? `${title}: drag handles` : "Drag handles of the figure" }, parent);
  const grid = element("svg:g", { class: "qb-grid", "aria-hidden": "true" }, svg);
  for (let t = -Math.floor(limit / ticks) * ticks; t <= limit; t += ticks) {
    if (Math.abs(t) < 1e-9) continue;
    element("svg:line", { x1: k * t, y1: -3, x2: k * t, y2: 3 }, grid);
    element("svg:line", { x1: -3, y1: k * t, x2: 3, y2: k * t }, grid);
  }
  const axes = element("svg:g", { class: "qb-axes", "aria-hidden": "true" }, svg);
  element("svg:line", { x1: -3, y1: 0, x2: 3, y2: 0 }, axes);
  element("svg:line", { x1: 0, y1: -3, x2: 0, y2: 3 }, axes);
  element("svg:text", { x: 2.9, y: -0.12, "text-anchor": "end" }, axes, axisLabels[0]);
  element("svg:text", { x: 0.12, y: -2.7 }, axes, axisLabels[1]);
  if (tickLabels) {
    element("svg:text", { x: k * ticks - 0.05, y: 0.3, "text-anchor": "end" }, axes, String(ticks));
    element("svg:text", { x: -0.08, y: -k * ticks - 0.06, "text-anchor": "end" }, axes, `${ticks}i`);
  }
  const layers = { drawn: element("svg:g", { "aria-hidden": "true" }, svg), handles: element("svg:g", {}, svg) };
  const head = arrowheads(svg);
  const clamp = (v) => Math.max(-limit, Math.min(limit, v));
  /** The point of the plane under a pointer event, kept inside the picture. */
  const pointAt = (event) => {
    const p = new DOMPoint(event.clientX, event.clientY).matrixTransform(svg.getScreenCTM().inverse());
    return [clamp(p.x / k), clamp(-p.y / k)];
  };
  return {
    svg, limit, layers, head, pointAt, at, clamp, inside: ([a, b]) => Math.abs(a) <= limit && Math.abs(b) <= limit,
    /** Where a handle dragged by this pointer goes: the point under it. */
    dragTo: (event) => pointAt(event),
    /** Where an arrow key takes a point: `size` along the plane's direction, kept inside the picture. */
    stepped: ([a, b], [dx, dy], size) => [clamp(a + dx * size), clamp(b + dy * size)],
  };
}

/** An arrow from a to b (points of the plane) with a label near its tip; update(a, b) moves it. */
function arrow(view, { tone, label, dashed = false }) {
  const group = element("svg:g", { class: `qb-tone-${tone}` }, view.layers.drawn);
  const line = element("svg:line", { "marker-end": view.head(tone), class: dashed ? "qb-dashed" : "" }, group);
  const text = element("svg:text", { class: "qb-label" }, group, label);
  return {
    group, text,
    /** Draws it, or hides it where b is outside the picture; returns whether it is shown. */
    update(from, to) {
      // a zero arrow (its tip on its start) has no direction: nothing is drawn, not a stray arrowhead
      const visible = view.inside(to) && (to[0] !== from[0] || to[1] !== from[1]);
      group.style.display = visible ? "" : "none";
      const [x1, y1] = view.at(from), [x2, y2] = view.at(to);
      line.setAttribute("x1", x1); line.setAttribute("y1", y1);
      line.setAttribute("x2", x2); line.setAttribute("y2", y2);
      const length = Math.hypot(x2 - x1, y2 - y1) || 1;
      placeLabel(text, x2 + (0.4 * (x2 - x1)) / length, y2 + (0.4 * (y2 - y1)) / length, x2 - x1);
      return visible;
    },
  };
}

/** Puts a label at (x, y) of the picture, kept inside it: anchored on the side away from its arrow. */
function placeLabel(text, x, y, direction) {
  const anchor = x > 1.6 ? "end" : x < -1.6 ? "start" : direction < -0.05 ? "end" : "start";
  text.setAttribute("x", Math.max(-2.9, Math.min(2.9, x)));
  text.setAttribute("y", Math.max(-2.75, Math.min(2.9, y + 0.08)));
  text.setAttribute("text-anchor", anchor);
}

/** A dot with a label, for a point that is drawn but not grabbed. */
function pointMark(view, { tone, label }) {
  const group = element("svg:g", { class: `qb-tone-${tone}` }, view.layers.drawn);
  const circle = element("svg:circle", { r: 0.08 }, group);
  const text = element("svg:text", { class: "qb-label" }, group, label);
  return {
    update(point) {
      group.style.display = view.inside(point) ? "" : "none";
      const [x, y] = view.at(point);
      circle.setAttribute("cx", x); circle.setAttribute("cy", y);
      text.setAttribute("x", x + 0.14); text.setAttribute("y", y - 0.14);
    },
  };
}

/** A circle of the plane (centre, radius), e.g. the unit circle. */
function planeCircle(view, { tone, centre = [0, 0], radius = 1, dashed = false }) {
  const [x, y] = view.at(centre);
  return element("svg:circle", { cx: x, cy: y, r: (radius * 3) / view.limit,
                                 class: `qb-curve qb-tone-${tone}${dashed ? " qb-dashed" : ""}` }, view.layers.drawn);
}

/** An arc of the circle of `radius` about 0, counter-clockwise from angle `from` to `to` (radians). */
function planeArc(view, { tone, dashed = false }) {
  const path = element("svg:path", { class: `qb-curve qb-tone-${tone}${dashed ? " qb-dashed" : ""}` }, view.layers.drawn);
  return {
    update(radius, from, to) {
      const sweep = (((to - from) % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
      const [x1, y1] = view.at([radius * Math.cos(from), radius * Math.sin(from)]);
      const [x2, y2] = view.at([radius * Math.cos(from + sweep), radius * Math.sin(from + sweep)]);
      const r = (radius * 3) / view.limit;
      path.setAttribute("d", sweep < 1e-9 || r === 0 ? "" : `M${x1},${y1} A${r},${r} 0 ${sweep > Math.PI ? 1 : 0} 0 ${x2},${y2}`);
    },
  };
}

/**
 * A handle the reader grabs: with a pointer (mouse, pen or finger: only the handle takes the
 * touch, so the page still scrolls elsewhere), or with the keyboard (Tab to it; the arrow keys
 * move it by `step`, with Shift by `bigStep`). Its target is at least 44 px across on a phone.
 * The view (a plane or a 3D scene) says where a drag takes it (`view.dragTo(event, start)`, or the
 * handle's own `dragTo`) and where an arrow key does (`view.stepped`, or the figure's `keys`).
 * `moveTo(point)` receives the wanted point and applies the figure's own rule.
 */
function handle(view, frame, { tone, name, moveTo, step = 0.1, bigStep = 0.5, keys = null, dragTo = view.dragTo }) {
  const group = element("svg:g", { class: `qb-handle qb-tone-${tone}`, tabindex: "0", role: "button",
                                   "aria-roledescription": "draggable point", "aria-label": name,
                                   "aria-describedby": frame.stateId }, view.layers.handles);
  const target = element("svg:circle", { r: 0.42, class: "qb-target", "aria-hidden": "true" }, group);
  const ring = element("svg:circle", { r: 0.16, class: "qb-ring", "aria-hidden": "true" }, group);
  let dragging = null;
  group.addEventListener("pointerdown", (event) => {
    dragging = { id: event.pointerId, start: group.point };
    group.setPointerCapture(event.pointerId);
    group.focus({ preventScroll: true });
    event.preventDefault();
  });
  group.addEventListener("pointermove", (event) => {
    if (dragging && event.pointerId === dragging.id) moveTo(dragTo(event, dragging.start));
  });
  const release = (event) => { if (dragging && event.pointerId === dragging.id) dragging = null; };
  group.addEventListener("pointerup", release);
  group.addEventListener("pointercancel", release);
  MOVE_KEYS.set(group, (event) => {
    const direction = { ArrowRight: [1, 0], ArrowLeft: [-1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] }[event.key];
    if (!direction) return;
    event.preventDefault();
    const size = event.shiftKey ? bigStep : step;
    if (keys) keys(direction, size); else moveTo(view.stepped(group.point, direction, size));
  });
  listenForMoveKeys();
  return {
    group,
    update(point, valueText) {
      group.point = point;
      const [x, y] = view.at(point);
      for (const c of [target, ring]) { c.setAttribute("cx", x); c.setAttribute("cy", y); }
      group.setAttribute("aria-label", `${name}: ${valueText}`);
    },
  };
}

/**
 * The keys that move a figure's handles and sliders. They are caught on the window, before anything
 * else: JupyterLab and Notebook 7 listen on the document (capturing) for their own shortcuts, and
 * would otherwise take the arrow keys from the figure. A handle's own rule runs here; a slider's
 * keys keep their native meaning; other keys (Tab, Shift+Enter …) go on as usual.
 */
const MOVE_KEYS = new WeakMap();
const ARROWS = new Set(["ArrowRight", "ArrowLeft", "ArrowUp", "ArrowDown", "PageUp", "PageDown", "Home", "End"]);
function listenForMoveKeys() {
  if (window.qbMoveKeys) return;
  window.qbMoveKeys = true;
  window.addEventListener("keydown", (event) => {
    const target = event.target;
    if (!ARROWS.has(event.key) || !(target instanceof Element) || !target.closest(".qb-explorable")) return;
    event.stopPropagation();
    if (MOVE_KEYS.has(target)) MOVE_KEYS.get(target)(event);
  }, true);
}

/** Rounds a dragged coordinate to the grid of the keyboard's step, so that values read cleanly. */
const snap = (value, step = 0.05) => Math.round(value / step) * step;

// ---------------------------------------------------------------- 3D scenes, drawn in SVG
// Line art in space (vectors, axes, circles, a small box to turn) needs no WebGL: an orthographic
// projection into SVG draws it crisp on any screen, on paper and on school machines without WebGL,
// for no library at all. The camera turns by its azimuth and elevation (degrees).
const DEFAULT_CAMERA = { azimuth: -50, elevation: 20 };

/** The camera's three directions: right and up on the screen, and towards the reader. */
function cameraBasis({ azimuth, elevation }) {
  const a = radians(azimuth), e = radians(elevation);
  return { right: [-Math.sin(a), Math.cos(a), 0],
           up: [-Math.sin(e) * Math.cos(a), -Math.sin(e) * Math.sin(a), Math.cos(e)],
           toward: [Math.cos(e) * Math.cos(a), Math.cos(e) * Math.sin(a), Math.sin(e)] };
}
const dot3 = (u, v) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];

/**
 * A 3D scene: x, y, z in [−limit, limit], seen by a camera the reader turns with the mouse (drag
 * the background; a finger there scrolls the page), with the arrow keys (Tab to the scene), or
 * back with "Reset view". Scenes given the same `camera` object turn together (linked views).
 */
function sceneView(frame, { limit, title, camera = null, onTurn = null, span = false }) {
  const k = 3 / limit;
  const shared = camera || { ...DEFAULT_CAMERA, listeners: [] };
  // span: in a wide figure, the scene takes a row of its own, above the views side by side
  const wrapper = element("div", { class: span ? "qb-scene qb-span" : "qb-scene" }, frame.drawing);
  if (title) element("p", { class: "qb-scene-title", "aria-hidden": "true" }, wrapper, title);
  const svg = element("svg:svg", { viewBox: "-3 -3 6 6", class: "qb-plane qb-space", role: "group",
                                   "aria-label": `${title || "The scene"}: its view and drag handles` }, wrapper);
  const view = element("svg:rect", { x: -3, y: -3, width: 6, height: 6, class: "qb-view", tabindex: "0", role: "button",
                                     "aria-roledescription": "3D view", "aria-describedby": frame.stateId }, svg);
  const layers = { axes: element("svg:g", { "aria-hidden": "true" }, svg), drawn: element("svg:g", { "aria-hidden": "true" }, svg),
                   handles: element("svg:g", {}, svg) };
  const head = arrowheads(svg);
  const redraws = [];
  const scene = {
    svg, limit, layers, head, camera: shared,
    /** The point of the picture (and its depth towards the reader) for a point of space. */
    at(point) {
      const { right, up, toward } = cameraBasis(shared);
      return [k * dot3(point, right), -k * dot3(point, up), dot3(point, toward)];
    },
    /** The point of space under a pointer event, at the given depth towards the reader. */
    pointAt(event, depth = 0) {
      const p = new DOMPoint(event.clientX, event.clientY).matrixTransform(svg.getScreenCTM().inverse());
      const { right, up, toward } = cameraBasis(shared);
      const [sx, sy] = [p.x / k, -p.y / k];
      return [0, 1, 2].map((n) => sx * right[n] + sy * up[n] + depth * toward[n]);
    },
    /** The point of the sphere of this radius under a pointer (its front half; its rim where the pointer is outside). */
    onSphere(event, radius) {
      const p = new DOMPoint(event.clientX, event.clientY).matrixTransform(svg.getScreenCTM().inverse());
      let [sx, sy] = [p.x / k, -p.y / k];
      const r2 = sx * sx + sy * sy;
      if (r2 > radius * radius) { const s = radius / Math.sqrt(r2); sx *= s; sy *= s; }
      const depth = Math.sqrt(Math.max(0, radius * radius - sx * sx - sy * sy));
      const { right, up, toward } = cameraBasis(shared);
      return [0, 1, 2].map((n) => sx * right[n] + sy * up[n] + depth * toward[n]);
    },
    basis: () => cameraBasis(shared),
    /** Where a handle dragged by this pointer goes: across the screen, at the depth it started from. */
    dragTo(event, start) { return scene.pointAt(event, dot3(start, cameraBasis(shared).toward)); },
    /** Where an arrow key takes a point: `size` along the screen's right or up direction. */
    stepped(point, [dx, dy], size) {
      const { right, up } = cameraBasis(shared);
      return [0, 1, 2].map((n) => point[n] + size * (dx * right[n] + dy * up[n]));
    },
    onRedraw(callback) { redraws.push(callback); },
    redraw() {
      view.setAttribute("aria-label", `${title || "The scene"}: turn the view with the arrow keys; `
        + `azimuth ${decimal(shared.azimuth, 0)}°, elevation ${decimal(shared.elevation, 0)}°`);
      drawAxes();
      redraws.forEach((callback) => callback());
    },
    turn(azimuth, elevation) {
      shared.azimuth = ((azimuth + 540) % 360) - 180;
      shared.elevation = Math.max(-89, Math.min(89, elevation));
      shared.listeners.forEach((listener) => listener());
      if (onTurn) onTurn(shared);
    },
  };
  shared.listeners.push(() => scene.redraw());
  const axisLines = [[1, 0, 0, "x (i)"], [0, 1, 0, "y (j)"], [0, 0, 1, "z (k)"]].map(([x, y, z, label]) => {
    const line = element("svg:line", { class: "qb-axis3" }, layers.axes);
    const text = element("svg:text", { class: "qb-axis-label" }, layers.axes, label);
    return { line, text, direction: [x, y, z] };
  });
  function drawAxes() {
    for (const { line, text, direction } of axisLines) {
      const [x1, y1] = scene.at(direction.map((v) => -limit * v)), [x2, y2] = scene.at(direction.map((v) => limit * v));
      line.setAttribute("x1", x1); line.setAttribute("y1", y1); line.setAttribute("x2", x2); line.setAttribute("y2", y2);
      placeLabel(text, x2 * 0.92, y2 * 0.92, x2);
    }
  }
  // the camera: mouse or pen dragged on the background, the arrow keys on the focused view
  let turning = null;
  view.addEventListener("pointerdown", (event) => {
    if (event.pointerType === "touch") return; // a finger on the background scrolls the page
    turning = { id: event.pointerId, x: event.clientX, y: event.clientY, ...shared };
    view.setPointerCapture(event.pointerId);
  });
  view.addEventListener("pointermove", (event) => {
    if (!turning || event.pointerId !== turning.id) return;
    const size = svg.getBoundingClientRect().width || 1;
    scene.turn(turning.azimuth - ((event.clientX - turning.x) / size) * 180,
               turning.elevation + ((event.clientY - turning.y) / size) * 180);
  });
  view.addEventListener("pointerup", () => { turning = null; });
  MOVE_KEYS.set(view, (event) => {
    const size = event.shiftKey ? 15 : 5;
    const turns = { ArrowLeft: [size, 0], ArrowRight: [-size, 0], ArrowUp: [0, size], ArrowDown: [0, -size] }[event.key];
    if (!turns) return;
    event.preventDefault();
    scene.turn(shared.azimuth + turns[0], shared.elevation + turns[1]);
  });
  listenForMoveKeys();
  return scene;
}

/**
 * A handle for a direction: it sits at `radius` along the unit vector `get()`, a drag takes it over
 * that sphere, and the arrow keys change its longitude and latitude by 5° (15° with Shift).
 * `set(unit)` receives the new unit vector.
 */
function directionHandle(scene, frame, { tone, name, radius, get, set }) {
  const control = handle(scene, frame, { tone, name, step: 5, bigStep: 15,
    dragTo: (event) => scene.onSphere(event, radius),
    moveTo: (point) => set(unit_vector(f, ...point).slice(0, 3)),
    keys: ([dx, dy], size) => {
      const [x, y, z] = unit_vector(f, ...get());
      const longitude = Math.atan2(y, x) + radians(dx * size);
      const latitude = Math.max(-1.55, Math.min(1.55, Math.asin(Math.max(-1, Math.min(1, z))) + radians(dy * size)));
      set([Math.cos(latitude) * Math.cos(longitude), Math.cos(latitude) * Math.sin(longitude), Math.sin(latitude)]);
    } });
  return { group: control.group, update: (unit) => control.update(unit.map((c) => radius * c), vectorText(unit, 2)) };
}

/** A "Reset view" button for scenes that share a camera. */
function resetViewControl(frame, scene) {
  const button = element("button", { type: "button", class: "qb-reset", "aria-describedby": frame.stateId }, frame.controls, "Reset view");
  button.addEventListener("click", () => scene.turn(DEFAULT_CAMERA.azimuth, DEFAULT_CAMERA.elevation));
  return button;
}

/** A segment or an arrow in space (from, to), with a label near its end. */
function arrow3(scene, { tone, label = "", dashed = false, head = true }) {
  const group = element("svg:g", { class: `qb-tone-${tone}` }, scene.layers.drawn);
  const line = element("svg:line", { class: dashed ? "qb-dashed" : "" }, group);
  if (head) line.setAttribute("marker-end", scene.head(tone));
  const text = element("svg:text", { class: "qb-label" }, group, label);
  return {
    group, text,
    update(from, to) {
      // a zero arrow has no direction: nothing is drawn, not a stray arrowhead
      group.style.display = from.every((c, n) => c === to[n]) ? "none" : "";
      const [x1, y1] = scene.at(from), [x2, y2] = scene.at(to);
      line.setAttribute("x1", x1); line.setAttribute("y1", y1); line.setAttribute("x2", x2); line.setAttribute("y2", y2);
      const length = Math.hypot(x2 - x1, y2 - y1) || 1;
      placeLabel(text, x2 + (0.3 * (x2 - x1)) / length, y2 + (0.3 * (y2 - y1)) / length, x2 - x1);
    },
  };
}

/** A path through points of space (a circle, an arc), drawn dashed where it lies behind `behindDepth`. */
function path3(scene, { tone, dashed = false }) {
  const path = element("svg:path", { class: `qb-curve qb-tone-${tone}${dashed ? " qb-dashed" : ""}` }, scene.layers.drawn);
  return {
    update(points) {
      path.setAttribute("d", points.map((point, n) => { const [x, y] = scene.at(point); return `${n ? "L" : "M"}${x},${y}`; }).join(" "));
    },
  };
}

/** The circle of `radius` about the origin, facing the reader: the outline of a sphere. */
function sphereOutline(scene, { tone, radius }) {
  return element("svg:circle", { cx: 0, cy: 0, r: (radius * 3) / scene.limit, class: `qb-curve qb-tone-${tone} qb-dashed` },
                 scene.layers.drawn);
}

/** Polygons in space (an object's faces), drawn back to front (the painter's rule, enough for a convex box). */
function solid3(scene, { faces, colours, opacity = 0.85 }) {
  const group = element("svg:g", { class: "qb-solid" }, scene.layers.drawn);
  const polygons = faces.map((face, n) => element("svg:polygon", { fill: colours[n], "fill-opacity": opacity }, group));
  return {
    update(vertices) {
      const order = faces.map((face, n) => {
        const points = face.map((index) => scene.at(vertices[index]));
        polygons[n].setAttribute("points", points.map(([x, y]) => `${x},${y}`).join(" "));
        return [points.reduce((sum, p) => sum + p[2], 0) / points.length, n];
      });
      order.sort((p, q) => p[0] - q[0]).forEach(([, n]) => group.appendChild(polygons[n]));
    },
  };
}

/**
 * Bars side by side, a group for each component (`groups`, e.g. ["s", "i", "j", "k"]), a bar in each
 * group for each series (a tone and a label): update(values) takes one array of values per series.
 * Values lie in [−limit, limit]. The chart is hidden from screen readers (the state is text).
 */
function barChart(frame, { groups, series, limit = 1, title = "" }) {
  const wrapper = element("div", { class: "qb-scene" }, frame.drawing);
  if (title) element("p", { class: "qb-scene-title", "aria-hidden": "true" }, wrapper, title);
  const svg = element("svg:svg", { viewBox: "-3 -3 6 6", class: "qb-plane qb-bars", "aria-hidden": "true" }, wrapper);
  const chart = element("svg:g", { "aria-hidden": "true" }, svg);
  const top = -2.4, bottom = 2.2, y = (value) => ((top + bottom) / 2) - (value / limit) * ((bottom - top) / 2);
  const left = -2.2, width = (2.9 - left) / groups.length, bar = (0.8 * width) / series.length;
  for (const value of [-limit, -limit / 2, limit / 2, limit]) {
    element("svg:line", { x1: left, y1: y(value), x2: 2.9, y2: y(value), class: "qb-bar-grid" }, chart);
    element("svg:text", { x: left - 0.1, y: y(value) + 0.08, "text-anchor": "end" }, chart, decimal(value, 1));
  }
  element("svg:line", { x1: left, y1: y(0), x2: 2.9, y2: y(0), class: "qb-bar-zero" }, chart);
  groups.forEach((name, n) => element("svg:text", { x: left + (n + 0.5) * width, y: 2.75, "text-anchor": "middle" }, chart, name));
  series.forEach(({ tone, label }, m) => {  // a legend along the top
    const key = element("svg:g", { class: `qb-tone-${tone}` }, chart);
    element("svg:rect", { x: -2.4 + m * 1.6, y: -2.95, width: 0.3, height: 0.3 }, key);
    element("svg:text", { x: -2.0 + m * 1.6, y: -2.7, class: "qb-label" }, key, label);
  });
  const rects = series.map(({ tone }, m) => groups.map((_, n) => element("svg:rect",
    { x: left + n * width + 0.1 * width + m * bar, width: bar, class: `qb-bar qb-tone-${tone}` }, chart)));
  return {
    update(values) {
      values.forEach((row, m) => row.forEach((value, n) => {
        const v = Math.max(-limit, Math.min(limit, value));
        rects[m][n].setAttribute("y", Math.min(y(v), y(0)));
        rects[m][n].setAttribute("height", Math.abs(y(v) - y(0)));
      }));
    },
  };
}

/**
 * Curves over an interval (a plot beside a path): x in `x` = [x0, x1], y in `y` = [y0, y1], one curve
 * per series (a tone, a label, dashed or not), and a cursor at the current x with a dot on each curve.
 * update(curves, cursor, values, y) takes one array of [x, y] per series, the cursor's x, the series'
 * values there (null: no dot) and, optionally, a new y range (its ticks follow: `yTicks(range)`).
 * Hidden from screen readers (the state is text).
 */
function lineChart(frame, { title = "", x, y, xLabel, yLabel, series, xTicks, yTicks }) {
  const wrapper = element("div", { class: "qb-scene" }, frame.drawing);
  if (title) element("p", { class: "qb-scene-title", "aria-hidden": "true" }, wrapper, title);
  const svg = element("svg:svg", { viewBox: "-3 -3 6 6", class: "qb-plane qb-chart", "aria-hidden": "true" }, wrapper);
  const chart = element("svg:g", { "aria-hidden": "true" }, svg);
  const left = -2.2, right = 2.8, top = -2.2, bottom = 2.0;
  let range = y;
  const at = ([u, v]) => [left + ((u - x[0]) / (x[1] - x[0])) * (right - left), bottom - ((v - range[0]) / (range[1] - range[0])) * (bottom - top)];
  const grid = element("svg:g", {}, chart);
  const drawGrid = () => grid.replaceChildren(...(Array.isArray(yTicks) ? yTicks : yTicks(range)).flatMap((value) => {
    const [, py] = at([x[0], value]);
    return [element("svg:line", { x1: left, y1: py, x2: right, y2: py, class: "qb-bar-grid" }),
            element("svg:text", { x: left - 0.1, y: py + 0.08, "text-anchor": "end" }, null, String(value))];
  }));
  drawGrid();
  for (const value of xTicks) {
    const [px] = at([value, range[0]]);
    element("svg:text", { x: px, y: bottom + 0.35, "text-anchor": "middle" }, chart, String(value));
  }
  element("svg:line", { x1: left, y1: bottom, x2: right, y2: bottom, class: "qb-bar-zero" }, chart);
  element("svg:text", { x: right, y: bottom + 0.7, "text-anchor": "end" }, chart, xLabel);
  element("svg:text", { x: left - 0.6, y: top - 0.3 }, chart, yLabel);
  series.forEach(({ tone, label }, m) => {  // a legend along the top
    const key = element("svg:g", { class: `qb-tone-${tone}` }, chart);
    element("svg:rect", { x: -2.4 + m * 1.75, y: -2.95, width: 0.3, height: 0.12 }, key);
    element("svg:text", { x: -2.0 + m * 1.75, y: -2.78, class: "qb-label" }, key, label);
  });
  const paths = series.map(({ tone, dashed }) => element("svg:path", { class: `qb-curve qb-tone-${tone}${dashed ? " qb-dashed" : ""}` }, chart));
  const cursor = element("svg:line", { y1: top, y2: bottom, class: "qb-cursor" }, chart);
  const dots = series.map(({ tone }) => element("svg:circle", { r: 0.09, class: `qb-tone-${tone}` }, chart));
  return {
    update(curves, where, values, newRange = null) {
      if (newRange && (newRange[0] !== range[0] || newRange[1] !== range[1])) { range = newRange; drawGrid(); }
      curves.forEach((points, m) => paths[m].setAttribute("d", points.map((point, n) => {
        const [px, py] = at(point); return `${n ? "L" : "M"}${px},${py}`; }).join(" ")));
      const [px] = at([where, range[0]]);
      cursor.setAttribute("x1", px); cursor.setAttribute("x2", px);
      values.forEach((value, m) => {
        dots[m].style.display = value === null ? "none" : "";
        if (value === null) return;
        const [, py] = at([where, value]);
        dots[m].setAttribute("cx", px); dots[m].setAttribute("cy", py);
      });
    },
  };
}

/**
 * The object that the 3D figures turn: the box with its fin, from the module's constants BOX, FIN,
 * FACES and COLOURS (quatbook.plots.scene, written in by the Python class: base.turned_object).
 * update(q) draws it turned by the unit quaternion q, by the compiled formula rotated (eq. 86).
 */
function turnedObject(scene, { opacity = 0.55, fin = true } = {}) {
  const box = solid3(scene, { faces: FACES, colours: COLOURS, opacity });
  const finSolid = fin ? solid3(scene, { faces: [[0, 1, 2]], colours: ["#444c56"], opacity: 0.8 }) : null;
  return {
    update(q) {
      box.update(BOX.map((vertex) => rotated(f, ...q, ...vertex)));
      if (finSolid) finSolid.update(FIN.map((vertex) => rotated(f, ...q, ...vertex)));
    },
  };
}

/** (x, y, z) as the book writes a vector: "(0.500, 0.866, 0.000)". */
const vectorText = (v, digits = 3) => `(${v.map((c) => decimal(c, digits)).join(", ")})`;
/** [s, x, y, z] as the book writes a quaternion. */
const quaternionText = (q, digits = 3) => `[${q.map((c) => decimal(c, digits)).join(", ")}]`;

// ---------------------------------------------------------------- the style, once per document
const STYLE = `
.qb-explorable { margin: 1rem 0; --qb-ink: #1f2328; --qb-grid: #d0d7de; --qb-blue: #0b5fa5; --qb-orange: #a84a00;
  --qb-green: #00745a; --qb-purple: #8f3b75; --qb-grey: #57606a; }
html[data-theme="dark"] .qb-explorable, body[data-jp-theme-light="false"] .qb-explorable {
  --qb-ink: #e6edf3; --qb-grid: #3d444d; --qb-blue: #6cb8f0; --qb-orange: #f0a44c; --qb-green: #3fcfa4;
  --qb-purple: #e59ad0; --qb-grey: #a0a8b2; color-scheme: dark; }
.qb-explorable { color: var(--qb-ink); }
.qb-explorable-host { container-type: inline-size; }
.qb-drawing { max-width: 30rem; margin: 0 auto; }
.qb-wide > .qb-drawing { display: grid; row-gap: 0.5rem; }
/* Wide enough (a desktop's column, a notebook's output): the drawing on the left, the rest beside it. */
@container (min-width: 620px) {
  .qb-explorable { display: grid; grid-template-columns: minmax(0, 26rem) minmax(14rem, 1fr); column-gap: 1.5rem;
    align-items: start; }
  .qb-explorable > .qb-drawing { grid-row: 1 / span 5; margin: 0; width: 100%; }
  .qb-explorable > figcaption { grid-column: 1 / -1; }
  .qb-controls { margin-top: 0; }
  /* two scenes side by side over the whole width; the controls and the readout below them */
  .qb-explorable.qb-wide { display: block; }
  .qb-wide > .qb-drawing { max-width: 50rem; grid-template-columns: 1fr 1fr; column-gap: 1.5rem; }
  .qb-wide > .qb-drawing > .qb-span { grid-column: 1 / -1; justify-self: center; width: min(100%, 24rem); }
}
.qb-plane { width: 100%; height: auto; display: block; font-size: 0.24px; touch-action: auto; }
.qb-plane text { fill: var(--qb-ink); font-size: 0.24px; font-family: inherit; }
.qb-grid line { stroke: var(--qb-grid); stroke-width: 0.012; }
.qb-axes line { stroke: var(--qb-grey); stroke-width: 0.02; }
.qb-plane line { stroke-linecap: round; }
.qb-plane g > line { stroke-width: 0.05; }
.qb-plane .qb-dashed { stroke-dasharray: 0.1 0.08; stroke-width: 0.03; }
.qb-plane .qb-curve { fill: none; stroke-width: 0.03; }
.qb-tone-blue { color: var(--qb-blue); } .qb-tone-orange { color: var(--qb-orange); }
.qb-tone-green { color: var(--qb-green); } .qb-tone-purple { color: var(--qb-purple); }
.qb-tone-grey { color: var(--qb-grey); }
.qb-plane [class^="qb-tone"] line, .qb-plane [class^="qb-tone"] path, .qb-plane [class*=" qb-tone"] line { stroke: currentColor; }
.qb-plane [class*="qb-tone"] circle { fill: currentColor; }
.qb-plane path.qb-curve, .qb-plane circle.qb-curve { fill: none; stroke: currentColor; }
.qb-plane [class*="qb-tone"] text.qb-label { fill: currentColor; font-weight: 600; }
.qb-handle { cursor: grab; touch-action: none; outline: none; }
.qb-handle .qb-target { fill: transparent !important; }
.qb-handle .qb-ring { stroke: var(--qb-ink); stroke-width: 0.03; }
.qb-handle:hover .qb-target { fill: currentColor !important; fill-opacity: 0.18; }
/* the keyboard's focus: a solid ring in the ink colour round the handle, plain on a projector */
.qb-handle:focus-visible .qb-target { fill: transparent !important; stroke: var(--qb-ink); stroke-width: 0.06; }
.qb-handle:focus-visible .qb-ring { stroke-width: 0.06; }
.qb-controls { display: flex; flex-wrap: wrap; gap: 0.5rem 1.25rem; align-items: end; margin: 0.5rem 0; }
.qb-controls input[type="range"] { width: 14rem; max-width: 100%; min-height: 44px; }
.qb-controls button, .qb-complex input { min-height: 44px; min-width: 44px; font: inherit; }
.qb-complex { border: 1px solid var(--qb-grid); border-radius: 0.3rem; padding: 0.2rem 0.6rem 0.5rem; margin: 0; }
.qb-complex legend { font-size: 1em; padding: 0 0.25rem; margin: 0; float: none; width: auto; }
.qb-complex label { display: inline-flex; flex-direction: column; margin-right: 0.5rem; font-size: 0.9em; }
.qb-complex input { width: 6rem; }
.qb-range { display: flex; flex-direction: column; }
.qb-choice { display: flex; flex-wrap: wrap; gap: 0.25rem; }
.qb-controls button { border: 1px solid var(--qb-grey); border-radius: 0.3rem; background: transparent; color: inherit;
  padding: 0 0.75rem; cursor: pointer; }
.qb-controls button[aria-pressed="true"] { border: 2px solid var(--qb-green); font-weight: 700; }
.qb-state { font-variant-numeric: tabular-nums; }
.qb-state .qb-line, .qb-notes .qb-note { display: block; }
.qb-notes { font-style: italic; min-height: 1.5em; margin: 0.25rem 0; }
.qb-alert .qb-notes { font-weight: 700; }
.qb-scene { position: relative; }
.qb-scene-title { margin: 0 0 0.25rem; font-weight: 600; text-align: center; }
.qb-space > [aria-hidden="true"] { pointer-events: none; }
.qb-space .qb-view { fill: transparent; cursor: grab; touch-action: auto; outline: none; }
.qb-space .qb-view:focus-visible { stroke: var(--qb-blue); stroke-width: 0.04; }
.qb-space .qb-axis3 { stroke: var(--qb-grey); stroke-width: 0.015; }
.qb-space text.qb-axis-label { fill: var(--qb-grey); }
.qb-solid polygon { stroke: var(--qb-ink); stroke-width: 0.01; }
.qb-bars .qb-bar-grid { stroke: var(--qb-grid); stroke-width: 0.012; }
.qb-bars .qb-bar-zero { stroke: var(--qb-grey); stroke-width: 0.025; }
.qb-bars rect, .qb-chart rect, .qb-chart circle { fill: currentColor; }
.qb-chart .qb-cursor { stroke: var(--qb-ink); stroke-width: 0.015; stroke-dasharray: 0.06 0.06; }
.qb-live { position: absolute; width: 1px; height: 1px; overflow: hidden; clip: rect(0 0 0 0); white-space: nowrap; }
.qb-explorable figcaption { font-size: 0.95em; color: var(--qb-grey); margin-top: 0.5rem; }
@media print { .qb-controls, .qb-live { display: none; } .qb-scene, .qb-drawing > svg { break-inside: avoid; } }
`;

function addStyle() {
  if (document.getElementById("qb-explorable-style")) return;
  element("style", { id: "qb-explorable-style" }, document.head, STYLE);
}
