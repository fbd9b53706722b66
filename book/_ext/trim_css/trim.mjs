// Drops the CSS rules that nothing in the built book can match (book/_ext/lean_theme.py runs it).
// Reads {"css": [files], "content": [files]} as JSON on stdin; rewrites each CSS file in place,
// keeping a rule when every class, id and tag in its selector is a word of some page or script
// (PurgeCSS's default extractor: any run of letters, digits, "-" and "_"), so that classes the
// theme's scripts add later (a menu's "show", a "scrolled" page) are kept. Prints what it did.
import { PurgeCSS } from "purgecss";
import fs from "node:fs";

const request = JSON.parse(fs.readFileSync(0, "utf-8"));
const results = await new PurgeCSS().purge({
  content: request.content,
  css: request.css,
});
const report = results.map((result) => {
  const before = fs.statSync(result.file).size;
  fs.writeFileSync(result.file, result.css);
  return { file: result.file, before, after: Buffer.byteLength(result.css) };
});
process.stdout.write(JSON.stringify(report));
