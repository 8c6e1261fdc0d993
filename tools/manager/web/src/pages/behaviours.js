// Behaviours: every YAML state machine as a state graph (dagre) with the current state lit,
// its time in state and which of its guards are true now; a timeline of the last transitions
// across machines. Click a transition to force it (FlexBE's "force outcome"); click a state
// to pause the engine when it is entered (a breakpoint), then step cycle by cycle. The robot
// releases every breakpoint once no page has been heard from for 5 s.
import { h, setText, setClass, fmt } from '../dom.js';
import { drawMachine, ANY } from '../graph.js';

const enc = encodeURIComponent;
const TIMELINE_S = 60;

export class BehavioursPage {
  constructor(app) {
    this.app = app;
    this.el = h('section.page.behaviours-page');
    this.debugBar = h('div.debug-bar', { dataset: { role: 'debug' } });
    this.debugText = h('span.debug-text');
    this.stepBtn = h('button', { dataset: { role: 'step' }, title: 'run one engine cycle, then pause again', onclick: () => app.command(() => app.api.post('/engine/step', { cycles: 1 })) }, 'Step one cycle');
    this.resumeBtn = h('button', { dataset: { role: 'resume' }, onclick: () => app.command(() => app.api.post('/engine/resume')) }, 'Continue');
    this.clearBtn = h('button', { dataset: { role: 'clear-breakpoints' }, onclick: () => app.command(() => app.api.del('/breakpoints')) }, 'Clear breakpoints');
    this.debugBar.append(this.debugText, this.stepBtn, this.resumeBtn, this.clearBtn);
    this.machines = h('div.machines');
    this.timeline = new Timeline();
    this.el.append(
      h('p.hint', 'Click a transition to force it now. Click a state to pause the engine when it is entered (a breakpoint); then step cycle by cycle. Green arrows: guards of the current state that are true now.'),
      this.debugBar,
      h('section.timeline-box', h('h2', 'Last transitions'), this.timeline.el),
      this.machines);
    this.cards = new Map();
    app.listeners.add((e) => {
      if (e.type === 'transition') this.timeline.add(e.fields.component, e.fields.from, e.fields.to, e.sim_time);
    });
  }

  onShape(shape) {
    this.machines.replaceChildren();
    this.cards.clear();
    const machines = shape.components.filter((c) => c.kind === 'behavior' && c.machine && c.machine.structure);
    machines.forEach((c, i) => {
      const card = new MachineCard(this.app, c, i);
      this.cards.set(c.name, card);
      this.machines.append(card.el);
      this.timeline.seed(c.name, c.machine);
    });
  }

  update(s) {
    const debug = s.debug || { breakpoints: [], paused: false };
    const bps = new Set((debug.breakpoints || []).map((b) => `${b.component}/${b.state}`));
    for (const c of s.components) {
      const card = this.cards.get(c.name);
      if (card) card.update(c, bps);
    }
    const paused = debug.paused;
    setClass(this.debugBar, 'paused', !!paused);
    const hit = debug.hit ? ` at ${debug.hit.component} → ${debug.hit.state} (breakpoint)` : '';
    setText(this.debugText, paused ? `Engine paused${hit}, cycle ${s.cycle}. ` :
      bps.size ? `Breakpoints: ${[...bps].map((b) => b.replace('/', ' → ')).join(', ')}. ` : 'No breakpoints. ');
    this.stepBtn.disabled = !paused;
    this.resumeBtn.disabled = !paused;
    this.clearBtn.disabled = bps.size === 0 && !paused;
    this.timeline.draw(s.sim_time);
  }
}

class MachineCard {
  constructor(app, c, index) {
    this.app = app;
    this.name = c.name;
    this.structure = c.machine.structure;
    const g = drawMachine(this.structure, index);
    this.graph = g;
    this.stateText = h('span.current', { dataset: { role: 'current-state' } });
    this.timeText = h('span.time');
    this.guards = h('ul.guards', { dataset: { role: 'guards' } });
    this.el = h('article.machine', { dataset: { machine: c.name } },
      h('header', h('h2', c.name), h('span.file', this.structure.file.split('/').pop()), ' state ', this.stateText, this.timeText),
      h('div.graph-scroll', g.el),
      h('div.guards-box', h('span', 'guards of the current state now:'), this.guards));
    for (const [name, el] of g.states) el.addEventListener('click', () => this.toggleBreakpoint(name));
    for (const e of g.edges) e.el.addEventListener('click', () => this.force(e));
    this.current = null;
    this.guardKey = '';
    this.bps = new Set();
  }

  force(e) {
    const state = this.current;
    if (e.from !== ANY && e.from !== state) {
      this.app.notice(`${this.name} is in ${state ?? 'no state'}: only its transitions (and any:) can be forced now`, 'info');
      return;
    }
    this.app.command(async () => {
      await this.app.api.post(`/components/${enc(this.name)}/force`, { to: e.t.to });
      this.app.notice(`forced ${this.name}: ${state} → ${e.t.to}`, 'info');
    });
  }

  toggleBreakpoint(state) {
    const path = `/breakpoints/${enc(this.name)}/${enc(state)}`;
    const on = this.bps.has(state);
    this.app.command(() => (on ? this.app.api.del(path) : this.app.api.put(path, {})));
  }

  update(c, bps) {
    const m = c.machine || {};
    const state = c.active ? m.state : null;
    if (state !== this.current) {
      if (this.current) this.graph.states.get(this.current)?.classList.remove('current');
      if (state) this.graph.states.get(state)?.classList.add('current');
      this.current = state;
      this.guardKey = '';
    }
    setClass(this.el, 'inactive', !c.active);
    setText(this.stateText, state ?? '(inactive)');
    setText(this.timeText, state ? ` for ${fmt(m.time_in_state, 1)} s` : '');
    for (const [name, el] of this.graph.states) {
      const on = bps.has(`${this.name}/${name}`);
      if (on !== this.bps.has(name)) {
        setClass(el, 'breakpoint', on);
        if (on) this.bps.add(name);
        else this.bps.delete(name);
      }
    }
    // The guards of the current state (and any:) as they were in the last step.
    const guards = m.guards || [], anyGuards = m.any_guards || [];
    const key = `${state}|${guards.join()}|${anyGuards.join()}`;
    if (key === this.guardKey) return;
    this.guardKey = key;
    const st = this.structure.states.find((x) => x.name === state);
    const rows = [];
    for (const e of this.graph.edges) {
      let v;
      if (e.from === ANY) v = state ? anyGuards[e.index] : undefined;
      else if (e.from === state) v = guards[e.index];
      const live = v !== undefined;
      setClass(e.el, 'live', live);
      setClass(e.el, 'true', v === true);
      if (live) rows.push(h(`li.${v === true ? 'yes' : v === false ? 'no' : 'unknown'}`, { dataset: { to: e.t.to } },
        `${e.from === ANY ? 'any' : ''} → ${e.t.to}: `, h('code', e.t.when), ` ${v === null ? 'not evaluated' : v}`));
    }
    if (!st && state) rows.push(h('li', 'state not in the structure (reloading?)'));
    this.guards.replaceChildren(...rows);
  }
}

// The last minute of every machine's states, one lane each, and the last transitions as text.
class Timeline {
  constructor() {
    this.el = h('div.timeline');
    this.width = 900;
    new ResizeObserver((e) => (this.width = Math.max(300, Math.min(1400, e[0].contentRect.width || 900)))).observe(this.el);
    this.canvas = h('canvas', { width: 900, height: 10 });
    this.list = h('ol.transitions', { dataset: { role: 'transitions' } });
    this.el.append(this.canvas, this.list);
    this.lanes = new Map();  // machine -> [{state, t}]
    this.recent = [];
  }

  seed(name, m) {
    if (this.lanes.has(name)) return;
    const lane = [];
    for (const r of m.transitions || []) lane.push({ state: r.to, t: r.t });
    this.lanes.set(name, lane);
  }

  add(machine, from, to, t) {
    if (!this.lanes.has(machine)) this.lanes.set(machine, []);
    const lane = this.lanes.get(machine);
    lane.push({ state: to, t });
    if (lane.length > 200) lane.splice(0, lane.length - 200);
    this.recent.push({ machine, from, to, t });
    if (this.recent.length > 12) this.recent.shift();
    this.list.prepend(h('li', h('span.t', `${fmt(t, 2)} s`), ` ${machine}: ${from || '·'} → `, h('strong', to)));
    while (this.list.children.length > 12) this.list.lastChild.remove();
  }

  draw(now) {
    const names = [...this.lanes.keys()];
    const laneH = 16, labelW = 90;
    const c = this.canvas;
    const width = Math.round(this.width);
    const height = names.length * laneH + 14;
    if (c.width !== width || c.height !== height) {
      c.width = width;
      c.height = height;
    }
    const g = c.getContext('2d');
    g.clearRect(0, 0, width, height);
    g.font = '11px sans-serif';
    const x = (t) => labelW + ((t - (now - TIMELINE_S)) / TIMELINE_S) * (width - labelW - 4);
    names.forEach((name, i) => {
      const y = i * laneH;
      g.fillStyle = '#333';
      g.fillText(name, 2, y + 12);
      const lane = this.lanes.get(name);
      for (let k = 0; k < lane.length; k++) {
        const a = Math.max(lane[k].t, now - TIMELINE_S), b = k + 1 < lane.length ? lane[k + 1].t : now;
        if (b < now - TIMELINE_S) continue;
        g.fillStyle = colour(lane[k].state);
        g.fillRect(x(a), y + 2, Math.max(1, x(b) - x(a)), laneH - 4);
        if (x(b) - x(a) > 40) {
          g.fillStyle = '#000';
          g.fillText(lane[k].state, x(a) + 3, y + 12, x(b) - x(a) - 6);
        }
      }
    });
    g.fillStyle = '#666';
    g.fillText(`−${TIMELINE_S} s`, labelW, height - 2);
    g.fillText('now', width - 26, height - 2);
  }
}

function colour(name) {
  let hsh = 0;
  for (const ch of name) hsh = (hsh * 31 + ch.charCodeAt(0)) >>> 0;
  return `hsl(${hsh % 360} 60% 78%)`;
}
