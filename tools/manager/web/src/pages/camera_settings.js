// Camera settings (paper Fig. 27: "camera values (brightness, contrast, ...)") on the Camera page:
// a slider per value in the Nao's range, the automatics on/off, for the camera the page shows;
// each change goes to the robot at once (the simulator renders the next frame with it), Save
// writes the settings file the robot loads at start. A backend whose frames cannot change (a
// replay) says so, and the controls stay disabled.
import { h, setText } from '../dom.js';

export class CameraSettingsPanel {
  // `camera`: the page's camera <select>; the settings shown are that camera's.
  constructor(app, camera) {
    this.app = app;
    this.camera = camera;
    this.inputs = {};
    this.rows = h('div.camera-settings', { dataset: { role: 'camera-settings' } });
    this.reason = h('p.hint', { dataset: { role: 'camera-settings-reason' } });
    this.saveBtn = h('button', { dataset: { role: 'camera-settings-save' }, disabled: true, onclick: () => this.save() }, 'Save settings');
    this.result = h('span.summary', { dataset: { role: 'camera-settings-result' } });
    this.el = h('div', h('h2', 'camera settings'), this.reason, this.rows, h('div.toolbar', this.saveBtn, this.result));
    camera.addEventListener('change', () => this.fill());
  }

  async load() {
    const s = await this.app.command(() => this.app.api.get('/camera/settings'));
    if (!s) return;
    this.state = s;
    if (!Object.keys(this.inputs).length) this.build(s);
    this.fill();
  }

  build(s) {
    for (const r of s.ranges) {
      const text = h('span.value', { dataset: { role: `camera-setting-${r.key}-value` } });
      const input = h('input', { type: 'range', min: r.min, max: r.max, step: 1, title: r.meaning,
        dataset: { role: `camera-setting-${r.key}` },
        oninput: () => setText(text, input.value),
        onchange: () => this.change({ [r.key]: Number(input.value) }) });
      this.inputs[r.key] = input;
      this.rows.append(h('label.camera-setting', h('span.key', r.key), input, text, h('span.hint', ` ${r.min}..${r.max}, ${r.meaning}`)));
    }
    for (const k of s.switches) {
      const box = h('input', { type: 'checkbox', dataset: { role: `camera-setting-${k}` },
        onchange: () => this.change({ [k]: box.checked }) });
      this.inputs[k] = box;
      this.rows.append(h('label.camera-setting', box, ` ${k.replace(/_/g, ' ')}`));
    }
  }

  // The shown camera's values into the controls; all disabled where the backend cannot change them.
  fill() {
    const s = this.state;
    if (!s) return;
    const values = s.cameras[this.camera.value];
    for (const [k, input] of Object.entries(this.inputs)) {
      if (input.type === 'checkbox') input.checked = values[k];
      else {
        input.value = values[k];
        setText(input.nextSibling, String(values[k]));
      }
      input.disabled = !s.supported;
    }
    this.saveBtn.disabled = !s.supported;
    this.el.dataset.supported = s.supported ? '1' : '0';
    setText(this.reason, s.supported ? `the ${this.camera.value} camera's settings: a change applies to its next frame`
      : `camera settings: ${s.reason}`);
  }

  async change(values) {
    const cam = this.camera.value;
    const s = await this.app.command(() => this.app.api.put(`/camera/settings/${cam}`, values));
    if (s) this.state = s;
    this.fill();  // refused: the values in use come back
    this.el.dataset.changes = String(Number(this.el.dataset.changes || 0) + (s ? 1 : 0));
  }

  async save() {
    const s = await this.app.command(() => this.app.api.post('/camera/settings/save'));
    if (s) setText(this.result, `saved ${s.saved}`);
    this.result.dataset.saved = s ? s.saved : '';
  }
}
