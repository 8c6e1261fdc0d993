// Editor: a behaviour file with YAML highlighting, completion from the schema and the running
// engine, and the robot's own checker as you type (a check that saves nothing). Apply sends
// it to the robot (checked again, saved only if clean, hot-reloaded with the states kept);
// Revert puts back the version the last write replaced. A rejected file never replaces the
// running one: its diagnostics are shown at their lines and listed below.
import { EditorView, basicSetup } from 'codemirror';
import { EditorState, Compartment } from '@codemirror/state';
import { keymap } from '@codemirror/view';
import { autocompletion } from '@codemirror/autocomplete';
import { yaml } from '@codemirror/lang-yaml';
import { linter, lintGutter, setDiagnostics, forceLinting } from '@codemirror/lint';
import { h, setText } from '../dom.js';
import { completionSource } from '../completion.js';

const enc = encodeURIComponent;

export class EditorPage {
  constructor(app) {
    this.app = app;
    this.el = h('section.page.editor-page');
    this.files = h('select', { dataset: { role: 'file' }, onchange: () => this.open(this.files.value) });
    this.status = h('span.editor-status', { dataset: { role: 'editor-status' } });
    this.applyBtn = h('button.primary', { dataset: { role: 'apply' }, title: 'check, save on the robot and hot-reload (Ctrl-S)', onclick: () => this.apply() }, 'Apply');
    this.checkBtn = h('button', { dataset: { role: 'check' }, onclick: () => this.check(true) }, 'Check');
    this.revertBtn = h('button', { dataset: { role: 'revert' }, title: 'go back one version on the robot', onclick: () => this.revert() }, 'Revert');
    this.reloadBtn = h('button', { title: 'read the robot\'s file again (drops your edits)', onclick: () => this.open(this.name) }, 'Reload');
    this.diags = h('ul.diagnostics', { dataset: { role: 'diagnostics' } });
    this.host = h('div.editor-host');
    this.el.append(h('div.toolbar', 'file ', this.files, this.checkBtn, this.applyBtn, this.revertBtn, this.reloadBtn, this.status), this.host, this.diags);
    this.name = null;
    this.saved = '';  // the text the robot has
    this.lintSeq = 0;
    this.view = new EditorView({
      parent: this.host,
      state: this.makeState(''),
    });
  }

  makeState(text) {
    return EditorState.create({
      doc: text,
      extensions: [
        basicSetup,
        yaml(),
        // The override, not the YAML language's data: this file's keys, names and values only.
        autocompletion({ override: [completionSource(() => this.app.shape)] }),
        lintGutter(),
        linter((view) => this.lint(view), { delay: 700 }),
        keymap.of([{ key: 'Mod-s', preventDefault: true, run: () => { this.apply(); return true; } }]),
        EditorView.updateListener.of((u) => { if (u.docChanged) this.showDirty(); }),
      ],
    });
  }

  async show() {
    const list = await this.app.command(() => this.app.api.get('/behaviors'));
    if (!list) return;
    const names = list.files.map((f) => f.name);
    this.files.replaceChildren(...list.files.map((f) => h('option', { value: f.name }, `${f.name}${f.versions ? ` (${f.versions} earlier)` : ''}`)));
    const want = this.name && names.includes(this.name) ? this.name : names.includes('player.yaml') ? 'player.yaml' : names[0];
    if (want) {
      this.files.value = want;
      if (want !== this.name) await this.open(want);
    }
  }

  async open(name) {
    const text = await this.app.command(() => this.app.api.get(`/behaviors/${enc(name)}`));
    if (text === null) return;
    this.name = name;
    this.saved = text;
    this.view.setState(this.makeState(text));
    this.showDiagnostics([]);
    setText(this.status, `${name}: as on the robot`);
  }

  text() {
    return this.view.state.doc.toString();
  }

  showDirty() {
    if (this.name) setText(this.status, this.text() === this.saved ? `${this.name}: as on the robot` : `${this.name}: edited, not applied`);
  }

  // The checker's findings for the file, as the editor marks them.
  marks(diagnostics) {
    const doc = this.view.state.doc;
    const out = [];
    for (const d of diagnostics) {
      if (d.file && d.file !== this.name && !d.file.endsWith(`/${this.name}`)) continue;
      const line = doc.line(Math.min(Math.max(d.line || 1, 1), doc.lines));
      const from = Math.min(line.from + Math.max((d.col || 1) - 1, 0), line.to);
      out.push({ from, to: line.to > from ? line.to : from, severity: d.severity === 'warning' ? 'warning' : 'error', message: d.message });
    }
    return out;
  }

  showDiagnostics(diagnostics, heading) {
    const rows = diagnostics.map((d) => h(`li.${d.severity === 'warning' ? 'warning' : 'error'}`, { dataset: { line: d.line } },
      h('a', { href: '#editor', onclick: (e) => { e.preventDefault(); this.goto(d); } }, `${d.file}:${d.line}:${d.col}`), `: ${d.severity}: ${d.message}`));
    this.diags.replaceChildren(...(heading ? [h('li.heading', heading)] : []), ...rows);
  }

  goto(d) {
    const doc = this.view.state.doc;
    const line = doc.line(Math.min(Math.max(d.line || 1, 1), doc.lines));
    this.view.dispatch({ selection: { anchor: line.from + Math.max((d.col || 1) - 1, 0) }, scrollIntoView: true });
    this.view.focus();
  }

  async lint(view) {
    if (!this.name) return [];
    const text = view.state.doc.toString();
    const seq = ++this.lintSeq;
    let r;
    try {
      r = await this.app.api.post(`/behaviors/${enc(this.name)}/check`, text);
    } catch {
      return [];
    }
    if (seq !== this.lintSeq || view.state.doc.toString() !== text) return [];
    const list = r.diagnostics || [];
    this.showDiagnostics(list, list.length ? null : undefined);
    return this.marks(list);
  }

  async check() {
    forceLinting(this.view);
  }

  async apply() {
    if (!this.name) return;
    const text = this.text();
    setText(this.status, `${this.name}: checking and applying…`);
    let r;
    try {
      r = await this.app.api.put(`/behaviors/${enc(this.name)}`, text);
    } catch (e) {
      this.app.notice(e.message);
      return;
    }
    const list = r.diagnostics || [];
    this.view.dispatch(setDiagnostics(this.view.state, this.marks(list)));
    if (r.status !== 'saved') {
      const first = list.find((d) => d.severity !== 'warning');
      this.showDiagnostics(list, `Rejected: the robot keeps playing the running version.${r.error ? ` ${r.error}` : ''}`);
      setText(this.status, `${this.name}: rejected${first ? ` (line ${first.line}: ${first.message})` : ''}`);
      this.el.dataset.result = 'rejected';
      return;
    }
    this.saved = text;
    this.showDiagnostics(list, r.saved.length ? 'Applied: hot reload at the next cycle, states kept.' : 'Unchanged: nothing to apply.');
    setText(this.status, `${this.name}: applied${r.staged ? '' : ' (not staged)'}`);
    this.el.dataset.result = 'applied';
  }

  async revert() {
    if (!this.name) return;
    const r = await this.app.command(() => this.app.api.post(`/behaviors/${enc(this.name)}/revert`));
    if (!r) return;
    if (r.status !== 'saved') {
      this.showDiagnostics(r.diagnostics || [], r.error || 'The earlier version was refused.');
      return;
    }
    await this.open(this.name);
    setText(this.status, `${this.name}: reverted one version`);
    await this.show();
  }
}
