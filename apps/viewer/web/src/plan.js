// Plan panel: lists the trajectories of a manipulation plan and, when the server posed the robot
// along them (view.plan_view, docs/viewer.md), plays them in the 3D view on a timeline.
import { el, section } from './dom.js';

export class PlanPlayer {
  constructor(root, view, s3) {
    this.s3 = s3;
    const trajectories = view.plan.trajectories || [];
    this.frames = view.plan_view?.trajectories || [];
    const list = el('ul', {}, trajectories.map((t, i) => {
      const n = t.waypoints?.length ?? t.times?.length ?? 0;
      return el('li', {}, `${t.name ?? t.task ?? `trajectory ${i}`}: ${t.agent ?? t.robot ?? ''} ${n} waypoints`);
    }));
    const panel = section(`Plan (${trajectories.length} trajectories)`, { id: 'plan-panel' }, list);
    if (this.frames.length) {
      this.select = el('select', { id: 'plan-trajectory', onchange: () => this.show(0) },
        this.frames.map((t, i) => el('option', { value: i }, t.name ?? `trajectory ${i}`)));
      this.slider = el('input', { type: 'range', id: 'plan-scrub', min: 0, max: 1000, value: 0, oninput: () => this.show(Number(this.slider.value) / 1000) });
      this.play = el('button', { id: 'plan-play', onclick: () => this.toggle() }, 'play');
      panel.append(el('div', {}, this.select, ' ', this.play), this.slider);
    } else {
      panel.append(el('p', { class: 'muted' }, 'No posed frames in the view document: listed only.'));
    }
    root.append(panel);
  }

  current() {
    return this.frames[Number(this.select.value)];
  }

  show(u) {
    const t = this.current();
    if (!t || !t.frames.length) return;
    const times = t.times;
    const target = times[0] + u * (times[times.length - 1] - times[0]);
    let k = 0;
    while (k + 1 < times.length && times[k + 1] <= target) ++k;
    this.s3.poseBodies(t.frames[k]);
  }

  toggle() {
    if (this.timer) {
      clearInterval(this.timer);
      this.timer = null;
      this.play.textContent = 'play';
      return;
    }
    this.play.textContent = 'pause';
    this.timer = setInterval(() => {
      const v = (Number(this.slider.value) + 10) % 1001;
      this.slider.value = v;
      this.show(v / 1000);
    }, 40);
  }
}
