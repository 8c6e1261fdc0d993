// The Movement page (issue 15, paper 6.3) in Debian's chromium against a real `activa sim` whose
// robot stands still (its root only reads the inertial sensor): a three-step kick built from the
// stand pose, a value outside a joint's limit refused with the reason, mirrored, saved (the diff
// against the robot's file before an overwrite), played through FixMove in the simulator with
// the ball before the foot, and the result read back -- each confirmed against the API.
import { test, expect, until } from './robot.mjs';

test.use({ robotRoot: 'Inertial' });

const joint = (page, name) => page.locator(`.joint-row[data-joint=${name}] input.angle`);

async function setJoint(page, name, value) {
  await joint(page, name).fill(String(value));
  await joint(page, name).press('Enter');
}

async function setDuration(page, step, seconds) {
  const d = page.locator(`tr[data-step="${step}"] input.duration`);
  await d.fill(String(seconds));
  await d.press('Enter');
}

test('Movement: build a three-step kick, refuse a value outside a limit, mirror, save, play it in the simulator', async ({ page, robot, errors }, info) => {
  // Four metres of field ahead of the robot: the ball stays in.
  expect((await robot.api('POST', '/sim/robot', { x: -1.5, y: 0, theta: 0 })).status).toBe(202);
  await page.goto(robot.pageUrl('movement'));
  await expect(page.locator('#badge')).toHaveText('connected');
  await expect(page.locator('[data-role=movement-file] option')).toHaveCount(13);  // "(new)" and the twelve files
  const first = await robot.get('/movements/getup_back');  // the first file, open at the start
  await expect(page.locator('[data-role=steps] tbody tr')).toHaveCount(first.movement.steps.length);

  // From the stand pose: swing back (0.5 s), kick (0.17 s), back to the stand pose (0.6 s).
  await page.locator('[data-role=new]').click();
  await page.locator('[data-role=movement-name]').fill('my_kick_right');
  await page.locator('[data-role=movement-name]').press('Enter');
  await expect(joint(page, 'RKneePitch')).toHaveValue('50');  // the stand pose
  await setJoint(page, 'RHipPitch', 15);
  await setJoint(page, 'RKneePitch', 60);
  await setJoint(page, 'RAnklePitch', -60);
  await page.locator('[data-role=step-add]').click();
  await setDuration(page, 1, 0.17);
  await setJoint(page, 'RHipPitch', -50);
  await setJoint(page, 'RKneePitch', 20);
  await setJoint(page, 'RAnklePitch', 10);
  await page.locator('[data-role=step-add]').click();
  await setDuration(page, 2, 0.6);
  await setJoint(page, 'RHipPitch', -25);
  await setJoint(page, 'RKneePitch', 50);
  await setJoint(page, 'RAnklePitch', -25);
  await expect(page.locator('[data-role=steps] tbody tr')).toHaveCount(3);
  await expect(page.locator('tr[data-step="1"] td.sets')).toHaveText('RHipPitch -50, RKneePitch 20, RAnklePitch 10');

  // Outside RKneePitch's limits: refused with the reason, the step keeps its value.
  await setJoint(page, 'RKneePitch', 130);
  await expect(page.locator('[data-role=refusal]')).toHaveText('refused: RKneePitch: 130° is outside its limits [-5.29, 121.04]°');
  await expect(joint(page, 'RKneePitch')).toHaveClass(/invalid/);
  await expect(page.locator('tr[data-step="2"] td.sets')).toContainText('RKneePitch 50');
  await setJoint(page, 'RKneePitch', 50);
  await expect(page.locator('[data-role=refusal]')).toBeHidden();
  await expect(page.locator('[data-role=movement-status]')).toHaveText('valid');  // the robot's check agrees

  // The pose as front and side stick figures; the preview takes the movement's real time.
  await expect(page.locator('[data-role=figure] g[data-view]')).toHaveCount(2);
  const t0 = Date.now();
  await page.locator('[data-role=preview]').click();
  await expect(page.locator('[data-role=preview-time]')).toHaveText('1.27 / 1.27 s', { timeout: 10_000 });
  expect(Date.now() - t0).toBeGreaterThanOrEqual(1200);

  // Mirror: the left-leg kick, the same steps.
  await page.locator('[data-role=mirror]').click();
  await expect(page.locator('[data-role=movement-name]')).toHaveValue('my_kick_left');
  await page.locator('tr[data-step="1"]').click();
  await expect(page.locator('tr[data-step="1"] td.sets')).toHaveText('LHipPitch -50, LKneePitch 20, LAnklePitch 10');
  await expect(joint(page, 'LHipPitch')).toHaveValue('-50');

  // Save: a new file is written at once; the robot has it.
  await page.locator('[data-role=save]').click();
  await expect(page.locator('[data-role=movement-status]')).toContainText('saved my_kick_left.mov');
  await expect(page.locator('[data-role=diff]')).toContainText('+my_kick_left');
  const saved = await robot.get('/movements/my_kick_left');
  expect(saved.ok).toBe(true);
  expect(saved.movement.steps).toEqual([0.5, 0.67, 1.27]);

  // Play it through FixMove with the ball before the left foot, and read the result back.
  await page.locator('[data-role=try-ball]').selectOption('left');
  await page.locator('[data-role=try-all]').click();
  const result = page.locator('[data-role=try-result]');
  await expect(result).toContainText('the robot stayed up; the ball went', { timeout: 30_000 });
  const trial = await robot.get('/movements/trial');
  expect(trial.state).toBe('done');
  expect(trial.what).toBe('my_kick_left');
  expect(trial.fell).toBe(false);
  expect(trial.ball.distance).toBeGreaterThan(0.5);
  expect(Math.abs(trial.ball.direction_deg)).toBeLessThan(20);  // a front kick: ahead
  expect(Number(await result.getAttribute('data-distance'))).toBeCloseTo(trial.ball.distance, 6);
  await page.screenshot({ path: info.outputPath('movement.png'), fullPage: true });

  // An edit of a file on the robot: the diff first, nothing written until Overwrite.
  await setJoint(page, 'LKneePitch', 25);
  await page.locator('[data-role=save]').click();
  await expect(page.locator('[data-role=diff]')).toContainText('-60 20 50');
  await expect(page.locator('[data-role=diff]')).toContainText('+60 25 50');
  expect((await robot.get('/movements/my_kick_left')).source).toBe(saved.source);
  await page.locator('[data-role=overwrite]').click();
  await expect(page.locator('[data-role=movement-status]')).toContainText('saved my_kick_left.mov');
  expect((await robot.get('/movements/my_kick_left')).movement.angles[1]).toEqual([60, 25, 50]);
  // The browser logs every 4xx; the 409 is the save's "here is the diff first" answer.
  expect(errors.filter((e) => !/status of 409/.test(e))).toEqual([]);
});

test('Movement: a joint with its stiffness off, moved by its slider in the simulator, is read back into the step', async ({ page, robot, errors }) => {
  await page.goto(robot.pageUrl('movement'));
  await expect(page.locator('#badge')).toHaveText('connected');
  await page.locator('[data-role=new]').click();
  const row = page.locator('.joint-row[data-joint=RKneePitch]');
  const knee = async () => (await robot.get('/joints')).joints.find((j) => j.name === 'RKneePitch');

  await page.locator('[data-role=read-pose]').click();
  await expect(page.locator('[data-role=refusal]')).toContainText('no joint is limp');

  await row.locator('[data-role=limp]').click();
  await expect(row).toHaveClass(/\blimp\b/);
  expect((await knee()).stiffness).toBe(0);
  await row.locator('input[type=range]').fill('70');  // the hand, in the simulator
  await until(knee, (k) => Math.abs(k.angle - 70) < 0.1, { what: 'the knee moved by hand to 70°' });

  await setJoint(page, 'RKneePitch', 40);  // the step says 40; the robot's knee stays at 70
  await expect(page.locator('tr[data-step="0"] td.sets')).toHaveText('RKneePitch 40');
  await page.locator('[data-role=read-pose]').click();
  await expect(page.locator('tr[data-step="0"] td.sets')).toHaveText('RKneePitch 70');
  await expect(page.locator('[data-role=movement-status]')).toContainText('read RKneePitch 70');

  await row.locator('[data-role=limp]').click();
  await expect(row).not.toHaveClass(/\blimp\b/);
  expect((await knee()).stiffness).toBe(1);
  expect(errors).toEqual([]);
});
