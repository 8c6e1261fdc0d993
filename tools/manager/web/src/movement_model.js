// A movement file (paper 5.2.3: one track of angles and times per joint) as the steps the paper's
// tool edits (6.3): each step has a duration and the joints it sets. The steps are the distinct
// keyframe times of all tracks (as platform/movement_steps.hpp counts them, so "step k" means the
// same here and on the robot); the file is written back from the steps. Angles in degrees.

const SAME = 1e-6;  // seconds: keyframes this close are one step

// The server's movement JSON ({name, joints, angles, times, steps}) -> {name, steps}.
export function fromMovement(m) {
  const times = m.steps;
  const steps = times.map((t, i) => ({ duration: round(t - (i ? times[i - 1] : 0), 3), set: {} }));
  m.joints.forEach((joint, j) => {
    m.times[j].forEach((t, k) => {
      const i = times.findIndex((s) => Math.abs(s - t) < SAME);
      if (i >= 0) steps[i].set[joint] = m.angles[j][k];
    });
  });
  return { name: m.name, steps };
}

// The joints the movement sets, in the order they first appear.
export function jointsOf(model) {
  const seen = [];
  for (const s of model.steps) for (const j of Object.keys(s.set)) if (!seen.includes(j)) seen.push(j);
  return seen;
}

export function endTimes(model) {
  let t = 0;
  return model.steps.map((s) => round((t += s.duration), 3));
}

// The file text: line 1 the name, line 2 the joints, then a line of angles per joint, then a
// line of times per joint.
export function toText(model) {
  const joints = jointsOf(model);
  const ends = endTimes(model);
  const angles = [], times = [];
  for (const j of joints) {
    const a = [], t = [];
    model.steps.forEach((s, i) => {
      if (j in s.set) {
        a.push(num(s.set[j], 2));
        t.push(num(ends[i], 3));
      }
    });
    angles.push(a.join(' '));
    times.push(t.join(' '));
  }
  return [model.name, joints.join(' '), ...angles, ...times].join('\n') + '\n';
}

// Every joint's angle at time t (s) of the movement, starting from `start` (joint -> deg): each
// joint moves linearly from where it was to its keyframes, as the simulator plays a file (the
// joints' speed limits aside).
export function poseAt(model, start, t) {
  const pose = { ...start };
  const ends = endTimes(model);
  for (const j of jointsOf(model)) {
    let t0 = 0, a0 = start[j] ?? 0;
    for (let i = 0; i < model.steps.length; i++) {
      if (!(j in model.steps[i].set)) continue;
      const t1 = ends[i], a1 = model.steps[i].set[j];
      if (t < t1) {
        pose[j] = t1 > t0 ? a0 + (a1 - a0) * Math.max(0, (t - t0) / (t1 - t0)) : a1;
        break;
      }
      pose[j] = a1;
      t0 = t1;
      a0 = a1;
    }
  }
  return pose;
}

// The pose once step i has been reached.
export function poseAtStep(model, start, i) {
  return poseAt(model, start, i < 0 ? 0 : endTimes(model)[i] + SAME);
}

// Why `value` cannot be `joint`'s angle, or '' if it can (limits: {min, max} in degrees).
export function refusal(joint, value, limits) {
  const l = limits[joint];
  if (!l) return `${joint} is not a joint of this robot`;
  if (!Number.isFinite(value)) return `${joint}: not a number`;
  if (value < l.min - 1e-6 || value > l.max + 1e-6) return `${joint}: ${value}° is outside its limits [${l.min}, ${l.max}]°`;
  return '';
}

function round(v, digits) {
  const f = 10 ** digits;
  return Math.round(v * f) / f;
}

function num(v, digits) {
  return String(round(v, digits));
}
