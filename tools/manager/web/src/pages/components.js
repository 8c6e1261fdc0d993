// Components (paper 6.1, Fig. 26), all of them at once: the activation tree with its
// refcounts, and per component its activation, rate, inputs (manager overrides marked and
// releasable), outputs, and step statistics with a small CPU history.
import { h, setText, setClass, fmt } from '../dom.js';
import { Sparkline } from '../sparkline.js';

const enc = encodeURIComponent;

export class ComponentsPage {
  constructor(app) {
    this.app = app;
    this.el = h('section.page.components-page');
    this.cards = new Map();  // name -> card
    this.treeKey = '';
    this.tree = h('ul.tree');
    this.head = h('div.summary');
    this.el.append(
      h('div.toolbar',
        h('button', { onclick: () => this.app.command(() => this.app.api.post('/stats/reset')), title: 'reset every component\'s statistics' }, 'Reset statistics'),
        h('button', { onclick: () => this.releaseAll(), title: 'release every manager hold, override and rate' }, 'Release all manager overrides'),
        this.head),
      h('div.columns',
        h('aside.tree-box', h('h2', 'Activation tree'), this.tree),
        this.grid = h('div.grid')));
  }

  onShape(shape) {
    this.grid.replaceChildren();
    this.cards.clear();
    for (const c of shape.components) {
      const card = new Card(this.app, c);
      this.cards.set(c.name, card);
      this.grid.append(card.el);
    }
    this.treeKey = '';
  }

  update(s) {
    setText(this.head, `cycle ${s.cycle} · sim ${fmt(s.sim_time, 1)} s · overrun cycles ${s.cycle_overruns}`);
    const byName = new Map();
    for (const c of s.components) byName.set(c.name, c);
    this.updateTree(s, byName);
    for (const c of s.components) {
      const card = this.cards.get(c.name);
      if (card) card.update(c);
    }
  }

  updateTree(s, byName) {
    // Rebuilt only when who holds whom changes.
    let key = s.root.join(',') + '|' + s.manager.join(',');
    for (const c of s.components) key += `|${c.name}:${c.active ? 1 : 0}:${c.holders.join(',')}:${c.children.map((x) => x.name).join(',')}`;
    if (key === this.treeKey) {
      for (const [name, nodes] of this.treeStates || []) {
        const m = byName.get(name)?.machine;
        for (const n of nodes) setText(n, m && m.state ? ` ${m.state}` : '');
      }
      return;
    }
    this.treeKey = key;
    this.treeStates = new Map();
    const node = (name, role, path) => {
      const c = byName.get(name);
      const li = h('li', { dataset: { tree: name } });
      const n = c ? c.holders.length : 0;
      const state = h('span.state');
      if (c?.machine?.state) state.textContent = ` ${c.machine.state}`;
      if (!this.treeStates.has(name)) this.treeStates.set(name, []);
      this.treeStates.get(name).push(state);
      li.append(h('span.name', name), state,
        h('span.refcount', { title: `held by ${c ? c.holders.join(', ') : '?'}` }, `×${n}`));
      if (role) li.append(h('span.role', role === 'provider' ? ' provides' : ' modulated'));
      if (c && !path.includes(name) && c.children.length) {
        const ul = h('ul');
        for (const ch of c.children) ul.append(node(ch.name, ch.role, [...path, name]));
        li.append(ul);
      }
      return li;
    };
    const top = [];
    top.push(h('li.holder', h('span.name', 'root'), h('ul', s.root.map((r) => node(r, null, [])))));
    if (s.manager.length) top.push(h('li.holder.manager', h('span.name', 'Manager'), h('ul', s.manager.map((r) => node(r, null, [])))));
    const idle = s.components.filter((c) => !c.active).map((c) => c.name);
    if (idle.length) top.push(h('li.holder.idle', h('span.name', 'inactive'), h('div.idle-list', idle.join(', '))));
    this.tree.replaceChildren(...top);
  }

  async releaseAll() {
    const s = this.app.snapshot;
    if (!s) return;
    const api = this.app.api;
    await this.app.command(async () => {
      for (const c of s.components) {
        if (c.manager_holds) await api.post(`/components/${enc(c.name)}/deactivate`);
        if (c.inputs.some((i) => i.overridden)) await api.del(`/components/${enc(c.name)}/inputs`);
        if (c.rate.manager_hz) await api.del(`/components/${enc(c.name)}/rate`);
      }
    });
  }
}

class Card {
  constructor(app, c) {
    this.app = app;
    this.name = c.name;
    this.base = `/components/${enc(c.name)}`;
    this.active = h('input', { type: 'checkbox', title: 'active (the Manager holds it while ticked)', dataset: { role: 'active' }, onchange: () => this.toggle() });
    this.holders = h('span.holders');
    this.rate = h('input.rate', { type: 'number', min: '0.1', max: '1000', step: 'any', dataset: { role: 'rate' }, title: 'rate in Hz; empty: the component\'s own' });
    this.rate.addEventListener('change', () => this.setRate());
    this.rateInfo = h('span.rate-info');
    this.effective = h('span.effective', { dataset: { role: 'effective-rate' } });
    this.rateRelease = h('button.release', { hidden: true, title: 'release the manager\'s rate', onclick: () => app.command(() => app.api.del(`${this.base}/rate`)) }, '×');
    this.inputs = c.inputs.map((spec) => new InputRow(app, this.base, spec));
    this.outputs = c.outputs.map((o) => {
      const v = h('td.value');
      return { v, row: h('tr', { title: o.doc || '' }, h('td', o.name), v) };
    });
    this.stats = h('div.stats');
    this.spark = new Sparkline(120, 24);
    this.lastRuns = -1;
    this.state = h('span.machine-state');
    this.el = h('article.card', { dataset: { component: c.name } },
      h('header',
        h('label.active', this.active, h('span.name', c.name)),
        h('span.kind', c.kind === 'behavior' ? 'YAML' : 'C++'),
        this.state, this.holders),
      h('div.rate-row', 'rate ', this.rate, ' Hz ', this.rateRelease, this.rateInfo, ' · effective ', this.effective, ' Hz'),
      this.inputs.length ? h('table.inputs', h('tbody', this.inputs.map((r) => r.row))) : null,
      this.outputs.length ? h('details.outputs', { open: this.outputs.length <= 6 }, h('summary', `outputs (${this.outputs.length})`),
        h('table', h('tbody', this.outputs.map((o) => o.row)))) : null,
      h('div.stats-row', this.stats, this.spark.el,
        h('button.small', { title: 'reset this component\'s statistics', onclick: () => app.command(() => app.api.post('/stats/reset', { component: c.name })) }, 'reset')));
    this.live = null;
  }

  toggle() {
    const c = this.live;
    const want = this.active.checked;
    this.pending = performance.now();  // the box stays as ticked until the snapshot can tell
    if (want) return this.app.command(() => this.app.api.post(`${this.base}/activate`));
    if (c && !c.manager_holds) {
      this.app.notice(`${this.name} is held by ${c.holders.join(', ')}: the Manager releases only its own hold`, 'info');
      return;
    }
    return this.app.command(() => this.app.api.post(`${this.base}/deactivate`));
  }

  setRate() {
    const v = this.rate.value.trim();
    this.rateEdited = performance.now();
    if (v === '') return this.app.command(() => this.app.api.del(`${this.base}/rate`));
    return this.app.command(() => this.app.api.put(`${this.base}/rate`, { hz: Number(v) }));
  }

  update(c) {
    this.live = c;
    if (this.active.checked !== c.active && !(performance.now() - (this.pending || 0) < 1500)) this.active.checked = c.active;
    setClass(this.el, 'on', c.active);
    setClass(this.el, 'held', c.manager_holds);
    setText(this.holders, c.holders.length ? `held by ${c.holders.join(', ')} (${c.holders.length})` : '');
    setText(this.state, c.machine && c.machine.state ? c.machine.state : '');
    const r = c.rate;
    if (document.activeElement !== this.rate && !(performance.now() - (this.rateEdited || 0) < 1000)) {
      const want = fmt(r.set_hz);
      if (this.rate.value !== want) this.rate.value = want;
    }
    setClass(this.rate, 'overridden', r.manager_hz !== null);
    this.rateRelease.hidden = r.manager_hz === null;
    setText(this.rateInfo, r.manager_hz !== null ? ` manager (own ${fmt(r.behavior_hz ?? r.default_hz)})` : r.behavior_hz !== null ? ' set by its holder' : '');
    setText(this.effective, fmt(r.effective_hz, 1));
    for (let i = 0; i < this.inputs.length && i < c.inputs.length; i++) this.inputs[i].update(c.inputs[i]);
    for (let i = 0; i < this.outputs.length && i < c.outputs.length; i++) setText(this.outputs[i].v, fmt(c.outputs[i].value, 3));
    const st = c.stats, cpu = st.cpu_us;
    setText(this.stats, `runs ${st.runs} · overruns ${st.overruns} · late ${st.late}${st.errors ? ` · errors ${st.errors}` : ''} · CPU µs mean ${fmt(cpu.mean)} min ${fmt(cpu.min)} max ${fmt(cpu.max)}`);
    setClass(this.stats, 'bad', st.overruns > 0 || st.errors > 0);
    if (st.runs !== this.lastRuns) {
      if (this.lastRuns >= 0 && st.runs > this.lastRuns) this.spark.push(cpu.last);
      this.lastRuns = st.runs;
      this.spark.draw();
    }
  }
}

class InputRow {
  constructor(app, base, spec) {
    this.app = app;
    this.spec = spec;
    this.path = `${base}/inputs/${enc(spec.name)}`;
    this.value = h('span.value');
    this.writer = h('span.writer');
    this.release = h('button.release', { hidden: true, title: 'release the manager\'s override', onclick: () => app.command(() => app.api.del(this.path)) }, '×');
    this.touched = 0;
    let control;
    if (spec.type === 'enum') {
      control = h('select', { dataset: { input: spec.name }, onchange: () => this.send(control.value) },
        spec.choices.map((ch) => h('option', { value: ch }, ch)));
    } else if (spec.type === 'bool') {
      control = h('input', { type: 'checkbox', dataset: { input: spec.name }, onchange: () => this.send(control.checked) });
    } else if (Number.isFinite(spec.min) && Number.isFinite(spec.max)) {
      const step = (spec.max - spec.min) / 200;
      control = h('input', { type: 'range', min: spec.min, max: spec.max, step: String(step), dataset: { input: spec.name } });
      control.addEventListener('input', () => this.sendSoon(Number(control.value)));
      control.addEventListener('change', () => this.send(Number(control.value)));
    } else {
      control = h('input', { type: 'number', step: 'any', dataset: { input: spec.name } });
      control.addEventListener('change', () => this.send(Number(control.value)));
    }
    this.control = control;
    const range = spec.type === 'number' ? `[${fmt(spec.min)}, ${fmt(spec.max)}]` : spec.type;
    this.row = h('tr', { title: spec.doc || '' },
      h('td.input-name', spec.name), h('td', control), h('td', this.value, this.release), h('td.range', range), h('td', this.writer));
  }

  // While a slider moves, at most one request per 100 ms, the last value always sent.
  sendSoon(v) {
    this.pending = v;
    this.touched = performance.now();
    if (this.timer) return;
    this.timer = setTimeout(() => {
      this.timer = null;
      this.send(this.pending);
    }, 100);
  }

  send(v) {
    this.touched = performance.now();
    this.shown = undefined;
    return this.app.command(() => this.app.api.put(this.path, { value: v }));
  }

  update(i) {
    const c = this.control;
    // A control the person is using is not moved under their hand.
    if (performance.now() - this.touched > 1000 && document.activeElement !== c) {
      if (this.spec.type === 'bool') {
        if (c.checked !== i.value) c.checked = i.value;
      } else if (this.shown !== i.value) {
        c.value = this.spec.type === 'enum' ? i.value : String(i.value ?? '');  // a slider rounds it to its step
        this.shown = i.value;
      }
    }
    setText(this.value, fmt(i.value, 3));
    setClass(this.row, 'overridden', i.overridden);
    this.release.hidden = !i.overridden;
    setText(this.writer, i.overridden ? `manager (holders: ${fmt(i.underneath, 3)})` : i.written_by ? `by ${i.written_by}` : '');
  }
}
