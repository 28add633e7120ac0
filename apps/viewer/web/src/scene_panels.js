// Side panels of the 3D view: map toggles per agent, effort level, support / open-side cells, the
// least-effort table, the picked object's efforts and blockers, and the later layers' data
// (facts, affordance candidates, plans) when the view document carries them.
import { el, table, section, checkbox } from './dom.js';
import { LEVEL_COLOURS } from './scene3d.js';
import { PlanPlayer } from './plan.js';

const fmtActions = (a) => (a && a.length ? a.join(', ') : '—');

export class ScenePanels {
  constructor(root, view, s3) {
    this.root = root;
    this.view = view;
    this.s3 = s3;
    this.picked = null;
    this.showOccluders = true;
    this.showObstructors = true;
    const persp = view.perspective;
    if (persp) {
      root.append(this.mapsPanel(persp));
      this.efforts = section('Picked object', { id: 'picked-panel' }, el('p', { class: 'muted' }, 'Click an object in the view or a row below.'));
      root.append(this.efforts);
      root.append(this.leastEffortPanel(persp));
    }
    if (view.facts) root.append((this.factsPanel = section('Facts', { id: 'facts-panel' })));
    if (view.affordances) root.append(this.affordancePanel(view.affordances));
    if (view.plan) this.plan = new PlanPlayer(root, view, s3);
    this.renderFacts();
    s3.onPick = (name) => this.pick(name);
  }

  mapsPanel(persp) {
    const levels = persp.levels || [];
    const rows = persp.agents.map((a) => {
      const boxes = [];
      if (a.clouds?.see) boxes.push(checkbox(`cloud-${a.id}-see`, 'see', false, (on) => this.toggle(`${a.id}/see`, on)));
      for (const side of Object.keys(a.clouds?.reach || {})) {
        boxes.push(checkbox(`cloud-${a.id}-reach-${side}`, `reach ${side}`, false, (on) => this.toggle(`${a.id}/reach/${side}`, on)));
      }
      return el('div', { class: 'agent-maps' }, el('strong', {}, a.id), ' ', boxes);
    });
    const select = el(
      'select',
      { id: 'effort-level', onchange: () => this.applyLevel() },
      levels.map((l, i) => el('option', { value: i, selected: i === this.s3.maxLevel }, `${i}: ${l.see} / ${l.reach}`)),
    );
    this.onlyLevel = el('input', { type: 'checkbox', id: 'only-level', onchange: () => this.applyLevel() });
    this.levelSelect = select;
    const legend = el(
      'div',
      { class: 'legend' },
      'see:',
      LEVEL_COLOURS.see.map((c, i) => [el('span', { style: `background:${c}` }), String(i)]),
      ' reach:',
      LEVEL_COLOURS.reach.map((c, i) => [el('span', { style: `background:${c}` }), String(i)]),
    );
    this.cellCount = el('span', { id: 'cell-count', class: 'muted' }, '0 cells shown');
    return section(
      'Mightability maps',
      { id: 'maps-panel' },
      rows,
      el('div', {}, 'effort up to ', select, ' ', el('label', { class: 'check' }, this.onlyLevel, ' only this level')),
      legend,
      el('div', {}, checkbox('support-cells', 'support cells', false, (on) => this.s3.setSupport(on)),
        checkbox('open-side-cells', 'open-side cells', false, (on) => this.s3.setOpenSide(on))),
      this.cellCount,
      el('p', { class: 'muted' }, `grid ${persp.grid.dims.join(' × ')} at ${persp.grid.cell} m; maps ${persp.timing_ms?.maps?.toFixed?.(1) ?? '?'} ms`),
    );
  }

  toggle(key, on) {
    this.s3.setLayer(key, on);
    this.updateCount();
  }

  applyLevel() {
    this.s3.setLevel(Number(this.levelSelect.value), this.onlyLevel.checked);
    this.updateCount();
  }

  updateCount() {
    this.cellCount.textContent = `${this.s3.visibleCells().toLocaleString('en')} cells shown`;
  }

  leastEffortPanel(persp) {
    const objects = persp.agents[0]?.objects.map((o) => o.id) || [];
    const header = ['object', ...persp.agents.flatMap((a) => [`${a.id} see`, `${a.id} reach`])];
    this.leastRows = new Map();
    const rows = objects.map((id) => {
      const cells = persp.agents.flatMap((a) => {
        const o = a.objects.find((x) => x.id === id);
        return [el('td', {}, o.see.effort), el('td', {}, o.reach.effort + (o.reach.hand ? ` (${o.reach.hand})` : ''))];
      });
      const tr = el('tr', { class: 'pickable', 'data-object': id, onclick: () => this.pick(id) }, el('td', {}, id), cells);
      this.leastRows.set(id, tr);
      return tr;
    });
    return section('Least feasible effort', { id: 'least-effort-panel' }, table(header, rows, { id: 'least-effort-table' }));
  }

  pick(name) {
    const persp = this.view.perspective;
    this.picked = name;
    this.s3.clearHighlights();
    for (const [id, tr] of this.leastRows || []) tr.classList.toggle('selected', id === name);
    const isObject = persp && persp.agents[0]?.objects.some((o) => o.id === name);
    if (!name || !isObject) {
      this.efforts.replaceChildren(el('h2', {}, 'Picked object'),
        el('p', { class: 'muted' }, name ? `${name} is not an object of the maps.` : 'Nothing picked.'));
      if (name) this.s3.highlight(name, 'picked');
      this.renderFacts();
      return;
    }
    const rows = [];
    const occluders = new Set();
    const obstructors = new Set();
    for (const a of persp.agents) {
      const o = a.objects.find((x) => x.id === name);
      (o.see.occluders || []).forEach((x) => occluders.add(x));
      (o.reach.obstructors || []).forEach((x) => obstructors.add(x));
      rows.push(
        el('tr', { 'data-agent': a.id },
          el('td', {}, a.id),
          el('td', { class: 'see-effort' }, o.see.effort, el('div', { class: 'muted' }, fmtActions(o.see.actions))),
          el('td', { class: 'reach-effort' }, o.reach.effort + (o.reach.hand ? ` (${o.reach.hand})` : ''),
            el('div', { class: 'muted' }, fmtActions(o.reach.actions))),
          el('td', {}, (o.see.occluders || []).join(', ') || '—', ' / ', (o.reach.obstructors || []).join(', ') || '—')),
      );
    }
    this.blockers = { occluders: [...occluders], obstructors: [...obstructors] };
    this.efforts.replaceChildren(
      el('h2', {}, `Picked: ${name}`),
      table(['agent', 'see (actions)', 'reach (actions)', 'occluders / obstructors'], rows, { id: 'efforts-table' }),
      el('div', {},
        checkbox('show-occluders', `occluders (${occluders.size})`, this.showOccluders, (on) => ((this.showOccluders = on), this.paintBlockers())),
        checkbox('show-obstructors', `obstructors (${obstructors.size})`, this.showObstructors, (on) => ((this.showObstructors = on), this.paintBlockers()))),
    );
    this.paintBlockers();
    this.renderFacts();
  }

  paintBlockers() {
    this.s3.clearHighlights();
    if (this.showOccluders) this.blockers.occluders.forEach((x) => this.s3.highlight(x, 'occluder'));
    if (this.showObstructors) this.blockers.obstructors.forEach((x) => this.s3.highlight(x, 'obstructor'));
    this.s3.highlight(this.picked, 'picked');
  }

  renderFacts() {
    if (!this.factsPanel) return;
    const facts = this.view.facts.facts || [];
    const shown = this.picked ? facts.filter((f) => f.subject === this.picked || f.target === this.picked) : facts;
    const rows = shown.slice(0, 400).map((f) =>
      el('tr', {}, el('td', {}, f.subject ?? ''), el('td', {}, f.predicate ?? ''), el('td', {}, f.target ?? ''),
        el('td', {}, f.value === undefined ? '' : typeof f.value === 'object' ? JSON.stringify(f.value) : String(f.value))));
    this.factsPanel.replaceChildren(
      el('h2', {}, `Facts${this.picked ? ` about ${this.picked}` : ''} (${shown.length})`),
      table(['subject', 'predicate', 'target', 'value'], rows, { id: 'facts-table' }),
    );
  }

  affordancePanel(aff) {
    const cands = aff.candidates || [];
    this.s3.setAffordances(cands);
    const rows = cands.slice(0, 200).map((c, i) =>
      el('tr', {}, el('td', {}, String(i)), el('td', {}, c.xyz.map((v) => v.toFixed(3)).join(', ')),
        el('td', {}, (c.weight ?? 0).toFixed(3)), el('td', {}, c.support ?? '')));
    return section(`Affordance candidates (${cands.length})`, { id: 'affordances-panel' },
      el('p', { class: 'muted' }, 'Spheres in the view, red (low weight) to green (high).'),
      table(['#', 'xyz (m)', 'weight', 'support'], rows));
  }
}
