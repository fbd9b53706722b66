// The HTML book's kernel-free figures (quatbook/plots/explorable.py makes their HTML and data).
// Every number drawn was computed by the core at build time; this script only picks the
// step the reader chose, restyles the plotly drawing with it, and writes the readouts.
window.quatbookExplorable = window.quatbookExplorable || (function () {
  "use strict";
  var LEVELS = 65535;
  // The book's two looks. Traces drawn in black (or near it) turn light grey in dark mode.
  var THEMES = {
    light: {font: "#222222", plot: "#eef2f8", grid: "#ffffff", line: "#555555", ink: null},
    dark: {font: "#e3e3e3", plot: "#232830", grid: "#3d4654", line: "#aaaaaa", ink: "#dddddd"}
  };
  var DARK_INKS = {"black": 1, "#000": 1, "#000000": 1, "#222": 1, "#222222": 1, "#444": 1, "#444444": 1};

  function isDark() { return document.documentElement.dataset.theme === "dark"; }

  function template(theme) {
    var t = THEMES[theme];
    var axis2d = {gridcolor: t.grid, zerolinecolor: t.grid, linecolor: t.line, color: t.font};
    var axis3d = {backgroundcolor: t.plot, showbackground: true, gridcolor: t.grid, zerolinecolor: t.grid,
                  linecolor: t.line, color: t.font};
    return {layout: {
      font: {color: t.font}, paper_bgcolor: "rgba(0,0,0,0)", plot_bgcolor: t.plot,
      colorway: ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"],
      xaxis: axis2d, yaxis: axis2d, legend: {bgcolor: "rgba(0,0,0,0)"},
      scene: {xaxis: axis3d, yaxis: axis3d, zaxis: axis3d}
    }};
  }

  // One moving array over all steps: 16-bit levels over [low, low + span] (quatbook/plots/explorable.py,
  // encode_stream). With one length for every step, the levels come point by point as second
  // differences along the point's track: two running sums give the levels back.
  function decode(stream, steps) {
    var scale = stream.span / LEVELS, levels = stream.levels, out = [], s, v;
    if (typeof stream.lengths === "number") {
      var n = stream.lengths;
      for (s = 0; s < steps; s++) out.push(new Array(n));
      for (v = 0; v < n; v++) {
        var slope = 0, level = 0;
        for (s = 0; s < steps; s++) {
          slope += levels[v * steps + s]; level += slope;
          out[s][v] = stream.low + level * scale;
        }
      }
      return out;
    }
    var offset = 0;
    stream.lengths.forEach(function (length) {
      out.push(levels.slice(offset, offset + length).map(function (l) { return stream.low + l * scale; }));
      offset += length;
    });
    return out;
  }

  // The figure's spec, as stored in the page: JSON, deflated (zlib) and base64-encoded.
  function unpack(text) {
    var bytes = Uint8Array.from(atob(text.trim()), function (c) { return c.charCodeAt(0); });
    var json = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("deflate"));
    return new Response(json).text().then(JSON.parse);
  }

  // Black ink in a trace's line or marker colour, to swap for light ink in dark mode.
  function inkPaths(data) {
    var paths = [];
    data.forEach(function (trace, n) {
      ["line.color", "marker.color"].forEach(function (path) {
        var parts = path.split("."), value = trace[parts[0]] && trace[parts[0]][parts[1]];
        if (typeof value === "string" && DARK_INKS[value.toLowerCase()]) paths.push([n, path, value]);
      });
    });
    return paths;
  }

  function init(plot) {
    var box = plot.closest(".quatbook-explorable");
    if (!("DecompressionStream" in window)) {  // Chrome 80, Firefox 113, Safari 16.4 and later have it
      withoutData(plot, box, "this browser cannot unpack the figure's data; a newer one can");
      return;
    }
    unpack(box.querySelector("script.quatbook-spec").textContent).then(function (spec) { start(plot, box, spec); },
      function () { withoutData(plot, box, "its data could not be unpacked"); });
  }

  // The poster stays, with the reason under it; controls that could not move anything are disabled.
  function withoutData(plot, box, why) {
    plot.setAttribute("data-quatbook-error", why);
    box.querySelectorAll("input, button").forEach(function (control) { control.disabled = true; });
  }

  function start(plot, box, spec) {
    var slider = spec.slider, range = box.querySelector("input[type=range]");
    var output = box.querySelector(".quatbook-slider output"), play = box.querySelector(".quatbook-play");
    var readouts = Array.prototype.slice.call(box.querySelectorAll(".quatbook-readout"));
    var choices = Array.prototype.slice.call(box.querySelectorAll(".quatbook-choice"));
    var inks = inkPaths(spec.data);
    var moving = slider ? slider.streams.map(function (s) {
      return {trace: s.trace, key: s.key, values: decode(s, slider.labels.length)};
    }).concat(slider.texts) : [];
    var step = range ? Number(range.value) : 0, row = spec.buttons[0], choice = row ? row.active : 0;
    var drawn = false, pending = false, narrowQuery = window.matchMedia("(max-width: " + spec.narrowPx + "px)");
    var wide = {};  // the layout values that the narrow layout replaces
    if (spec.narrow) Object.keys(spec.narrow).forEach(function (key) { wide[key] = valueAt(spec.layout, key); });

    function valueAt(object, path) {
      return path.split(".").reduce(function (o, k) { return o == null ? o : o[k]; }, object);
    }

    function stepUpdate(s) {  // {key: [value per trace]} and the traces, for Plotly.restyle
      var traces = [], update = {};
      moving.forEach(function (m) { if (traces.indexOf(m.trace) < 0) traces.push(m.trace); });
      moving.forEach(function (m) {
        if (!update[m.key]) update[m.key] = traces.map(function (t) { return plot.data[t][m.key]; });
        update[m.key][traces.indexOf(m.trace)] = m.values[s];
      });
      return [update, traces];
    }

    function showReadouts() {
      var position = 0;
      readouts.forEach(function (element, r) {
        var readout = spec.readouts[r];
        var at = Math.min(step, readout.html.length - 1);
        element.innerHTML = readout.html[at];  // made and escaped at build time
        if (readout.alert) element.classList.toggle("quatbook-alert", readout.alert[at]);
        if (readout.trace !== null && row) element.hidden = !row.readoutVisible[choice][position++];
      });
    }

    function showValue() {  // at once, on every key press: what a screen reader reads out
      var label = slider.labels[step];
      range.value = step;
      range.setAttribute("aria-valuetext", slider.name + " = " + label);
      output.textContent = label;
    }

    function showStep() {  // at the next frame: the readouts and the drawing
      pending = false;
      if (!slider) return;
      showValue();
      showReadouts();
      if (drawn && moving.length) { var u = stepUpdate(step); Plotly.restyle(plot, u[0], u[1]); }
    }

    function request() { if (!pending) { pending = true; requestAnimationFrame(showStep); } }

    function themed(layout) {
      var theme = isDark() ? "dark" : "light";
      layout.template = template(theme);
      return layout;
    }

    function applyInk() {
      if (!inks.length) return;
      var ink = THEMES[isDark() ? "dark" : "light"].ink;
      inks.forEach(function (p) {
        var update = {}; update[p[1]] = ink || p[2];
        Plotly.restyle(plot, update, [p[0]]);
      });
    }

    function applyWidth() {
      if (!spec.narrow) return;
      Plotly.relayout(plot, narrowQuery.matches ? spec.narrow : wide);
    }

    function linkCameras() {  // dragging one scene turns the other with it
      var busy = false;
      plot.on("plotly_relayout", function (event) {
        if (busy) return;
        spec.linked.forEach(function (scene) {
          var camera = event[scene + ".camera"];
          if (!camera) return;
          var update = {};
          spec.linked.forEach(function (other) { if (other !== scene) update[other + ".camera"] = camera; });
          busy = true;
          Plotly.relayout(plot, update).then(function () { busy = false; }, function () { busy = false; });
        });
      });
    }

    function draw() {
      var layout = themed(JSON.parse(JSON.stringify(spec.layout)));
      if (spec.narrow && narrowQuery.matches) Object.keys(spec.narrow).forEach(function (key) {
        var parts = key.split("."), last = parts.pop(), at = layout;
        parts.forEach(function (k) { at = at[k] = at[k] || {}; });
        at[last] = spec.narrow[key];
      });
      var data = JSON.parse(JSON.stringify(spec.data));
      if (isDark()) inks.forEach(function (p) { var parts = p[1].split("."); data[p[0]][parts[0]][parts[1]] = THEMES.dark.ink; });
      if (row) data.forEach(function (trace, n) { trace.visible = row.visible[choice][n]; });
      Plotly.newPlot(plot, data, layout, spec.config).then(function () {
        drawn = true;
        plot.setAttribute("data-quatbook-drawn", "");
        if (slider) { var u = stepUpdate(step); if (moving.length) Plotly.restyle(plot, u[0], u[1]); }
        if (spec.linked.length > 1) linkCameras();
        new MutationObserver(function () {
          Plotly.relayout(plot, {template: template(isDark() ? "dark" : "light")});
          applyInk();
        }).observe(document.documentElement, {attributes: true, attributeFilter: ["data-theme"]});
        (narrowQuery.addEventListener ? narrowQuery.addEventListener.bind(narrowQuery, "change") : narrowQuery.addListener.bind(narrowQuery))(applyWidth);
      });
    }

    // The controls work at once, before plotly.js has arrived (the readouts follow them).
    if (range) {
      range.addEventListener("input", function () { step = Number(range.value); stop(); showValue(); request(); });
      if (step !== slider.active) showStep();  // the reader moved it while the data were unpacked
    }
    choices.forEach(function (button) {
      button.addEventListener("click", function () {
        choice = Number(button.dataset.choice);
        choices.forEach(function (b) { b.setAttribute("aria-pressed", String(b === button)); });
        showReadouts();
        if (drawn) Plotly.restyle(plot, {visible: row.visible[choice]});
      });
    });

    var timer = null;
    function stop() {
      if (timer === null) return;
      clearInterval(timer); timer = null;
      play.textContent = "Play"; play.setAttribute("aria-pressed", "false");
    }
    if (play) {
      play.setAttribute("aria-pressed", "false");
      play.addEventListener("click", function () {
        if (timer !== null) { stop(); return; }
        if (step >= slider.labels.length - 1) step = 0;
        play.textContent = "Pause"; play.setAttribute("aria-pressed", "true");
        // About 6 s for the whole range, whatever its number of steps.
        var every = Math.max(16, 6000 / slider.labels.length);
        timer = setInterval(function () {
          if (step >= slider.labels.length - 1) { stop(); return; }
          step += 1; request();
        }, every);
      });
    }

    function withPlotly(then) {
      if (window.Plotly) { then(); return; }
      var script = document.querySelector("script[data-quatbook-plotly]");
      if (!script) {
        script = document.createElement("script");
        // Outside the book (e.g. a notebook front end with HTML only) plotly's CDN is the last resort.
        script.src = window.quatbookPlotlyJs || spec.fallback;
        script.setAttribute("data-quatbook-plotly", "");
        document.head.appendChild(script);
      }
      script.addEventListener("load", then);
      script.addEventListener("error", function () { plot.setAttribute("data-quatbook-error", "plotly.js did not load"); });
    }

    // Draw when the figure nears the screen. In the book, plotly.js is downloaded (not run: running
    // 1.2-1.8 MB of script would hold up a phone's reader) once the page has loaded.
    if (!("IntersectionObserver" in window)) { withPlotly(draw); return; }
    var watch = new IntersectionObserver(function (entries) {
      if (entries.some(function (e) { return e.isIntersecting; })) { watch.disconnect(); withPlotly(draw); }
    }, {rootMargin: "400px 0px"});
    watch.observe(plot);
    if (window.quatbookPlotlyJs && !window.quatbookPlotlyHinted) {
      window.quatbookPlotlyHinted = true;
      var hint = document.createElement("link");
      hint.rel = "prefetch"; hint.as = "script"; hint.href = window.quatbookPlotlyJs;
      window.addEventListener("load", function () { document.head.appendChild(hint); });
    }
  }
  return init;
})();
