// 2D view of navigation and guide runs: the occupancy map with Voronoi cells and boundary lines,
// the robot and people replayed on one shared timeline (play / pause / scrub, events marked), and
// plots of the distance to the nearest person and of the robot's speed. Several runs (social vs
// reactive) are drawn side by side and scrub together.
import uPlot from 'uplot';
import { el, checkbox } from './dom.js';

const IBL_COLOURS = { wide: '#93c5fd', narrow: '#f59e0b', door: '#dc2626', corridor: '#7c3aed' };
const EVENT_COLOURS = { collision: '#dc2626', replan: '#2563eb', goal_reached: '#16a34a', wait: '#f59e0b' };

/// Index of the last sample at or before t (samples sorted by time, [t, ...]).
function sampleAt(samples, t) {
  let lo = 0;
  let hi = samples.length - 1;
  if (hi < 0 || t < samples[0][0]) return -1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (samples[mid][0] <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/// Distance to the nearest active person and speed, per robot sample (plots only).
function series(run) {
  const t = [];
  const dist = [];
  const speed = [];
  const r = run.robot;
  for (let k = 0; k < r.length; ++k) {
    const [tk, x, y] = r[k];
    let best = null;
    for (const p of run.people) {
      const s = p.samples[sampleAt(p.samples, tk)];
      if (!s || !s[4]) continue;
      const d = Math.hypot(s[1] - x, s[2] - y);
      if (best === null || d < best) best = d;
    }
    const j = Math.max(0, k - 1);
    const dt = tk - r[j][0];
    t.push(tk);
    dist.push(best);
    speed.push(dt > 0 ? Math.hypot(x - r[j][1], y - r[j][2]) / dt : 0);
  }
  return { t, dist, speed };
}

class MapImage {
  constructor(map) {
    this.map = map;
    const c = document.createElement('canvas');
    c.width = map.width;
    c.height = map.height;
    this.canvas = c;
    this.voronoi = document.createElement('canvas');
    this.voronoi.width = map.width;
    this.voronoi.height = map.height;
    const ctx = c.getContext('2d');
    const img = ctx.createImageData(map.width, map.height);
    const shade = { 0: 255, 1: 40, 2: 185 };
    for (let idx = 0; idx < map.cells.length; ++idx) {
      const x = idx % map.width;
      const y = map.height - 1 - (idx - x) / map.width; // row 0 is the lowest y
      const v = shade[map.cells[idx]];
      const o = 4 * (y * map.width + x);
      img.data[o] = img.data[o + 1] = img.data[o + 2] = v;
      img.data[o + 3] = 255;
    }
    ctx.putImageData(img, 0, 0);
    const vctx = this.voronoi.getContext('2d');
    const vimg = vctx.createImageData(map.width, map.height);
    for (const idx of map.voronoi || []) {
      const x = idx % map.width;
      const y = map.height - 1 - (idx - x) / map.width;
      const o = 4 * (y * map.width + x);
      vimg.data[o] = 37;
      vimg.data[o + 1] = 99;
      vimg.data[o + 2] = 235;
      vimg.data[o + 3] = 200;
    }
    vctx.putImageData(vimg, 0, 0);
  }
}

const mapImages = new WeakMap();
function mapImage(map) {
  if (!mapImages.has(map)) mapImages.set(map, new MapImage(map));
  return mapImages.get(map);
}

class RunCard {
  constructor(root, run, index, options) {
    this.run = run;
    this.options = options;
    this.image = mapImage(run.map);
    this.canvas = el('canvas', { class: 'map', id: `run-map-${index}` });
    const m = run.metrics || {};
    const facts = [
      run.kind,
      run.planner,
      m.success !== undefined ? (m.success ? 'reached goal' : 'did not reach goal') : '',
      m.goal_reached !== undefined ? (m.goal_reached ? 'goal with person' : 'goal not reached with person') : '',
      m.collisions !== undefined ? `collisions ${m.collisions}` : '',
      m.min_person_distance_m !== undefined ? `min distance ${Number(m.min_person_distance_m).toFixed(2)} m` : '',
    ].filter(Boolean);
    this.events = el('div', { class: 'events' });
    this.plotBox = el('div', { class: 'plots' });
    this.card = el('div', { class: 'panel run-card', 'data-run': index },
      el('h2', {}, run.label), el('div', { class: 'muted' }, facts.join(' · ')), this.canvas, this.plotBox, this.events);
    root.append(this.card);
    this.fillEvents();
    this.bounds();
  }

  bounds() {
    const { map } = this.run;
    let lo = [Infinity, Infinity];
    let hi = [-Infinity, -Infinity];
    const grow = (x, y) => {
      lo = [Math.min(lo[0], x), Math.min(lo[1], y)];
      hi = [Math.max(hi[0], x), Math.max(hi[1], y)];
    };
    for (const s of this.run.robot) grow(s[1], s[2]);
    for (const p of this.run.people) for (const s of p.samples) if (s[4]) grow(s[1], s[2]);
    if (!isFinite(lo[0])) {
      lo = map.origin;
      hi = [map.origin[0] + map.width * map.resolution, map.origin[1] + map.height * map.resolution];
    }
    const pad = 2.5;
    this.view = { lo: [lo[0] - pad, lo[1] - pad], hi: [hi[0] + pad, hi[1] + pad] };
  }

  fillEvents() {
    const rows = (this.run.events || []).map((e) =>
      el('div', { class: 'event' }, `${Number(e.t).toFixed(1)} s  ${e.type}${e.reason ? ` — ${e.reason}` : ''}${e.side ? ` (${e.side})` : ''}`));
    const states = (this.run.states || []).map((s) => el('div', {}, `${Number(s.t).toFixed(1)} s  state ${s.state}${s.reason ? ` — ${s.reason}` : ''}`));
    this.events.replaceChildren(...states, ...rows);
  }

  buildPlots(width) {
    this.plotBox.replaceChildren();
    const s = series(this.run);
    const cursorLine = {
      hooks: {
        draw: [(u) => {
          if (this.time === undefined) return;
          const x = u.valToPos(this.time, 'x', true);
          u.ctx.save();
          u.ctx.strokeStyle = '#dc2626';
          u.ctx.beginPath();
          u.ctx.moveTo(x, u.bbox.top);
          u.ctx.lineTo(x, u.bbox.top + u.bbox.height);
          u.ctx.stroke();
          u.ctx.restore();
        }],
      },
    };
    const opts = (title, label, colour) => ({
      title, width: Math.max(200, width / 2 - 30), height: 150, plugins: [cursorLine],
      scales: { x: { time: false } }, legend: { show: false },
      axes: [{ label: 't (s)' }, { label }],
      series: [{}, { stroke: colour, width: 1.5, spanGaps: false }],
    });
    this.plots = [
      new uPlot(opts('distance to nearest person', 'm', '#7c3aed'), [s.t, s.dist], this.plotBox),
      new uPlot(opts('robot speed', 'm/s', '#0891b2'), [s.t, s.speed], this.plotBox),
    ];
  }

  toCanvas(x, y, W, H) {
    const { lo, hi } = this.view;
    const s = Math.min(W / (hi[0] - lo[0]), H / (hi[1] - lo[1]));
    const ox = (W - s * (hi[0] - lo[0])) / 2;
    const oy = (H - s * (hi[1] - lo[1])) / 2;
    return [ox + (x - lo[0]) * s, H - oy - (y - lo[1]) * s, s];
  }

  /// Robot position at time t (tests read it).
  robotAt(t) {
    const k = Math.max(0, sampleAt(this.run.robot, t));
    return this.run.robot[k];
  }

  draw(t) {
    this.time = t;
    const c = this.canvas;
    const W = (c.width = c.clientWidth * (window.devicePixelRatio || 1) || 600);
    const H = (c.height = c.clientHeight * (window.devicePixelRatio || 1) || 360);
    const ctx = c.getContext('2d');
    ctx.fillStyle = '#fafafa';
    ctx.fillRect(0, 0, W, H);
    const { map } = this.run;
    const [x0, y0, s] = this.toCanvas(map.origin[0], map.origin[1] + map.height * map.resolution, W, H);
    const size = [map.width * map.resolution * s, map.height * map.resolution * s];
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(this.image.canvas, x0, y0, size[0], size[1]);
    if (this.options.voronoi) ctx.drawImage(this.image.voronoi, x0, y0, size[0], size[1]);
    if (this.options.ibls) {
      ctx.lineWidth = 1.5;
      for (const b of map.ibls || []) {
        const a = this.toCanvas(b.p1[0], b.p1[1], W, H);
        const d = this.toCanvas(b.p2[0], b.p2[1], W, H);
        ctx.strokeStyle = IBL_COLOURS[b.kind] || '#999';
        ctx.beginPath();
        ctx.moveTo(a[0], a[1]);
        ctx.lineTo(d[0], d[1]);
        ctx.stroke();
      }
    }
    const trail = (samples, colour, upto) => {
      ctx.strokeStyle = colour;
      ctx.beginPath();
      let first = true;
      for (const smp of samples) {
        if (smp[0] > upto) break;
        if (!smp[4]) {
          first = true;
          continue;
        }
        const p = this.toCanvas(smp[1], smp[2], W, H);
        if (first) ctx.moveTo(p[0], p[1]);
        else ctx.lineTo(p[0], p[1]);
        first = false;
      }
      ctx.stroke();
    };
    if (this.run.path?.length) {
      ctx.setLineDash([4, 4]);
      ctx.strokeStyle = '#94a3b8';
      ctx.beginPath();
      this.run.path.forEach((p, i) => {
        const q = this.toCanvas(p[0], p[1], W, H);
        if (i === 0) ctx.moveTo(q[0], q[1]);
        else ctx.lineTo(q[0], q[1]);
      });
      ctx.stroke();
      ctx.setLineDash([]);
    }
    ctx.lineWidth = 1.2;
    for (const p of this.run.people) trail(p.samples, 'rgba(234,88,12,0.45)', t);
    ctx.lineWidth = 2;
    trail(this.run.robot, 'rgba(22,101,52,0.8)', t);
    for (const p of this.run.people) {
      const smp = p.samples[sampleAt(p.samples, t)];
      if (!smp || !smp[4]) continue;
      if (this.options.regions && this.run.regions) {
        this.region(ctx, smp, this.run.regions.social, 'rgba(234,88,12,0.06)', 'rgba(234,88,12,0.35)', W, H);
        this.region(ctx, smp, this.run.regions.personal, 'rgba(234,88,12,0.14)', 'rgba(234,88,12,0.7)', W, H);
      }
      this.disc(ctx, smp, p.radius || 0.25, '#ea580c', W, H);
    }
    const r = this.robotAt(t);
    if (r) this.disc(ctx, r, 0.3, '#15803d', W, H);
    if (this.plots) for (const u of this.plots) u.redraw(false, false);
  }

  /// A proximity region: front and rear half-ellipses in the person's frame, turned by its heading.
  region(ctx, smp, r, fill, stroke, W, H) {
    const c = Math.cos(smp[3]);
    const s = Math.sin(smp[3]);
    ctx.beginPath();
    for (let k = 0; k <= 48; ++k) {
      const a = (k / 48) * 2 * Math.PI;
      const x = (Math.cos(a) >= 0 ? r.front : r.back) * Math.cos(a);
      const y = (Math.sin(a) >= 0 ? r.left : r.right) * Math.sin(a);
      const q = this.toCanvas(smp[1] + c * x - s * y, smp[2] + s * x + c * y, W, H);
      if (k === 0) ctx.moveTo(q[0], q[1]);
      else ctx.lineTo(q[0], q[1]);
    }
    ctx.fillStyle = fill;
    ctx.fill();
    ctx.strokeStyle = stroke;
    ctx.lineWidth = 1;
    ctx.stroke();
  }

  disc(ctx, smp, radius, colour, W, H) {
    const [x, y, s] = this.toCanvas(smp[1], smp[2], W, H);
    ctx.fillStyle = colour;
    ctx.beginPath();
    ctx.arc(x, y, Math.max(3, radius * s), 0, 2 * Math.PI);
    ctx.fill();
    ctx.strokeStyle = '#111';
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.lineTo(x + Math.cos(smp[3]) * radius * s * 1.6, y - Math.sin(smp[3]) * radius * s * 1.6);
    ctx.stroke();
  }
}

export class RunView {
  constructor(root, runs) {
    this.runs = runs;
    this.options = { voronoi: false, ibls: true, regions: true };
    this.tEnd = Math.max(...runs.map((r) => (r.robot.length ? r.robot[r.robot.length - 1][0] : 0)));
    this.time = 0;
    this.slider = el('input', { type: 'range', id: 'run-scrub', min: 0, max: 1000, value: 0, oninput: () => this.seek((this.slider.value / 1000) * this.tEnd) });
    this.playButton = el('button', { id: 'run-play', onclick: () => this.toggle() }, 'play');
    this.label = el('span', { id: 'run-time' }, '0.0 s');
    this.eventBar = el('canvas', { id: 'run-events', width: 600, height: 14, title: 'events' });
    const toggles = el('div', {},
      checkbox('show-voronoi', 'Voronoi', this.options.voronoi, (on) => ((this.options.voronoi = on), this.redraw())),
      checkbox('show-ibls', 'boundary lines', this.options.ibls, (on) => ((this.options.ibls = on), this.redraw())),
      checkbox('show-regions', "people's regions", this.options.regions, (on) => ((this.options.regions = on), this.redraw())));
    root.append(el('div', { class: 'timeline' }, this.playButton, el('div', { style: 'flex:1' }, this.slider, this.eventBar), this.label, toggles));
    const grid = el('div', { class: 'runs-grid' });
    root.append(grid);
    this.cards = runs.map((r, i) => new RunCard(grid, r, i, this.options));
    requestAnimationFrame(() => this.resize());
  }

  resize() {
    for (const c of this.cards) c.buildPlots(c.card.clientWidth || 600);
    this.drawEventBar();
    this.redraw();
  }

  drawEventBar() {
    const c = this.eventBar;
    c.width = c.clientWidth || 600;
    const ctx = c.getContext('2d');
    ctx.clearRect(0, 0, c.width, c.height);
    ctx.fillStyle = '#e5e7eb';
    ctx.fillRect(0, 5, c.width, 4);
    for (const run of this.runs) {
      for (const e of run.events || []) {
        ctx.fillStyle = EVENT_COLOURS[e.type] || '#6b7280';
        ctx.fillRect((e.t / this.tEnd) * (c.width - 2), 0, 2, c.height);
      }
    }
  }

  seek(t) {
    this.time = Math.max(0, Math.min(this.tEnd, t));
    this.slider.value = String(Math.round((this.time / this.tEnd) * 1000));
    this.label.textContent = `${this.time.toFixed(1)} s`;
    this.redraw();
  }

  redraw() {
    for (const c of this.cards) c.draw(this.time);
  }

  toggle() {
    if (this.timer) {
      cancelAnimationFrame(this.timer);
      this.timer = null;
      this.playButton.textContent = 'play';
      return;
    }
    this.playButton.textContent = 'pause';
    let last = performance.now();
    const step = (now) => {
      const dt = (now - last) / 1000;
      last = now;
      const next = this.time + dt * 2; // 2x real time
      this.seek(next > this.tEnd ? 0 : next);
      this.timer = requestAnimationFrame(step);
    };
    this.timer = requestAnimationFrame(step);
  }
}
