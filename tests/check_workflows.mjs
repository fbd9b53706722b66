// Check GitHub Actions workflow files with GitHub's own parser (@actions/workflow-parser, from
// github.com/actions/languageservices: the parser behind the Actions extension for VS Code).
// It validates each file against the workflow schema and parses every ${{ expression }}.
// Usage: node tests/check_workflows.mjs FILE...   Prints one JSON line per file:
//   {"file": ..., "errors": [...], "jobs": [...]}; exits 1 when a file has an error.
import { readFileSync } from "node:fs";
import { register } from "node:module";

// The parser imports its JSON schema the way bundlers allow ("import schema from './x.json'"),
// which Node 20 refuses without `with { type: "json" }`: this hook loads such files as JSON.
const jsonHook = `
import { readFile } from "node:fs/promises";
export async function load(url, context, nextLoad) {
  if (url.endsWith(".json")) return { format: "json", source: await readFile(new URL(url), "utf8"), shortCircuit: true };
  return nextLoad(url, context);
}`;
register("data:text/javascript," + encodeURIComponent(jsonHook));
const { convertWorkflowTemplate, NoOperationTraceWriter, parseWorkflow } = await import("@actions/workflow-parser");

let failed = false;
for (const name of process.argv.slice(2)) {
  const content = readFileSync(name, "utf8");
  const parsed = parseWorkflow({ name, content }, new NoOperationTraceWriter());
  const errors = parsed.context.errors.getErrors().map((e) => e.message);
  let jobs = [];
  if (parsed.value !== undefined) {
    const template = await convertWorkflowTemplate(parsed.context, parsed.value);
    errors.push(...(template.errors ?? []).map((e) => e.Message ?? e.message ?? String(e)));
    jobs = (template.jobs ?? []).map((job) => job.id?.value ?? job.id);
  }
  failed ||= errors.length > 0;
  console.log(JSON.stringify({ file: name, errors: [...new Set(errors)], jobs }));
}
process.exit(failed ? 1 : 0);
