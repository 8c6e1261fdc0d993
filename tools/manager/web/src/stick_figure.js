// The robot's pose as front and side stick figures. The legs follow platform/kinematics.cpp
// (leg_point: hip pitch, knee and ankle pitch in the sagittal plane, then the hip roll; lengths
// from the robot config the server sends); arms and head are drawn with the Nao's documented
// lengths (not in the config: nothing on the robot computes with them).
import { svg } from './dom.js';

const DEG = Math.PI / 180;
// Aldebaran's Nao documentation: shoulder offsets and arm lengths, metres.
const ARM = { shoulder_y: 0.098, shoulder_z: 0.100, upper: 0.105, lower: 0.1137 };

const ry = (a, [x, y, z]) => [x * Math.cos(a) + z * Math.sin(a), y, -x * Math.sin(a) + z * Math.cos(a)];
const rx = (a, [x, y, z]) => [x, y * Math.cos(a) - z * Math.sin(a), y * Math.sin(a) + z * Math.cos(a)];
const rz = (a, [x, y, z]) => [x * Math.cos(a) - y * Math.sin(a), x * Math.sin(a) + y * Math.cos(a), z];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];

// One leg's points in the torso frame (x forward, y left, z up), as leg_point() computes them.
export function legPoints(body, pose, side) {
  const a = (n) => (pose[side + n] ?? 0) * DEG;
  const hp = a('HipPitch'), kp = a('KneePitch'), ap = a('AnklePitch'), roll = a('HipRoll');
  const hip = [0, (side === 'L' ? 1 : -1) * body.hip_offset_y, -body.hip_offset_z];
  const chain = (v) => add(hip, rx(roll, v));
  const knee = ry(hp, [0, 0, -body.thigh_length]);
  const ankle = add(knee, ry(hp + kp, [0, 0, -body.tibia_length]));
  const foot = (x) => add(ankle, ry(hp + kp + ap, [x, 0, -body.foot_height]));
  return { hip, knee: chain(knee), ankle: chain(ankle), heel: chain(foot(-body.heel_length)), toe: chain(foot(body.toe_length)) };
}

function armPoints(pose, side) {
  const s = side === 'L' ? 1 : -1;
  const a = (n) => (pose[side + n] ?? 0) * DEG;
  const shoulder = [0, s * ARM.shoulder_y, ARM.shoulder_z];
  const upper = (v) => ry(a('ShoulderPitch'), rz(a('ShoulderRoll'), v));
  const elbow = add(shoulder, upper([ARM.upper, 0, 0]));
  const hand = add(elbow, upper(rx(a('ElbowYaw'), rz(a('ElbowRoll'), [ARM.lower, 0, 0]))));
  return { shoulder, elbow, hand };
}

// Draws both views into `el` (an <svg>), replacing what was there.
export function drawFigures(el, body, pose) {
  const legs = { L: legPoints(body, pose, 'L'), R: legPoints(body, pose, 'R') };
  const arms = { L: armPoints(pose, 'L'), R: armPoints(pose, 'R') };
  const neck = [0, 0, body.neck_offset_z];
  const yaw = (pose.HeadYaw ?? 0) * DEG, pitch = (pose.HeadPitch ?? 0) * DEG;
  const nose = add(neck, rz(yaw, ry(pitch, [0.06, 0, 0.04])));
  const sole = Math.min(...['L', 'R'].flatMap((k) => [legs[k].heel[2], legs[k].toe[2]]));
  // Front view: the robot's left on the viewer's right (y -> screen x); side view from its right: x -> screen x.
  const views = [{ name: 'front', x: (p) => p[1], cx: 110 }, { name: 'side', x: (p) => p[0], cx: 330 }];
  const scale = 420, top = 40;
  const nodes = [];
  for (const v of views) {
    const P = (p) => `${(v.cx + scale * v.x(p)).toFixed(1)},${(top + scale * (0.2 - p[2])).toFixed(1)}`;
    const line = (pts, cls) => svg('polyline', { points: pts.map(P).join(' '), class: cls });
    const g = svg('g', { 'data-view': v.name });
    g.append(svg('text', { x: v.cx, y: 16, 'text-anchor': 'middle', class: 'fig-label' }, v.name));
    g.append(line(v.name === 'side' ? [[-0.22, 0, sole], [0.22, 0, sole]] : [[0, -0.22, sole], [0, 0.22, sole]], 'fig-floor'));
    const pelvis = [0, 0, -body.hip_offset_z];
    g.append(line([legs.L.hip, pelvis, legs.R.hip], 'fig-torso'));
    g.append(line([pelvis, neck], 'fig-torso'));
    g.append(line([arms.L.shoulder, [0, 0, ARM.shoulder_z], arms.R.shoulder], 'fig-torso'));
    g.append(line([neck, nose], 'fig-head'));
    for (const k of ['R', 'L']) {  // the left side last: in front in the side view
      const l = legs[k], a = arms[k];
      const cls = k === 'L' ? 'fig-left' : 'fig-right';
      g.append(line([l.hip, l.knee, l.ankle, l.heel, l.toe, l.ankle], `fig-limb ${cls}`));
      g.append(line([a.shoulder, a.elbow, a.hand], `fig-limb ${cls}`));
    }
    nodes.push(g);
  }
  el.replaceChildren(...nodes);
}
