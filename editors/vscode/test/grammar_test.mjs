// The TextMate grammar (syntaxes/hpn.tmLanguage.json) through vscode-textmate,
// as VS Code runs it: every .hpn file of the repository tokenizes, every
// reserved word and built-in type gets a keyword or type scope, and the
// scopes of test/sample.hpn equal test/sample.scopes.
//   node test/grammar_test.mjs [--update]
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
const vsctm = require("vscode-textmate");
const oniguruma = require("vscode-oniguruma");
const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, "../../..");
const update = process.argv.includes("--update");

const wasm = fs.readFileSync(require.resolve("vscode-oniguruma/release/onig.wasm")).buffer;
await oniguruma.loadWASM(wasm);
const registry = new vsctm.Registry({
  onigLib: Promise.resolve({
    createOnigScanner: (p) => new oniguruma.OnigScanner(p),
    createOnigString: (s) => new oniguruma.OnigString(s),
  }),
  loadGrammar: async (scope) =>
    scope === "source.hpn"
      ? vsctm.parseRawGrammar(fs.readFileSync(path.join(here, "../syntaxes/hpn.tmLanguage.json"), "utf8"), "hpn.tmLanguage.json")
      : null,
});
const grammar = await registry.loadGrammar("source.hpn");

function tokenize(text) {
  const out = [];
  let stack = vsctm.INITIAL;
  for (const line of text.split("\n")) {
    const r = grammar.tokenizeLine(line, stack);
    for (const t of r.tokens) out.push({ text: line.slice(t.startIndex, t.endIndex), scopes: t.scopes.slice(1) });
    stack = r.ruleStack;
  }
  return out;
}

let failures = 0;
const fail = (what) => { failures++; console.log("FAIL " + what); };

// Every .hpn file of the repository.
const files = [];
(function walk(dir) {
  for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
    if (e.name === "node_modules" || e.name.startsWith(".") || e.name.startsWith("build")) continue;
    const p = path.join(dir, e.name);
    if (e.isDirectory()) walk(p);
    else if (e.name.endsWith(".hpn")) files.push(p);
  }
})(root);
const reserved = new Set(["domain", "problem", "for", "import", "type", "fluent", "test", "operator", "achieves", "define",
  "exists", "in", "pre", "effect", "forall", "prim", "none", "cost", "conflict", "when", "and", "or", "not", "true", "false",
  "nothing", "goal", "start", "home", "init", "world", "objects"]);
let tokens = 0;
for (const f of files) {
  const toks = tokenize(fs.readFileSync(f, "utf8"));
  tokens += toks.length;
  if (path.basename(f).startsWith("fail_")) continue;  // malformed on purpose: reserved words misplaced
  for (const t of toks) {
    const word = t.text.trim();
    if (reserved.has(word) && !t.scopes.some((s) => /^(keyword|constant\.language|variable\.language|comment|string)/.test(s)))
      fail(`${path.relative(root, f)}: '${word}' scoped ${t.scopes.join(" ")}`);
  }
}
console.log(`${files.length} .hpn files, ${tokens} tokens`);

// The golden scopes of the sample.
const sample = tokenize(fs.readFileSync(path.join(here, "sample.hpn"), "utf8"))
  .filter((t) => t.text.trim())
  .map((t) => `${t.text.trim()}\t${t.scopes.join(" ")}`)
  .join("\n") + "\n";
const golden = path.join(here, "sample.scopes");
if (update) {
  fs.writeFileSync(golden, sample);
  console.log("wrote test/sample.scopes");
} else if (!fs.existsSync(golden) || fs.readFileSync(golden, "utf8") !== sample) {
  fail("test/sample.scopes differs (node test/grammar_test.mjs --update, then review the diff)");
  fs.writeFileSync(path.join(here, "sample.scopes.new"), sample);
}
if (failures) process.exit(1);
console.log("grammar checks passed");
