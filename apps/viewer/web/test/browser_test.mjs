// Browser tests of the viewer in headless Debian Chromium driven by playwright-core (run by ctest
// as `viewer_browser`). Exit 77 = skipped, with the reason on stdout. Screenshots go to
// $MANAVA_ARTEFACTS (default: ./viewer-artefacts).
//   1. `manava view --run NAV.json`: loads with no console errors, the 3D canvas is not blank,
//      toggling a reach map changes the picture, clicking an object shows its efforts (checked
//      against /data/view.json), the run timeline scrubs and the robot moves (in the pixels).
//   2. the report.html of `manava demo`, opened from disk: 3D scene and plots render.
import { spawn, execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { decodePng, pixelStats, differingPixels, colourCentroid } from './png.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, '../../../..');
const exe = process.env.MANAVA_EXE;
const chromium = process.env.MANAVA_CHROMIUM || '/usr/bin/chromium';
const artefacts = process.env.MANAVA_ARTEFACTS || resolve('viewer-artefacts');

function skip(reason) {
  console.log(`SKIPPED: ${reason}`);
  process.exit(77);
}
if (!existsSync(chromium)) skip(`no Chromium at ${chromium} (scripts/install-deps.sh installs Debian's chromium)`);
if (process.env.MANAVA_VIEWER_BUNDLED === 'OFF') skip('the front end was not bundled (no Node.js/npm at configure time; run scripts/build.sh)');
let playwright;
try {
  playwright = await import('playwright-core');
} catch {
  skip('playwright-core is not installed in apps/viewer/web (run `npm ci` there, as scripts/build.sh does)');
}
if (!exe || !existsSync(exe)) {
  console.error(`MANAVA_EXE not set or missing: ${exe}`);
  process.exit(1);
}

let failures = 0;
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures++;
};
mkdirSync(artefacts, { recursive: true });
const work = mkdtempSync(join(tmpdir(), 'manava-browser-'));
const t0 = Date.now();

// Fixtures: a navigation run with people (scripted corridor scenario through the CLI) and the demo.
const nav = execFileSync(exe, ['navigate', join(repo, 'data/maps/corridor_door_hall.yaml'), '--from', '1,1', '--to', '28,8', '--json'], { maxBuffer: 1 << 28 }).toString();
writeFileSync(join(work, 'nav.json'), nav);
const hall = join(repo, 'data/guide/hall/map.yaml');
const guide = execFileSync(exe, ['guide', hall, '--from', '2,4', '--to', '26,4', '--person', 'leave', '--json'], { maxBuffer: 1 << 28 }).toString();
writeFileSync(join(work, 'guide.json'), guide);
execFileSync(exe, ['demo', '--out', join(work, 'demo')], { stdio: ['ignore', 'ignore', 'inherit'] });
console.log(`fixtures in ${((Date.now() - t0) / 1000).toFixed(1)} s`);

function startServer(args) {
  return new Promise((resolvePromise, reject) => {
    const child = spawn(exe, ['view', '--port', '0', ...args], { stdio: ['ignore', 'pipe', 'inherit'] });
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/serving (http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) resolvePromise({ child, url: m[1] });
    });
    child.on('exit', (code) => reject(new Error(`manava view exited with ${code}: ${out}`)));
  });
}

const browser = await playwright.chromium.launch({
  executablePath: chromium,
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});

async function openPage(url) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  await page.goto(url);
  try {
    await page.waitForSelector('body[data-ready="1"]', { state: 'attached', timeout: 20000 });
  } catch (err) {
    throw new Error(`${url} never became ready: ${errors.join(' | ') || err.message}`);
  }
  return { page, errors };
}

async function shot(locator, name) {
  const buf = await locator.screenshot({ path: join(artefacts, name) });
  return decodePng(buf);
}

// The later layers' documents: the real `manava facts` / `manava affordances` output where this
// build has those commands, else small documents in the shapes docs/viewer.md names.
const sceneFile = join(repo, 'data/scenes/table-two-humans-pr2.yaml');
const realJson = (args) => {
  try {
    return JSON.parse(execFileSync(exe, args, { stdio: ['ignore', 'pipe', 'ignore'], maxBuffer: 1 << 28 }).toString());
  } catch {
    return null;
  }
};
const facts = realJson(['facts', sceneFile, '--json']) || { facts: [
  { subject: 'human1', predicate: 'can_see', target: 'box', value: true },
  { subject: 'box', predicate: 'is_on', target: 'table', value: true },
  { subject: 'human2', predicate: 'can_reach', target: 'bottle', value: false }] };
const affordances = realJson(['affordances', sceneFile, '--task', 'give', '--performer', 'pr2', '--target', 'human1', '--object', 'bottle', '--json'])
  || { candidates: [0, 1, 2, 3, 4].map((i) => ({ xyz: [-0.2 + 0.1 * i, 0.0, 0.8], weight: i / 4, support: 'table' })) };
console.log(`facts: ${facts.facts.length}, affordance candidates: ${affordances.candidates.length}`);
const plan = { trajectories: [{ name: 'swing', agent: 'pr2', joint_names: ['r_shoulder_pan', 'r_shoulder_lift'],
  waypoints: [{ t: 0, q: [-0.6, 0.0] }, { t: 1, q: [0.0, 0.4] }, { t: 2, q: [0.6, 0.8] }] }] };
for (const [name, doc] of Object.entries({ facts, affordances, plan })) writeFileSync(join(work, `${name}.json`), JSON.stringify(doc));
const server = await startServer(['--run', join(work, 'nav.json'), '--run', join(work, 'guide.json'), '--map', hall,
  '--facts', join(work, 'facts.json'), '--affordances', join(work, 'affordances.json'), '--plan', join(work, 'plan.json')]);
try {
  // --- 1. the served viewer ---
  const { page, errors } = await openPage(server.url);
  const view = await (await fetch(`${server.url}data/view.json`)).json();
  const canvas = page.locator('#scene-canvas canvas');
  const base = await shot(canvas, 'viewer-3d.png');
  const stats = pixelStats(base);
  check(stats.nonBackground > 0.2 && stats.colours > 200, `3D canvas not blank (${(100 * stats.nonBackground).toFixed(0)} % off background, ${stats.colours} colours)`);

  const human = view.perspective.agents.find((a) => a.clouds?.reach?.right) || view.perspective.agents[0];
  const side = Object.keys(human.clouds.reach)[0];
  await page.selectOption('#effort-level', '3'); // up to Whole_Body: every cell of the map
  await page.click(`#cloud-${human.id}-reach-${side}`);
  const reach = await shot(canvas, 'viewer-reach.png');
  const changed = differingPixels(base, reach);
  check(changed > 2000, `toggling ${human.id}'s ${side} reach map changes the picture (${changed} pixels)`);
  const shown = await page.textContent('#cell-count');
  check(Number(shown.replace(/\D/g, '')) === human.clouds.reach[side].cells.length, `cell count shown (${shown}) = cells of the map (${human.clouds.reach[side].cells.length})`);
  await page.selectOption('#effort-level', '1');
  const upToArm = human.clouds.reach[side].level.filter((l) => l <= 1).length;
  const shownArm = Number((await page.textContent('#cell-count')).replace(/\D/g, ''));
  check(shownArm === upToArm && upToArm < human.clouds.reach[side].cells.length, `effort level 1 shows only its cells (${shownArm} = ${upToArm})`);
  await page.selectOption('#effort-level', '3');
  await page.click(`#cloud-${human.id}-reach-${side}`);
  const off = await shot(canvas, 'viewer-reach-off.png');
  check(differingPixels(base, off) < 50, 'toggling it off restores the picture');

  // Every map of every agent at once: frame time on the CPU rasteriser (reported, not asserted).
  const perf = await page.evaluate(() => {
    const s3 = window.__manava.scene3d;
    for (const key of s3.layers.keys()) s3.enabled.add(key);
    s3.setLevel(3, false);
    const gl = s3.renderer.getContext();
    const px = new Uint8Array(4);
    s3.render(); // warm-up (buffers uploaded, shaders compiled)
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const t = performance.now();
    s3.render();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px); // waits for the frame
    const ms = performance.now() - t;
    const cells = s3.visibleCells();
    s3.enabled.clear();
    s3.applyLayers();
    return { cells, ms };
  });
  console.log(`info every map shown: ${perf.cells} cells, ${perf.ms.toFixed(1)} ms per frame (SwiftShader, CPU)`);
  check(perf.cells > 200000, `all maps together exceed 200k cells (${perf.cells})`);

  // Click each object at its projected centre until one is picked (a nearer body may cover one).
  let picked = null;
  for (const o of view.perspective.agents[0].objects) {
    const p = await page.evaluate((id) => window.__manava.scene3d.projectEntity(id), o.id);
    await page.mouse.click(p.x, p.y);
    const title = await page.textContent('#picked-panel h2');
    if (title === `Picked: ${o.id}`) {
      picked = o.id;
      break;
    }
  }
  check(picked !== null, `clicking an object in the 3D view picks it (${picked})`);
  if (picked) {
    await shot(page.locator('body'), 'viewer-picked.png');
    for (const a of view.perspective.agents) {
      const o = a.objects.find((x) => x.id === picked);
      const see = await page.textContent(`#efforts-table tr[data-agent="${a.id}"] td.see-effort`);
      const reachCell = await page.textContent(`#efforts-table tr[data-agent="${a.id}"] td.reach-effort`);
      check(see.startsWith(o.see.effort) && reachCell.startsWith(o.reach.effort), `${a.id}: efforts shown for ${picked} (${o.see.effort} / ${o.reach.effort})`);
    }
  }

  // --- the later layers' panels ---
  const about = facts.facts.filter((f) => !picked || f.subject === picked || f.target === picked).length;
  const factRows = await page.locator('#facts-table tbody tr').count();
  check(factRows === Math.min(400, about) && about > 0, `the facts panel lists the facts about the picked object (${factRows})`);
  const candRows = await page.locator('#affordances-panel tbody tr').count();
  check(candRows === Math.min(200, affordances.candidates.length), `the affordance panel lists the candidates (${candRows})`);
  const beforePlan = await shot(canvas, 'viewer-plan-start.png');
  await page.$eval('#plan-scrub', (el) => {
    el.value = '1000';
    el.dispatchEvent(new Event('input'));
  });
  const afterPlan = await shot(canvas, 'viewer-plan-end.png');
  const moved = differingPixels(beforePlan, afterPlan);
  check(moved > 300, `scrubbing the plan moves the robot's arm (${moved} pixels)`);

  // --- the run view: scrub and play ---
  await page.click('#tab-runs');
  const map = page.locator('#run-map-0');
  const robotColour = [21, 128, 61];
  const start = await shot(map, 'viewer-run-start.png');
  const c0 = colourCentroid(start, robotColour);
  await page.$eval('#run-scrub', (el) => {
    el.value = '600';
    el.dispatchEvent(new Event('input'));
  });
  const later = await shot(map, 'viewer-run-scrubbed.png');
  const c1 = colourCentroid(later, robotColour);
  const label = await page.textContent('#run-time');
  check(c0 && c1 && Math.hypot(c1.x - c0.x, c1.y - c0.y) > 30, `scrubbing moves the robot on the map (${c0 && c1 ? Math.hypot(c1.x - c0.x, c1.y - c0.y).toFixed(0) : '?'} px; ${label})`);
  const tEnd = view.runs[0].robot[view.runs[0].robot.length - 1][0];
  check(Math.abs(parseFloat(label) - 0.6 * tEnd) < 0.15, `the time label follows the slider (${label} of ${tEnd.toFixed(1)} s)`);
  await page.click('#run-play');
  await page.waitForTimeout(600);
  await page.click('#run-play');
  const after = parseFloat(await page.textContent('#run-time'));
  check(after > parseFloat(label) + 0.2 || after < parseFloat(label), `play advances the timeline (${label} -> ${after} s)`);
  // The guide run (card 1) has its person in view: the proximity regions are drawn around it.
  const withRegions = await shot(page.locator('#run-map-1'), 'viewer-run-regions.png');
  await page.click('#show-regions');
  const noRegions = await shot(page.locator('#run-map-1'), 'viewer-run-no-regions.png');
  await page.click('#show-regions');
  const regionPixels = differingPixels(withRegions, noRegions, 8);
  check(regionPixels > 300, `people's regions toggle on the map (${regionPixels} pixels)`);
  const plots = await page.locator('#pane-runs .uplot').count();
  check(plots >= 2, `metric plots drawn (${plots})`);
  await shot(page.locator('body'), 'viewer-run.png');
  check(errors.length === 0, `no console errors in the viewer${errors.length ? `: ${errors.join(' | ')}` : ''}`);
  await page.close();
} finally {
  server.child.kill('SIGTERM');
}

// --- 2. report.html from disk ---
{
  const file = join(work, 'demo', 'report.html');
  check(existsSync(file), 'manava demo wrote report.html');
  const { page, errors } = await openPage(pathToFileURL(file).href);
  const img = await shot(page.locator('#scene-canvas canvas'), 'report-3d.png');
  const s = pixelStats(img);
  check(s.nonBackground > 0.2 && s.colours > 200, `report.html renders the 3D scene (${(100 * s.nonBackground).toFixed(0)} % off background)`);
  // Panels follow the data: the facts panel when the demo has a facts section, no affordance or plan panel.
  const demoJson = JSON.parse(readFileSync(join(work, 'demo', 'demo.json'), 'utf8'));
  const factsShown = await page.locator('#facts-panel').count();
  check(factsShown === (demoJson.sections.facts ? 1 : 0), `report.html's facts panel follows the demo's facts section (${factsShown})`);
  const absent = await page.locator('#affordances-panel, #plan-panel').count();
  check(absent === 0, 'panels of layers without data are hidden');
  await page.click('#tab-runs');
  const runs = await page.locator('#pane-runs .run-card').count();
  const plots = await page.locator('#pane-runs .uplot').count();
  check(runs >= 4 && plots === 2 * runs, `report.html shows the navigation and guide runs with plots (${runs} runs, ${plots} plots)`);
  const plotImg = await shot(page.locator('#pane-runs .uplot canvas').first(), 'report-plot.png');
  check(pixelStats(plotImg).nonBackground > 0.01, 'a plot has a curve');
  await shot(page.locator('body'), 'report-runs.png');
  await page.click('#tab-report');
  const timings = await page.locator('#timings-table tbody tr').count();
  check(timings >= 2, `report.html plots the timings against the thesis (${timings} rows)`);
  check(errors.length === 0, `no console errors in report.html${errors.length ? `: ${errors.join(' | ')}` : ''}`);
}

await browser.close();
rmSync(work, { recursive: true, force: true });
console.log(`${failures ? 'FAILED' : 'passed'} in ${((Date.now() - t0) / 1000).toFixed(1)} s; screenshots in ${artefacts}`);
process.exit(failures ? 1 : 0);
