// Completion in the behaviour editor: keys from schemas/behavior.schema.json (built in at
// build time), component and input names from the running engine under activate:, state
// names after to: and initial:, enum values, and Component.output names in Lua guards.
import schema from '../../../../schemas/behavior.schema.json';
import { yamlContext, schemaAt } from './yaml_context.js';

// The keys at two spaces under a top-level `section:` (states, params).
function keysUnder(text, section) {
  const m = new RegExp(`^${section}:\\s*$`, 'm').exec(text);
  if (!m) return [];
  const out = [];
  for (const line of text.slice(m.index + m[0].length).split('\n')) {
    if (/^\S/.test(line)) break;
    const k = /^ {2}([A-Za-z_]\w*)\s*:/.exec(line);
    if (k) out.push(k[1]);
  }
  return out;
}
const states = (text) => keysUnder(text, 'states');
const params = (text) => keysUnder(text, 'params');

export function completionSource(getShape) {
  return (ctx) => {
    const text = ctx.state.doc.toString();
    const pos = ctx.pos;
    const lineStart = text.lastIndexOf('\n', pos - 1) + 1;
    const before = text.slice(lineStart, pos);
    const shape = getShape();
    const comps = shape ? shape.components : [];

    // Lua: "Component.out" or "params.x" inside a guard or expression.
    const dot = /([A-Za-z_]\w*)\.(\w*)$/.exec(before);
    if (dot) {
      const from = pos - dot[2].length;
      if (dot[1] === 'params') return { from, options: params(text).map((p) => ({ label: p, type: 'variable', detail: 'param' })) };
      const c = comps.find((x) => x.name === dot[1]);
      if (c) return { from, options: c.outputs.map((o) => ({ label: o.name, type: 'property', detail: o.type, info: o.doc || undefined })) };
      return null;
    }
    const cx = yamlContext(text, pos);
    if (!ctx.explicit && !cx.prefix && cx.key) return null;
    const options = [];
    const path = cx.path;
    const last = path[path.length - 1];
    if (cx.key) {
      if (last === 'activate') {
        for (const c of comps) options.push({ label: c.name, type: 'class', detail: c.kind === 'behavior' ? 'YAML' : 'C++', apply: `${c.name}: {}` });
      } else if (path[path.length - 2] === 'activate') {
        const c = comps.find((x) => x.name === last);
        if (c) for (const i of c.inputs) options.push({ label: i.name, type: 'property', detail: i.type === 'number' ? `[${i.min}, ${i.max}]` : i.type === 'enum' ? i.choices.join(' | ') : i.type, info: i.doc || undefined });
        for (const k of ['$rate_hz', '$role', '$restart']) options.push({ label: k, type: 'keyword' });
      } else {
        const node = schemaAt(schema, path);
        if (node && node.properties)
          for (const [k, v] of Object.entries(node.properties)) options.push({ label: k, type: 'keyword', info: v.description || schemaAt(schema, [...path, k])?.description });
      }
    } else if (!cx.inString) {
      const v = cx.valueOf;
      if (v === 'to' || v === 'initial') for (const s of states(text)) options.push({ label: s, type: 'enum' });
      else if (path[path.length - 1] && path[path.length - 2] === 'activate') {
        const c = comps.find((x) => x.name === last);
        const i = c && c.inputs.find((x) => x.name === v);
        if (i && i.type === 'enum') for (const ch of i.choices) options.push({ label: ch, type: 'enum' });
        if (i && i.type === 'bool') options.push({ label: 'true', type: 'keyword' }, { label: 'false', type: 'keyword' });
        if (v === '$role') options.push({ label: 'provider', type: 'enum' }, { label: 'modulated', type: 'enum' });
      } else {
        const node = schemaAt(schema, [...path, v]);
        if (node && node.enum) for (const e of node.enum) options.push({ label: String(e), type: 'enum' });
      }
    }
    if (!options.length) return null;
    return { from: cx.from, options, validFor: /^[\w$]*$/ };
  };
}
