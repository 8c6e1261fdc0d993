// The Game page against `activa sim --game` (the simulated GameController runs a half).
import { test, expect, until } from './robot.mjs';

test.use({ robotArgs: ['--game'] });

const output = (c, name) => c.outputs.find((o) => o.name === name)?.value;

test('Game: the state the robot heard; with the referee\'s clock off the buttons run the game and the robot follows', async ({ page, robot, errors }, info) => {
  await page.goto(robot.pageUrl('game'));
  const state = page.locator('[data-role=state]');
  await expect(state).toHaveText(/^(initial|ready)$/);
  const next = page.locator('[data-role=next]');
  await expect(next).toBeDisabled();  // the referee's clock runs the game

  await page.locator('[data-role=automatic]').uncheck();
  await until(() => robot.get('/game'), (g) => !g.automatic, { what: 'the referee\'s clock off' });
  await expect(next).toBeEnabled();
  const was = (await robot.get('/game')).state;
  const after = { initial: 'ready', ready: 'set' }[was];
  await next.click();
  await expect(state).toHaveText(after);
  const gs = await until(() => robot.component('GameState'), (c) => output(c, 'state') === after, { what: `GameState reads ${after}` });
  expect(output(gs, 'penalised')).toBe(false);
  await expect(page.locator('[data-role=robot-reads]')).toContainText(`GameState reads ${after}`);

  await page.locator('[data-role=state-playing]').click();
  await expect(state).toHaveText('playing');
  await page.locator('[data-role=penalty-kind]').selectOption('pushing');
  await page.locator('[data-role=penalise]').click();
  const penalty = page.locator('[data-role=penalty]');
  await expect(penalty).toContainText('penalised: pushing');
  await expect(page.locator('[data-role=robot-reads]')).toContainText('penalised (pushing)');
  await expect(page.locator('[data-role=records]')).toContainText('penalised pushing');
  await page.screenshot({ path: info.outputPath('game.png') });
  await page.locator('[data-role=unpenalise]').click();
  await expect(penalty).toHaveText('not penalised');

  await page.locator('[data-role=goal-theirs]').click();
  await expect(state).toHaveText('ready');
  await expect(page.locator('[data-role=score]')).toHaveText('0 : 1');
  expect(errors).toEqual([]);
});
