// `sgrl run --html`: the replay page opens from a file:// URL (no server) in the browser and
// plays to its last frame; the screenshot at the end shows the trail along the run's
// trajectory (from `sgrl run --trajectory` of the same run, independent of the page) and
// the dropped boxes. (The live test plays the replay its record button saved.)
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { check, env, launch, run, screenPoint, screenshot, waitFor, TRAIL, BOX } from './support.mjs';

run('viewer replay', async () => {
  const html = path.join(env.workDir, 'office-run.html');
  const csv = path.join(env.workDir, 'office-run.csv');
  const report = JSON.parse(execFileSync(env.sgrl, ['run', env.nav, '--from', '28.5,25.5', '--to', '46.5,25.5',
    '--obstacles', '2', '--obstacle-size', '1,1', '--seed', '1', '--json', '--html', html, '--trajectory', csv], { encoding: 'utf8' }));
  check(report.arrived, 'the run arrives');
  const rows = fs.readFileSync(csv, 'utf8').trim().split('\n').slice(1).map((l) => l.split(',').map(Number));
  const { browser, page, errors } = await launch();
  try {
    await page.goto('file://' + html + '#speed=8');
    await waitFor(page, () => window.sgrlViewer && window.sgrlViewer.ready, 10000, 'the replay to load');
    const frames = await page.evaluate(() => window.SGRL_REPLAY.frames.length);
    check(frames === rows.length, `one frame per trajectory row (${frames} frames, ${rows.length} rows)`);
    await waitFor(page, () => document.getElementById('replay-status').textContent === 'ended',
      Math.max(20000, (frames * 100) / 8 * 2), 'the replay to play to its end');
    const last = await page.$eval('#replay-status', (e) => Number(e.dataset.frame));
    check(last === frames - 1, `it ended on the last frame (${last} of ${frames - 1})`);
    const npc = (await page.evaluate(() => window.sgrlViewer.npcs()))[0];
    const end = rows[rows.length - 1];
    check(Math.hypot(npc.x - end[1], npc.y - end[2]) < 0.01, 'the NPC is shown where the trajectory ends');
    check(npc.status === 'arrived', 'the NPC is shown arrived');

    const colourNear = await screenshot(page, 'viewer-replay.png');
    const points = [];
    for (let k = 0; k < rows.length; k += 4) points.push(await screenPoint(page, rows[k][1], rows[k][2]));
    const found = await colourNear(points, 3, TRAIL);
    const share = found.filter(Boolean).length / found.length;
    check(share > 0.9, `the trail colour lies along the trajectory (${(share * 100).toFixed(0)} %)`);
    for (const box of report.obstacles) {
      const centre = await screenPoint(page, box.centre[0], box.centre[1]);
      check((await colourNear([centre], 1, BOX))[0], `box at ${box.centre} drawn`);
    }
    check(errors.length === 0, 'no script errors: ' + errors.join('; '));
  } finally {
    await browser.close();
  }
});
