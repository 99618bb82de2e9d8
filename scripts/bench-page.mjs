// The page's slider step (issue 14): headless Chromium moves the shoulder-finish slider ψf through
// STEPS steps of 1° (after WARMUP unmeasured ones), each a real `input` event, and times each from the
// event to the end of the frame that redrew the page: the recompute through the wasm SwingRun (1,001
// samples, the page's default grid), every chart, the stick figure, the readouts, and the browser's
// style, layout and paint of that frame. The wait for the next frame (the page coalesces its work into
// one animation frame) is idle time and is left out: a step is the input handler's time plus the
// time from the start of the frame's animation callbacks to the end of its rendering (a task posted
// from the first callback runs after the frame's rendering).
// Then (issue 25) LOADS fresh page loads, each timed from navigation to the first chart drawn.
// Usage: node scripts/bench-page.mjs [DIR]   DIR: the site (default web/, built by scripts/build-web.sh)
import path from 'node:path';
import { serveWeb, launchBrowser, webRoot } from '../tests/e2e/harness.js';

const STEPS = 60;
const WARMUP = 10;
const SAMPLES = 1001;
/** Fresh page loads timed for the page-interactive figure. */
const LOADS = 10;

const root = path.resolve(process.argv[2] ?? webRoot);
const server = await serveWeb(root);
const browser = await launchBrowser();
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1500 } });
  await page.goto(server.url);
  await page.waitForFunction(() => window.swingPage?.ready === true);
  const samples = await page.evaluate(() => window.swingPage.timings.at(-1).samples);
  if (samples !== SAMPLES) throw new Error(`the page evaluates ${samples} samples, not its default ${SAMPLES}`);
  const steps = await page.evaluate(async ({ steps, warmup }) => {
    const range = document.getElementById('psi_f-range');
    const nextMessage = () => {
      const channel = new MessageChannel();
      return new Promise((resolve) => {
        channel.port1.onmessage = () => resolve(performance.now());
        channel.port2.postMessage(null);
      });
    };
    const measured = [];
    for (let k = 0; k < steps + warmup; k++) {
      const updates = window.swingPage.updates;
      // ψf from 80° to 110° and back, 1° a step.
      const phase = k % 60;
      range.value = String(80 + (phase < 30 ? phase : 60 - phase));
      // Registered before the page's own frame callback, so it runs first in the same frame.
      const frame = new Promise((resolve) => {
        requestAnimationFrame(() => {
          const start = performance.now();
          resolve(nextMessage().then((end) => ({ start, end })));
        });
      });
      const t0 = performance.now();
      range.dispatchEvent(new Event('input', { bubbles: true }));
      const handler = performance.now() - t0;
      const { start, end } = await frame;
      if (window.swingPage.updates !== updates + 1) throw new Error(`step ${k} did not redraw the page once`);
      if (k >= warmup) measured.push({ total: handler + end - start, ...window.swingPage.timings.at(-1) });
    }
    return measured;
  }, { steps: STEPS, warmup: WARMUP });
  const sorted = (key) => steps.map((s) => s[key]).sort((a, b) => a - b);
  const at = (values, q) => values[Math.min(values.length - 1, Math.floor(q * values.length))];
  const total = sorted('total');
  console.log(
    `page slider step (recompute + redraw, ${SAMPLES} samples): median ${at(total, 0.5).toFixed(2)} ms ` +
      `(p90 ${at(total, 0.9).toFixed(2)}, min ${total[0].toFixed(2)}) over ${steps.length} steps`,
  );
  console.log(
    `  of which the page's own update (JS): recompute median ${at(sorted('compute'), 0.5).toFixed(2)} ms, ` +
      `redraw median ${at(sorted('draw'), 0.5).toFixed(2)} ms`,
  );
  // Page interactive (issue 25): fresh pages (a new browser context each, so nothing is cached)
  // navigated to the site, timed from navigation to the first frame painted with the charts in view
  // (`swingPage.interactiveMs`), and to every panel built and drawn (`completeMs`), both on the page's
  // own clock, whose origin is the navigation.
  const loads = [];
  for (let k = 0; k < LOADS; k++) {
    const context = await browser.newContext({ viewport: { width: 1400, height: 1500 } });
    const fresh = await context.newPage();
    await fresh.goto(server.url);
    await fresh.waitForFunction(() => window.swingPage?.ready === true);
    loads.push(await fresh.evaluate(() => ({ interactive: window.swingPage.interactiveMs, complete: window.swingPage.completeMs })));
    await context.close();
  }
  const median = (key) => {
    const values = loads.map((l) => l[key]).sort((a, b) => a - b);
    return { median: values[Math.floor(values.length / 2)], min: values[0], max: values.at(-1) };
  };
  const interactive = median('interactive');
  const complete = median('complete');
  console.log(
    `page interactive (first chart drawn) ${interactive.median.toFixed(0)} ms after navigation ` +
      `(median of ${loads.length} fresh loads; min ${interactive.min.toFixed(0)}, max ${interactive.max.toFixed(0)}); ` +
      `every panel built and drawn ${complete.median.toFixed(0)} ms (min ${complete.min.toFixed(0)}, max ${complete.max.toFixed(0)})`,
  );
} finally {
  await browser.close();
  await server.close();
}
