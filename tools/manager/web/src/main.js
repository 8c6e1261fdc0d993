// The Manager's pages in one tab: a live stream feeds the page on show; the shape (ports,
// ranges, state machines) is fetched again whenever the behaviours are reloaded or the
// process restarted. Pages other than Components load their code on first use.
import { Api, takeToken, setToken } from './api.js';
import { h, setText, fmt } from './dom.js';
import { Live } from './live.js';
import { ComponentsPage } from './pages/components.js';

const loaders = {
  components: async (app) => new ComponentsPage(app),
  behaviours: async (app) => new (await import('./pages/behaviours.js')).BehavioursPage(app),
  editor: async (app) => new (await import('./pages/editor.js')).EditorPage(app),
  field: async (app) => new (await import('./pages/field.js')).FieldPage(app),
  game: async (app) => new (await import('./pages/game.js')).GamePage(app),
  movement: async (app) => new (await import('./pages/movement.js')).MovementPage(app),
  camera: async (app) => new (await import('./pages/camera.js')).CameraPage(app),
};

class App {
  constructor() {
    this.main = document.getElementById('main');
    this.badge = document.getElementById('badge');
    this.clock = document.getElementById('clock');
    this.noticeEl = document.getElementById('notice');
    this.api = new Api(takeToken(), () => this.status('refused'));
    this.pages = {};
    this.page = null;
    this.shape = null;
    this.snapshot = null;
    this.events = [];  // the last events of the stream, oldest first
    this.listeners = new Set();  // (event) => void, for pages that keep a history
    this.live = new Live(this.api, {
      snapshot: (s, t0) => this.onSnapshot(s, t0),
      event: (e) => this.onEvent(e),
      status: (st) => this.status(st),
    });
    this.updates = 0;
    window.addEventListener('hashchange', () => this.route());
  }

  async start() {
    if (!this.api.token) this.status('refused');
    else this.live.start();
    await this.route();
  }

  status(st) {
    const text = { connected: 'connected', reconnecting: 'reconnecting…', refused: 'token refused', connecting: 'connecting' }[st] || st;
    this.badge.dataset.state = st;
    setText(this.badge, text);
    if (st === 'refused') this.refused();
    else if (st === 'connected' && this.noticeEl.dataset.kind === 'refused') this.clearNotice();
    if (st === 'connected') this.fetchShape();
  }

  refused() {
    const input = h('input', { type: 'password', placeholder: 'token', size: 28, autocomplete: 'off' });
    const use = () => {
      setToken(input.value.trim());
      this.api.token = input.value.trim();
      this.clearNotice();
      this.status('connecting');
      this.live.stop();
      this.live.start();
    };
    this.notice([
      h('strong', 'The robot refused this page\'s token. '),
      'Open the URL the process printed (manager: http://…/?token=…), or paste its token: ',
      input, h('button', { onclick: use }, 'Use'),
    ], 'refused', true);
  }

  notice(content, kind = 'error', sticky = false) {
    this.noticeEl.replaceChildren(...(Array.isArray(content) ? content : [content]));
    if (!sticky) this.noticeEl.append(h('button.close', { onclick: () => this.clearNotice(), title: 'close' }, '×'));
    this.noticeEl.dataset.kind = kind;
    this.noticeEl.hidden = false;
    clearTimeout(this.noticeTimer);
    if (!sticky && kind !== 'error') this.noticeTimer = setTimeout(() => this.clearNotice(), 6000);
  }

  clearNotice() {
    this.noticeEl.hidden = true;
    this.noticeEl.dataset.kind = '';
  }

  // Runs a request; a refusal is said in the notice bar (the robot keeps playing).
  async command(f) {
    try {
      return await f();
    } catch (e) {
      if (e.status !== 401) this.notice(e.message || String(e));
      return null;
    }
  }

  async fetchShape() {
    if (this.fetching) return;
    this.fetching = true;
    try {
      this.shape = await this.api.get('/components');
      for (const p of Object.values(this.pages)) p.onShape?.(this.shape);
    } catch (e) {
      if (e.status !== 401 && e.status !== 503) this.notice(`cannot read the components: ${e.message}`);
    } finally {
      this.fetching = false;
    }
  }

  onSnapshot(s, t0 = performance.now()) {
    const prev = this.snapshot;
    this.snapshot = s;
    if (!s.components) return;
    if (prev && s.cycle < prev.cycle) {
      // Another run (the process restarted): its events count from 1 again.
      this.live.restart();
      this.events = [];
    }
    if (this.shape && !this.fetching && (s.behaviors_generation !== this.shape.behaviors_generation ||
        s.components.length !== this.shape.components.length || (prev && s.cycle < prev.cycle))) this.fetchShape();
    setText(this.clock, `sim ${fmt(s.sim_time, 1)} s`);
    if (this.shape && this.page && !document.hidden) this.page.update?.(s);
    // The scripting cost of each update, for the browser test (and a person's profiler).
    if (++this.updates % 3000 === 0) performance.clearMeasures('activa-update');
    performance.measure('activa-update', { start: t0, end: performance.now() });
  }

  onEvent(e) {
    this.events.push(e);
    if (this.events.length > 500) this.events.splice(0, this.events.length - 500);
    for (const f of this.listeners) f(e);
  }

  async route() {
    const name = (location.hash.replace(/^#/, '').split('/')[0]) || 'components';
    if (!loaders[name]) return;
    for (const a of document.querySelectorAll('nav a')) a.classList.toggle('current', a.dataset.page === name);
    if (this.page) this.page.hide?.();
    if (!this.pages[name]) {
      const p = await loaders[name](this);
      this.pages[name] = p;
      if (this.shape) p.onShape?.(this.shape);
    }
    this.page = this.pages[name];
    this.main.replaceChildren(this.page.el);
    this.page.show?.();
    if (this.snapshot && this.shape) this.page.update?.(this.snapshot);
  }
}

const app = new App();
window.activaManager = app;  // for the browser tests and a curious person's console
app.start();
