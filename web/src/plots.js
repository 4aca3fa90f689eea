// Live strip charts on 2D canvases: the last `span` seconds of one or more signals (one colour
// each: two arms, say), autoscaled together.
export class StripChart {
  constructor(canvas, label, unit, colors, span = 10) {
    this.canvas = canvas; this.label = label; this.unit = unit; this.span = span;
    this.colors = Array.isArray(colors) ? colors : [colors];
    this.t = []; this.v = [];
  }

  // One sample of every series at time t (a series not given is 0).
  push(t, ...values) {
    if (this.t.length && t < this.t[this.t.length - 1]) { this.t = []; this.v = []; }
    this.t.push(t); this.v.push(values.map((v) => (Number.isFinite(v) ? v : 0)));
    while (this.t.length && this.t[0] < t - this.span) { this.t.shift(); this.v.shift(); }
  }

  draw() {
    const c = this.canvas.getContext('2d');
    const w = this.canvas.width, h = this.canvas.height;
    c.clearRect(0, 0, w, h);
    const max = Math.max(1e-9, ...this.v.map((row) => Math.max(...row))) * 1.1;
    c.strokeStyle = '#333'; c.beginPath(); c.moveTo(0, h - 1); c.lineTo(w, h - 1); c.stroke();
    const series = this.v.length ? this.v[this.v.length - 1].length : 0;
    if (this.t.length > 1) {
      const t1 = this.t[this.t.length - 1], t0 = t1 - this.span;
      for (let k = 0; k < series; ++k) {
        c.strokeStyle = this.colors[k % this.colors.length]; c.lineWidth = 1.5; c.beginPath();
        this.t.forEach((t, i) => {
          const x = ((t - t0) / this.span) * w, y = h - 2 - ((this.v[i][k] || 0) / max) * (h - 14);
          if (i === 0) c.moveTo(x, y); else c.lineTo(x, y);
        });
        c.stroke();
      }
    }
    const last = this.v.length ? this.v[this.v.length - 1] : [0];
    c.fillStyle = '#aab'; c.font = '11px system-ui';
    c.fillText(`${this.label}: ${last.map((v) => v.toFixed(1)).join(' / ')} ${this.unit} (max ${(max / 1.1).toFixed(1)})`, 4, 12);
  }
}

// The handle in the device's workspace (top view, x up, y left) with the rendered force.
export function drawHandle(canvas, f, workspace) {
  const c = canvas.getContext('2d');
  const w = canvas.width, h = canvas.height, r = Math.min(w, h) / 2 - 6;
  const s = r / workspace;
  c.clearRect(0, 0, w, h);
  c.strokeStyle = '#445'; c.beginPath(); c.arc(w / 2, h / 2, r, 0, 2 * Math.PI); c.stroke();
  const px = (p) => w / 2 - p[1] * s, py = (p) => h / 2 - p[0] * s;
  c.fillStyle = '#667'; c.beginPath(); c.arc(px(f.intent_p), py(f.intent_p), 3, 0, 2 * Math.PI); c.fill();
  c.fillStyle = '#9cf'; c.beginPath(); c.arc(px(f.handle_p), py(f.handle_p), 6, 0, 2 * Math.PI); c.fill();
  const k = 6; // px per N
  c.strokeStyle = '#f44'; c.lineWidth = 2; c.beginPath();
  c.moveTo(px(f.handle_p), py(f.handle_p));
  c.lineTo(px(f.handle_p) - f.felt_force[1] * k, py(f.handle_p) - f.felt_force[0] * k);
  c.stroke();
  const z = f.handle_p[2];
  c.fillStyle = '#aab'; c.font = '11px system-ui'; c.fillText(`z ${(1000 * z).toFixed(0)} mm`, 4, h - 4);
}
