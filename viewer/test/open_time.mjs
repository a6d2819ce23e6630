// The time a page takes to draw the viewer's first frame in headless Chromium, and its size.
// Usage: node open_time.mjs PAGE [DESCRIPTION]. Opens it five times, each in a newly started
// browser (as a person opening the file), and prints the median.
import fs from 'node:fs';
import { pathToFileURL } from 'node:url';
import { launchChromium } from './chromium.mjs';

const [page, what = ''] = process.argv.slice(2);
const times = [];
for (let i = 0; i < 5; ++i) {
  const browser = await launchChromium();
  const p = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const errors = [];
  p.on('pageerror', (e) => errors.push(String(e)));
  await p.goto(pathToFileURL(page).href);
  await p.waitForFunction(() => window.mdnViewer && (window.mdnViewer.ready || window.mdnViewer.errors.length), null, { timeout: 60000 });
  errors.push(...(await p.evaluate(() => window.mdnViewer.errors)));
  if (errors.length) throw new Error(errors.join(' | '));
  times.push(await p.evaluate(() => window.mdnViewer.firstFrameMs));
  if (process.env.MDN_VIEWER_TIMINGS) console.log(JSON.stringify(await p.evaluate(() => ({ ...window.mdnViewer.timings, drawn: window.mdnViewer.firstFrameMs }))));
  await browser.close();
}
times.sort((a, b) => a - b);
const mb = fs.statSync(page).size / 1e6;
console.log(`viewer_open: ${what}: page ${mb.toFixed(2)} MB, first frame drawn ${times[2].toFixed(0)} ms after navigation (median of 5; ${times.map((t) => t.toFixed(0)).join(', ')})`);
