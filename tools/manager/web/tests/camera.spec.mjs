// The Camera page on the replay backend (`activa perceive --manager`) over the nao-2009 dev
// frames: a real colour calibration session from an empty calibration -- freeze, step through
// the frames, take them, click the ball, the carpet, the lines, the goal and (shift) the red
// arms and the wall -- saved, and the saved table scored by tools/eval_nao2009.sh against the
// shipped nao2009_lab.yaml. Skipped, saying why, where the dataset is absent.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test, expect } from '@playwright/test';
import { root, startReplay, TOKEN } from './robot.mjs';

const data = join(root, '../shared/datasets/nao-2009');
// The frames a person steps through (dev split only), in the replay's order.
const FRAMES = ['000', '007', '008', '010', '013', '015', '017', '019', '023', '026', '029', '033', '037', '042', '043'];
// The clicks, in the 640x240 frames' own pixels: [class, x, y, brush radius, grow]. The ball is
// clicked at its labelled centre (labels-dev.tsv) with region growing; carpet, goal posts and
// lines with a brush; red arms and the lab's wall as negatives (shift-click).
const CLICKS = {
  green: [['000', 180, 195], ['000', 500, 107], ['008', 140, 155], ['008', 575, 170], ['010', 150, 172], ['010', 565, 202],
    ['015', 150, 160], ['029', 350, 90], ['033', 460, 90], ['037', 390, 165]].map(([f, x, y]) => [f, x, y, 12, 0]),
  blue: [['008', 228, 97, 2], ['008', 468, 97, 2], ['010', 215, 110, 3], ['010', 455, 105, 3], ['015', 183, 105, 4],
    ['015', 423, 101, 4], ['008', 348, 64, 1]].map(([f, x, y, r]) => [f, x, y, r, 0]),
  white: [['000', 300, 235, 1, 0], ['000', 190, 150, 0, 0], ['000', 17, 178, 3, 0]],
  none: [['029', 100, 150, 12], ['029', 200, 150, 12], ['029', 300, 150, 12], ['033', 150, 150, 15], ['033', 250, 150, 15],
    ['033', 100, 135, 8], ['037', 50, 192, 18], ['042', 100, 15, 12], ['023', 50, 12, 10], ['008', 50, 20, 15],
    ['000', 290, 27, 15], ['015', 75, 60, 30], ['010', 450, 35, 20], ['029', 350, 10, 8]].map(([f, x, y, r]) => [f, x, y, r, 0]),
};
const SETTINGS = `classes:
  orange: {radius: 8, min_count: 1}
  green: {radius: 4, min_count: 3}
  white: {radius: 8, min_count: 1}
  blue: {radius: 8, min_count: 3}
  none: {radius: 4, min_count: 2}
detector:
  subsample: [2, 1]
`;

function ballClicks() {
  const rows = readFileSync(join(data, 'labels-dev.tsv'), 'utf8').trim().split('\n').slice(1).map((l) => l.split('\t'));
  return rows.filter((r) => r[0].startsWith('bh2009_') && r[1] === '1')
    .map((r) => [r[0].slice(-3), Math.floor(2 * Number(r[6])), Math.floor(Number(r[7])), 3, 20]);
}

// tools/eval_nao2009.sh on the dev split with a calibration: ball recall and false balls.
function score(calibration) {
  const r = spawnSync('bash', ['tools/eval_nao2009.sh', 'dev'], { cwd: root, env: { ...process.env, CALIBRATION: calibration }, encoding: 'utf8' });
  expect(r.status, r.stderr).toBe(0);
  const recall = /ball recall (\d+)\/(\d+)/.exec(r.stdout);
  const falseBalls = /ball on ball-free frames (\d+)\/(\d+)/.exec(r.stdout);
  return { found: Number(recall[1]), of: Number(recall[2]), falseBalls: Number(falseBalls[1]), free: Number(falseBalls[2]) };
}

test.skip(!existsSync(join(data, 'INDEX.tsv')), `no dataset at ${data} (it stays in the shared folder)`);

test('a calibration session on the replayed nao-2009 dev frames finds the ball as well as the shipped calibration', async ({ page }) => {
  const dir = mkdtempSync(join(tmpdir(), 'activa-camera-'));
  const { url, stop } = await startReplay(dir, '640x240', FRAMES.map((f) => join(data, `frames/bh2009_img${f}.yuyv`)));
  try {
    await page.goto(`${url}?token=${TOKEN}#camera`);
    await expect(page.locator('[data-role=live]')).toHaveAttribute('data-seq', /\d+/);
    await expect(page.locator('[data-role=seen]')).toContainText('sky-blue goal');
    await page.locator('[data-role=settings]').evaluate((t) => { t.closest('details').open = true; });
    await page.locator('[data-role=settings]').fill(SETTINGS);
    await page.locator('[data-role=use-settings]').click();
    await expect(page.locator('[data-role=calibration-result]')).toHaveText('options in use');

    // Freeze, then step: one logged frame a step; take each (seq 1 is the first file).
    await page.locator('[data-role=freeze]').click();
    await expect(page.locator('[data-role=freeze]')).toHaveAttribute('data-frozen', '1');
    // The frame a take adds is named by its seq, and seq k is file (k - 1) mod FRAMES.length.
    const names = {};
    const live = page.locator('[data-role=live]');
    const current = page.locator('[data-role=frame][data-current="1"]');
    let last = '';
    while (Object.keys(names).length < FRAMES.length) {
      const before = await live.getAttribute('data-seq');
      await page.locator('[data-role=step]').click();
      await expect(live).not.toHaveAttribute('data-seq', before);
      await page.locator('[data-role=take]').click();
      await expect(current).not.toHaveAttribute('data-name', last);
      last = await current.getAttribute('data-name');
      const file = FRAMES[(Number(last.split('-')[1]) - 1) % FRAMES.length];
      names[file] ??= last;
    }

    // The clicks, frame by frame, on the upper half of the preview (the image itself).
    const clicks = [...ballClicks().map((c) => ['orange', ...c]), ...Object.entries(CLICKS).flatMap(([k, cs]) => cs.map((c) => [k, ...c]))];
    const preview = page.locator('[data-role=preview]');
    let strokes = 0;
    for (const f of FRAMES) {
      const mine = clicks.filter((c) => c[1] === f);
      if (!mine.length) continue;
      await page.locator(`[data-role=frame][data-name="${names[f]}"]`).click();
      await expect(preview).toHaveAttribute('data-frame', names[f]);
      for (const [cls, , x, y, radius, grow] of mine) {
        // A negative is a shift-click whatever class is picked.
        await page.locator('[data-role=class]').selectOption(cls === 'none' ? 'orange' : cls);
        await page.locator('[data-role=radius]').fill(String(radius));
        await page.locator('[data-role=grow]').fill(String(grow));
        const box = await preview.boundingBox();
        const size = await preview.evaluate((img) => [img.naturalWidth, img.naturalHeight]);
        const sx = box.width / size[0], sy = box.height / size[1];
        const half = size[1] / 2;
        // A quarter into the pixel: the browser rounds a click to whole CSS pixels.
        await preview.click({ position: { x: ((x + 0.25) * size[0] / 640) * sx, y: ((y + 0.25) * half / 240) * sy },
          modifiers: cls === 'none' ? ['Shift'] : [] });
        strokes += 1;
        await expect(preview).toHaveAttribute('data-strokes', String(strokes));
      }
    }
    // Undo and redo the last stroke: the same session afterwards.
    await page.locator('[data-role=undo]').click();
    await expect(page.locator('[data-role=calibration-status]')).toHaveAttribute('data-strokes', String(strokes - 1));
    await page.locator('[data-role=redo]').click();
    await expect(page.locator('[data-role=calibration-status]')).toHaveAttribute('data-strokes', String(strokes));

    await page.locator('[data-role=save-name]').fill('session');
    await page.locator('[data-role=save]').click();
    const result = page.locator('[data-role=calibration-result]');
    await expect(result).toHaveAttribute('data-kind', 'saved');
    const saved = await result.getAttribute('data-calibration');

    const ms = (await page.evaluate(() => window.activaManager.previewMs)).slice().sort((a, b) => a - b);
    const median = ms[Math.floor(ms.length / 2)];
    const session = score(saved);
    const shipped = score(join(root, 'primitives/vision/calibration/nao2009_lab.yaml'));
    console.log(`camera page: ${strokes} strokes; preview after a stroke: median ${median.toFixed(1)} ms, max ${ms[ms.length - 1].toFixed(1)} ms`);
    console.log(`dev split: session table ball recall ${session.found}/${session.of}, false balls ${session.falseBalls}/${session.free}; ` +
      `nao2009_lab.yaml ${shipped.found}/${shipped.of}, ${shipped.falseBalls}/${shipped.free}`);
    expect(median).toBeLessThan(1000);  // generous: the figure is printed, not asserted tightly
    expect(session.found).toBeGreaterThanOrEqual(shipped.found);
    expect(session.falseBalls).toBeLessThanOrEqual(shipped.falseBalls);

    await page.locator('[data-role=apply]').click();
    await page.locator('[data-role=freeze]').click();  // runs again
    await expect(page.locator('[data-role=calibration-status]')).toContainText('applied 1/1');
    await expect(page.locator('[data-role=seen]')).toContainText('ball: at');  // the running Perception, with the new table
  } finally {
    stop();
    if (!process.env.ACTIVA_KEEP) rmSync(dir, { recursive: true, force: true });
  }
});
