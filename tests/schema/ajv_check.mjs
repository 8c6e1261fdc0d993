// The behaviour schema as an editor sees it (issue 10): ajv in strict mode must compile
// schemas/behavior.schema.json, accept every good behaviour file, and reject every file that
// `activa check` rejects for its structure, so no editor shows such a file as clean. YAML is read
// by the `yaml` package (YAML 1.2 core schema, as yaml-language-server reads it).
// Run by ctest (tests/schema/CMakeLists.txt); exit 0 pass, 1 fail, 77 skipped.
import fs from "node:fs";
import path from "node:path";

import { fail, finish, ok, read, root, strictChecker } from "./ajv_support.mjs";

const errors = strictChecker("schemas/behavior.schema.json", "the schema");
if (!errors) finish();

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
  const e = errors(read(f));
  if (e.length) fail(`${f} is valid but the schema refuses it: ${e.join("; ")}`);
  else ok("accepts " + f);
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
const bad = [...structural.map((f) => [f, read(f)]), ...Object.entries(generated)];
for (const [name, text] of bad) {
  if (errors(text).length === 0) fail(`${name} is rejected by activa check but the schema accepts it`);
  else ok("refuses " + name);
}

// Behaviour tests (issue 17): the shipped ones pass their schema in strict mode, broken ones fail it.
const testErrors = strictChecker("schemas/behavior-test.schema.json", "the test schema");
if (testErrors) {
  for (const f of yamlFiles("behaviors", true)) {
    const e = testErrors(read(f));
    if (e.length) fail(`${f} is valid but the test schema refuses it: ${e.join("; ")}`);
    else ok("accepts " + f);
  }
  const badTests = {
    "no cases": "behavior: x.yaml\n",
    "an expectation without at": "cases:\n  - name: a\n    expect:\n      - {state: A}\n",
    "an unknown key in an expectation": "cases:\n  - name: a\n    expect:\n      - {at: 1, stat: A}\n",
    "a stub time beyond an hour": "cases:\n  - name: a\n    stubs: [{at: 4000, C: {x: 1}}]\n    expect: [{at: 1}]\n",
  };
  for (const [name, text] of Object.entries(badTests)) {
    if (testErrors(text).length === 0) fail(`a test file with ${name} is accepted by the test schema`);
    else ok("the test schema refuses " + name);
  }
}

finish();
