// What the schema checks share: the repository root, ajv and yaml (or exit 77, skipped, when
// they are not installed), failure counting, and a schema compiled in strict mode whose errors
// for a YAML text are listed as an editor (yaml-language-server) would show them.
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
export const read = (f) => fs.readFileSync(path.isAbsolute(f) ? f : path.join(root, f), "utf8");

let Ajv, YAML;
try {
  Ajv = (await import("ajv")).default;
  YAML = await import("yaml");
} catch {
  console.log("SKIPPED: ajv and yaml are not installed (bash tools/install-deps.sh runs npm ci in tests/schema)");
  process.exit(77);
}

let failures = 0;
export const fail = (msg) => {
  console.log("FAIL " + msg);
  failures++;
};
export const ok = (msg) => console.log("ok   " + msg);
export const finish = () => {
  console.log(failures ? `${failures} failure(s)` : "all passed");
  process.exit(failures ? 1 : 0);
};

// (text) => messages, [] when valid; null when the schema does not compile in strict mode (a
// failure, reported). The YAML itself refused (a syntax error, a duplicate key) gives its errors.
export function strictChecker(schemaFile, what) {
  let validate;
  try {
    validate = new Ajv({ strict: true, allErrors: true }).compile(JSON.parse(read(schemaFile)));
    ok(`${what} compiles in strict mode`);
  } catch (e) {
    fail(`${what} does not compile in strict mode: ${e.message}`);
    return null;
  }
  return (text) => {
    const doc = YAML.parseDocument(text, { uniqueKeys: true });
    if (doc.errors.length) return doc.errors.map((e) => e.message);
    return validate(doc.toJS()) ? [] : validate.errors.map((e) => `${e.instancePath} ${e.message}`);
  };
}
