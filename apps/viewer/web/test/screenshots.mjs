// Regenerates the README's screenshots (docs/images/viewer.png, docs/images/report.png) in headless
// Chromium. Run through scripts/viewer-screenshots.sh after a build.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, '../../../..');
const exe = process.env.MANAVA_EXE || join(repo, 'build/bin/manava');
const out = process.env.MANAVA_SCREENSHOTS || join(repo, 'docs/images');
const work = mkdtempSync(join(tmpdir(), 'manava-shots-'));

execFileSync(exe, ['view', '--html', join(work, 'view.html')]);
execFileSync(exe, ['demo', '--out', join(work, 'demo')], { stdio: 'ignore' });
const browser = await chromium.launch({
  executablePath: process.env.MANAVA_CHROMIUM || '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
});
const open = async (file) => {
  const page = await browser.newPage({ viewport: { width: 1280, height: 760 } });
  await page.goto(pathToFileURL(file).href);
  await page.waitForSelector('body[data-ready="1"]', { state: 'attached' });
  return page;
};

// The viewer: human1's right-hand reach map up to Arm_Torso, the bottle picked.
const view = await open(join(work, 'view.html'));
await view.selectOption('#effort-level', '2');
await view.click('#cloud-human1-reach-right');
await view.click('#least-effort-table tr[data-object="bottle"]');
await view.screenshot({ path: join(out, 'viewer.png') });

// The demo's report.html: the navigation comparison and the guided tours, half-way through.
const report = await open(join(work, 'demo', 'report.html'));
await report.click('#tab-runs');
await report.$eval('#run-scrub', (el) => {
  el.value = '420';
  el.dispatchEvent(new Event('input'));
});
await report.screenshot({ path: join(out, 'report.png') });
await browser.close();
rmSync(work, { recursive: true, force: true });
console.log(`wrote ${join(out, 'viewer.png')} and ${join(out, 'report.png')}`);
