// Bundles the viewer's front end into OUTDIR/{index.html, viewer.js, viewer.css} (no CDN at run
// time: three.js and uPlot are inside viewer.js / viewer.css). Usage: node build.mjs [--outdir DIR]
import { build } from 'esbuild';
import { copyFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const i = process.argv.indexOf('--outdir');
const outdir = i > 0 ? process.argv[i + 1] : join(here, 'dist');
mkdirSync(outdir, { recursive: true });
await build({
  entryPoints: { viewer: join(here, 'src/main.js') },
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['chrome100', 'firefox100', 'safari15'],
  outdir,
  legalComments: 'none',
  logLevel: 'warning',
});
copyFileSync(join(here, 'index.html'), join(outdir, 'index.html'));
