// Bundles the Manager's pages with esbuild into one folder the robot process serves
// (default: ../../../build/web, beside build/activa). Nothing generated is committed.
//   node build.mjs [--outdir DIR] [--dev]
import * as esbuild from 'esbuild';
import { cpSync, mkdirSync, rmSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const at = args.indexOf('--outdir');
const outdir = resolve(at >= 0 ? args[at + 1] : join(here, '../../../build/web'));
const dev = args.includes('--dev');

// Only what this script writes is removed: --outdir may point anywhere.
for (const f of ['chunks', 'app.js', 'app.js.LEGAL.txt', 'index.html', 'style.css']) rmSync(join(outdir, f), { recursive: true, force: true });
mkdirSync(outdir, { recursive: true });
const result = await esbuild.build({
  entryPoints: [join(here, 'src/main.js')],
  outdir,
  bundle: true,
  splitting: true,  // pages other than the first load their code (and the editor) on demand
  format: 'esm',
  target: 'es2022',
  minify: !dev,
  sourcemap: dev ? 'inline' : false,
  entryNames: 'app',
  chunkNames: 'chunks/[name]-[hash]',
  metafile: true,
  legalComments: 'linked',
  logLevel: 'warning',
});
for (const f of ['index.html', 'style.css']) cpSync(join(here, 'src', f), join(outdir, f));
const bytes = Object.values(result.metafile.outputs).reduce((n, o) => n + o.bytes, 0);
console.log(`manager web: ${Object.keys(result.metafile.outputs).length} files, ${(bytes / 1024).toFixed(0)} KiB of script in ${outdir}`);
