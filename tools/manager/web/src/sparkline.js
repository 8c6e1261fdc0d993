// A small history of one number (a component's CPU per step), drawn on a canvas.
import { h } from './dom.js';

export class Sparkline {
  constructor(width, height, size = 60) {
    this.el = h('canvas.spark', { width, height, title: 'CPU µs of the last steps' });
    this.values = new Float64Array(size);
    this.count = 0;
    this.next = 0;
  }

  push(v) {
    this.values[this.next] = Number.isFinite(v) ? v : 0;
    this.next = (this.next + 1) % this.values.length;
    this.count = Math.min(this.count + 1, this.values.length);
  }

  draw() {
    const g = this.el.getContext('2d');
    const { width: w, height: hgt } = this.el;
    g.clearRect(0, 0, w, hgt);
    if (this.count < 2) return;
    let max = 0;
    for (let i = 0; i < this.count; i++) max = Math.max(max, this.values[i]);
    if (max <= 0) max = 1;
    const n = this.values.length, first = (this.next - this.count + n) % n;
    g.beginPath();
    for (let k = 0; k < this.count; k++) {
      const v = this.values[(first + k) % n];
      const x = (k / (n - 1)) * (w - 1), y = hgt - 1 - (v / max) * (hgt - 2);
      if (k === 0) g.moveTo(x, y);
      else g.lineTo(x, y);
    }
    g.strokeStyle = '#2a7';
    g.lineWidth = 1;
    g.stroke();
    g.fillStyle = '#888';
    g.font = '9px sans-serif';
    g.fillText(`${max.toFixed(1)}`, 1, 9);
  }
}
