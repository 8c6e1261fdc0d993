// Where the cursor is in a behaviour file, for completion: the keys that lead to it (by
// indentation and open flow mappings), and whether a key or a value is being typed. Plain
// text analysis: it must work on a half-written file that does not parse.

const KEY = /^(\s*)(?:-\s+)?([A-Za-z_$][\w$.-]*)\s*:(?:\s|$)/;

function indentOf(line) {
  const m = /^(\s*)(-\s+)?/.exec(line);
  return m[1].length + (m[2] ? m[2].length : 0);
}

// {path: ['states', 'Approach', 'activate', 'Body'], key: true|false, valueOf: 'to' | null,
//  prefix: 'wo', from: offset where the typed word starts}
export function yamlContext(text, pos) {
  const lineStart = text.lastIndexOf('\n', pos - 1) + 1;
  const before = text.slice(lineStart, pos);
  const word = /[\w$]*$/.exec(before)[0];
  const from = pos - word.length;

  // Keys of the enclosing block lines: each earlier line with a smaller indent.
  const path = [];
  let limit = indentOf(before);
  if (/^\s*$/.test(before)) limit = before.length;
  let end = lineStart - 1;
  while (end > 0 && limit > 0) {
    const start = text.lastIndexOf('\n', end - 1) + 1;
    const line = text.slice(start, end);
    end = start - 1;
    if (/^\s*(#|$)/.test(line)) continue;
    const ind = indentOf(line);
    const bare = /^(\s*)/.exec(line)[1].length;
    if (bare >= limit && ind >= limit) continue;
    const m = KEY.exec(line);
    if (m && bare < limit) {
      // A block scalar (lua: |) holds text, not keys.
      path.unshift(m[2]);
      limit = bare;
    } else if (bare < limit) {
      limit = bare;
    }
    if (start === 0) break;
  }

  // Inside flow mappings on this line: {to: X, when: ...} or Body: {v: 1, w: }.
  let rest = before.slice(indentOf(before));
  const lineKey = KEY.exec(before);
  const stack = [];
  let depth = 0, quote = null, keyStart = 0;
  let lastKey = lineKey ? lineKey[2] : null;
  for (let i = 0; i < rest.length; i++) {
    const ch = rest[i];
    if (quote) {
      if (ch === quote) quote = null;
      continue;
    }
    if (ch === '"' || ch === "'") quote = ch;
    else if (ch === '{') {
      stack.push(lastKey);
      depth++;
      keyStart = i + 1;
      lastKey = null;
    } else if (ch === '}') {
      stack.pop();
      depth--;
    } else if (ch === ',') {
      keyStart = i + 1;
      lastKey = null;
    } else if (ch === ':' && (rest[i + 1] === ' ' || i + 1 === rest.length)) {
      lastKey = rest.slice(keyStart, i).trim().replace(/^-\s*/, '');
    }
  }
  if (lineKey && depth === 0 && stack.length === 0) {
    // "key: value" on this line (block style)
    const afterColon = before.indexOf(':', lineKey[1].length) + 1;
    if (pos - lineStart > afterColon) return { path, key: false, valueOf: lineKey[2], prefix: word, from, inString: !!quote };
    return { path, key: true, valueOf: null, prefix: word, from, inString: false };
  }
  for (const k of stack) if (k) path.push(k);
  // In a flow mapping: after "key: " a value, else a key.
  const seg = rest.slice(keyStart);
  const colon = seg.indexOf(': ');
  if (depth > 0 && colon >= 0) return { path, key: false, valueOf: lastKey, prefix: word, from, inString: !!quote };
  return { path, key: true, valueOf: null, prefix: word, from, inString: !!quote };
}

// The schema node at `path`, following $ref, properties, additionalProperties and items.
export function schemaAt(schema, path) {
  const deref = (n) => {
    let guard = 0;
    while (n && n.$ref && guard++ < 20) n = n.$ref.replace(/^#\//, '').split('/').reduce((o, k) => o && o[k], schema);
    return n;
  };
  let node = deref(schema);
  for (const seg of path) {
    if (!node) return null;
    if (node.items && !node.properties) node = deref(node.items);
    if (node.properties && node.properties[seg]) node = deref(node.properties[seg]);
    else if (node.additionalProperties && typeof node.additionalProperties === 'object') node = deref(node.additionalProperties);
    else return null;
  }
  if (node && node.items && !node.properties) node = deref(node.items);
  return node;
}
