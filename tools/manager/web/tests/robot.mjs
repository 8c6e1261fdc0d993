// A robot process for one test: `activa sim` with a known seed and token on a free port, on a
// copy of the behaviours (the editor tests write files), and its Manager API.
import { spawn } from 'node:child_process';
import { cpSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { test as base, expect } from '@playwright/test';

export const root = resolve(dirname(fileURLToPath(import.meta.url)), '../../../..');
export const TOKEN = 'browser-test-token-0123456789';
export const SEED = 7;

export class Robot {
  constructor(dir) {
    this.dir = dir;
    this.lines = [];
  }

  // Starts the process and waits for the URL it prints; `port` 0: any free one.
  // `root`: what the robot runs (default the game; "Inertial": it stands still); `args` go to
  // `activa sim` after the usual ones (e.g. --game). A restart keeps both.
  async start({ port = 0, token = TOKEN, root: runs = this.runs, args = this.args || [] } = {}) {
    this.runs = runs;
    this.args = args;
    writeFileSync(join(this.dir, 'token'), `${token}\n`);
    const bin = process.env.ACTIVA_BIN || join(root, 'build/activa');
    this.proc = spawn(bin, ['sim', '--seed', String(SEED), '--duration', '900', '--manager', `127.0.0.1:${port}`,
      '--manager-token-file', join(this.dir, 'token'), '--behaviors', join(this.dir, 'behaviors'),
      '--motions', join(this.dir, 'motions'), '--out', join(this.dir, 'out'), ...(runs ? ['--root', runs] : []), ...args],
    { cwd: root, stdio: ['ignore', 'pipe', 'pipe'] });
    this.exited = new Promise((r) => this.proc.on('exit', r));
    const url = await new Promise((resolveUrl, reject) => {
      let buf = '';
      const timer = setTimeout(() => reject(new Error(`no manager URL printed:\n${buf}`)), 30_000);
      const onData = (d) => {
        buf += d;
        const m = /manager: (http:\/\/\S+\/)\?token=(\S+)/.exec(buf);
        if (m) {
          clearTimeout(timer);
          resolveUrl(m[1]);
        }
      };
      this.proc.stdout.on('data', onData);
      this.proc.stderr.on('data', (d) => this.lines.push(String(d)));
      this.proc.on('exit', (code) => reject(new Error(`activa sim exited (${code}) before printing its URL:\n${buf}${this.lines.join('')}`)));
    });
    this.url = url;
    this.token = token;
    this.port = Number(new URL(url).port);
    return this;
  }

  async stop() {
    if (!this.proc || this.proc.exitCode !== null) return;
    this.proc.kill('SIGTERM');
    const t = setTimeout(() => this.proc.kill('SIGKILL'), 5000);
    await this.exited;
    clearTimeout(t);
  }

  pageUrl(hash = '', token = this.token) {
    return `${this.url}?token=${encodeURIComponent(token)}${hash ? `#${hash}` : ''}`;
  }

  async api(method, path, body) {
    const init = { method, headers: { Authorization: `Bearer ${this.token}` } };
    if (body !== undefined) {
      init.body = typeof body === 'string' ? body : JSON.stringify(body);
      init.headers['Content-Type'] = typeof body === 'string' ? 'text/yaml' : 'application/json';
    }
    const res = await fetch(`${this.url}api/v1${path}`, init);
    const type = res.headers.get('Content-Type') || '';
    const data = type.includes('json') ? await res.json() : await res.text();
    return { status: res.status, data };
  }

  async get(path) {
    const r = await this.api('GET', path);
    expect(r.status, `GET ${path}: ${JSON.stringify(r.data)}`).toBe(200);
    return r.data;
  }

  async component(name) {
    return this.get(`/components/${name}`);
  }

  async snapshot() {
    return this.get('/snapshot');
  }
}

// `robot`: started before the test, stopped after, on copies of behaviors/ and motions/ (tests
// write files); `robotRoot` and `robotArgs` (test.use) what it runs and how; `errors`: the
// page's console errors.
export const test = base.extend({
  robotRoot: [undefined, { option: true }],
  robotArgs: [[], { option: true }],
  robot: async ({ robotRoot, robotArgs }, use) => {
    const dir = mkdtempSync(join(tmpdir(), 'activa-web-'));
    cpSync(join(root, 'behaviors'), join(dir, 'behaviors'), { recursive: true });
    cpSync(join(root, 'motions'), join(dir, 'motions'), { recursive: true });
    const robot = new Robot(dir);
    await robot.start({ root: robotRoot, args: robotArgs });
    await use(robot);
    await robot.stop();
    rmSync(dir, { recursive: true, force: true });
  },
  errors: async ({ page }, use) => {
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(e.message));
    await use(errors);
  },
});

export { expect };

// Polls `f` (an async function) until `check` holds for its value; returns that value.
export async function until(f, check, { timeout = 20_000, what = 'condition' } = {}) {
  const end = Date.now() + timeout;
  let last;
  for (;;) {
    last = await f();
    if (check(last)) return last;
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}; last: ${JSON.stringify(last)?.slice(0, 400)}`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

// Waits until the page has handled `n` more live snapshots (its update counter), however long
// the robot takes to send them: a wait on the page's own progress, not on the clock.
export async function updates(page, n, timeout = 30_000) {
  const from = await page.evaluate(() => window.activaManager.updates);
  await page.waitForFunction((k) => window.activaManager.updates >= k, from + n, { timeout });
}

// Logged frames with their Manager: `activa perceive` on `frames` (YUYV files of `size`, e.g.
// '640x240') with the simulator's calibration, its token and calibration folder in `dir`.
// Resolves once it prints its URL; stop() ends it.
export async function startReplay(dir, size, frames) {
  writeFileSync(join(dir, 'token'), `${TOKEN}\n`);
  const bin = process.env.ACTIVA_BIN || join(root, 'build/activa');
  const proc = spawn(bin, ['perceive', '--calibration', join(root, 'primitives/vision/calibration/sim.yaml'), '--size', size,
    '--manager', '127.0.0.1:0', '--manager-token-file', join(dir, 'token'), '--fps', '10', '--calibration-dir', join(dir, 'cal'),
    ...frames], { cwd: root, stdio: ['ignore', 'pipe', 'pipe'] });
  const stop = () => proc.kill('SIGTERM');
  try {
    const url = await new Promise((resolveUrl, reject) => {
      let out = '';
      const timer = setTimeout(() => reject(new Error(`no manager URL:\n${out}`)), 20_000);
      proc.stdout.on('data', (d) => {
        out += d;
        const m = /manager: (http:\/\/\S+\/)\?token=/.exec(out);
        if (m) { clearTimeout(timer); resolveUrl(m[1]); }
      });
      proc.on('exit', (c) => reject(new Error(`activa perceive exited (${c}):\n${out}`)));
    });
    return { url, stop };
  } catch (e) {
    stop();
    throw e;
  }
}
