// A state machine's structure laid out by dagre (top to bottom) and drawn as SVG: a box per
// state with its activation set, an arrow per transition labelled with its guard, and the
// `any` transitions from a dashed pseudo-state. Returned parts let the page highlight the
// current state and the guards that are true without drawing again.
import dagre from '@dagrejs/dagre';
import { svg } from './dom.js';

const CHAR = 6.6;    // px per character at the labels' 11px monospace font
const LINE = 14;     // px per line in a state box
const MAX_GUARD = 34;  // characters of a guard shown on its arrow; the whole one in the tooltip
const LOOP = 34;     // px a transition of a state to itself takes beside the box

export const ANY = '(any)';

function short(s, n) {
  s = s.replace(/\s+/g, ' ').trim();
  return s.length > n ? `${s.slice(0, n - 1)}…` : s;
}

export function guardLabel(t) {
  return short(t.when, MAX_GUARD) + (t.for ? ` for ${t.for} s` : '');
}

export function drawMachine(structure, id) {
  const g = new dagre.graphlib.Graph({ multigraph: true });
  g.setGraph({ rankdir: 'TB', nodesep: 30, ranksep: 46, edgesep: 12, marginx: 8, marginy: 8 });
  g.setDefaultEdgeLabel(() => ({}));
  const boxes = new Map();
  for (const st of structure.states) {
    const lines = st.activates.length ? st.activates : ['(nothing)'];
    const w = Math.max(st.name.length * 7.6, ...lines.map((l) => l.length * CHAR)) + 22;
    const hgt = LINE * (lines.length + 1) + 12;
    // Room beside the box for a loop back to itself and its label (see selfLoop).
    const loops = st.transitions.filter((t) => t.to === st.name).map((t) => guardLabel(t).length * CHAR + 8 + LOOP);
    g.setNode(st.name, { width: w + 2 * Math.max(0, ...loops), height: hgt });
    boxes.set(st.name, { name: st.name, lines, w, h: hgt });
  }
  if (structure.any.length) g.setNode(ANY, { width: 56, height: 26 });
  const edges = [];
  const addEdge = (from, t, index) => {
    const name = `${from}#${index}`;
    const label = guardLabel(t);
    // A state's transition to itself is drawn by hand after the layout (dagre's loops come out
    // as a stray line); the others are laid out with their labels.
    if (from !== t.to) g.setEdge(from, t.to, { label, width: label.length * CHAR + 8, height: 16, labelpos: 'c' }, name);
    edges.push({ from, index, t, name, label });
  };
  structure.any.forEach((t, i) => addEdge(ANY, t, i));
  for (const st of structure.states) st.transitions.forEach((t, i) => addEdge(st.name, t, i));
  dagre.layout(g);

  const { width, height } = g.graph();
  const root = svg('svg', { class: 'machine-graph', viewBox: `0 0 ${width} ${height}`, width, height });
  root.append(svg('defs', null,
    svg('marker', { id: `arrow-${id}`, viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 7, markerHeight: 7, orient: 'auto-start-reverse' },
      svg('path', { d: 'M0,0 L10,5 L0,10 z', class: 'arrow-head' }))));
  const edgeLayer = svg('g', { class: 'edges' });
  const nodeLayer = svg('g', { class: 'nodes' });
  root.append(edgeLayer, nodeLayer);

  const states = new Map();
  for (const [name, b] of boxes) {
    const n = g.node(name);
    const x = n.x - b.w / 2, y = n.y - b.h / 2;
    const rect = svg('rect', { x, y, width: b.w, height: b.h, rx: 6, class: 'state-box' });
    const title = svg('text', { x: n.x, y: y + LINE + 2, class: 'state-name', 'text-anchor': 'middle' }, name);
    const acts = b.lines.map((l, i) => svg('text', { x: x + 8, y: y + LINE * (i + 2) + 4, class: 'state-act' }, l));
    const bp = svg('circle', { cx: x + b.w - 8, cy: y + 8, r: 5, class: 'bp-dot' });
    const grp = svg('g', { class: 'state', 'data-state': name }, svg('title', null, `${name}: click to set or clear a breakpoint on entering it`), rect, title, ...acts, bp);
    nodeLayer.append(grp);
    states.set(name, grp);
  }
  if (structure.any.length) {
    const n = g.node(ANY);
    nodeLayer.append(svg('g', { class: 'state any' },
      svg('rect', { x: n.x - 28, y: n.y - 13, width: 56, height: 26, rx: 13, class: 'state-box any-box' }),
      svg('text', { x: n.x, y: n.y + 4, 'text-anchor': 'middle', class: 'state-name' }, 'any')));
  }

  for (const e of edges) {
    const ge = e.from === e.t.to ? selfLoop(g.node(e.from), boxes.get(e.from).w, e.label) : g.edge({ v: e.from, w: e.t.to, name: e.name });
    const d = ge.d || ge.points.map((p, i) => `${i ? 'L' : 'M'}${p.x.toFixed(1)},${p.y.toFixed(1)}`).join(' ');
    const path = svg('path', { d, class: 'edge-line', 'marker-end': `url(#arrow-${id})` });
    const hit = svg('path', { d, class: 'edge-hit' });  // a wider invisible stroke to click
    const lw = e.label.length * CHAR + 8;
    const label = svg('g', { class: 'edge-label', transform: `translate(${ge.x - lw / 2} ${ge.y - 8})` },
      svg('rect', { width: lw, height: 16, rx: 3 }),
      svg('text', { x: 4, y: 12 }, e.label));
    const grp = svg('g', { class: `edge${e.from === ANY ? ' from-any' : ''}`, 'data-from': e.from, 'data-to': e.t.to, 'data-index': e.index },
      svg('title', null, `${e.from === ANY ? 'any' : e.from} → ${e.t.to} when ${e.t.when}${e.t.for ? ` for ${e.t.for} s` : ''} (line ${e.t.line}). Click to force it.`),
      hit, path, label);
    edgeLayer.append(grp);
    e.el = grp;
  }
  return { el: root, states, edges };
}

// A loop out of the right side of a state's box (`w` wide, centred in its node) and back, its
// label to the right of it, in the room the node was given.
function selfLoop(n, w, label) {
  const right = n.x + w / 2, r = 12;
  const d = `M${right},${n.y - 8} C${right + 2 * r},${n.y - 8 - r} ${right + 2 * r},${n.y + 8 + r} ${right},${n.y + 8}`;
  return { d, x: right + LOOP + (label.length * CHAR + 8) / 2 - 4, y: n.y };
}
