// Builds the page into the folder given as the first argument (default dist/):
// app.js (bundled with three.js, minified), app.css (minified), index.html (copied).
// The semcell binary embeds dist/; a Rust test rebuilds into a temp folder and checks
// that the committed dist/ is what these sources build to.
import { build } from 'esbuild';
import { copyFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';

const out = process.argv[2] || 'dist';
mkdirSync(out, { recursive: true });
const common = { bundle: true, minify: true, legalComments: 'eof', logLevel: 'warning', charset: 'utf8' };
await build({ ...common, entryPoints: ['src/main.js'], outfile: join(out, 'app.js'), format: 'iife', target: 'es2020' });
await build({ ...common, entryPoints: ['src/app.css'], outfile: join(out, 'app.css') });
copyFileSync('src/index.html', join(out, 'index.html'));
