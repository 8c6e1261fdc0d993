// Field (simulator): the field from above with the robot and the ball as they are, and what
// the robot believes (the ball as Perception places it, its pose from the goals). Click to
// place the ball, drag the robot to place it; pause, step and speed.
import { h, svg, setText, fmt } from '../dom.js';
import { Poll } from '../poll.js';

const GOAL_COLOURS = { yellow: '#e8d21d', sky_blue: '#3aa6e8' };

export class FieldPage {
  constructor(app) {
    this.app = app;
    this.el = h('section.page.field-page');
    this.info = h('span.sim-info');
    this.pauseBtn = h('button', { dataset: { role: 'pause' }, onclick: () => this.togglePause() }, 'Pause');
    this.speed = h('select', { dataset: { role: 'speed' }, onchange: () => app.command(() => app.api.put('/sim/speed', { speed: Number(this.speed.value) })) },
      [['0.25', '¼×'], ['0.5', '½×'], ['1', '1× real time'], ['2', '2×'], ['4', '4×'], ['0', 'as fast as it goes']].map(([v, t]) => h('option', { value: v }, t)));
    this.el.append(h('div.toolbar',
      this.pauseBtn,
      h('button', { dataset: { role: 'step' }, title: 'one cycle (pauses)', onclick: () => app.command(() => app.api.post('/sim/step', { cycles: 1 })) }, 'Step'),
      h('button', { title: 'ten cycles (pauses)', onclick: () => app.command(() => app.api.post('/sim/step', { cycles: 10 })) }, 'Step 10'),
      h('label', ' speed ', this.speed),
      this.info),
      h('p.hint', 'Click the field to put the ball there; drag the robot to move it. Solid: the world as it is. Dashed: what the robot believes (the ball as Perception places it, its pose from the goals).'));
    this.svg = svg('svg', { class: 'field', 'data-role': 'field' });
    this.el.append(this.svg);
    this.truth = null;
    this.poll = new Poll(app.api, '/sim', 100, {
      data: (t) => { this.truth = t; this.draw(); },
      missing: () => setText(this.info, 'no simulator in this process'),
    });
    this.drawn = null;  // the field the static drawing is for
    this.svg.addEventListener('click', (e) => this.click(e));
    this.svg.addEventListener('pointerdown', (e) => this.dragStart(e));
    this.svg.addEventListener('pointermove', (e) => this.dragMove(e));
    this.svg.addEventListener('pointerup', (e) => this.dragEnd(e));
  }

  show() {
    this.poll.start();
  }

  hide() {
    this.poll.stop();
  }

  update() {}  // the beliefs are read from the last snapshot when the truth is drawn

  // Field coordinates (m, x towards the goal we attack, y left) from a pointer event.
  at(e) {
    const p = this.svg.createSVGPoint();
    p.x = e.clientX;
    p.y = e.clientY;
    const q = p.matrixTransform(this.world.getScreenCTM().inverse());
    return { x: q.x, y: q.y };
  }

  click(e) {
    if (this.dragged || !this.truth) return;
    const { x, y } = this.at(e);
    this.app.command(() => this.app.api.post('/sim/ball', { x, y }));
  }

  dragStart(e) {
    this.dragged = false;
    if (!e.target.closest('[data-role=robot]')) return;
    this.drag = { id: e.pointerId };
    this.svg.setPointerCapture(e.pointerId);
    e.preventDefault();
  }

  dragMove(e) {
    if (!this.drag) return;
    this.dragged = true;
    const { x, y } = this.at(e);
    this.drag.x = x;
    this.drag.y = y;
    this.robot.setAttribute('transform', `translate(${x} ${y}) rotate(${(this.truth.robot.theta * 180) / Math.PI})`);
  }

  dragEnd(e) {
    if (!this.drag) return;
    const d = this.drag;
    this.drag = null;
    this.svg.releasePointerCapture(e.pointerId);
    if (this.dragged && d.x !== undefined)
      this.app.command(() => this.app.api.post('/sim/robot', { x: d.x, y: d.y, theta: this.truth.robot.theta }));
    setTimeout(() => (this.dragged = false), 0);  // the click that ends a drag places no ball
  }

  togglePause() {
    const t = this.truth;
    this.app.command(() => this.app.api.post(t && t.paused ? '/sim/resume' : '/sim/pause'));
  }

  drawField(f) {
    const L = f.length / 2, W = f.width / 2, B = f.border;
    this.svg.setAttribute('viewBox', `${-L - B} ${-W - B} ${2 * (L + B)} ${2 * (W + B)}`);
    const line = { fill: 'none', stroke: '#fff', 'stroke-width': 0.05 };
    const goal = (side) => {
      const colour = GOAL_COLOURS[(f.goal_colours || {})[side > 0 ? 'plus_x' : 'minus_x'] || (side > 0 ? 'sky_blue' : 'yellow')];
      const gx = side * L, gw = f.goal_width / 2;
      return svg('g', null,
        svg('rect', { x: side > 0 ? gx : gx - 0.45, y: -gw, width: 0.45, height: 2 * gw, fill: colour, opacity: 0.35 }),
        svg('line', { x1: gx, y1: -gw, x2: gx, y2: gw, stroke: colour, 'stroke-width': 0.1 }));
    };
    this.world = svg('g', { transform: 'scale(1 -1)' },
      svg('rect', { x: -L - B, y: -W - B, width: 2 * (L + B), height: 2 * (W + B), fill: '#2f8a3a' }),
      svg('rect', { x: -L, y: -W, width: 2 * L, height: 2 * W, ...line }),
      svg('line', { x1: 0, y1: -W, x2: 0, y2: W, ...line }),
      svg('circle', { cx: 0, cy: 0, r: f.centre_circle_radius, ...line }),
      svg('rect', { x: -L, y: -f.penalty_width / 2, width: f.penalty_depth, height: f.penalty_width, ...line }),
      svg('rect', { x: L - f.penalty_depth, y: -f.penalty_width / 2, width: f.penalty_depth, height: f.penalty_width, ...line }),
      goal(1), goal(-1));
    this.others = svg('g');
    this.beliefs = svg('g', { class: 'beliefs' });
    this.ballBelief = svg('circle', { r: 0.06, fill: 'none', stroke: '#ffb000', 'stroke-width': 0.025, 'stroke-dasharray': '0.04 0.03', 'data-role': 'ball-belief' });
    this.poseBelief = svg('g', null, robotShape('none', '#fff', '0.05 0.04'));
    this.beliefs.append(this.ballBelief, this.poseBelief);
    this.ball = svg('circle', { r: f.ball_diameter / 2 + 0.02, fill: '#ff7a00', stroke: '#000', 'stroke-width': 0.01, 'data-role': 'ball' });
    this.robot = svg('g', { 'data-role': 'robot', class: 'robot' }, robotShape('#dde', '#223'));
    this.world.append(this.others, this.beliefs, this.ball, this.robot);
    this.svg.replaceChildren(this.world);
    this.drawn = f;
  }

  draw() {
    const t = this.truth;
    if (!t) return;
    if (this.drawn === null || JSON.stringify(this.drawn) !== JSON.stringify(t.field)) this.drawField(t.field);
    this.ball.setAttribute('cx', t.ball.x);
    this.ball.setAttribute('cy', t.ball.y);
    const r = t.robot;
    if (!this.drag) this.robot.setAttribute('transform', `translate(${r.x} ${r.y}) rotate(${(r.theta * 180) / Math.PI})`);
    this.others.replaceChildren(...t.others.map((o) => svg('circle', { cx: o.x, cy: o.y, r: o.radius, fill: o.team === 'red' ? '#c33' : '#36c', opacity: o.fallen ? 0.5 : 0.9 })));
    // Beliefs, from Perception's outputs in the last snapshot.
    const p = this.perception();
    if (p && p.ball_ground_valid && p.ball_visible) {
      const c = Math.cos(r.theta), s = Math.sin(r.theta);
      this.ballBelief.setAttribute('cx', r.x + c * p.ball_ground_x - s * p.ball_ground_y);
      this.ballBelief.setAttribute('cy', r.y + s * p.ball_ground_x + c * p.ball_ground_y);
      this.ballBelief.style.display = '';
    } else this.ballBelief.style.display = 'none';
    if (p && p.pose_valid) {
      this.poseBelief.setAttribute('transform', `translate(${p.pose_x} ${p.pose_y}) rotate(${p.pose_theta_deg})`);
      this.poseBelief.style.display = '';
    } else this.poseBelief.style.display = 'none';
    setText(this.pauseBtn, t.paused ? 'Resume' : 'Pause');
    if (document.activeElement !== this.speed && this.speed.value !== String(t.speed)) this.speed.value = String(t.speed);
    const goals = t.goals.length ? ` · goals ${t.goals.map((g) => `${fmt(g.t, 1)} s`).join(', ')}` : '';
    setText(this.info, `sim ${fmt(t.sim_time, 2)} s${t.paused ? ' · paused' : ''} · robot (${fmt(r.x)}, ${fmt(r.y)}) ${r.stance} · ball (${fmt(t.ball.x)}, ${fmt(t.ball.y)})${goals}`);
  }

  perception() {
    const s = this.app.snapshot;
    const c = s && s.components && s.components.find((x) => x.name === 'Perception');
    if (!c || !c.active) return null;
    const o = {};
    for (const out of c.outputs) o[out.name] = out.value;
    return o;
  }
}

// A robot seen from above, facing +x, about its size (0.3 m).
function robotShape(fill, stroke, dash) {
  return svg('g', null,
    svg('circle', { r: 0.15, fill, stroke, 'stroke-width': 0.02, 'stroke-dasharray': dash }),
    svg('line', { x1: 0, y1: 0, x2: 0.22, y2: 0, stroke, 'stroke-width': 0.03, 'stroke-dasharray': dash }));
}
