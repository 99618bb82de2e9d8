// The page in a real browser (Debian's headless Chromium): it loads, its readouts print what `swing run`
// prints for the same parameters, the shoulder-finish slider drives it, an impossible combination is
// refused beside its control without breaking anything, the URL carries the setting, and the CSV
// download is byte for byte the CLI's. Screenshots and timings go to tests/e2e/artifacts/.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir, readFile, writeFile } from 'node:fs/promises';
import path from 'node:path';
import { serveWeb, launchBrowser, swingRun, printedValue, artifacts, webRoot } from './harness.js';

/** The page's grid (web/app.js PAGE_SAMPLES); the CLI is asked for the same. */
const SAMPLES = 1001;

let server;
let browser;
let page;
/** Uncaught exceptions and console errors seen by the page; each test asserts none appeared. */
const problems = [];

async function openPage(query = '') {
  const p = await browser.newPage({ viewport: { width: 1400, height: 1500 }, acceptDownloads: true });
  p.on('pageerror', (err) => problems.push(`uncaught: ${err.message}`));
  p.on('console', (msg) => {
    if (msg.type() === 'error') problems.push(`console.error: ${msg.text()}`);
  });
  await p.goto(`${server.url}${query}`);
  await p.waitForFunction(() => window.swingPage?.ready === true);
  return p;
}

/** Every readout on the page: summary field name → { text, unit, meaning }. */
function readouts(p) {
  return p.evaluate(() =>
    [...document.querySelectorAll('[data-field]')].map((el) => ({
      name: el.dataset.field,
      text: el.querySelector('.value').textContent,
      unit: el.querySelector('.unit').textContent,
      meaning: el.title,
    })),
  );
}

/** Checks each readout equals the value `swing run` printed, and the --json value at its decimals. */
function assertMatchesCli(shown, cli) {
  assert.ok(shown.length >= 9, `expected the impact speed and peak moments, got ${shown.length} readouts`);
  for (const r of shown) {
    const printed = printedValue(cli.table, r.meaning, r.unit);
    assert.equal(r.text, printed, `${r.name}: page shows ${r.text} ${r.unit}, swing run prints ${printed}`);
    const decimals = printed.includes('.') ? printed.split('.')[1].length : 0;
    assert.equal(
      Number(r.text).toFixed(decimals),
      cli.json[r.name].toFixed(decimals),
      `${r.name}: page ${r.text} vs swing run --json ${cli.json[r.name]}`,
    );
  }
}

/** Runs `action` on page `p` and waits until the page has recomputed the swing at least once more. */
async function afterUpdate(p, action) {
  const before = await p.evaluate(() => window.swingPage.updates);
  await action();
  await p.waitForFunction((n) => window.swingPage.updates > n, before);
}

/**
 * The page's URL once the page has written its settings there: it throttles the writes (at most one
 * per 250 ms, the last state always included), so right after a change the address may still be the
 * previous one. Read in the page (playwright's page.url() learns of history.replaceState by a later
 * protocol event).
 */
async function writtenUrl(p) {
  await p.waitForFunction(() => window.swingPage.urlPending === false);
  return new URL(await p.evaluate(() => window.location.href));
}

function assertNoProblems() {
  assert.deepEqual(problems, [], 'the page raised errors');
}

before(async () => {
  await mkdir(artifacts, { recursive: true });
  server = await serveWeb();
  browser = await launchBrowser();
  page = await openPage();
});

after(async () => {
  await browser?.close();
  await server?.close();
});

test('on load the impact speed is what swing run prints for the thesis swing', async () => {
  const cli = await swingRun(['--samples', String(SAMPLES)]);
  const shown = await readouts(page);
  const speed = shown.find((r) => r.name === 'impact_club_head_speed_m_per_s');
  assert.ok(speed, 'the page shows the impact speed');
  assert.equal(speed.unit, 'm/s');
  console.log(`thesis swing: page impact speed ${speed.text} ${speed.unit}`);
  assertMatchesCli(shown, cli);
  // The joint torques are the main readout and chart; the thesis' generalised forces have their own.
  for (const joint of ['hub', 'shoulder', 'wrist', 'roll']) {
    assert.ok(shown.some((r) => r.name === `peak_tau_${joint}_N_m`), `the page shows the peak ${joint} joint torque`);
  }
  const charts = await page.evaluate(async () => {
    const { chartState } = await import('./plot.js');
    return Object.fromEntries(['chart-moments', 'chart-roll', 'chart-joint-power', 'chart-generalised']
      .map((id) => [id, chartState(document.getElementById(id))]));
  });
  assert.deepEqual(charts['chart-moments']?.labels, ['hub (torso turn)', 'lead shoulder', 'wrist release'], 'the joint-torque chart');
  assert.deepEqual(charts['chart-joint-power']?.labels, ['hub', 'lead shoulder', 'wrist release', 'wrist roll'], 'the joint-power chart');
  assert.deepEqual(charts['chart-generalised']?.labels, ['shoulders (ψ)', 'arm (α)', 'shaft (β)'], 'the generalised-force chart');
  assert.match(charts['chart-generalised'].title, /generalised forces/i);
  assertNoProblems();
});

test('the shoulder-finish slider moved to 110° gives swing run --psi-f 110, step by step within a frame', async () => {
  const slider = page.locator('#psi_f-range');
  assert.equal(await slider.inputValue(), '90');
  await slider.focus();
  // Twenty keyboard steps of 1°, each a real `input` event, waiting for the page's redraw each time.
  for (let step = 0; step < 20; step++) {
    const before = await page.evaluate(() => window.swingPage.updates);
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction((n) => window.swingPage.updates > n, before);
  }
  assert.equal(await slider.inputValue(), '110');
  assert.equal(await page.locator('#psi_f').inputValue(), '110', 'the number box follows the slider');

  const cli = await swingRun(['--psi-f', '110', '--samples', String(SAMPLES)]);
  const shown = await readouts(page);
  assertMatchesCli(shown, cli);
  const speed = shown.find((r) => r.name === 'impact_club_head_speed_m_per_s');
  console.log(`ψf = 110°: page impact speed ${speed.text} m/s (thesis Fig 3.20: 47.70 m/s)`);

  // Recompute + redraw per slider step, as the page measured it (performance.now around each update).
  const timings = (await page.evaluate(() => window.swingPage.timings)).slice(-20);
  const totals = timings.map((t) => t.total).sort((a, b) => a - b);
  const median = totals[Math.floor(totals.length / 2)];
  const summary = {
    samples: timings[0].samples,
    steps: totals.length,
    median_ms: median,
    max_ms: totals[totals.length - 1],
    median_compute_ms: timings.map((t) => t.compute).sort((a, b) => a - b)[Math.floor(totals.length / 2)],
    median_draw_ms: timings.map((t) => t.draw).sort((a, b) => a - b)[Math.floor(totals.length / 2)],
  };
  console.log(
    `recompute + redraw of ${summary.samples} samples per slider step: median ${median.toFixed(2)} ms, ` +
      `max ${summary.max_ms.toFixed(2)} ms (compute ${summary.median_compute_ms.toFixed(2)} ms, ` +
      `draw ${summary.median_draw_ms.toFixed(2)} ms) over ${summary.steps} steps`,
  );
  await writeFile(path.join(artifacts, 'slider-timings.json'), `${JSON.stringify({ summary, timings }, null, 2)}\n`);
  await page.screenshot({ path: path.join(artifacts, 'page-psi-f-110.png'), fullPage: true });
  assertNoProblems();
});

test('the setting is in the URL, and the URL alone reproduces it', async () => {
  const url = await writtenUrl(page);
  assert.equal(url.searchParams.get('psi_f'), '110');
  assert.equal([...url.searchParams.keys()].join(','), 'psi_f', 'only values that differ from the thesis');
  const shared = await openPage(url.search);
  assert.equal(await shared.locator('#psi_f-range').inputValue(), '110');
  assert.deepEqual(await readouts(shared), await readouts(page));
  await shared.close();
  assertNoProblems();
});

test('the CSV download is byte for byte swing run\'s timeseries.csv', async () => {
  const cli = await swingRun(['--psi-f', '110', '--samples', String(SAMPLES)]);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#download')]);
  assert.equal(download.suggestedFilename(), 'timeseries.csv');
  const saved = path.join(artifacts, 'timeseries-psi-f-110.csv');
  await download.saveAs(saved);
  const csv = await readFile(saved, 'utf8');
  assert.equal(csv.split('\n').length, cli.csv.split('\n').length, 'same number of lines');
  assert.ok(csv === cli.csv, 'the page\'s CSV differs from swing run\'s timeseries.csv');
  assertNoProblems();
});

test('an impossible release time is refused beside its control and the last valid swing stays', async () => {
  const before = await readouts(page);
  const chart = () => page.evaluate(() => document.getElementById('chart-moments').toDataURL());
  const chartBefore = await chart();

  await page.fill('#tr', '0.35'); // release after impact (ta = 0.3 s)
  const message = page.locator('#tr-error');
  await message.waitFor({ state: 'visible' });
  // The core's rule, in the controls' names, and the value the swing shown keeps.
  assert.equal(
    await message.textContent(),
    'Release time: 0.35 s must satisfy 0 < release time ≤ downswing time − 0.001 s = 0.299 s (downswing time = 0.3 s). ' +
      'The swing shown keeps the last valid values: release time 0.1 s.',
  );
  assert.ok(await page.locator('.control[data-param="tr"]').evaluate((el) => el.classList.contains('invalid')));
  assert.equal(await page.locator('#tr').getAttribute('aria-invalid'), 'true', 'the box is marked invalid for assistive technology');
  assert.equal(await page.locator('#tr').getAttribute('aria-describedby'), 'tr-error', 'the message describes the box');
  assert.match(await page.locator('#status').textContent(), /last valid one \(release time 0\.1 s\)/);
  assert.deepEqual(await readouts(page), before, 'the readouts keep the last valid swing');
  assert.equal(await chart(), chartBefore, 'the plots keep the last valid swing');
  assert.equal((await writtenUrl(page)).searchParams.get('tr'), null, 'the URL holds only the last valid swing');
  await page.screenshot({ path: path.join(artifacts, 'page-impossible-release.png'), fullPage: true });

  // The page still works: a short downswing overtaking the roll time is refused beside tw ...
  await page.fill('#tr', '0.1');
  await page.fill('#ta', '0.15');
  await page.locator('#tw-error').waitFor({ state: 'visible' });
  assert.match(await page.locator('#tw-error').textContent(), /^Wrist-roll time: 0\.18 s must satisfy/);
  assert.equal(await page.locator('#tr-error').textContent(), '', 'the fixed control is no longer blamed');
  // ... and resetting brings back the thesis swing with no message left.
  await page.click('#reset');
  await page.waitForFunction(() => document.querySelector('#tw-error').textContent === '');
  const cli = await swingRun(['--samples', String(SAMPLES)]);
  assertMatchesCli(await readouts(page), cli);
  assert.equal((await writtenUrl(page)).search, '', 'the reset swing needs no query');
  assertNoProblems();
});

test('a bad value in a shared link falls back to its default, said in the notice, and the rest of the link is kept', async () => {
  const shared = await openPage('?head_mass=-0.2&psi_f=100');
  const notice = shared.locator('#url-problems li');
  assert.deepEqual(await notice.allTextContents(), ['Club-head mass: -0.2 kg must be greater than zero; the page uses 0.2 kg instead.']);
  assert.equal(await shared.locator('#head_mass').inputValue(), '0.2', 'the head mass box shows the default in use');
  assert.equal(await shared.locator('#psi_f').inputValue(), '100', 'the valid value of the link is kept');
  assert.equal((await writtenUrl(shared)).search, '?psi_f=100', 'the URL keeps only the valid values');
  const cli = await swingRun(['--psi-f', '100', '--samples', String(SAMPLES)]);
  assertMatchesCli(await readouts(shared), cli);
  await shared.screenshot({ path: path.join(artifacts, 'page-shared-link.png'), fullPage: true });
  await shared.close();
  assertNoProblems();
});

test('the head preset, convention κ and head mass reach the model as swing run\'s flags do', async () => {
  const p = await openPage();
  const changed = (action) => afterUpdate(p, action);
  await changed(() => p.selectOption('#head', '470cc-principal'));
  await changed(() => p.selectOption('#convention', 'physical'));
  await changed(() => p.fill('#head_mass', '0.21'));
  const cli = await swingRun([
    '--head', '470cc-principal', '--convention', 'physical', '--head-mass', '0.21', '--samples', String(SAMPLES),
  ]);
  assertMatchesCli(await readouts(p), cli);
  assert.match(await p.locator('#convention-note').textContent(), /κ = 1/);
  await p.close();
  assertNoProblems();
});

test('gravity on an inclined plane reaches the model as swing run --gravity --plane-angle does', async () => {
  const p = await openPage();
  const changed = (action) => afterUpdate(p, action);
  assert.equal(await p.locator('#plane_angle').isDisabled(), true, 'gravity controls start disabled (gravity off)');
  await changed(() => p.selectOption('#gravity', 'on'));
  await changed(() => p.fill('#plane_angle', '60'));
  const cli = await swingRun(['--gravity', '--plane-angle', '60', '--samples', String(SAMPLES)]);
  assertMatchesCli(await readouts(p), cli);
  assert.match(await p.locator('#convention-note').textContent(), /gravity g = 9\.80665 m\/s² on a swing plane inclined φ = 60°/);
  // The download is the CLI's CSV, header line included.
  const [download] = await Promise.all([p.waitForEvent('download'), p.click('#download')]);
  const csv = await readFile(await download.path(), 'utf8');
  assert.match(csv.split('\n')[0], /^# swing run: 1001 samples, head 350cc, κ = 2 .*; gravity g = 9\.80665 m\/s² on a swing plane inclined φ = 60° to the horizontal$/);
  assert.ok(csv === cli.csv, 'the downloaded CSV with gravity differs from swing run --gravity --plane-angle 60\'s timeseries.csv');
  await p.screenshot({ path: path.join(artifacts, 'page-gravity-60.png'), fullPage: true });
  await p.close();
  assertNoProblems();
});

/** The modules `file` (a path under web/) imports statically, as paths under web/, and theirs in turn. */
async function staticImports(file, seen = new Set()) {
  const source = await readFile(path.join(webRoot, file), 'utf8');
  for (const [, spec] of source.matchAll(/^import\s[^;]*?from\s+'(\.\/[^']+)';/gms)) {
    const target = path.posix.normalize(path.posix.join(path.posix.dirname(file), spec));
    if (!seen.has(target)) {
      seen.add(target);
      await staticImports(target, seen);
    }
  }
  return seen;
}

test('the page asks at once for every module its first chart waits for, and for the wasm module', async () => {
  const html = await readFile(path.join(webRoot, 'index.html'), 'utf8');
  const preloaded = new Set([...html.matchAll(/<link rel="modulepreload" href="([^"]+)">/g)].map((m) => m[1]));
  const imported = await staticImports('app.js');
  assert.deepEqual([...preloaded].sort(), [...imported].sort(), 'index.html\'s modulepreload links against app.js\'s static import graph');
  // The glue fetches its module next to itself; the preload must name that URL, fetched the same way.
  const glue = await readFile(path.join(webRoot, 'pkg', 'swing_wasm.js'), 'utf8');
  assert.match(glue, /new URL\('swing_wasm_bg\.wasm', import\.meta\.url\)/, 'where the wasm-bindgen glue fetches its module');
  assert.match(html, /<link rel="preload" href="pkg\/swing_wasm_bg\.wasm" as="fetch" type="application\/wasm" crossorigin>/);
  const wasmFetches = await page.evaluate(() =>
    performance.getEntriesByType('resource').filter((r) => r.name.endsWith('/pkg/swing_wasm_bg.wasm')).length);
  assert.equal(wasmFetches, 1, 'the preloaded wasm module is the one the page instantiates (fetched once)');
});

test('the first frame shows the charts in view; those below follow, and every chart outside a closed panel is drawn when the page is ready', async () => {
  const { interactiveMs, completeMs, first, drawn } = await page.evaluate(async () => {
    const { chartState } = await import('./plot.js');
    return {
      interactiveMs: window.swingPage.interactiveMs,
      completeMs: window.swingPage.completeMs,
      first: window.swingPage.chartsInFirstFrame,
      drawn: Object.fromEntries([...document.querySelectorAll('canvas[id^="chart-"]')]
        .filter((c) => c.closest('details:not([open])') === null)
        .map((c) => [c.id, chartState(c) !== null])),
    };
  });
  assert.ok(interactiveMs > 0 && completeMs >= interactiveMs, `interactive at ${interactiveMs} ms, complete at ${completeMs} ms`);
  // At 1400 × 1500 px the first screen holds the first four charts; the speed chart is below it.
  for (const id of ['chart-moments', 'chart-roll', 'chart-joint-power', 'chart-generalised']) {
    assert.ok(first.includes(id), `${id} is drawn in the first frame (it drew ${JSON.stringify(first)})`);
  }
  assert.ok(!first.includes('chart-speed'), `the speed chart, below the first screen, waits for it (it drew ${JSON.stringify(first)})`);
  // Below the first screen at this window's size: drawn after the first frame, by the time `ready` is set.
  assert.equal(drawn['chart-speed'], true, `the speed chart is drawn once the page is ready (charts: ${JSON.stringify(drawn)})`);
  assert.ok(Object.values(drawn).every(Boolean), `every chart outside a closed panel is drawn: ${JSON.stringify(drawn)}`);
  assertNoProblems();
});
