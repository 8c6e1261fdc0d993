// The schema `activa schema` writes (issue 17), as an editor sees it: ajv in strict mode must
// compile it, accept every shipped behaviour, and flag -- as yaml-language-server would while
// typing -- an unknown component, an unknown input, an enum input's unknown choice as a number
// out of range, and a to: or initial: state the file does not have.
// Usage: node ajv_engine_check.mjs SCHEMA. Exit 0 pass, 1 fail, 77 skipped.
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
const fail = (m) => {
  console.log("FAIL " + m);
  failures++;
};
let validate;
try {
  validate = new Ajv({ strict: true, allErrors: true }).compile(JSON.parse(fs.readFileSync(process.argv[2], "utf8")));
  console.log("ok   the engine's schema compiles in strict mode");
} catch (e) {
  fail("the engine's schema does not compile in strict mode: " + e.message);
  process.exit(1);
}
const errors = (text) => (validate(YAML.parse(text)) ? [] : validate.errors.map((e) => `${e.instancePath} ${e.message}`));

const shipped = fs.readdirSync(path.join(root, "behaviors")).filter((f) => f.endsWith(".yaml") && !f.endsWith(".test.yaml"));
for (const f of shipped) {
  const e = errors(fs.readFileSync(path.join(root, "behaviors", f), "utf8"));
  if (e.length) fail(`behaviors/${f} is valid but the engine's schema refuses it: ${e.join("; ")}`);
  else console.log("ok   accepts behaviors/" + f);
}
const follow = fs.readFileSync(path.join(root, "behaviors/follow_ball.yaml"), "utf8");
const bad = {
  "an unknown component": follow.replace("FaceBall: {}\n      Body: {v: 1", "FaceBal: {}\n      Body: {v: 1"),
  "an unknown input": follow.replace("Body: {v: 1, w: 0}", "Body: {v: 1, ww: 0}"),
  "a number outside an input's range": follow.replace("Body: {v: 1, w: 0}", "Body: {v: 3, w: 0}"),
  "a to: state the file does not have": follow.replace("- to: Straight", "- to: Stright"),
  "an initial: state the file does not have": follow.replace("initial: Straight", "initial: Strait"),
};
for (const [name, text] of Object.entries(bad)) {
  if (text === follow) fail(`the edit for ${name} did not apply`);
  else if (errors(text).length === 0) fail(`the engine's schema accepts ${name}`);
  else console.log("ok   flags " + name);
}
const enumChoice = follow.replace("FaceBall: {}\n      Body: {v: 1, w: 0}", "FaceBall: {}\n      Head: {mode: velocity}\n      Body: {v: 1, w: 0}");
if (errors(enumChoice).length) fail("an enum input's choice is refused: " + errors(enumChoice).join("; "));
else console.log("ok   accepts an enum input's choice");
console.log(failures ? `${failures} failure(s)` : "all passed");
process.exit(failures ? 1 : 0);
