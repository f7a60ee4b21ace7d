// Shared pieces of the viewer's browser tests: start `sgrl serve` on a free port, launch
// Debian's chromium headless (never a downloaded browser), and read the pixels of a
// screenshot back (decoded by the browser itself, so no image library is needed).
// Environment (set by ctest): SGRL (the binary), CHROMIUM, WORK_DIR, NAV (the baked office).
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

export const env = {
  sgrl: process.env.SGRL,
  chromium: process.env.CHROMIUM || '/usr/bin/chromium',
  workDir: process.env.WORK_DIR,
  nav: process.env.NAV,
  docsImages: process.env.SGRL_DOCS_IMAGES || '',  // set to save the screenshots for docs/viewer.md
};
for (const key of ['sgrl', 'workDir', 'nav'])
  if (!env[key]) throw new Error(`environment variable ${key.toUpperCase()} is not set (ctest sets it)`);
fs.mkdirSync(env.workDir, { recursive: true });

export function check(condition, what) {
  if (!condition) throw new Error('check failed: ' + what);
}

/// Starts `sgrl serve NAV --port 0 extra...`; resolves {url, process} once it prints its URL.
export function startServe(extra = []) {
  return new Promise((resolve, reject) => {
    const child = spawn(env.sgrl, ['serve', env.nav, '--port', '0', ...extra], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    let err = '';
    const timer = setTimeout(() => reject(new Error('sgrl serve printed no URL in 20 s:\n' + out + err)), 20000);
    child.stdout.on('data', (chunk) => {
      out += chunk;
      const match = out.match(/ at (http:\/\/\S+)/);
      if (match) {
        clearTimeout(timer);
        resolve({ url: match[1], process: child, stderr: () => err });
      }
    });
    child.stderr.on('data', (chunk) => { err += chunk; });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`sgrl serve exited (${code}):\n${out}${err}`)); });
  });
}

export async function stopServe(server) {
  server.process.removeAllListeners('exit');
  const exited = new Promise((resolve) => server.process.on('exit', (code, signal) => resolve({ code, signal })));
  server.process.kill('SIGTERM');
  return exited;
}

export async function launch() {
  const browser = await puppeteer.launch({
    executablePath: env.chromium,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--allow-file-access-from-files'],
  });
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 820, deviceScaleFactor: 1 });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  return { browser, page, errors };
}

/// Screen point (page pixels) of world point (x, y) on the viewer's canvas.
export async function screenPoint(page, x, y) {
  return page.evaluate((x, y) => {
    const r = document.getElementById('map').getBoundingClientRect();
    const [sx, sy] = window.sgrlViewer.worldToScreen(x, y);
    return [r.left + sx, r.top + sy];
  }, x, y);
}

export async function clickWorld(page, x, y, options = {}) {
  const [sx, sy] = await screenPoint(page, x, y);
  await page.mouse.click(sx, sy, options);
}

/// Takes a screenshot (saved as WORK_DIR/name, and under SGRL_DOCS_IMAGES when set) and
/// returns a function colourNear(sx, sy, radius, predicate): is there a pixel within
/// radius of page point (sx, sy) whose [r, g, b] passes predicate.
export async function screenshot(page, name) {
  const file = path.join(env.workDir, name);
  const png = await page.screenshot({ path: file });
  if (env.docsImages) fs.copyFileSync(file, path.join(env.docsImages, name));
  const base64 = Buffer.from(png).toString('base64');
  await page.evaluate(async (data) => {
    const image = new Image();
    image.src = 'data:image/png;base64,' + data;
    await image.decode();
    const c = document.createElement('canvas');
    c.width = image.width;
    c.height = image.height;
    const g = c.getContext('2d');
    g.drawImage(image, 0, 0);
    window.__shot = g.getImageData(0, 0, c.width, c.height);
  }, base64);
  return async (points, radius, predicateSource) =>
    page.evaluate((points, radius, predicateSource) => {
      const predicate = new Function('r', 'g', 'b', 'return ' + predicateSource);
      const shot = window.__shot;
      return points.map(([sx, sy]) => {
        for (let dy = -radius; dy <= radius; ++dy)
          for (let dx = -radius; dx <= radius; ++dx) {
            const x = Math.round(sx) + dx;
            const y = Math.round(sy) + dy;
            if (x < 0 || y < 0 || x >= shot.width || y >= shot.height) continue;
            const o = (y * shot.width + x) * 4;
            if (predicate(shot.data[o], shot.data[o + 1], shot.data[o + 2])) return true;
          }
        return false;
      });
    }, points, radius, predicateSource);
}

// The page's colours (viewer.js COLOR): the trail orange #ff8c00, a box grey #787878 or #505050.
export const TRAIL = 'Math.abs(r - 255) < 30 && Math.abs(g - 140) < 40 && b < 60';
export const BOX = 'Math.abs(r - g) < 8 && Math.abs(g - b) < 8 && (Math.abs(r - 120) < 12 || Math.abs(r - 80) < 12)';

export async function waitFor(page, predicate, timeoutMs, what, ...args) {
  try {
    await page.waitForFunction(predicate, { timeout: timeoutMs, polling: 100 }, ...args);
  } catch (e) {
    throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}`);
  }
}

/// Runs test(), always closing the browser and the server; exits 1 on failure.
export async function run(name, test) {
  const started = Date.now();
  try {
    await test();
    console.log(`${name}: passed in ${((Date.now() - started) / 1000).toFixed(1)} s`);
    process.exit(0);
  } catch (e) {
    console.error(`${name}: FAILED: ${e.stack || e}`);
    process.exit(1);
  }
}
