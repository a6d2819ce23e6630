// The 3D viewer in a real browser: headless Debian Chromium driven by playwright-core.
//
// A report is made from a real clip by the mdn binary (noise, two filters, report); the page is
// opened from disk. Checks: the canvas is drawn (pixels other than the background inside the
// figures' box), moving the frame slider changes the drawn pose (the two screenshots differ inside
// the figures' boxes and nowhere else on the canvas, and the rest of the page is unchanged), the
// page logged no error; then the same for a keypoint report and for `mdn view` on a BVH and a
// keypoint track. Prints the time to the first drawn frame. Screenshots land in WORK.
//
// Usage: node browser_test.mjs --mdn PATH/TO/mdn --work DIR [--data SHARED_DATA]
// Exit 0 pass, 1 fail, 77 skipped (no Chromium, no playwright-core, no data), saying why.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const arg = (name, fallback) => {
  const i = process.argv.indexOf(name);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const mdn = arg('--mdn');
const work = arg('--work', '/tmp/mdn_viewer_test');
const data = arg('--data', process.env.MDN_DATA || path.resolve(here, '../../../shared/data'));
const chromiumPath = process.env.MDN_CHROMIUM || '/usr/bin/chromium';  // as chromium.mjs, which needs playwright-core

function skip(why) {
  console.log(`SKIPPED: ${why}`);
  process.exit(77);
}
if (!mdn) {
  console.error('usage: browser_test.mjs --mdn PATH --work DIR');
  process.exit(1);
}
if (!fs.existsSync(chromiumPath)) skip(`no Chromium at ${chromiumPath} (scripts/setup.sh installs Debian's chromium)`);
let launchChromium, PNG;
try {
  ({ launchChromium } = await import('./chromium.mjs'));
  ({ PNG } = await import('pngjs'));
} catch (e) {
  skip(`viewer/node_modules lacks playwright-core or pngjs (run scripts/setup.sh): ${e.message}`);
}
const clip = path.join(data, 'cmu/02/02_01.bvh');
if (!fs.existsSync(clip)) skip(`the shared data is absent (${clip}); set MDN_DATA`);

let failures = 0;
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures += 1;
};
const run = (...a) => execFileSync(mdn, ['-q', ...a], { stdio: ['ignore', 'pipe', 'inherit'] }).toString();

fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });
const w = (f) => path.join(work, f);
run('noise', clip, w('noisy.bvh'), '--sigma', '0.1', '--seed', '3');
run('denoise', w('noisy.bvh'), w('gauss.bvh'), '--method', 'gaussian:sigma=2');
run('denoise', w('noisy.bvh'), w('lap.bvh'), '--method', 'laplacian');
run('report', '--clean', clip, '--noisy', w('noisy.bvh'), '--denoised', w('gauss.bvh'), w('lap.bvh'), '--labels', 'gauss,lap', '--out', w('report'));
run('convert', clip, w('clean_h36m.npy'), '--to-keypoints', 'h36m-17');
const h36m = ['--layout', 'h36m-17'];
run('noise', w('clean_h36m.npy'), w('noisy_h36m.npy'), '--model', 'estimator', '--seed', '2', ...h36m);
run('denoise', w('noisy_h36m.npy'), w('gauss_h36m.npy'), '--method', 'gaussian:sigma=2', ...h36m);
run('report', '--clean', w('clean_h36m.npy'), '--noisy', w('noisy_h36m.npy'), '--denoised', w('gauss_h36m.npy'), '--out', w('kp_report'), ...h36m);
const viewPage = run('view', clip, w('noisy_h36m.npy'), '--out', w('view.html'), ...h36m).trim();

const browser = await launchChromium();

const decode = (buf) => PNG.sync.read(buf);
const pixel = (img, x, y) => {
  const i = (y * img.width + x) * 4;
  return [img.data[i], img.data[i + 1], img.data[i + 2]];
};
const differs = (a, b, tol = 24) => Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2]) > tol;
const inside = (box, x, y) => x >= box.x0 && x <= box.x1 && y >= box.y0 && y <= box.y1;
const grow = (b, m, up = 0) => ({ x0: b.x0 - m, y0: b.y0 - m - up, x1: b.x1 + m, y1: b.y1 + m });

async function open(file, name) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 }, deviceScaleFactor: 1 });
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(String(e)));
  const t0 = Date.now();
  await page.goto(pathToFileURL(file).href);
  try {
    await page.waitForFunction(() => window.mdnViewer && (window.mdnViewer.ready || window.mdnViewer.errors.length), null, { timeout: 30000 });
  } catch (e) {
    errors.push(`the viewer did not become ready: ${e.message}`);
  }
  const wall = Date.now() - t0;
  const firstFrameMs = await page.evaluate(() => window.mdnViewer && window.mdnViewer.firstFrameMs);
  errors.push(...(await page.evaluate(() => (window.mdnViewer ? window.mdnViewer.errors : ['no window.mdnViewer']))));
  console.log(`${name}: ${(fs.statSync(file).size / 1e6).toFixed(2)} MB, first frame drawn ${firstFrameMs?.toFixed(0)} ms after navigation (${wall} ms wall from goto)`);
  return { page, errors };
}

// Screenshot of the viewer element, and the canvas and figure boxes inside it (element pixels).
async function shoot(page, file) {
  const root = page.locator('#mdn-viewer');
  await root.scrollIntoViewIfNeeded();
  const boxes = await page.evaluate(() => {
    const r = document.getElementById('mdn-viewer').getBoundingClientRect();
    const c = window.mdnViewer.canvasBox(), f = window.mdnViewer.figureBox();
    const ox = r.left + window.scrollX, oy = r.top + window.scrollY;
    return {
      canvas: { x0: c.x0 - ox, y0: c.y0 - oy, x1: c.x1 - ox - 1, y1: c.y1 - oy - 1 },
      figure: { x0: f.x0 - ox, y0: f.y0 - oy, x1: f.x1 - ox, y1: f.y1 - oy },
    };
  });
  const buf = await root.screenshot({ path: file });
  return { img: decode(buf), ...boxes };
}

// Figure pixels inside the figures' box: coloured or dark, unlike the light grey background and
// the grey grid.
function drawnPixels(shot) {
  let n = 0;
  const b = shot.figure;
  for (let y = Math.max(0, Math.floor(b.y0)); y <= Math.min(shot.img.height - 1, b.y1); ++y)
    for (let x = Math.max(0, Math.floor(b.x0)); x <= Math.min(shot.img.width - 1, b.x1); ++x) {
      const [r, g, bl] = pixel(shot.img, x, y);
      if (Math.max(r, g, bl) - Math.min(r, g, bl) > 40 || r + g + bl < 270) ++n;
    }
  return n;
}

// Changed canvas pixels inside and outside the union of the two frames' figure boxes.
function changes(a, b, margin) {
  const boxes = [grow(a.figure, margin, 3 * margin), grow(b.figure, margin, 3 * margin)];
  let inFig = 0, outFig = 0;
  const c = a.canvas;
  for (let y = Math.ceil(c.y0); y <= c.y1; ++y)
    for (let x = Math.ceil(c.x0); x <= c.x1; ++x) {
      if (!differs(pixel(a.img, x, y), pixel(b.img, x, y))) continue;
      if (boxes.some((bx) => inside(bx, x, y))) ++inFig;
      else ++outFig;
    }
  return { inFig, outFig };
}

async function scrub(name, file, { toFrame = 60, checkRest = true } = {}) {
  const { page, errors } = await open(file, name);
  const restBefore = checkRest ? await page.locator('table.metrics').first().screenshot() : null;
  const a = await shoot(page, w(`${name}_frame0.png`));
  const drawn = drawnPixels(a);
  check(drawn > 200, `${name}: the canvas is drawn (${drawn} coloured or dark pixels in the figures' box)`);
  const frames = await page.evaluate(() => window.mdnViewer.frames);
  const target = Math.min(frames - 1, toFrame);
  await page.locator('#mdn-viewer input[type=range]').fill(String(target));
  await page.waitForFunction((t) => window.mdnViewer.frame === t, target);
  const b = await shoot(page, w(`${name}_frame${target}.png`));
  const { inFig, outFig } = changes(a, b, 14);
  check(inFig > 100, `${name}: moving the slider to frame ${target} changes the drawn pose (${inFig} pixels changed in the figures' region)`);
  check(outFig === 0, `${name}: and nothing else on the canvas (${outFig} pixels changed outside it)`);
  if (checkRest) {
    const restAfter = await page.locator('table.metrics').first().screenshot();
    check(Buffer.compare(restBefore, restAfter) === 0, `${name}: the page outside the viewer is unchanged (the metric table)`);
  }
  check(errors.length === 0, `${name}: no error in the console${errors.length ? ': ' + errors.join(' | ') : ''}`);
  await page.close();
}

await scrub('report', w('report/report.html'));
await scrub('keypoint_report', w('kp_report/report.html'));
await scrub('view', viewPage, { checkRest: false });

// The report's table marks a best value in each column and names a recommended method.
const html = fs.readFileSync(w('report/report.html'), 'utf8');
check(/class="best"/.test(html) && /Recommended: (gauss|lap)/.test(html), 'report: best values marked and a method recommended');

await browser.close();
console.log(failures ? `${failures} check(s) failed` : 'all checks passed');
process.exit(failures ? 1 : 0);
