// The Manager's pages in Debian's chromium against a real `activa sim` (issue 13): every check
// goes through the page and is confirmed against the API.
import { test, expect, until, updates } from './robot.mjs';

const card = (page, name) => page.locator(`article.card[data-component="${name}"]`);
const machine = (page, name) => page.locator(`article.machine[data-machine="${name}"]`);

async function openPage(page, robot, hash = '') {
  await page.goto(robot.pageUrl(hash));
  await expect(page.locator('#badge')).toHaveText('connected');
}

test('loads with no console errors and shows every component', async ({ page, robot, errors }, info) => {
  await openPage(page, robot);
  const { components } = await robot.get('/components');
  expect(components.length).toBeGreaterThanOrEqual(13);
  for (const c of components) await expect(card(page, c.name)).toBeVisible();
  await expect(page.locator('article.card')).toHaveCount(components.length);
  // The activation tree shows who holds the player and its refcount.
  await expect(page.locator('.tree li[data-tree="Player"] > .refcount').first()).toHaveText('×1');
  await updates(page, 10);  // a few live updates: values, statistics and CPU histories drawn
  await page.screenshot({ path: info.outputPath('components.png'), fullPage: true });
  expect(errors).toEqual([]);
});

test('Turn: the checkbox activates it, a slider modulates it, 5 Hz sets its rate', async ({ page, robot, errors }) => {
  await openPage(page, robot);
  const turn = card(page, 'Turn');
  expect((await robot.component('Turn')).active).toBe(false);

  await turn.locator('input[data-role=active]').check();
  const held = await until(() => robot.component('Turn'), (c) => c.active && c.manager_holds, { what: 'Turn active' });
  expect(held.holders).toContain('Manager');
  await expect(turn).toHaveClass(/\bon\b/);

  const slider = turn.locator('input[type=range][data-input=speed]');
  await slider.fill('0.5');
  const modulated = await until(() => robot.component('Turn'), (c) => c.inputs[0].overridden && c.inputs[0].value === 0.5, { what: 'Turn.speed 0.5' });
  expect(modulated.inputs[0].written_by).toBe('Manager');
  await expect(turn.locator('tr.overridden')).toHaveCount(1);

  const rate = turn.locator('input[data-role=rate]');
  await rate.fill('5');
  await rate.press('Enter');
  const slowed = await until(() => robot.component('Turn'), (c) => c.rate.manager_hz === 5 && c.stats.runs >= 15, { what: 'Turn at 5 Hz', timeout: 30_000 });
  expect(slowed.rate.set_hz).toBe(5);
  // The effective rate over 3 s at 5 Hz alone: reset the statistics (the runs at 10 Hz before
  // go), then wait for 16 runs after the reset.
  await page.locator('button', { hasText: 'Reset statistics' }).click();
  await until(() => robot.component('Turn'), (c) => c.stats.runs < slowed.stats.runs, { what: 'statistics reset' });
  const c = await until(() => robot.component('Turn'), (t) => t.stats.runs >= 16, { what: '16 runs at 5 Hz', timeout: 30_000 });
  await updates(page, 2);  // the page has shown a snapshot at least that new
  expect(c.rate.effective_hz).toBeGreaterThan(4.5);
  expect(c.rate.effective_hz).toBeLessThan(5.5);
  const shown = Number(await turn.locator('[data-role=effective-rate]').textContent());
  expect(Math.abs(shown - 5)).toBeLessThan(0.5);
  expect(errors).toEqual([]);
});

test('Behaviours: the Player\'s current state is lit and follows the game', async ({ page, robot, errors }, info) => {
  await openPage(page, robot, 'behaviours');
  const player = machine(page, 'Player');
  await expect(player.locator('g.state.current')).toHaveCount(1);
  const first = await player.locator('g.state.current').getAttribute('data-state');
  expect((await robot.component('Player')).machine.state).toBe(first);
  await expect(player.locator('[data-role=current-state]')).toHaveText(first);
  // The simulation goes on: the lit state changes, and agrees with the API.
  await expect(player.locator('g.state.current')).not.toHaveAttribute('data-state', first, { timeout: 30_000 });
  const now = await player.locator('g.state.current').getAttribute('data-state');
  const api = (await robot.component('Player')).machine;
  expect([now, ...api.transitions.map((t) => t.to)]).toContain(api.state);
  await expect(page.locator('[data-role=transitions] li').first()).toBeVisible();
  await page.screenshot({ path: info.outputPath('behaviours.png'), fullPage: true });
  expect(errors).toEqual([]);
});

test('Behaviours: force a transition; a breakpoint pauses, step runs one cycle, closing the page releases it', async ({ browser, robot }) => {
  const context = await browser.newContext();
  const page = await context.newPage();
  await openPage(page, robot, 'behaviours');
  const search = machine(page, 'SearchBall');
  // SearchBall held by the Manager too, so that it stays active whatever the Player does.
  await robot.api('POST', '/components/SearchBall/activate');
  await until(() => robot.component('SearchBall'), (c) => c.active, { what: 'SearchBall active' });
  await until(() => robot.component('SearchBall'), (c) => c.machine.state === 'HeadSearch' || c.machine.state === 'BodySearch', { what: 'a SearchBall state' });

  // Force: click the transition out of the current state.
  const from = (await robot.component('SearchBall')).machine.state;
  const to = from === 'HeadSearch' ? 'BodySearch' : 'HeadSearch';
  if (from === 'HeadSearch') {
    await expect(search.locator('g.state.current')).toHaveAttribute('data-state', 'HeadSearch');
    await search.locator(`g.edge[data-from="HeadSearch"][data-to="BodySearch"]`).click();
    await until(() => robot.component('SearchBall'), (c) => c.machine.state === 'BodySearch', { what: 'forced to BodySearch' });
  } else {
    // BodySearch has no way out but a forced one (through the API): the graph has no edge back.
    await robot.api('POST', '/components/SearchBall/force', { to: 'HeadSearch' });
    await until(() => robot.component('SearchBall'), (c) => c.machine.state === 'HeadSearch', { what: 'forced to HeadSearch' });
  }
  await expect(search.locator('g.state.current')).toHaveAttribute('data-state', to);

  // Breakpoint on entering HeadSearch (click the state), then force the machine into it.
  await robot.api('POST', '/components/SearchBall/force', { to: 'BodySearch' });
  await until(() => robot.component('SearchBall'), (c) => c.machine.state === 'BodySearch', { what: 'in BodySearch' });
  await search.locator('g.state[data-state="HeadSearch"]').click();
  await until(() => robot.snapshot(), (s) => s.debug.breakpoints.some((b) => b.component === 'SearchBall' && b.state === 'HeadSearch'), { what: 'breakpoint set' });
  await expect(search.locator('g.state[data-state="HeadSearch"]')).toHaveClass(/breakpoint/);
  await robot.api('POST', '/components/SearchBall/force', { to: 'HeadSearch' });
  const hit = await until(() => robot.snapshot(), (s) => s.debug.paused, { what: 'paused at the breakpoint' });
  expect(hit.debug.hit).toMatchObject({ component: 'SearchBall', state: 'HeadSearch' });
  await expect(page.locator('[data-role=debug]')).toHaveClass(/paused/);
  const c0 = hit.cycle;
  await updates(page, 5);  // half a second of the page's live stream
  expect((await robot.snapshot()).cycle).toBe(c0);  // the engine stays where it stopped

  await page.locator('button[data-role=step]').click();
  const stepped = await until(() => robot.snapshot(), (s) => s.cycle > c0, { what: 'one step' });
  await updates(page, 3);
  expect((await robot.snapshot()).cycle).toBe(c0 + 1);
  expect(stepped.debug.paused).toBe(true);

  // The page goes away: 5 s after it was last heard from (its stream's last snapshot), the robot
  // releases the breakpoint and plays on; not before (the test's own reads are no heartbeat).
  const closed = Date.now();
  await context.close();
  const released = await until(() => robot.snapshot(), (s) => !s.debug.paused && s.debug.breakpoints.length === 0, { timeout: 15_000, what: 'released' });
  expect(Date.now() - closed).toBeGreaterThan(4000);
  const told = (await robot.get('/events?since=0')).events.filter((e) => e.type === 'breakpoints_released');
  expect(told.length).toBe(1);
  await until(() => robot.snapshot(), (s) => s.cycle > released.cycle + 5, { what: 'playing again' });
});

test('Editor: an applied guard threshold changes the running behaviour; a broken edit is shown at its line and the old one keeps playing', async ({ page, robot, errors }, info) => {
  await openPage(page, robot, 'editor');
  await page.locator('select[data-role=file]').selectOption('search_ball.yaml');
  const editor = page.locator('.cm-content');
  const original = "state_time >= (params.first == 'far' and 2 or 3) * params.sweep_s";  // three sweeps (two when far)
  await expect(editor).toContainText(original);
  const text = (await robot.get('/behaviors/search_ball.yaml'));
  const lines = text.split('\n');
  const guardLine = lines.findIndex((l) => l.includes(original)) + 1;
  const gen0 = (await robot.get('/behaviors')).generation;

  // Edit the threshold in the editor (3 sweeps -> 0.2 of one) and apply.
  await replaceInEditor(page, original, 'state_time >= 0.2 * params.sweep_s');
  await page.locator('button[data-role=apply]').click();
  await expect(page.locator('[data-role=editor-status]')).toContainText('applied');
  await until(() => robot.get('/behaviors'), (b) => b.generation > gen0, { what: 'reloaded' });
  const structure = (await robot.component('SearchBall')).machine.structure;
  expect(structure.states.find((s) => s.name === 'HeadSearch').transitions[0].when).toBe('state_time >= 0.2 * params.sweep_s');
  // The running behaviour: HeadSearch now gives way after 0.6 s of simulated time.
  await robot.api('POST', '/components/SearchBall/activate');
  await until(() => robot.component('SearchBall'), (c) => c.active, { what: 'SearchBall active' });
  // Forced into HeadSearch (the new guard may already have sent it on): the first entry after
  // the force, and the first way out after that entry.
  const forcedAt = (await robot.snapshot()).sim_time;
  await robot.api('POST', '/components/SearchBall/force', { to: 'HeadSearch' });
  const entry = (c) => c.machine.transitions.find((x) => x.to === 'HeadSearch' && x.t >= forcedAt);
  const exit = (c, e) => e && c.machine.transitions.find((x) => x.from === 'HeadSearch' && x.to === 'BodySearch' && x.t > e.t);
  const left = await until(() => robot.component('SearchBall'), (c) => exit(c, entry(c)), { what: 'HeadSearch -> BodySearch after the force', timeout: 20_000 });
  const held = exit(left, entry(left)).t - entry(left).t;
  expect(held).toBeGreaterThan(0.5);
  expect(held).toBeLessThan(1.0);  // 0.6 s now; 9 s before the edit

  // A broken edit: a Lua syntax error in the same guard. The robot's checker marks it as it is
  // typed (a check that saves nothing), then Apply is refused.
  await replaceInEditor(page, 'state_time >= 0.2 * params.sweep_s', 'state_time >= 0.2 * params.sweep_s +');
  await expect(page.locator('[data-role=editor-status]')).toContainText('edited, not applied');
  await expect(page.locator(`[data-role=diagnostics] li.error[data-line="${guardLine}"]`).first()).toBeVisible();
  await page.locator('button[data-role=apply]').click();
  await expect(page.locator('[data-role=editor-status]')).toContainText('rejected');
  const diag = page.locator(`[data-role=diagnostics] li.error[data-line="${guardLine}"]`);
  await expect(diag.first()).toContainText(`search_ball.yaml:${guardLine}:`);
  // Marked in the editor at that line.
  const marked = page.locator('.cm-gutter-lint .cm-gutterElement').filter({ has: page.locator('.cm-lint-marker-error') });
  await expect(marked.first()).toBeVisible();
  const markerLine = await lineOfGutterMarker(page);
  expect(markerLine).toBe(guardLine);
  await page.screenshot({ path: info.outputPath('editor.png') });
  // The robot kept the applied version, on disk and running.
  expect(await robot.get('/behaviors/search_ball.yaml')).toContain('state_time >= 0.2 * params.sweep_s"');
  const still = (await robot.component('SearchBall')).machine.structure;
  expect(still.states.find((s) => s.name === 'HeadSearch').transitions[0].when).toBe('state_time >= 0.2 * params.sweep_s');
  const s0 = await robot.snapshot();
  await until(() => robot.snapshot(), (s) => s.cycle > s0.cycle + 10, { what: 'still playing' });

  // Completion from the schema: a top-level key typed at the start of a new line.
  await page.evaluate(() => {
    const view = window.activaManager.pages.editor.view;
    view.dispatch({ changes: { from: 0, insert: '\n' }, selection: { anchor: 0 } });
    view.focus();
  });
  await page.keyboard.type('rat');
  await expect(page.locator('.cm-tooltip-autocomplete li', { hasText: 'rate_hz' })).toBeVisible();

  // Revert: the robot goes back one version (the file before the applied edit), and runs it.
  await page.keyboard.press('Escape');
  await page.locator('button[data-role=revert]').click();
  await expect(page.locator('[data-role=editor-status]')).toContainText('reverted');
  await expect(editor).toContainText(original);
  expect(await robot.get('/behaviors/search_ball.yaml')).toBe(text);
  await until(() => robot.component('SearchBall'), (c) => c.machine.structure.states.find((x) => x.name === 'HeadSearch').transitions[0].when === original, { what: 'the reverted version running' });
  expect(errors.filter((e) => !/status of 422/.test(e))).toEqual([]);
});

test('Field: the robot and the ball as they are; click places the ball; pause and step', async ({ page, robot, errors }, info) => {
  await openPage(page, robot, 'field');
  const field = page.locator('svg[data-role=field]');
  await expect(field.locator('[data-role=robot]')).toBeVisible();
  // Click the field at a point: the ball goes there.
  const box = await field.boundingBox();
  const truth = await robot.get('/sim');
  const f = truth.field;
  const W = f.length + 2 * f.border, H = f.width + 2 * f.border;
  const x = 1.0, y = -1.0;  // metres
  await field.click({ position: { x: ((x + W / 2) / W) * box.width, y: ((H / 2 - y) / H) * box.height } });
  const placed = await until(() => robot.get('/sim'), (t) => Math.hypot(t.ball.x - x, t.ball.y - y) < 0.15, { what: 'ball placed' });
  expect(placed.ball.out).toBe(false);
  await page.locator('button[data-role=pause]').click();
  await until(() => robot.get('/sim'), (t) => t.paused, { what: 'paused' });
  const t0 = (await robot.get('/sim')).sim_time;
  await page.locator('button[data-role=step]').click();
  await until(() => robot.get('/sim'), (t) => t.sim_time > t0, { what: 'a step' });
  await expect(page.locator('button[data-role=pause]')).toHaveText('Resume');
  // Drag the robot (paused, so that it stays where it is put): it goes where it is dropped.
  const at = (p) => ({ x: box.x + ((p.x + W / 2) / W) * box.width, y: box.y + ((H / 2 - p.y) / H) * box.height });
  const from = at((await robot.get('/sim')).robot), to = at({ x: -1.5, y: 0.5 });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 8 });
  await page.mouse.up();
  const moved = await until(() => robot.get('/sim'), (t) => Math.hypot(t.robot.x + 1.5, t.robot.y - 0.5) < 0.1, { what: 'robot placed' });
  expect(Math.hypot(moved.ball.x - x, moved.ball.y - y)).toBeLessThan(0.15);  // the drop put no ball there
  await page.screenshot({ path: info.outputPath('field.png') });
  await page.locator('button[data-role=pause]').click();
  await until(() => robot.get('/sim'), (t) => !t.paused, { what: 'resumed' });
  expect(errors).toEqual([]);
});

test('a wrong token is refused with a clear message; the page reconnects after a restart', async ({ page, robot }, info) => {
  await page.goto(robot.pageUrl('', 'not-the-token-at-all'));
  await expect(page.locator('#badge')).toHaveText('token refused');
  await expect(page.locator('#notice')).toContainText('refused this page\'s token');
  await page.screenshot({ path: info.outputPath('refused.png') });

  // The right token, then the process restarts on the same port: the page comes back by itself.
  await page.goto(robot.pageUrl());
  await expect(page.locator('#badge')).toHaveText('connected');
  const port = robot.port;
  await robot.stop();
  await expect(page.locator('#badge')).toHaveText('reconnecting…');
  await robot.start({ port });
  expect(robot.port).toBe(port);
  await expect(page.locator('#badge')).toHaveText('connected', { timeout: 20_000 });
  await expect(card(page, 'Turn')).toBeVisible();
});

test('speed: scripting per 10 Hz update and the first load', async ({ page, robot, errors }) => {
  await openPage(page, robot);
  await updates(page, 70);  // 7 s of 10 Hz updates; the first 10 (the page settling) are left out
  const m = await page.evaluate(() => {
    const d = performance.getEntriesByName('activa-update').map((e) => e.duration).slice(10).sort((a, b) => a - b);
    // What the first load fetched (the live stream is no page file): bytes on the wire.
    const files = [performance.getEntriesByType('navigation')[0], ...performance.getEntriesByType('resource')]
      .filter((e) => !e.name.includes('/api/'))
      .map((e) => ({ name: new URL(e.name).pathname, bytes: e.transferSize || 0, body: e.encodedBodySize || 0 }));
    const bytes = files.reduce((n, f) => n + Math.max(f.bytes, f.body), 0);
    const mean = d.reduce((a, b) => a + b, 0) / d.length;
    return { n: d.length, mean, median: d[Math.floor(d.length / 2)], p95: d[Math.floor(d.length * 0.95)], max: d[d.length - 1], bytes, files,
      components: document.querySelectorAll('article.card').length };
  });
  console.log(`manager web: ${m.components} components, scripting per update over ${m.n} updates: mean ${m.mean.toFixed(2)} ms, median ${m.median.toFixed(2)} ms, p95 ${m.p95.toFixed(2)} ms, max ${m.max.toFixed(2)} ms; first load ${(m.bytes / 1024).toFixed(1)} KiB (${m.files.map((f) => `${f.name} ${f.bytes}`).join(', ')})`);
  expect(m.n).toBeGreaterThan(30);
  expect(m.bytes).toBeLessThanOrEqual(500 * 1024);
  expect(errors).toEqual([]);
});

// Replaces text in the CodeMirror editor as a person would: select it and type.
async function replaceInEditor(page, from, to) {
  const done = await page.evaluate(([a, b]) => {
    const view = document.querySelector('.cm-editor')?.cmView?.view ?? window.activaManager.pages.editor.view;
    const at = view.state.doc.toString().indexOf(a);
    if (at < 0) return false;
    view.dispatch({ selection: { anchor: at, head: at + a.length } });
    view.focus();
    return true;
  }, [from, to]);
  expect(done).toBe(true);
  await page.keyboard.insertText(to);
}

// The 1-based line of the first error marker in the lint gutter.
async function lineOfGutterMarker(page) {
  return page.evaluate(() => {
    const view = window.activaManager.pages.editor.view;
    const m = document.querySelector('.cm-gutter-lint .cm-lint-marker-error');
    const el = m.closest('.cm-gutterElement');
    const r = el.getBoundingClientRect();
    const block = view.lineBlockAtHeight(r.top + r.height / 2 - view.documentTop);
    return view.state.doc.lineAt(block.from).number;
  });
}
