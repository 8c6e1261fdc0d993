// Game: what the robot heard from the GameController (state, set play, score, clocks, our
// penalty) next to what its GameState component makes of it, and in a simulated game the
// GameController's buttons. They work while the referee's clock is off (otherwise it would
// move the game on over a person's head), as at a match the GameController's operator does.
import { h, setText, fmt } from '../dom.js';
import { Poll } from '../poll.js';

const STATES = ['initial', 'ready', 'set', 'playing', 'finished'];
const PENALTIES = ['pushing', 'illegal_ball_contact', 'illegal_motion_in_set', 'inactive_player', 'illegal_position',
  'leaving_the_field', 'request_for_pickup', 'local_game_stuck'];

export class GamePage {
  constructor(app) {
    this.app = app;
    this.el = h('section.page.game-page');
    const press = (path, body, method = 'post') => app.command(() => app.api[method](`/game/${path}`, body));
    this.state = h('span.game-state', { dataset: { role: 'state' } }, '–');
    this.score = h('span.game-score', { dataset: { role: 'score' } }, '–');
    this.clock = h('span.game-clock', { dataset: { role: 'clock' } });
    this.detail = h('span.summary', { dataset: { role: 'detail' } });
    this.penalty = h('span', { dataset: { role: 'penalty' } }, '–');
    this.robotReads = h('span.summary', { dataset: { role: 'robot-reads' } });
    this.link = h('span.summary', { dataset: { role: 'link' } });
    this.automatic = h('input', { type: 'checkbox', dataset: { role: 'automatic' },
      onchange: () => press('referee', { automatic: this.automatic.checked }) });
    this.penaltyKind = h('select', { dataset: { role: 'penalty-kind' } }, PENALTIES.map((p) => h('option', { value: p }, p.replaceAll('_', ' '))));
    this.penaltySecs = h('input', { type: 'number', min: 0, max: 255, value: 45, size: 4, dataset: { role: 'penalty-secs' } });
    this.buttons = [
      h('button.primary', { dataset: { role: 'next' }, title: 'initial → ready → set → playing → finished', onclick: () => press('next') }, 'Next state'),
      ...STATES.map((s) => h('button', { dataset: { role: `state-${s}` }, onclick: () => press('state', { state: s }) }, s)),
      h('button', { dataset: { role: 'penalise' }, onclick: () => press('penalty', { penalty: this.penaltyKind.value, secs: Number(this.penaltySecs.value) }) }, 'Penalise'),
      h('button', { dataset: { role: 'unpenalise' }, onclick: () => press('penalty', undefined, 'del') }, 'Unpenalise'),
      h('button', { dataset: { role: 'goal-ours' }, onclick: () => press('goal', { team: 'ours' }) }, 'Goal ours'),
      h('button', { dataset: { role: 'goal-theirs' }, onclick: () => press('goal', { team: 'theirs' }) }, 'Goal theirs'),
    ];
    this.controls = h('div.game-controls',
      h('label', this.automatic, ' the referee\'s clock runs the game (initial 2 s, ready 45 s, set 5 s, the half)'),
      h('div.toolbar', this.buttons.slice(0, 6)),
      h('div.toolbar', this.penaltyKind, h('label', ' for ', this.penaltySecs, ' s '), this.buttons.slice(6)),
      this.hint = h('p.hint', { dataset: { role: 'buttons-hint' } }));
    this.records = h('ol.game-records', { dataset: { role: 'records' } });
    this.none = h('p.hint', { hidden: true }, 'This robot has no GameController link (run activa sim --game, or --gamecontroller listen).');
    this.el.append(this.none,
      h('div.game-board', this.state, this.score, this.clock),
      h('p', this.detail),
      h('p', 'our robot: ', this.penalty, ' · ', this.robotReads),
      h('p', this.link),
      this.controls,
      h('h2', 'the game so far'),
      this.records);
    this.view = null;
    this.poll = new Poll(app.api, '/game', 250, {
      data: (g) => { this.view = g; this.draw(); },
      missing: () => { this.none.hidden = false; this.controls.hidden = true; },
    });
  }

  show() {
    this.poll.start();
  }

  hide() {
    this.poll.stop();
  }

  update() {
    if (this.view) this.drawRobot();
  }

  draw() {
    const g = this.view;
    this.none.hidden = true;
    setText(this.state, g.heard ? g.state : 'no GameController heard');
    this.state.dataset.state = g.heard ? g.state : '';
    const ours = g.teams?.find((t) => t.ours), theirs = g.teams?.find((t) => !t.ours);
    setText(this.score, ours && theirs ? `${ours.score} : ${theirs.score}` : '–');
    setText(this.clock, g.heard ? `${clock(g.secs_remaining)}${g.secondary_time ? ` (${g.secondary_time} s)` : ''}` : '');
    setText(this.detail, g.heard
      ? `${g.first_half ? 'first' : 'second'} half · set play ${g.set_play.replaceAll('_', ' ')} · kick-off ${g.kicking_team === 255 ? 'none' : g.we_kick_off ? 'ours' : 'theirs'} · team ${g.team}, player ${g.player}`
      : `team ${g.team}, player ${g.player}`);
    setText(this.penalty, g.me ? (g.me.penalty === 'none' ? 'not penalised' : `penalised: ${g.me.penalty.replaceAll('_', ' ')}, ${g.me.secs_till_unpenalised} s left`) : '–');
    setText(this.link, `GameController ${g.gamecontroller} · ${g.connected ? 'connected' : 'not connected'} · ${g.counts.accepted} messages, ${g.counts.ignored} ignored, ${g.counts.answers} answers sent`);
    this.controls.hidden = g.gamecontroller !== 'simulated';
    if (document.activeElement !== this.automatic) this.automatic.checked = g.automatic;
    for (const b of this.buttons) b.disabled = g.automatic;
    setText(this.hint, g.automatic ? 'Turn the referee\'s clock off to press the buttons yourself.' : 'The buttons run the game; the robot hears them with the next control message.');
    if (this.shown !== g.records.length || this.records.childElementCount !== g.records.length) {
      this.shown = g.records.length;
      this.records.replaceChildren(...g.records.map((r) => h('li', `${fmt(r.t, 1)} s  ${r.what}`)));
    }
    this.drawRobot();
  }

  // What the GameState component publishes, from the last snapshot.
  drawRobot() {
    const s = this.app.snapshot;
    const c = s && s.components && s.components.find((x) => x.name === 'GameState');
    if (!c) return setText(this.robotReads, '');
    const o = {};
    for (const out of c.outputs) o[out.name] = out.value;
    setText(this.robotReads, `GameState reads ${o.state ?? '–'}${o.penalised ? `, penalised (${o.penalty})` : ''}`);
  }
}

function clock(secs) {
  const s = Math.max(0, secs | 0);
  return `${Math.floor(s / 60)}:${String(s % 60).padStart(2, '0')}`;
}
