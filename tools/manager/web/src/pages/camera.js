// Camera (paper 6.2, Fig. 27): the live image of either camera with Perception's overlay
// (classes, blobs, horizon, ball and goals), freeze (the engine's pause) and step frame by frame
// (on a replay, one logged frame a step); and colour calibration on frames taken from it: a
// class, a brush size and a region-grow threshold, a click adds the pixels under the brush
// (shift-click: a negative, class none), undo/redo, the segmentation preview after each stroke,
// a strip of the session's frames, the table options, Apply (into the running Perception) and
// Save (frames, annotations and the calibration `activa calibrate` regenerates); the camera's
// settings (camera_settings.js).
import { h, setText, fmt } from '../dom.js';
import { CameraSettingsPanel } from './camera_settings.js';

const CLASSES = ['orange', 'green', 'white', 'yellow', 'blue', 'none'];
const SETTINGS = `# table options and detector thresholds (calibration format)
classes:
  orange: {radius: 8, min_count: 1}
  green: {radius: 4, min_count: 3}
  none: {radius: 4, min_count: 2}
detector:
  subsample: [2, 2]
`;

export class CameraPage {
  constructor(app) {
    this.app = app;
    this.el = h('section.page.camera-page');
    const api = app.api;
    const press = (path, body) => app.command(() => api.post(path, body));
    this.previewMs = [];  // click to preview drawn, per stroke (the browser test prints them)
    app.previewMs = this.previewMs;

    this.camera = h('select', { dataset: { role: 'camera' } }, ['top', 'bottom'].map((c) => h('option', { value: c }, c)));
    this.layers = ['classes', 'blobs', 'horizon', 'detections'].map((k) =>
      [k, h('input', { type: 'checkbox', checked: true, dataset: { role: `overlay-${k}` } })]);
    this.freezeBtn = h('button', { dataset: { role: 'freeze' }, onclick: () => this.freeze(!this.frozen) }, 'Freeze');
    this.stepBtn = h('button', { dataset: { role: 'step' }, disabled: true, onclick: () => press('/engine/step') }, 'Step');
    this.seq = h('span.summary', { dataset: { role: 'seq' } }, '–');
    this.live = h('img.camera-image', { dataset: { role: 'live' }, alt: 'the camera image' });
    this.liveNote = h('p.hint', 'With an overlay: the image over its colour classes (or over itself), with the horizon, blobs and detections as ticked.');
    this.seen = h('p.summary', { dataset: { role: 'seen' } }, '–');
    this.cameraSettings = new CameraSettingsPanel(app, this.camera);

    this.cls = h('select', { dataset: { role: 'class' } }, CLASSES.map((c) => h('option', { value: c }, c)));
    this.radius = h('input', { type: 'range', min: 0, max: 64, value: 4, dataset: { role: 'radius' },
      oninput: () => setText(this.radiusText, this.radius.value) });
    this.radiusText = h('span', '4');
    this.grow = h('input', { type: 'number', min: 0, max: 64, value: 0, size: 3, dataset: { role: 'grow' } });
    this.strip = h('div.frame-strip', { dataset: { role: 'strip' } });
    this.preview = h('img.camera-image.calibration-preview', { dataset: { role: 'preview' }, alt: 'a frame of the session, segmented',
      onpointerdown: (e) => this.strokeStart(e), onpointermove: (e) => this.strokeMove(e),
      onpointerup: (e) => this.strokeEnd(e), onpointercancel: () => { this.drag = null; } });
    this.preview.draggable = false;  // a drag paints; it must not pick the image up
    this.status = h('p.summary', { dataset: { role: 'calibration-status' } });
    this.settings = h('textarea.settings', { rows: 8, cols: 60, spellcheck: false, dataset: { role: 'settings' } });
    this.settings.value = SETTINGS;
    this.saveName = h('input', { type: 'text', value: 'session', size: 16, dataset: { role: 'save-name' } });
    this.result = h('pre.calibration-result', { dataset: { role: 'calibration-result' } });

    this.el.append(
      h('div.toolbar', h('label', 'camera ', this.camera), this.layers.map(([k, box]) => h('label', box, ` ${k}`)), this.freezeBtn, this.stepBtn,
        h('span', 'frame ', this.seq),
        h('button.primary', { dataset: { role: 'take' }, onclick: () => this.take() }, 'Take frame')),
      this.live, this.seen, this.liveNote, this.cameraSettings.el,
      h('h2', 'colour calibration'),
      h('div.toolbar', h('label', 'class ', this.cls), h('label', 'brush ', this.radius, ' ', this.radiusText, ' px'),
        h('label', 'grow ', this.grow, ' YUV'),
        h('button', { dataset: { role: 'undo' }, onclick: () => this.edit('/calibration/undo') }, 'Undo'),
        h('button', { dataset: { role: 'redo' }, onclick: () => this.edit('/calibration/redo') }, 'Redo'),
        h('button.primary', { dataset: { role: 'apply' }, onclick: () => this.apply() }, 'Apply'),
        this.saveName, h('button', { dataset: { role: 'save' }, onclick: () => this.save() }, 'Save')),
      h('p.hint', 'Click or drag over a colour on the frame to add it to the class (with shift: never classify it). The lower half is the segmentation by the table so far.'),
      this.strip, this.preview, this.status,
      h('details', h('summary', 'table options'), this.settings,
        h('div', h('button', { dataset: { role: 'use-settings' }, onclick: () => this.useSettings() }, 'Use these options'))),
      this.result);
    this.frozen = false;
    this.frame = null;  // the selected frame of the session
    this.session = null;
  }

  show() {
    this.shown = true;
    this.liveLoop();
    this.refresh();
    this.cameraSettings.load();
    this.beat = setInterval(() => { if (this.frozen) this.app.api.post('/heartbeat').catch(() => {}); }, 2000);
  }

  hide() {
    this.shown = false;
    clearInterval(this.beat);
  }

  // What Perception makes of the image, from its outputs in the live snapshot.
  update(s) {
    const c = s.components && s.components.find((x) => x.name === 'Perception');
    if (!c) return;
    const o = {};
    for (const out of c.outputs) o[out.name] = out.value;
    const ball = !o.ball_visible ? 'ball: not seen'
      : `ball: at (${fmt(o.ball_x)}, ${fmt(o.ball_y)}) in the image` +
        (o.ball_ground_valid ? `, ${fmt(o.ball_distance)} m away at ${fmt(o.ball_bearing_deg, 0)}°` : '');
    const goal = (k, name) => `${name}: ${o[`${k}_visible`] ? `at x ${fmt(o[`${k}_x`])}` : 'not seen'}`;
    setText(this.seen, `${c.active ? '' : 'Perception is not active · '}${ball} · ${goal('blue_goal', 'sky-blue goal')} · ` +
      `${goal('yellow_goal', 'yellow goal')}${o.pose_valid ? ` · pose from the goal (${fmt(o.pose_x)}, ${fmt(o.pose_y)}) m` : ''}`);
  }

  // The PNG at `path` as an object URL (an <img> cannot send the token header).
  async png(path) {
    const res = await fetch(`/api/v1${path}`, { headers: this.app.api.headers(), cache: 'no-store' });
    if (!res.ok) return null;
    return { url: URL.createObjectURL(await res.blob()), seq: res.headers.get('X-Frame-Seq') };
  }

  async liveLoop() {
    while (this.shown) {
      const started = performance.now();
      try {
        const on = this.layers.filter(([, box]) => box.checked).map(([k]) => k);
        const got = await this.png(`/cameras/${this.camera.value}.png${on.length ? `?overlay=${on.join(',')}` : ''}`);
        if (got) {
          const old = this.live.src;
          this.live.src = got.url;
          if (old) URL.revokeObjectURL(old);
          setText(this.seq, got.seq || '–');
          this.live.dataset.seq = got.seq || '';
        }
      } catch { /* the badge says when the robot is gone */ }
      await new Promise((r) => setTimeout(r, Math.max(0, 200 - (performance.now() - started))));
    }
  }

  async freeze(on) {
    await this.app.command(() => this.app.api.post(on ? '/engine/pause' : '/engine/resume'));
    this.frozen = on;
    this.stepBtn.disabled = !on;
    setText(this.freezeBtn, on ? 'Run' : 'Freeze');
    this.freezeBtn.dataset.frozen = on ? '1' : '0';
  }

  async take() {
    const s = await this.app.command(() => this.app.api.post('/calibration/frames', { camera: this.camera.value }));
    if (!s) return;
    this.frame = s.name;
    this.draw(s);
    await this.loadPreview();
  }

  async refresh() {
    const s = await this.app.command(() => this.app.api.get('/calibration'));
    if (s) this.draw(s);
  }

  draw(s) {
    this.session = s;
    this.strip.replaceChildren(...s.frames.map((f) => h('button.frame', {
      dataset: { role: 'frame', name: f.name, current: f.name === this.frame ? '1' : '0' },
      onclick: () => { this.frame = f.name; this.draw(this.session); this.loadPreview(); },
    }, `${f.name} (${f.strokes})`)));
    const c = s.classes;
    setText(this.status, `${s.strokes} strokes (${s.redo} to redo) · table built in ${fmt(s.build_ms, 1)} ms · ` +
      CLASSES.filter((k) => c[k].pixels).map((k) => `${k} ${c[k].pixels} px / ${c[k].cells} cells`).join(', ') +
      ` · contested cells ${s.contested} · applied ${s.applied}/${s.offered}`);
    this.status.dataset.strokes = String(s.strokes);
    this.status.dataset.pixels = String(CLASSES.reduce((n, k) => n + (c[k].pixels || 0), 0));
  }

  async loadPreview(t0) {
    if (!this.frame) return;
    const got = await this.png(`/calibration/frames/${this.frame}.png`);
    if (!got) return;
    await new Promise((resolve) => {
      this.preview.onload = resolve;
      this.preview.onerror = resolve;
      const old = this.preview.src;
      this.preview.src = got.url;
      if (old) URL.revokeObjectURL(old);
    });
    if (t0 !== undefined) this.previewMs.push(performance.now() - t0);
    // A log with every second row (640x240) comes as it is and is shown with its rows doubled.
    const f = this.session?.frames.find((x) => x.name === this.frame);
    const squashed = f && f.width >= 2.5 * f.height;
    this.preview.style.width = `${this.preview.naturalWidth}px`;
    this.preview.style.height = `${this.preview.naturalHeight * (squashed ? 2 : 1)}px`;
    this.preview.dataset.frame = this.frame;
    this.preview.dataset.strokes = String(this.session?.strokes ?? 0);
  }

  // A pointer position on the preview as a pixel of the frame (either half: the image or its
  // classes; a drag stays in the half it started in), clamped to the frame.
  framePixel(e, f, half = null) {
    const r = this.preview.getBoundingClientRect();
    const px = (e.clientX - r.left) * this.preview.naturalWidth / r.width;
    const py = (e.clientY - r.top) * this.preview.naturalHeight / r.height;
    const rows = this.preview.naturalHeight / 2;
    const inHalf = half ?? (py >= rows ? 1 : 0);
    const x = Math.max(0, Math.min(f.width - 1, Math.floor(px * f.width / this.preview.naturalWidth)));
    const y = Math.max(0, Math.min(f.height - 1, Math.floor((py - inHalf * rows) * f.height / rows)));
    return { x, y, half: inHalf };
  }

  // A click or a drag on the preview is one stroke: the brush at the first point and swept
  // through the later ones (thinned to half a brush radius apart; the robot sweeps between).
  strokeStart(e) {
    const f = this.session?.frames.find((x) => x.name === this.frame);
    if (!f || !this.preview.naturalWidth || e.button !== 0) return;
    e.preventDefault();
    this.preview.setPointerCapture?.(e.pointerId);
    const p = this.framePixel(e, f);
    this.drag = { f, half: p.half, points: [[p.x, p.y]], none: e.shiftKey, t0: performance.now() };
  }

  strokeMove(e) {
    const d = this.drag;
    if (!d) return;
    const p = this.framePixel(e, d.f, d.half);
    const [lx, ly] = d.points[d.points.length - 1];
    const step = Math.max(1, Math.floor(Number(this.radius.value) / 2));
    if (Math.max(Math.abs(p.x - lx), Math.abs(p.y - ly)) >= step && d.points.length < 256) d.points.push([p.x, p.y]);
  }

  async strokeEnd(e) {
    const d = this.drag;
    this.drag = null;
    if (!d) return;
    this.strokeMove(e);
    const [[x, y], ...drag] = d.points;
    const body = { frame: d.f.name, class: d.none ? 'none' : this.cls.value, x, y,
      radius: Number(this.radius.value), grow: Number(this.grow.value), ...(drag.length ? { drag } : {}) };
    const t0 = d.t0;
    const s = await this.app.command(() => this.app.api.post('/calibration/strokes', body));
    if (!s) return;
    this.draw(s);
    await this.loadPreview(t0);
  }

  async edit(path) {
    const s = await this.app.command(() => this.app.api.post(path));
    if (!s) return;
    this.draw(s);
    await this.loadPreview();
  }

  async useSettings() {
    const s = await this.app.command(() => this.app.api.put('/calibration/settings', this.settings.value));
    if (!s) return;
    if (s.diagnostics) {
      setText(this.result, s.error);
      this.result.dataset.kind = 'error';
      return;
    }
    this.result.dataset.kind = '';
    setText(this.result, 'options in use');
    this.draw(s);
    await this.loadPreview();
  }

  async apply() {
    const a = await this.app.command(() => this.app.api.post('/calibration/apply'));
    if (a) setText(this.result, `table ${a.offer} offered to Perception: it takes it before its next frame`);
    setTimeout(() => this.refresh(), 300);
  }

  async save() {
    const s = await this.app.command(() => this.app.api.post('/calibration/save', { name: this.saveName.value }));
    if (!s) return;
    this.result.dataset.kind = 'saved';
    this.result.dataset.calibration = s.calibration;
    setText(this.result, `saved ${s.calibration}\n  and ${s.annotations} (activa calibrate regenerates it)\n  frames in ${s.frames}\n${s.report}`);
  }
}
