// The schema `activa schema` writes (issue 17), as an editor sees it: ajv in strict mode must
// compile it, accept every shipped behaviour, and flag -- as yaml-language-server would while
// typing -- an unknown component, an unknown input, an enum input's unknown choice as a number
// out of range, and a to: or initial: state the file does not have.
// Usage: node ajv_engine_check.mjs SCHEMA. Exit 0 pass, 1 fail, 77 skipped.
import fs from "node:fs";
import path from "node:path";

import { fail, finish, ok, read, root, strictChecker } from "./ajv_support.mjs";

const errors = strictChecker(process.argv[2], "the engine's schema");
if (!errors) finish();

const shipped = fs.readdirSync(path.join(root, "behaviors")).filter((f) => f.endsWith(".yaml") && !f.endsWith(".test.yaml"));
for (const f of shipped) {
  const e = errors(read(path.join("behaviors", f)));
  if (e.length) fail(`behaviors/${f} is valid but the engine's schema refuses it: ${e.join("; ")}`);
  else ok("accepts behaviors/" + f);
}
const follow = read("behaviors/follow_ball.yaml");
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
  else ok("flags " + name);
}
const enumChoice = follow.replace("FaceBall: {}\n      Body: {v: 1, w: 0}", "FaceBall: {}\n      Head: {mode: velocity}\n      Body: {v: 1, w: 0}");
if (errors(enumChoice).length) fail("an enum input's choice is refused: " + errors(enumChoice).join("; "));
else ok("accepts an enum input's choice");
finish();
