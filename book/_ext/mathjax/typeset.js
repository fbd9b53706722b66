// Typesets the book's maths at build time, with the MathJax 3.2.2 that the pages used to load.
// book/_ext/static_maths.py runs it once per build:
//   stdin:  [{"formulas": [{"tex": "...", "display": true}, ...]}, ...]   one entry per page
//   stdout: [{"html": ["<mjx-container ...>", ...], "css": "...", "errors": ["message", ...]}, ...]
// Each formula becomes MathJax's CommonHTML (CHTML) markup with hidden MathML beside it for screen
// readers, as the browser would have made it; "css" is the style sheet for the characters that
// page uses. Its fonts are looked for at the URL "MJX-FONT-URL", which the caller replaces.
"use strict";
const {mathjax} = require("mathjax-full/js/mathjax.js");
const {TeX} = require("mathjax-full/js/input/tex.js");
const {CHTML} = require("mathjax-full/js/output/chtml.js");
const {liteAdaptor} = require("mathjax-full/js/adaptors/liteAdaptor.js");
const {RegisterHTMLHandler} = require("mathjax-full/js/handlers/html.js");
const {AssistiveMmlHandler} = require("mathjax-full/js/a11y/assistive-mml.js");
require("mathjax-full/js/input/tex/base/BaseConfiguration.js");
require("mathjax-full/js/input/tex/ams/AmsConfiguration.js");
require("mathjax-full/js/input/tex/boldsymbol/BoldsymbolConfiguration.js");

// The TeX packages the chapters use; a macro from any other is an error (reported, not drawn).
const PACKAGES = ["base", "ams", "boldsymbol"];
// The book's body text: a 16 px font whose x-height is 9 px (what MathJax measured in the browser,
// when it typeset the pages there: it scaled the maths to 127.3 %), and MathJax's default
// container width.
const METRICS = {em: 16, ex: 9, containerWidth: 80 * 16};

const adaptor = liteAdaptor({fontSize: METRICS.em});
AssistiveMmlHandler(RegisterHTMLHandler(adaptor));

function typesetPage(page) {
  const tex = new TeX({packages: PACKAGES, formatError: (jax, err) => jax.formatError(err)});
  const chtml = new CHTML({fontURL: "MJX-FONT-URL", adaptiveCSS: true});
  const document = mathjax.document("", {InputJax: tex, OutputJax: chtml});
  // As in the browser, the maths is scaled so that its x-height matches the text's.
  const scale = METRICS.ex / (METRICS.em * chtml.font.params.x_height);
  const html = [], errors = [];
  for (const formula of page.formulas) {
    const node = document.convert(formula.tex, {display: formula.display, scale, ...METRICS});
    const error = adaptor.tags(node, "mjx-merror")[0];
    if (error) errors.push(`${adaptor.getAttribute(error, "data-mjx-error") || "TeX error"} in: ${formula.tex}`);
    html.push(adaptor.outerHTML(node));
  }
  return {html, css: adaptor.textContent(chtml.styleSheet(document)), errors};
}

let input = "";
process.stdin.setEncoding("utf8");
process.stdin.on("data", (chunk) => { input += chunk; });
process.stdin.on("end", () => {
  process.stdout.write(JSON.stringify(JSON.parse(input).map(typesetPage)));
});
