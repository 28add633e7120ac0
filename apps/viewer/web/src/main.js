// Entry point of the viewer page. The view document (docs/viewer.md) comes inlined in the page
// (report.html) or from the server (/data/view.json); each part of it gets a tab, and a tab whose
// data is absent is not shown.
import './viewer.css';
import 'uplot/dist/uPlot.min.css';
import { el } from './dom.js';
import { Scene3D } from './scene3d.js';
import { ScenePanels } from './scene_panels.js';
import { RunView } from './run2d.js';
import { ReportView } from './report.js';

async function loadView() {
  const inline = document.getElementById('manava-view');
  if (inline) return JSON.parse(inline.textContent);
  const res = await fetch('data/view.json');
  if (!res.ok) throw new Error(`data/view.json: HTTP ${res.status}`);
  return res.json();
}

function tabs(root, entries) {
  const bar = el('nav', { class: 'tabs' });
  const body = el('div', { class: 'tab-body' });
  root.append(bar, body);
  const shown = {};
  let current = null;
  const select = (key) => {
    for (const e of entries) {
      e.button.classList.toggle('active', e.key === key);
      e.pane.hidden = e.key !== key;
    }
    current = key;
    const e = entries.find((x) => x.key === key);
    if (!shown[key]) {
      shown[key] = true;
      e.build(e.pane);
    }
    e.onShow?.();
  };
  for (const e of entries) {
    e.button = el('button', { id: `tab-${e.key}`, onclick: () => select(e.key) }, e.title);
    e.pane = el('div', { class: 'tab-pane', id: `pane-${e.key}` });
    e.pane.hidden = true;
    bar.append(e.button);
    body.append(e.pane);
  }
  if (entries.length) select(entries[0].key);
  return { select, current: () => current };
}

async function main() {
  const app = document.getElementById('app');
  const api = (window.__manava = { ready: false, errors: [] });
  let view;
  try {
    view = await loadView();
  } catch (err) {
    app.replaceChildren(el('p', { class: 'error' }, `Could not load the view: ${err.message}`));
    throw err;
  }
  api.view = view;
  app.replaceChildren();
  const header = el('header', {}, el('h1', {}, view.title || 'manava view'));
  app.append(header);
  const entries = [];
  if (view.scene) {
    entries.push({
      key: 'scene',
      title: '3D scene',
      build: (pane) => {
        const wrap = el('div', { class: 'scene-layout' });
        const canvasBox = el('div', { class: 'scene-canvas', id: 'scene-canvas' });
        const side = el('aside', { class: 'side' });
        wrap.append(canvasBox, side);
        pane.append(wrap);
        const s3 = new Scene3D(canvasBox, view);
        api.scene3d = s3;
        api.panels = new ScenePanels(side, view, s3);
      },
      onShow: () => api.scene3d?.resize(),
    });
  }
  if (view.runs && view.runs.length) {
    entries.push({
      key: 'runs',
      title: 'Navigation & guide runs',
      build: (pane) => {
        api.runs = new RunView(pane, view.runs.map((r) => ({ ...r, map: typeof r.map === 'string' ? view.maps[r.map] : r.map })));
      },
      onShow: () => api.runs?.resize(),
    });
  }
  if (view.report) {
    entries.push({ key: 'report', title: 'Report', build: (pane) => (api.report = new ReportView(pane, view)) });
  }
  api.tabs = tabs(app, entries);
  // Every tab is built once up front so tests and the report can reach them without clicks.
  for (const e of entries.slice(1)) {
    api.tabs.select(e.key);
  }
  if (entries.length) api.tabs.select(entries[0].key);
  api.ready = true;
  document.body.dataset.ready = '1';
}

window.addEventListener('error', (e) => window.__manava?.errors.push(String(e.message)));
if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', main);
else main();
