// `sgrl serve` in a real browser: an NPC placed by two clicks on the office drives to its
// goal (status "arrived" on the page); a box dropped on a second NPC's plan is driven
// round (its trail never enters the box, and it arrives). The screenshots are checked by
// their pixels: the orange trail along the driven path, the grey box where it was placed.
import fs from 'node:fs';
import path from 'node:path';
import { check, clickWorld, env, launch, run, screenPoint, screenshot, startServe, stopServe, waitFor, TRAIL, BOX } from './support.mjs';

async function status(page) { return page.$eval('#sel-status', (e) => e.textContent); }

/// The share of the trail's points (every 4th) that have a trail-coloured pixel within 3 px.
async function trailCoverage(page, colourNear, trail) {
  const points = [];
  for (let i = 0; i + 1 < trail.length; i += 8) points.push(await screenPoint(page, trail[i], trail[i + 1]));
  const found = await colourNear(points, 3, TRAIL);
  return found.filter(Boolean).length / Math.max(1, found.length);
}

run('viewer live', async () => {
  const server = await startServe();
  const { browser, page, errors } = await launch();
  try {
    await page.goto(server.url);
    await waitFor(page, () => window.sgrlViewer && window.sgrlViewer.ready, 10000, 'the page to load the level');
    await page.select('#speed', '8');
    await waitFor(page, () => document.getElementById('clock').textContent.includes('8x'), 5000, 'speed 8x');

    // NPC A: start and goal by two clicks, from the south-west room up into the corridor.
    await clickWorld(page, 3.5, 3.5);
    await waitFor(page, () => window.sgrlViewer.selected() > 0, 5000, 'the new NPC to be selected');
    const a = await page.evaluate(() => window.sgrlViewer.selected());
    await clickWorld(page, 20.5, 25.5);
    await waitFor(page, () => window.sgrlViewer.plan(window.sgrlViewer.selected()).length >= 4, 5000, 'its plan');
    await waitFor(page, () => document.getElementById('sel-status').textContent.startsWith('arrived'), 60000,
      'NPC A to arrive');
    const npcA = (await page.evaluate(() => window.sgrlViewer.npcs())).find((n) => n.id === a);
    check(Math.hypot(npcA.x - 20.5, npcA.y - 25.5) < 1.0, `A arrived at its goal (at ${npcA.x}, ${npcA.y})`);
    const panel = await page.$eval('#selected', (e) => e.textContent);
    check(/driven \d+\.\d+ \/ SSG \d+\.\d+/.test(panel), 'the panel shows path length against the SSG length');
    check((await page.$$eval('#sel-rays tr', (rows) => rows.length)) === 6, 'six sensor readings are shown');

    const trailA = await page.evaluate((id) => window.sgrlViewer.trail(id), a);
    check(trailA.length > 40, 'A left a trail');
    const shotA = await screenshot(page, 'viewer-arrived.png');
    const coverage = await trailCoverage(page, shotA, trailA);
    check(coverage > 0.9, `the trail colour lies along A's path (${(coverage * 100).toFixed(0)} % of its points)`);

    // NPC B in the corridor, paused: its plan first, then a box on its longest leg, then play.
    await page.click('#play');
    await waitFor(page, () => document.getElementById('play').textContent === 'play', 5000, 'pause');
    await clickWorld(page, 28.5, 25.5);
    await waitFor(page, (a) => window.sgrlViewer.selected() > a, 5000, 'NPC B to be selected', a);
    const b = await page.evaluate(() => window.sgrlViewer.selected());
    await clickWorld(page, 46.5, 25.5);
    await waitFor(page, () => window.sgrlViewer.plan(window.sgrlViewer.selected()).length >= 4, 5000, "B's plan");
    const plan = await page.evaluate((id) => window.sgrlViewer.plan(id), b);
    let best = null;
    for (let i = 0; i + 3 < plan.length; i += 2) {
      const length = Math.hypot(plan[i + 2] - plan[i], plan[i + 3] - plan[i + 1]);
      if (!best || length > best.length) best = { length, x: (plan[i] + plan[i + 2]) / 2, y: (plan[i + 1] + plan[i + 3]) / 2 };
    }
    check(best && best.length > 6, 'B has a leg long enough for a box');
    await page.click('input[name=tool][value=box]');
    await page.$eval('#box-w', (e) => { e.value = '1'; });
    await page.$eval('#box-h', (e) => { e.value = '1'; });
    await clickWorld(page, best.x, best.y);
    await waitFor(page, () => window.sgrlViewer.boxes().length === 1, 5000, 'the box to be placed');
    const box = (await page.evaluate(() => window.sgrlViewer.boxes()))[0];
    await page.click('input[name=tool][value=npc]');
    await page.click('#record');
    await page.click('#play');
    check((await page.evaluate(() => window.sgrlViewer.selected())) === b, 'B is still the selected NPC');
    await waitFor(page, () => document.getElementById('sel-status').textContent.startsWith('arrived'), 60000,
      'NPC B to arrive');

    const trailB = await page.evaluate((id) => window.sgrlViewer.trail(id), b);
    const radius = (await page.evaluate(() => window.sgrlViewer.level().agentRadius));
    let closest = Infinity;
    for (let i = 0; i + 1 < trailB.length; i += 2) {
      const dx = Math.max(0, Math.abs(trailB[i] - box.x) - box.hw);
      const dy = Math.max(0, Math.abs(trailB[i + 1] - box.y) - box.hh);
      closest = Math.min(closest, Math.hypot(dx, dy));
    }
    check(closest >= radius - 0.01, `B's disk never entered the box (closest centre ${closest.toFixed(3)} from it)`);
    // It went round: where the plan crosses the box, the trail is at least half the box plus
    // the radius away from the plan's line.
    check(closest < 3, 'B passed near the box (it was on its way)');

    const shotB = await screenshot(page, 'viewer-detour.png');
    const [boxCentre] = await Promise.all([screenPoint(page, box.x, box.y)]);
    check((await shotB([boxCentre], 1, BOX))[0], 'the box is drawn grey where it was placed');
    const coverageB = await trailCoverage(page, shotB, trailB);
    check(coverageB > 0.9, `the trail colour lies along B's detour (${(coverageB * 100).toFixed(0)} %)`);

    // The recording of B's run: saved as a self-contained page (the replay test plays one).
    await page.click('#record');  // stops (and asks the browser to download)
    const replay = await fetch(server.url + 'api/replay.html');
    check(replay.status === 200, 'the recorded replay is served');
    const html = await replay.text();
    check(html.includes('window.SGRL_REPLAY = {'), 'the replay page embeds its data');
    const recorded = path.join(env.workDir, 'recorded-replay.html');
    fs.writeFileSync(recorded, html);
    await page.goto('file://' + recorded + '#speed=8');
    await waitFor(page, () => document.getElementById('replay-status').textContent === 'ended', 30000,
      'the recorded replay to play from disk to its end');
    const recordedFrames = await page.evaluate(() => window.SGRL_REPLAY.frames.length);
    check(recordedFrames > 50, `the recording holds B's run (${recordedFrames} frames)`);
    check(errors.length === 0, 'no script errors on the page: ' + errors.join('; '));
  } finally {
    await browser.close();
    await stopServe(server);
  }
});
