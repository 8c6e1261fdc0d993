// The behaviour schema as an editor sees it (issue 10): ajv in strict mode must compile
// schemas/behavior.schema.json, accept every good behaviour file, and reject every file that
// `activa check` rejects for its structure, so no editor shows such a file as clean. YAML is read
// by the `yaml` package (YAML 1.2 core schema, as yaml-language-server reads it).
// Run by ctest (tests/schema/CMakeLists.txt); exit 0 pass, 1 fail, 77 skipped.
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
let Ajv, YAML;
try {
  Ajv = (await import("ajv")).default;
  YAML = await import("yaml");
} catch {
  console.log("SKIPPED: ajv and yaml are not installed (bash tools/install-deps.sh runs npm ci in tests/schema)");
  process.exit(77);
}

let failures = 0;
const fail = (msg) => {
  console.log("FAIL " + msg);
  failures++;
};

const schema = JSON.parse(fs.readFileSync(path.join(root, "schemas/behavior.schema.json"), "utf8"));
let validate;
try {
  validate = new Ajv({ strict: true, allErrors: true }).compile(schema);
  console.log("ok   the schema compiles in strict mode");
} catch (e) {
  fail("the schema does not compile in strict mode: " + e.message);
  process.exit(1);
}

// null: the YAML itself is refused (a syntax error, a duplicate key), as an editor shows it.
function errors(text) {
  const doc = YAML.parseDocument(text, { uniqueKeys: true });
  if (doc.errors.length) return doc.errors.map((e) => e.message);
  return validate(doc.toJS()) ? [] : validate.errors.map((e) => `${e.instancePath} ${e.message}`);
}

// Behaviour files; their unit tests (*.test.yaml) beside them have a schema of their own.
const yamlFiles = (dir, tests = false) =>
  fs.readdirSync(path.join(root, dir))
    .filter((f) => f.endsWith(".yaml") && f.endsWith(".test.yaml") === tests)
    .sort()
    .map((f) => path.join(dir, f));

const good = [
  ...yamlFiles("behaviors"),
  ...yamlFiles("tests/data/good"),
  "examples/any_ball/any_ball_player.yaml",
  "examples/obstacle_stop/obstacle_stop.yaml",
];
for (const f of good) {
  const e = errors(fs.readFileSync(path.join(root, f), "utf8"));
  if (e.length) fail(`${f} is valid but the schema refuses it: ${e.join("; ")}`);
  else console.log("ok   accepts " + f);
}

// Every structural rejection of the checker; the semantic ones (unknown components, Lua
// errors, unreachable states...) need the components and are the checker's alone.
const structural = [
  ...yamlFiles("tests/data/structural"),
  ...["missing_initial", "schema_violation", "unknown_key", "duplicate_key", "malformed"].map(
    (f) => `tests/data/bad/${f}.yaml`),
];
const generated = {
  "1001 states": "component: Many\ninitial: S0\nstates:\n" + Array.from({ length: 1001 }, (_, i) => `  S${i}: {}\n`).join(""),
  "a guard of 8000 terms": "component: Q\ninitial: A\nstates:\n  A:\n    transitions:\n      - {to: A, when: \"" +
    Array.from({ length: 8000 }, (_, i) => `x > ${i}`).join(" or ") + "\"}\n",
  "a lua: block of 36000 characters": "component: Q\nlua: |\n" + "  x = 1\n".repeat(6000) + "initial: A\nstates:\n  A: {}\n",
};
const bad = [...structural.map((f) => [f, fs.readFileSync(path.join(root, f), "utf8")]), ...Object.entries(generated)];
for (const [name, text] of bad) {
  if (errors(text).length === 0) fail(`${name} is rejected by activa check but the schema accepts it`);
  else console.log("ok   refuses " + name);
}

// Behaviour tests (issue 17): the shipped ones pass their schema in strict mode, broken ones fail it.
const testSchema = JSON.parse(fs.readFileSync(path.join(root, "schemas/behavior-test.schema.json"), "utf8"));
let validateTest;
try {
  validateTest = new Ajv({ strict: true, allErrors: true }).compile(testSchema);
  console.log("ok   the test schema compiles in strict mode");
} catch (e) {
  fail("the test schema does not compile in strict mode: " + e.message);
}
if (validateTest) {
  const testErrors = (text) => {
    const doc = YAML.parseDocument(text, { uniqueKeys: true });
    if (doc.errors.length) return doc.errors.map((e) => e.message);
    return validateTest(doc.toJS()) ? [] : validateTest.errors.map((e) => `${e.instancePath} ${e.message}`);
  };
  for (const f of yamlFiles("behaviors", true)) {
    const e = testErrors(fs.readFileSync(path.join(root, f), "utf8"));
    if (e.length) fail(`${f} is valid but the test schema refuses it: ${e.join("; ")}`);
    else console.log("ok   accepts " + f);
  }
  const badTests = {
    "no cases": "behavior: x.yaml\n",
    "an expectation without at": "cases:\n  - name: a\n    expect:\n      - {state: A}\n",
    "an unknown key in an expectation": "cases:\n  - name: a\n    expect:\n      - {at: 1, stat: A}\n",
    "a stub time beyond an hour": "cases:\n  - name: a\n    stubs: [{at: 4000, C: {x: 1}}]\n    expect: [{at: 1}]\n",
  };
  for (const [name, text] of Object.entries(badTests)) {
    if (testErrors(text).length === 0) fail(`a test file with ${name} is accepted by the test schema`);
    else console.log("ok   the test schema refuses " + name);
  }
}

console.log(failures ? `${failures} failure(s)` : "all passed");
process.exit(failures ? 1 : 0);
