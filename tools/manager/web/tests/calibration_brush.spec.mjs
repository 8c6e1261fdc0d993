// The calibration brush on the Camera page, as a person uses it: a click takes the disc under
// the pointer; a drag paints along the pointer's path, as one stroke that one Undo takes back.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test, expect } from '@playwright/test';
import { startReplay, TOKEN } from './robot.mjs';

test('a drag on the frame paints one stroke along its path; a click takes one disc', async ({ page }) => {
  const dir = mkdtempSync(join(tmpdir(), 'activa-brush-'));
  // One carpet-green 160x120 YUYV frame, looped.
  const frame = Buffer.alloc(160 * 120 * 2);
  for (let i = 0; i < frame.length; i += 4) frame.set([100, 110, 100, 120], i);
  writeFileSync(join(dir, 'f.yuyv'), frame);
  const { url, stop } = await startReplay(dir, '160x120', [join(dir, 'f.yuyv')]);
  try {
    await page.goto(`${url}?token=${TOKEN}#camera`);
    await expect(page.locator('[data-role=live]')).toHaveAttribute('data-seq', /\d+/);
    await page.locator('[data-role=take]').click();
    const preview = page.locator('[data-role=preview]');
    await expect(preview).toHaveAttribute('data-frame', /.+/);
    await page.locator('[data-role=class]').selectOption('green');
    await page.locator('[data-role=radius]').fill('3');
    const status = page.locator('[data-role=calibration-status]');
    const box = await preview.boundingBox();
    const [w, h] = await preview.evaluate((img) => [img.naturalWidth, img.naturalHeight]);
    // A point of the upper half (the frame itself), in frame pixels.
    const at = (x, y) => ({ x: box.x + (x + 0.5) * box.width / w, y: box.y + (y + 0.5) * (box.height / 2) / (h / 2) });

    await preview.click({ position: { x: at(40, 60).x - box.x, y: at(40, 60).y - box.y } });
    await expect(status).toHaveAttribute('data-strokes', '1');
    const disc = Number(await status.getAttribute('data-pixels'));
    expect(disc).toBe(29);  // the lattice points within 3 px of the centre
    await page.locator('[data-role=undo]').click();
    await expect(status).toHaveAttribute('data-strokes', '0');

    const from = at(40, 60), to = at(120, 60);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(to.x, to.y, { steps: 12 });
    await page.mouse.up();
    await expect(status).toHaveAttribute('data-strokes', '1');
    const swept = Number(await status.getAttribute('data-pixels'));
    // A band 7 rows high from x 40 to 120, give or take the rounding of the ends.
    expect(swept).toBeGreaterThan(7 * 80);
    expect(swept).toBeLessThan(7 * 80 + 2 * disc);
    await page.locator('[data-role=undo]').click();
    await expect(status).toHaveAttribute('data-strokes', '0');
    await expect(status).toHaveAttribute('data-pixels', '0');
  } finally {
    stop();
    rmSync(dir, { recursive: true, force: true });
  }
});
