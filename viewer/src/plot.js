// The plot strip: the selected joint's angle (deg, left axis) and torques by source (N·m,
// right axis) over the run, amber/red bands where the joint is at its limit / broken, and a
// cursor at the current time.
import { severity } from './data.js';

const SOURCE_COLORS = ['#1f77b4', '#ff7f0e', '#2ca02c', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#bcbd22'];

function range(vals) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const v of vals) {
    if (Number.isFinite(v)) {
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  if (!Number.isFinite(lo)) return [-1, 1];
  if (hi - lo < 1e-9) return [lo - 1, hi + 1];
  const pad = 0.08 * (hi - lo);
  return [lo - pad, hi + pad];
}

export class Plot {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
  }

  /** Fallback for runs with nothing to pose: one column over time. */
  drawColumn(run, col, t) {
    const cols = col ? { [col]: col } : {};
    const d = { joints: [{ i: 0, name: col || 'no column', q: null, torques: {}, plain: cols }] };
    this.draw(run, d, 0, t);
  }

  draw(run, d, jointIndex, t) {
    const c = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const w = c.clientWidth || 800;
    const h = c.clientHeight || 160;
    if (c.width !== Math.round(w * dpr) || c.height !== Math.round(h * dpr)) {
      c.width = Math.round(w * dpr);
      c.height = Math.round(h * dpr);
    }
    const g = this.ctx;
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    g.fillStyle = '#fff';
    g.fillRect(0, 0, w, h);
    const j = d.joints[jointIndex];
    if (!run || !j || run.length === 0) {
      g.fillStyle = '#666';
      g.font = '12px sans-serif';
      g.fillText('no joint data', 10, 20);
      return;
    }
    const L = 52;
    const R = 60;
    const T = 18;
    const B = 18;
    const pw = w - L - R;
    const ph = h - T - B;
    const tm = run.time;
    const t0 = tm[0];
    const t1 = tm[tm.length - 1] > t0 ? tm[tm.length - 1] : t0 + 1;
    const X = (tt) => L + ((tt - t0) / (t1 - t0)) * pw;
    const n = run.length;
    const step = Math.max(1, Math.floor(n / (2 * pw)));
    // safety bands
    for (let i = 0; i < n; i += step) {
      const s = severity(run, j, i);
      if (s) {
        g.fillStyle = s === 2 ? 'rgba(214,39,40,0.18)' : 'rgba(240,160,32,0.22)';
        const xa = X(tm[i]);
        const xb = X(tm[Math.min(n - 1, i + step)]);
        g.fillRect(xa, T, Math.max(1, xb - xa), ph);
      }
    }
    const series = (col, scale, lo, hi, color, width) => {
      const Y = (v) => T + ph - ((v - lo) / (hi - lo)) * ph;
      g.strokeStyle = color;
      g.lineWidth = width;
      g.beginPath();
      let pen = false;
      for (let i = 0; i < n; i += step) {
        const v = run.at(col, i) * scale;
        if (!Number.isFinite(v)) {
          pen = false;
          continue;
        }
        if (pen) g.lineTo(X(tm[i]), Y(v));
        else g.moveTo(X(tm[i]), Y(v));
        pen = true;
      }
      g.stroke();
    };
    g.font = '11px sans-serif';
    const legend = [];
    if (j.q) {
      const vals = [];
      for (let i = 0; i < n; i += step) vals.push((run.at(j.q, i) * 180) / Math.PI);
      const [lo, hi] = range(vals);
      series(j.q, 180 / Math.PI, lo, hi, '#000', 2);
      g.fillStyle = '#000';
      g.fillText(`${lo.toPrecision(3)}`, 2, T + ph);
      g.fillText(`${hi.toPrecision(3)}`, 2, T + 9);
      g.fillText('deg', 2, T + ph / 2);
      legend.push(['#000', `${j.q} (deg)`]);
    }
    const cols = Object.entries(j.plain || j.torques);
    if (cols.length) {
      const vals = [];
      for (const [, col] of cols) for (let i = 0; i < n; i += step) vals.push(run.at(col, i));
      const [lo, hi] = range(vals);
      cols.forEach(([src, col], k) => {
        const color = SOURCE_COLORS[k % SOURCE_COLORS.length];
        series(col, 1, lo, hi, color, 1.2);
        legend.push([color, j.plain ? src : `τ ${src}`]);
      });
      g.fillStyle = '#333';
      g.fillText(`${lo.toPrecision(3)}`, L + pw + 4, T + ph);
      g.fillText(`${hi.toPrecision(3)}`, L + pw + 4, T + 9);
      if (!j.plain) g.fillText('N·m', L + pw + 4, T + ph / 2);
    }
    // frame, time axis, cursor
    g.strokeStyle = '#999';
    g.lineWidth = 1;
    g.strokeRect(L, T, pw, ph);
    g.fillStyle = '#333';
    g.fillText(`${t0.toFixed(2)} s`, L, h - 4);
    g.fillText(`${t1.toFixed(2)} s`, L + pw - 40, h - 4);
    g.fillText(j.plain ? 'plot' : `joint ${j.i}: ${j.name}`, L + 4, 12);
    let x = L + 150;
    for (const [color, text] of legend) {
      g.fillStyle = color;
      g.fillRect(x, 5, 10, 3);
      g.fillStyle = '#333';
      g.fillText(text, x + 13, 12);
      x += g.measureText(text).width + 26;
    }
    const xc = X(Math.min(Math.max(t, t0), t1));
    g.strokeStyle = '#d62728';
    g.beginPath();
    g.moveTo(xc, T);
    g.lineTo(xc, T + ph);
    g.stroke();
  }
}
