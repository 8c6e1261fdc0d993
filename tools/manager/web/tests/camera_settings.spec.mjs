// Camera settings on the Camera page (paper Fig. 27): in the simulator, a lower exposure set with
// its slider darkens the live image the page shows (measured in the page, on the image itself);
// on a replay the controls are disabled and the page says why.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test, expect, until, startReplay, TOKEN } from './robot.mjs';

test.use({ robotRoot: 'Inertial' });

// The mean luminance of the live <img> as drawn (BT.601 from its RGB).
function liveLuminance(page) {
  return page.locator('[data-role=live]').evaluate((img) => {
    const c = document.createElement('canvas');
    c.width = img.naturalWidth;
    c.height = img.naturalHeight;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let sum = 0;
    for (let i = 0; i < d.length; i += 4) sum += 0.299 * d[i] + 0.587 * d[i + 1] + 0.114 * d[i + 2];
    return sum / (d.length / 4);
  });
}

test('in the simulator, a lower exposure darkens the live image', async ({ page, robot, errors }) => {
  // The camera Perception has selected delivers; show that one, with no overlay.
  const { cameras } = await until(() => robot.get('/cameras'), (c) => c.cameras.some((x) => x.seq > 0), { what: 'a frame' });
  const cam = cameras.find((x) => x.seq > 0).camera;
  await page.goto(robot.pageUrl('camera'));
  await page.locator('[data-role=camera]').selectOption(cam);
  for (const k of ['classes', 'blobs', 'horizon', 'detections']) await page.locator(`[data-role=overlay-${k}]`).uncheck();
  const live = page.locator('[data-role=live]');
  await expect(live).toHaveAttribute('data-seq', /\d+/);
  const panel = page.locator('[data-role=camera-settings]').locator('..');
  await expect(panel).toHaveAttribute('data-supported', '1');
  const exposure = page.locator('[data-role=camera-setting-exposure]');
  await expect(exposure).toBeEnabled();
  await expect(exposure).toHaveValue('100');
  const before = await liveLuminance(page);

  await exposure.fill('40');
  await expect(panel).toHaveAttribute('data-changes', '1');
  const set = await robot.get('/camera/settings');
  expect(set.cameras[cam].exposure).toBe(40);
  // The image follows: frames rendered after the change are about 0.4 as bright.
  const after = await until(() => liveLuminance(page), (y) => y < 0.6 * before, { what: `the ${cam} image darker than ${before}` });
  console.log(`camera settings: ${cam} camera mean luminance ${before.toFixed(1)} at exposure 100, ${after.toFixed(1)} at 40`);
  expect(after).toBeGreaterThan(0.2 * before);

  await page.locator('[data-role=camera-setting-auto_exposure]').check();
  await expect(panel).toHaveAttribute('data-changes', '2');
  await page.locator('[data-role=camera-settings-save]').click();
  await expect(page.locator('[data-role=camera-settings-result]')).toContainText('saved');
  // The page asks for the top camera first; while the robot's camera is the bottom one, that
  // request answers 503 (no frame yet), which the browser logs as a failed resource.
  expect(errors.filter((e) => !e.includes('status of 503'))).toEqual([]);
});

test('on a replay the settings are disabled: its frames are fixed', async ({ page }) => {
  const dir = mkdtempSync(join(tmpdir(), 'activa-camset-'));
  // One grey-green 64x48 YUYV frame, looped.
  const frame = Buffer.alloc(64 * 48 * 2);
  for (let i = 0; i < frame.length; i += 4) frame.set([100, 110, 100, 120], i);
  writeFileSync(join(dir, 'f.yuyv'), frame);
  const { url, stop } = await startReplay(dir, '64x48', [join(dir, 'f.yuyv')]);
  try {
    await page.goto(`${url}?token=${TOKEN}#camera`);
    const panel = page.locator('[data-role=camera-settings]').locator('..');
    await expect(panel).toHaveAttribute('data-supported', '0');
    await expect(page.locator('[data-role=camera-settings-reason]')).toContainText('not supported: replay frames are fixed');
    await expect(page.locator('[data-role=camera-setting-exposure]')).toBeDisabled();
    await expect(page.locator('[data-role=camera-setting-auto_white_balance]')).toBeDisabled();
    await expect(page.locator('[data-role=camera-settings-save]')).toBeDisabled();
  } finally {
    stop();
    rmSync(dir, { recursive: true, force: true });
  }
});

// Paper 6.2: the light changed, so calibrate again. In the simulator, the ball in front of the
// robot is lost when the exposure drops; one click on it in the page (grown over the ball) and
// Apply give Perception a table that finds it again.
test('under a lower exposure the old table loses the ball; a click on it and Apply find it again', async ({ page, robot }) => {
  await robot.api('POST', '/sim/robot', { x: 0, y: 0, theta: 0 });
  await robot.api('POST', '/sim/ball', { x: 0.45, y: 0.05 });
  await robot.api('POST', '/components/Perception/activate');
  const perception = async () => (await robot.snapshot()).components.find((c) => c.name === 'Perception');
  const value = (p, name) => p.outputs.find((o) => o.name === name).value;
  const out = (p, name) => Number(value(p, name));
  const seen = await until(perception, (p) => out(p, 'ball_visible') === 1, { what: 'the ball seen at the start' });
  const camera = value(seen, 'active_camera');
  const cam = typeof camera === 'string' ? camera : ['bottom', 'top'][camera];
  const [bx, by] = [out(seen, 'ball_x'), out(seen, 'ball_y')];

  await page.goto(robot.pageUrl('camera'));
  await page.locator('[data-role=camera]').selectOption(cam);
  await page.locator('[data-role=camera-setting-exposure]').fill('35');
  await until(perception, (p) => out(p, 'ball_visible') === 0, { what: 'the ball lost at exposure 35' });

  // The frame as it is now: one click on the ball's centre, grown over the ball, and the carpet
  // below and beside it brushed in (Perception wants a ball on carpet).
  await page.locator('[data-role=take]').click();
  const preview = page.locator('[data-role=preview]');
  await expect(preview).toHaveAttribute('data-frame', /.+/);
  const box = await preview.boundingBox();
  const [w, h] = await preview.evaluate((img) => [img.naturalWidth, img.naturalHeight]);
  const status = page.locator('[data-role=calibration-status]');
  let strokes = 0;
  const stroke = async (cls, radius, grow, fx, fy) => {  // fx, fy: 0..1 of the frame (its upper half)
    await page.locator('[data-role=class]').selectOption(cls);
    await page.locator('[data-role=radius]').fill(String(radius));
    await page.locator('[data-role=grow]').fill(String(grow));
    await preview.click({ position: { x: fx * box.width, y: fy * box.height / 2 } });
    await expect(status).toHaveAttribute('data-strokes', String(++strokes));
  };
  await stroke('orange', 2, 16, (bx + 1) / 2, (by + 1) / 2);
  expect(Number(await status.getAttribute('data-pixels'))).toBeGreaterThan(20);
  for (const [fx, fy] of [[0.1, 0.92], [0.9, 0.92], [0.1, 0.12], [0.9, 0.12], [0.5, 0.08]]) await stroke('green', 20, 0, fx, fy);
  await page.locator('[data-role=apply]').click();
  await expect(page.locator('[data-role=calibration-result]')).toContainText('offered to Perception');
  await until(perception, (p) => out(p, 'ball_visible') === 1, { what: 'the ball found again with the new table' });
});
