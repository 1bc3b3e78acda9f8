// End-to-end test of the operator page in headless Debian Chromium (playwright-core):
// survey -> set ontology -> find, asserting on what the page shows, checking that the
// 3D canvas is not all background, and writing a screenshot of each tab.
//
// Usage: node tests/e2e.mjs BASE_URL OUT_DIR [DYNAMIC STATIC TASK [PERCEPTION]]
// PERCEPTION: a text the page's "Perception" line must contain (e.g. "oracle").
// E2E_JOB_TIMEOUT_MS: how long a survey or reconstruction may take (default 60000).
// E2E_LIVE_INSTANCES: the instances the cell's live map holds (unset: it has none).
// Started by crates/server/tests/browser.rs (the README's test command runs it).
import { chromium } from 'playwright-core';
import { mkdtempSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const [base, out, dynamic = 'screwdriver', staticObject = 'table', task = 'screwing', perception = ''] = process.argv.slice(2);
const jobTimeout = Number(process.env.E2E_JOB_TIMEOUT_MS) || 60000;
if (!base || !out) {
  console.error('usage: node tests/e2e.mjs BASE_URL OUT_DIR [DYNAMIC STATIC TASK [PERCEPTION]]');
  process.exit(2);
}
mkdirSync(out, { recursive: true });
const profile = mkdtempSync(join(tmpdir(), 'semcell-chromium-'));
const log = (m) => console.log(`e2e: ${m}`);
const check = (ok, what) => {
  if (!ok) throw new Error(`check failed: ${what}`);
  log(`ok: ${what}`);
};

const context = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1280, height: 860 },
  args: [
    '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
    '--disable-quic', '--no-first-run', '--disable-component-update', '--disable-sync',
    // Software WebGL (SwiftShader) for the 3D view without a GPU.
    '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
  ],
});
const page = context.pages()[0] || (await context.newPage());
const errors = [];
page.on('pageerror', (e) => errors.push(e.message));
page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
page.on('response', (r) => r.status() >= 400 && errors.push(`${r.status()} ${r.url()}`));
const phase = () => page.locator('#phase').textContent();
const waitPhase = (p, timeout = jobTimeout) =>
  page.waitForFunction((want) => document.getElementById('phase').textContent === want, p, { timeout });
const tab = async (name) => {
  await page.click(`.tabs button[data-tab="${name}"]`);
  await page.waitForTimeout(150);
};
const shot = (name) => page.screenshot({ path: join(out, `${name}.png`) });

try {
  await page.goto(base);
  await page.waitForFunction(() => ['idle', 'ready'].includes(document.getElementById('phase').textContent));
  const startPhase = await phase();
  log(`start phase ${startPhase}`);
  await page.waitForFunction(() => document.getElementById('about').textContent.includes('Perception'));
  const about = await page.locator('#about').textContent();
  check(about.includes(perception), `the page says what perceives: "${about}"`);
  if (startPhase === 'idle') {
    check(await page.locator('#reconstruct').isDisabled(), 'Reconstruct disabled before any survey');
  }
  check(await page.locator('#survey').isEnabled(), 'Survey enabled');

  // Survey.
  await page.click('#survey');
  await waitPhase('surveying', 10000).catch(() => {}); // may be too quick to see
  check(await page.locator('#reconstruct').isDisabled() || (await phase()) === 'ready', 'Reconstruct disabled while surveying');
  await waitPhase('ready');
  await page.waitForFunction(() => document.querySelectorAll('#det-rows tr').length > 0);
  const statics = await page.locator('#det-rows tr td:first-child').allTextContents();
  check(statics.includes(staticObject), `survey lists ${staticObject} (got ${statics.join(', ')})`);
  await page.waitForFunction(() => document.getElementById('det-img').naturalWidth > 0);
  await shot('1-detections-survey');
  await tab('masks');
  await page.waitForFunction(() => document.getElementById('mask-img').naturalWidth > 0);
  check((await page.locator('#mask-legend').textContent()).includes(staticObject), 'mask legend names the static object');
  await shot('2-masks-survey');

  // Ontology.
  await tab('ontology');
  await page.selectOption('#ont-dynamic', dynamic);
  await page.selectOption('#ont-static', staticObject);
  await page.fill('#ont-task', task);
  await page.click('#ont-set');
  await page.waitForFunction((d) => [...document.querySelectorAll('#ont-rows td:first-child')].some((td) => td.textContent === d), dynamic);
  const row = await page.locator('#ont-rows tr').filter({ hasText: dynamic }).allTextContents();
  check(row[0].includes(staticObject) && row[0].includes(task), `relation row ${dynamic} / ${staticObject} / ${task}`);
  await shot('3-ontology');

  // Find.
  await tab('find');
  const findButton = page.locator(`#find-buttons button[data-object="${dynamic}"]`);
  check(await findButton.isEnabled(), `Find ${dynamic} enabled`);
  await findButton.click();
  await waitPhase('ready');
  const card = page.locator(`#answers article[data-object="${dynamic}"]`);
  await card.waitFor();
  const heading = await card.locator('h3').textContent();
  check(heading === `${dynamic}: found`, `answer heading "${heading}"`);
  check((await card.locator('dd[data-field="on"]').textContent()) === staticObject, `answer: on ${staticObject}`);
  check((await card.locator('dd[data-field="task"]').textContent()) === task, `answer: for ${task}`);
  const centroid = await card.locator('dd[data-field="centroid"]').textContent();
  check(/^\(-?\d+\.\d{3}, -?\d+\.\d{3}, \d+\.\d{3}\) m$/.test(centroid), `answer centroid ${centroid}`);
  await page.waitForFunction(() => document.getElementById('find-img').naturalWidth > 0);
  await shot('4-find');
  await tab('detections');
  await page.waitForFunction(() => [...document.querySelectorAll('#det-rows .tag')].some((t) => t.textContent === 'dynamic'));
  await shot('5-detections-online');
  await tab('masks');
  await page.waitForFunction((d) => document.getElementById('mask-legend').textContent.includes(d), dynamic);
  await shot('6-masks-online');

  // 3D.
  await tab('view3d');
  await page.waitForFunction(() => {
    const s = window.semcell.canvasStats();
    return s.width > 0 && s.foreground > 0.02 * s.width * s.height;
  }, null, { timeout: 30000 });
  const stats = await page.evaluate(() => window.semcell.canvasStats());
  check(stats.foreground > 0.02 * stats.width * stats.height, `3D canvas ${stats.width}x${stats.height}, ${stats.foreground} foreground pixels`);
  const legend = await page.locator('#v3d-legend').textContent();
  check(legend.includes(dynamic) && legend.includes(staticObject), '3D legend names both classes');
  // Click points until one is hit: the label and camera-frame coordinates appear.
  const canvas = await page.locator('#viewer3d canvas').boundingBox();
  let picked = null;
  for (let i = 0; i < 60 && !picked; i++) {
    const x = canvas.x + canvas.width * (0.2 + 0.6 * ((i * 7) % 11) / 10);
    const y = canvas.y + canvas.height * (0.2 + 0.6 * ((i * 3) % 7) / 6);
    await page.mouse.click(x, y);
    const text = await page.locator('#v3d-pick').textContent();
    if (text.includes('camera frame')) picked = text;
  }
  check(!!picked, `picking a point shows "${picked}"`);
  await shot('7-3d');

  // Live map: E2E_LIVE_INSTANCES instances in the cell's live map, or none (no map).
  await tab('live');
  const liveWant = process.env.E2E_LIVE_INSTANCES;
  await page.waitForFunction(() => document.getElementById('live-summary').textContent !== '' || !document.getElementById('live-empty').hidden, null, { timeout: 30000 });
  if (liveWant) {
    await page.waitForFunction((n) => document.querySelectorAll('#live-rows tr').length === n, Number(liveWant), { timeout: 30000 });
    const rows = await page.locator('#live-rows tr').allTextContents();
    check(rows.length === Number(liveWant), `live map lists ${liveWant} instances (${rows.slice(0, 3).join(' | ')} ...)`);
    await page.waitForFunction(() => {
      const s = window.semcell.liveStats();
      return s.width > 0 && s.foreground > 0.02 * s.width * s.height;
    }, null, { timeout: 30000 });
    const live = await page.evaluate(() => window.semcell.liveStats());
    check(live.foreground > 0.02 * live.width * live.height, `live 3D canvas ${live.width}x${live.height}, ${live.foreground} foreground pixels`);
  } else {
    check(await page.locator('#live-empty').isVisible(), 'no live map: the tab says how to make one');
  }
  await shot('8-live');
  check(errors.length === 0, `no page errors (${errors.join(' | ')})`);
  log('passed');
} catch (e) {
  await shot('failure').catch(() => {});
  console.error(`e2e: FAILED: ${e.message}`);
  if (errors.length) console.error(`e2e: page errors: ${errors.join(' | ')}`);
  process.exitCode = 1;
} finally {
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
