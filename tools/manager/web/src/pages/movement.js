// Movement (paper 6.3, Fig. 28): the fixed-movement tool. Open a motions/*.mov file (or start
// from the stand pose), edit it as steps -- each a duration and the joints it sets -- with a
// slider and a number per joint inside the robot's limits, see the pose of the selected step as
// front and side stick figures and the whole movement animated with its real timing, mirror it
// for the other leg, read a pose back from the robot (a joint's stiffness off, moved by hand --
// in the simulator by its slider), save it (the diff against the file on the robot is shown
// before anything is overwritten) and try it -- whole, one step, or up to a step -- through FixMove on the
// running robot, with the ball before a foot in the simulator.
import { h, svg, setText, fmt } from '../dom.js';
import { fromMovement, toText, jointsOf, endTimes, poseAt, poseAtStep, refusal } from '../movement_model.js';
import { drawFigures } from '../stick_figure.js';

const GROUPS = [
  ['Head', ['HeadYaw', 'HeadPitch']],
  ['Left arm', ['LShoulderPitch', 'LShoulderRoll', 'LElbowYaw', 'LElbowRoll']],
  ['Right arm', ['RShoulderPitch', 'RShoulderRoll', 'RElbowYaw', 'RElbowRoll']],
  ['Left leg', ['LHipYawPitch', 'LHipRoll', 'LHipPitch', 'LKneePitch', 'LAnklePitch', 'LAnkleRoll']],
  ['Right leg', ['RHipYawPitch', 'RHipRoll', 'RHipPitch', 'RKneePitch', 'RAnklePitch', 'RAnkleRoll']],
];
const NEW_DURATION = 0.5;  // s: a new step's duration until someone changes it

export class MovementPage {
  constructor(app) {
    this.app = app;
    this.el = h('section.page.movement-page');
    this.robot = null;  // {joints: {name: {min, max}}, standing, body}, degrees and metres
    this.model = null;  // {name, steps: [{duration, set: {joint: deg}}]}
    this.selected = 0;
    this.pendingDigest = null;  // the file on disk the shown diff is against
    this.limp = new Set();  // joints whose stiffness is off on the robot
    this.loading = 0;  // counts opens and News: only the latest one's file is shown
    this.byHand = false;    // the simulator: a limp joint follows its slider

    this.fileSelect = h('select', { dataset: { role: 'movement-file' }, onchange: () => this.open(this.fileSelect.value) });
    this.nameInput = h('input', { dataset: { role: 'movement-name' }, size: 22, spellcheck: false,
      onchange: () => { this.model.name = this.nameInput.value.trim(); this.changed(); } });
    this.status = h('span.editor-status', { dataset: { role: 'movement-status' } });
    this.el.append(h('div.toolbar',
      h('label', 'movement ', this.fileSelect),
      h('button', { dataset: { role: 'new' }, onclick: () => this.fresh() }, 'New from stand pose'),
      h('label', 'name ', this.nameInput),
      h('button', { dataset: { role: 'mirror' }, title: 'the same movement for the other leg', onclick: () => this.mirror() }, 'Mirror'),
      h('button.primary', { dataset: { role: 'save' }, onclick: () => this.save() }, 'Save'),
      this.status));

    this.ball = h('select', { dataset: { role: 'try-ball' } },
      [['none', 'ball: leave it'], ['right', 'ball before the right foot'], ['left', 'ball before the left foot']].map(([v, t]) => h('option', { value: v }, t)));
    this.result = h('span.try-result', { dataset: { role: 'try-result' } });
    this.el.append(h('div.toolbar',
      h('strong', 'Try on the robot:'),
      h('button', { dataset: { role: 'try-all' }, onclick: () => this.tryIt('all') }, 'Play all'),
      h('button', { dataset: { role: 'try-step' }, onclick: () => this.tryIt('step') }, 'Play this step'),
      h('button', { dataset: { role: 'try-until' }, onclick: () => this.tryIt('until') }, 'Play up to this step'),
      this.ball, this.result));

    this.refusalEl = h('div.refusal', { dataset: { role: 'refusal' }, hidden: true });
    this.overwrite = h('button.primary', { dataset: { role: 'overwrite' }, onclick: () => this.save(this.pendingDigest) }, 'Overwrite');
    this.diffTitle = h('span');
    this.diffBox = h('div.diff-box', { hidden: true },
      h('div', this.diffTitle, ' ', this.overwrite, h('button', { onclick: () => { this.diffBox.hidden = true; } }, 'Close')),
      this.diff = h('pre.diff', { dataset: { role: 'diff' } }));
    this.el.append(this.refusalEl, this.diffBox);

    this.stepsBody = h('tbody');
    const stepButtons = [
      ['add', 'Add', 'a step at the end, holding the last pose', () => this.addStep()],
      ['insert', 'Insert', 'a step before the selected one, holding the pose before it', () => this.insertStep()],
      ['duplicate', 'Duplicate', 'a copy of the selected step after it', () => this.duplicateStep()],
      ['delete', 'Delete', 'the selected step', () => this.deleteStep()],
      ['up', '↑', 'move the selected step earlier', () => this.moveStep(-1)],
      ['down', '↓', 'move the selected step later', () => this.moveStep(1)],
    ].map(([role, text, title, f]) => h('button.small', { dataset: { role: `step-${role}` }, title, onclick: f }, text));
    this.jointsEl = h('div.joint-editor', { dataset: { role: 'joints' } });
    this.figure = svg('svg', { class: 'figure', 'data-role': 'figure', viewBox: '0 0 440 290' });
    this.previewTime = h('span.editor-status', { dataset: { role: 'preview-time' } });
    this.el.append(h('div.movement-columns',
      h('div.card',
        h('h2', 'Steps'),
        h('table.steps', { dataset: { role: 'steps' } },
          h('thead', h('tr', h('th', '#'), h('th', 'duration s'), h('th', 'ends s'), h('th', 'sets'))), this.stepsBody),
        h('div.toolbar', stepButtons)),
      h('div.card', h('h2', this.jointsTitle = h('span', 'Joints'), ' ',
        h('button.small', { dataset: { role: 'read-pose' }, title: 'the limp joints\' positions into this step', onclick: () => this.readPose() }, 'Read pose')),
      this.jointsEl),
      h('div.card',
        h('h2', 'Pose'),
        this.figure,
        h('div.toolbar', h('button', { dataset: { role: 'preview' }, onclick: () => this.preview() }, 'Preview'), this.previewTime))));
  }

  async show() {
    if (this.robot) return;
    const list = await this.app.command(() => this.app.api.get('/movements'));
    if (!list) return;
    this.robot = list.robot;
    this.fillFiles(list.movements.map((m) => m.name));
    this.buildJoints();
    await this.readJoints();
    if (list.movements.length) await this.open(list.movements[0].name);
    else this.fresh();
  }

  hide() {
    cancelAnimationFrame(this.animation);
  }

  update() {}

  fillFiles(names, current) {
    this.fileSelect.replaceChildren(h('option', { value: '' }, '(new)'), ...names.map((n) => h('option', { value: n }, n)));
    this.fileSelect.value = current ?? names[0] ?? '';
  }

  async open(name) {
    if (!name) return this.fresh();
    // A file still loading when another is opened, or New is pressed, must not replace it.
    const token = ++this.loading;
    const m = await this.app.command(() => this.app.api.get(`/movements/${encodeURIComponent(name)}`));
    if (!m || token !== this.loading) return;
    if (!m.ok) {
      this.say(`${name}.mov does not parse here: ${m.text}`, 'bad');
      return;
    }
    this.setModel(fromMovement(m.movement));
  }

  // A one-step movement that holds the stand pose; the sliders start there.
  fresh() {
    ++this.loading;
    this.fileSelect.value = '';
    this.setModel({ name: 'new_movement', steps: [{ duration: NEW_DURATION, set: {} }] });
  }

  setModel(model) {
    this.model = model;
    this.selected = 0;
    this.nameInput.value = model.name;
    this.diffBox.hidden = true;
    this.refuse('');
    this.render();
    this.check();
  }

  // ---- Steps ----

  addStep() {
    const last = this.model.steps.length - 1;
    this.model.steps.push({ duration: NEW_DURATION, set: this.hold(last) });
    this.select(this.model.steps.length - 1);
    this.changed();
  }

  insertStep() {
    this.model.steps.splice(this.selected, 0, { duration: NEW_DURATION, set: this.hold(this.selected - 1) });
    this.changed();
  }

  duplicateStep() {
    const s = this.model.steps[this.selected];
    this.model.steps.splice(this.selected + 1, 0, { duration: s.duration, set: { ...s.set } });
    this.select(this.selected + 1);
    this.changed();
  }

  deleteStep() {
    if (this.model.steps.length <= 1) return this.refuse('a movement has at least one step');
    this.model.steps.splice(this.selected, 1);
    this.selected = Math.min(this.selected, this.model.steps.length - 1);
    this.changed();
  }

  moveStep(d) {
    const i = this.selected, j = i + d;
    if (j < 0 || j >= this.model.steps.length) return;
    [this.model.steps[i], this.model.steps[j]] = [this.model.steps[j], this.model.steps[i]];
    this.selected = j;
    this.changed();
  }

  // The movement's joints as they are once step i is reached (the stand pose before step 0).
  hold(i) {
    const pose = poseAtStep(this.model, this.robot.standing, i);
    const set = {};
    for (const j of jointsOf(this.model)) set[j] = pose[j];
    return set;
  }

  select(i) {
    this.selected = i;
    this.render();
  }

  setDuration(i, text) {
    const v = Number(text);
    if (!(v > 0) || v > 60) {
      this.refuse(`step ${i + 1}: the duration must be a number of seconds above 0 (at most 60), not '${text}'`);
      this.render();
      return;
    }
    this.refuse('');
    this.model.steps[i].duration = v;
    this.changed();
  }

  // ---- Joints ----

  buildJoints() {
    const known = Object.keys(this.robot.joints);
    const grouped = GROUPS.map(([title, names]) => [title, names.filter((n) => known.includes(n))]);
    const rest = known.filter((n) => !GROUPS.some(([, names]) => names.includes(n)));
    if (rest.length) grouped.push(['Other', rest]);
    this.rows = {};
    const nodes = [];
    for (const [title, names] of grouped) {
      if (!names.length) continue;
      nodes.push(h('div.joint-group', title));
      for (const joint of names) {
        const l = this.robot.joints[joint];
        const row = {
          check: h('input', { type: 'checkbox', title: 'this step sets the joint', onchange: () => this.toggleJoint(joint, row.check.checked) }),
          slider: h('input', { type: 'range', min: l.min, max: l.max, step: 'any', oninput: () => this.slide(joint, Number(row.slider.value)) }),
          number: h('input.angle', { type: 'number', step: 0.1, dataset: { joint },
            onchange: () => this.typeJoint(joint, row.number.value) }),
        };
        row.limp = h('button.small.limp', { dataset: { role: 'limp' }, title: 'stiffness off: move the joint by hand (in the simulator: with the slider), then Read pose',
          onclick: () => this.toggleLimp(joint) }, 'stiff');
        row.el = h('div.joint-row', { dataset: { joint } },
          row.check, h('span.joint-name', joint), row.slider, row.number, h('span.range', `[${fmt(l.min, 1)}, ${fmt(l.max, 1)}]°`), row.limp);
        this.rows[joint] = row;
        nodes.push(row.el);
      }
    }
    this.jointsEl.replaceChildren(...nodes);
  }

  typeJoint(joint, text) {
    const v = text.trim() === '' ? NaN : Number(text);
    const why = refusal(joint, v, this.robot.joints);
    if (why) {
      this.refuse(`refused: ${why}`);
      this.rows[joint].number.classList.add('invalid');
      return;
    }
    this.setJoint(joint, v);
  }

  setJoint(joint, v) {
    const why = refusal(joint, v, this.robot.joints);
    if (why) return this.refuse(`refused: ${why}`);
    this.refuse('');
    this.model.steps[this.selected].set[joint] = Math.round(v * 100) / 100;
    this.changed();
  }

  // A limp joint's slider is the hand that moves it on the simulated robot as well.
  slide(joint, v) {
    this.setJoint(joint, v);
    if (!this.limp.has(joint) || !this.byHand) return;
    clearTimeout(this.handTimer);
    this.handTimer = setTimeout(() => this.app.command(() => this.app.api.post(`/joints/${joint}/move`, { angle: v })), 30);
  }

  async toggleLimp(joint) {
    const stiffness = this.limp.has(joint) ? 1 : 0;
    if (!await this.app.command(() => this.app.api.put(`/joints/${joint}/stiffness`, { stiffness }))) return;
    await this.readJoints();
  }

  // The robot's joints as they are now: which are limp, and where each is.
  async readJoints() {
    const r = await this.app.command(() => this.app.api.get('/joints'));
    if (!r) return null;
    this.byHand = r.by_hand;
    this.limp = new Set(r.joints.filter((j) => j.stiffness === 0).map((j) => j.name));
    for (const [joint, row] of Object.entries(this.rows)) {
      const limp = this.limp.has(joint);
      row.el.classList.toggle('limp', limp);
      setText(row.limp, limp ? 'limp' : 'stiff');
    }
    return r;
  }

  // Paper 6.3: "turn off a single joint and move it manually to the desired position, and then
  // get that position": every limp joint's angle goes into the selected step.
  async readPose() {
    const r = await this.readJoints();
    if (!r) return;
    const limp = r.joints.filter((j) => j.stiffness === 0);
    if (!limp.length) return this.refuse('no joint is limp: turn one\'s stiffness off (its "stiff" button), move it, then read its position');
    this.refuse('');
    for (const j of limp) this.model.steps[this.selected].set[j.name] = Math.round(j.angle * 10) / 10;
    this.say(`read ${limp.map((j) => `${j.name} ${fmt(j.angle, 1)}°`).join(', ')} into step ${this.selected + 1}`, 'ok');
    this.changed();
  }

  toggleJoint(joint, on) {
    const set = this.model.steps[this.selected].set;
    if (on) set[joint] = Math.round(poseAtStep(this.model, this.robot.standing, this.selected)[joint] * 100) / 100;
    else delete set[joint];
    this.changed();
  }

  refuse(text) {
    this.refusalEl.hidden = !text;
    setText(this.refusalEl, text);
  }

  // ---- Drawing ----

  changed() {
    this.render();
    clearTimeout(this.checkTimer);
    this.checkTimer = setTimeout(() => this.check(), 250);
  }

  render() {
    const ends = endTimes(this.model);
    this.stepsBody.replaceChildren(...this.model.steps.map((s, i) => {
      const duration = h('input.duration', { type: 'number', step: 0.05, min: 0.01, value: s.duration, onchange: (e) => this.setDuration(i, e.target.value) });
      const tr = h('tr', { dataset: { step: i }, onclick: (e) => { if (e.target !== duration) this.select(i); } },
        h('td', String(i + 1)), h('td', duration), h('td', fmt(ends[i], 3)),
        h('td.sets', Object.keys(s.set).length ? Object.entries(s.set).map(([j, a]) => `${j} ${fmt(a, 1)}`).join(', ') : '(holds)'));
      if (i === this.selected) tr.classList.add('selected');
      return tr;
    }));
    setText(this.jointsTitle, `Joints of step ${this.selected + 1} (ends at ${fmt(ends[this.selected], 3)} s)`);
    const pose = poseAtStep(this.model, this.robot.standing, this.selected);
    const set = this.model.steps[this.selected].set;
    for (const [joint, row] of Object.entries(this.rows)) {
      const on = joint in set;
      const v = on ? set[joint] : pose[joint] ?? 0;
      row.check.checked = on;
      row.el.classList.toggle('set', on);
      row.slider.value = v;
      if (document.activeElement !== row.number || !row.number.classList.contains('invalid')) {
        row.number.value = Math.round(v * 100) / 100;
        row.number.classList.remove('invalid');
      }
    }
    drawFigures(this.figure, this.robot.body, pose);
  }

  // The whole movement at its real timing, from the stand pose.
  preview() {
    cancelAnimationFrame(this.animation);
    const total = endTimes(this.model).at(-1) ?? 0;
    const t0 = performance.now();
    this.figure.dataset.previewing = '1';
    const frame = () => {
      const t = Math.min((performance.now() - t0) / 1000, total);
      drawFigures(this.figure, this.robot.body, poseAt(this.model, this.robot.standing, t));
      setText(this.previewTime, `${fmt(t, 2)} / ${fmt(total, 2)} s`);
      if (t < total) this.animation = requestAnimationFrame(frame);
      else delete this.figure.dataset.previewing;
    };
    frame();
  }

  // ---- The robot ----

  // Problems the page cannot see itself (a step setting nothing), before the server's check.
  localProblem() {
    const empty = this.model.steps.findIndex((s) => !Object.keys(s.set).length);
    if (empty >= 0) return `step ${empty + 1} sets no joint: set one, or delete the step`;
    if (!/^[A-Za-z0-9_-]{1,64}$/.test(this.model.name)) return 'the name is letters, digits, _ and - (it is the file name too)';
    return '';
  }

  async check() {
    const problem = this.localProblem();
    if (problem) return this.say(problem, 'bad');
    const r = await this.app.command(() => this.app.api.post(`/movements/${this.model.name}/check`, toText(this.model)));
    if (!r) return;
    if (r.ok) this.say(r.diagnostics.length ? r.text.trim() : 'valid', r.diagnostics.length ? 'warn' : 'ok');
    else this.say(r.text.trim(), 'bad');
  }

  say(text, kind) {
    setText(this.status, text);
    this.status.dataset.kind = kind;
  }

  async mirror() {
    const problem = this.localProblem();
    if (problem) return this.say(problem, 'bad');
    const r = await this.app.command(() => this.app.api.post('/movements/mirror', toText(this.model)));
    if (!r) return;
    if (!r.ok) return this.say(r.text.trim(), 'bad');
    const selected = this.selected;
    this.fileSelect.value = '';
    this.setModel(fromMovement(r.movement));
    this.select(Math.min(selected, this.model.steps.length - 1));
  }

  // Without `base` an existing file is not overwritten: the answer is the diff, shown with an
  // Overwrite button that saves over exactly the version the diff was made against.
  async save(base = null) {
    const problem = this.localProblem();
    if (problem) return this.say(problem, 'bad');
    let r;
    try {
      r = await this.app.api.put(`/movements/${this.model.name}`, { text: toText(this.model), base });
    } catch (e) {
      if (e.status === 409 && e.body) {
        this.pendingDigest = e.body.digest;
        this.showDiff(e.body.diff, true);
        this.say(`${this.model.name}.mov is on the robot: see what would change`, 'warn');
        return;
      }
      if (e.status !== 401) this.say(e.message, 'bad');
      return;
    }
    if (r.status === 'rejected') return this.say(r.text.trim(), 'bad');
    this.pendingDigest = null;
    this.showDiff(r.diff, false);
    this.say(r.status === 'unchanged' ? `${this.model.name}.mov is already so` : `saved ${this.model.name}.mov; FixMove plays it from its next activation`, 'ok');
    const list = await this.app.command(() => this.app.api.get('/movements'));
    if (list) this.fillFiles(list.movements.map((m) => m.name), this.model.name);
  }

  // `pending`: nothing written yet, the diff is what Overwrite would do; else what the save did.
  showDiff(diff, pending) {
    setText(this.diffTitle, pending ? `${this.model.name}.mov on the robot differs: lines with - are on the robot, + would replace them.`
      : `Saved: what changed in ${this.model.name}.mov on the robot.`);
    this.overwrite.hidden = !pending;
    setText(this.diff, diff);
    this.diffBox.hidden = !diff;
  }

  async tryIt(mode) {
    const problem = this.localProblem();
    if (problem) return this.say(problem, 'bad');
    const body = { text: toText(this.model), mode, step: this.selected, ball: this.ball.value };
    let r;
    try {
      r = await this.app.api.post('/movements/try', body);
    } catch (e) {
      if (e.status !== 401) this.setResult(e.message, 'bad');
      return;
    }
    if (!r.trial) return this.setResult(r.text?.trim() || 'refused', 'bad');
    this.setResult(`playing ${r.what}…`, 'warn');
    const id = r.trial;
    clearTimeout(this.trialTimer);
    const poll = async () => {
      const t = await this.app.command(() => this.app.api.get('/movements/trial'));
      if (t && t.id === id && (t.state === 'done' || t.state === 'failed')) return this.report(t);
      this.trialTimer = setTimeout(poll, 200);
    };
    poll();
  }

  report(t) {
    if (t.state === 'failed') return this.setResult(`${t.what}: ${t.error}`, 'bad');
    const stance = t.lying_at_start ? (t.lying_at_end ? 'the robot is still lying' : 'the robot got up')
      : t.fell ? 'the robot FELL' : 'the robot stayed up';
    const parts = [`${t.what}: ${stance}`];
    if (t.ball) {
      const side = Math.abs(t.ball.direction_deg) < 5 ? 'straight ahead' : t.ball.direction_deg > 0 ? 'to the left' : 'to the right';
      parts.push(t.ball.distance < 0.05 ? 'the ball did not move'
        : `the ball went ${t.ball.replaced ? 'at least ' : ''}${fmt(t.ball.distance, 2)} m at ${fmt(t.ball.direction_deg, 0)}° (${side})` +
          (t.ball.replaced ? ', then out of the field or into a goal (the referee moved it)' : ''));
    }
    this.setResult(parts.join('; '), t.fell || t.lying_at_end ? 'bad' : 'ok');
    this.result.dataset.distance = t.ball ? t.ball.distance : '';
    this.result.dataset.direction = t.ball ? t.ball.direction_deg : '';
    this.result.dataset.fell = String(t.fell);
  }

  setResult(text, kind) {
    setText(this.result, text);
    this.result.dataset.kind = kind;
  }
}
