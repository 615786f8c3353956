// Assembles the page template of `arena report`: dist/report.html, one self-contained HTML file with the
// CSS and one script bundle (src/app.js with three.js and OrbitControls from node_modules, minified by
// esbuild) inlined. The C++ side (src/io/report.cpp) fills its two markers, the title and the data.
// Run after `npm ci`: node build.mjs
import { mkdirSync, readFileSync, renameSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';

const here = dirname(fileURLToPath(import.meta.url));
const read = (p) => readFileSync(join(here, p), 'utf8');
const MARKERS = ['__ARENA_REPORT_TITLE__', '__ARENA_REPORT_DATA__'];

const bundle = await build({
  entryPoints: [join(here, 'src/app.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  write: false,
  legalComments: 'eof',
  logLevel: 'warning',
});
let script = bundle.outputFiles[0].text;
// "</script" inside the inlined code would close the element; "<\/script" means the same in JS strings,
// template literals and regular expressions (and cannot occur elsewhere).
script = script.replace(/<\/(script)/gi, '<\\/$1');
const style = read('src/report.css');
let page = read('src/template.html');
for (const [placeholder, value] of [['/*ARENA_STYLE*/', style], ['/*ARENA_SCRIPT*/', script]]) {
  const at = page.indexOf(placeholder);
  if (at < 0 || page.indexOf(placeholder, at + 1) >= 0) throw new Error(`src/template.html: ${placeholder} must appear once`);
  page = page.slice(0, at) + value + page.slice(at + placeholder.length);
}
for (const marker of MARKERS) {
  const count = page.split(marker).length - 1;
  if (count !== 1) throw new Error(`dist/report.html: the marker ${marker} appears ${count} times, must be once`);
}
mkdirSync(join(here, 'dist'), { recursive: true });
const out = join(here, 'dist/report.html');
const temporary = `${out}.tmp.${process.pid}`;
writeFileSync(temporary, page);
renameSync(temporary, out);
console.log(`web: dist/report.html (${(page.length / 1024).toFixed(0)} KiB, script ${(script.length / 1024).toFixed(0)} KiB)`);
