// `sgrl serve` under bad requests: a bounded burst of malformed, out-of-range, unknown-id,
// over-the-cap and oversized requests, each answered with a 4xx and a JSON error; the
// server keeps running and still serves the page, which still loads in the browser.
import net from 'node:net';
import { check, launch, run, startServe, stopServe, waitFor } from './support.mjs';

const big = JSON.stringify({ x: 3.5, y: 3.5, pad: 'x'.repeat(100 * 1024) });

// [method, path, body (string), expected status, what]
const burst = [
  ['POST', 'api/agents', 'not json', 400, 'a body that is not JSON'],
  ['POST', 'api/agents', '[1, 2]', 400, 'JSON that is not an object'],
  ['POST', 'api/agents', '{"x": "3", "y": 3}', 400, 'a string for a number'],
  ['POST', 'api/agents', '{"x": 1e999, "y": 3}', 400, 'an infinite coordinate'],
  ['POST', 'api/agents', '{"x": -4, "y": 3}', 400, 'a point left of the map'],
  ['POST', 'api/agents', '{"x": 3, "y": 5000}', 400, 'a point above the map'],
  ['POST', 'api/agents', '{"y": 3}', 400, 'a missing field'],
  ['POST', 'api/agents', big, 413, 'a body over the size limit'],
  ['POST', 'api/agents/goal', '{"id": 999, "x": 10, "y": 10}', 404, 'an id that does not exist'],
  ['POST', 'api/agents/goal', '{"id": "1", "x": 10, "y": 10}', 400, 'an id that is a string'],
  ['POST', 'api/agents/goal', '{"id": 1.5, "x": 10, "y": 10}', 400, 'an id that is not whole'],
  ['POST', 'api/agents/goal', '{"id": -1, "x": 10, "y": 10}', 400, 'a negative id'],
  ['POST', 'api/agents/goal', '{"id": 18446744073709551615, "x": 10, "y": 10}', 400, 'an id beyond 64 bits signed'],
  ['POST', 'api/agents/remove', '{"id": 12345}', 404, 'removing an NPC that does not exist'],
  ['POST', 'api/agents/spawn', '{"count": 0}', 400, 'spawning none'],
  ['POST', 'api/agents/spawn', '{"count": 100}', 400, 'spawning past --max-agents'],
  ['POST', 'api/obstacles', '{"x": 10, "y": 10, "w": 0, "h": 1}', 400, 'a box of width 0'],
  ['POST', 'api/obstacles', '{"x": 10, "y": 10, "w": 1e6, "h": 1}', 400, 'a box wider than the map'],
  ['POST', 'api/obstacles/move', '{"id": 77, "x": 10, "y": 10}', 404, 'moving a box that does not exist'],
  ['POST', 'api/control', '{"speed": 100}', 400, 'a speed above 8x'],
  ['POST', 'api/control', '{"speed": 0}', 400, 'speed 0'],
  ['POST', 'api/control', '{"playing": "yes"}', 400, 'a string for a boolean'],
  ['POST', 'api/record', '{}', 400, 'record without on'],
  ['GET', 'api/state?since=abc', null, 400, 'a since that is not a number'],
  ['GET', 'api/state?since=-1', null, 400, 'a negative since'],
  ['GET', 'api/state?selected=1e3', null, 400, 'a selected id that is not whole'],
  ['GET', 'etc/passwd', null, 404, 'a path to a file'],
  ['GET', 'api/../../etc/passwd', null, 404, 'a path with ..'],
  ['GET', 'api/replay.html', null, 409, 'a replay before anything was recorded'],
  ['DELETE', 'api/agents', null, 404, 'a method no route has'],
];

async function send(url, [method, path, body]) {
  const response = await fetch(url + path, {
    method, body: body ?? undefined, headers: body ? { 'Content-Type': 'application/json' } : {},
  });
  return { status: response.status, text: await response.text() };
}

/// Sends bytes on a fresh connection; resolves with the first answer (the server keeps the
/// connection open: the answer is complete once its JSON body has arrived).
function rawRequest(url, bytes) {
  const { hostname, port } = new URL(url);
  return new Promise((resolve) => {
    const socket = net.connect(Number(port), hostname, () => socket.write(bytes));
    let answer = '';
    const done = () => { socket.destroy(); resolve(answer); };
    socket.on('data', (d) => { answer += d; if (answer.includes('\r\n\r\n') && answer.endsWith('}')) done(); });
    socket.on('close', done);
    socket.on('error', done);
    socket.setTimeout(5000, done);
  });
}

run('viewer requests', async () => {
  const server = await startServe(['--max-agents', '3', '--max-obstacles', '2', '--max-body', '4096']);
  let answered = 0;
  try {
    for (let round = 0; round < 3; ++round) {
      for (const request of burst) {
        const { status, text } = await send(server.url, request);
        check(status === request[3], `${request[4]}: status ${status}, expected ${request[3]} (${text})`);
        let error = null;
        try { error = JSON.parse(text).error; } catch (e) { /* checked below */ }
        check(typeof error === 'string' && error.length > 10, `${request[4]}: a JSON error message (${text})`);
        ++answered;
      }
      // Not HTTP at all, and a request line with a huge path.
      const garbage = await rawRequest(server.url, 'GARBAGE\r\n\r\n');
      check(garbage.startsWith('HTTP/1.1 400'), 'garbage bytes are answered 400: ' + garbage.slice(0, 40));
      const huge = await rawRequest(server.url, 'GET /' + 'a'.repeat(20000) + ' HTTP/1.1\r\nHost: x\r\n\r\n');
      check(/^HTTP\/1\.1 414/.test(huge) && huge.includes('"error"'), 'a huge request line gets 414: ' + huge.slice(0, 40));
      answered += 2;
    }
    // The caps: 3 NPCs and 2 boxes fit, the next ones are refused with the option's name.
    for (const [x, y] of [[3.5, 3.5], [6.5, 3.5], [3.5, 6.5]]) {
      const { status } = await send(server.url, ['POST', 'api/agents', JSON.stringify({ x, y })]);
      check(status === 200, `NPC at ${x},${y} placed`);
    }
    const fourth = await send(server.url, ['POST', 'api/agents', '{"x": 10.5, "y": 3.5}']);
    check(fourth.status === 400 && fourth.text.includes('--max-agents'), 'the 4th NPC is refused: ' + fourth.text);
    for (const x of [20, 30]) {
      const { status } = await send(server.url, ['POST', 'api/obstacles', JSON.stringify({ x, y: 40, w: 1, h: 1 })]);
      check(status === 200, `box at ${x},40 placed`);
    }
    const third = await send(server.url, ['POST', 'api/obstacles', '{"x": 40, "y": 40, "w": 1, "h": 1}']);
    check(third.status === 400 && third.text.includes('--max-obstacles'), 'the 3rd box is refused: ' + third.text);
    const state = JSON.parse((await send(server.url, ['GET', 'api/state', null])).text);
    check(state.agents.length === 3 && state.obstacles.length === 2, 'the refused requests changed nothing');

    // Still serving: the process runs, the page is served and loads in the browser.
    check(server.process.exitCode === null, 'the server is still running');
    const index = await send(server.url, ['GET', '', null]);
    check(index.status === 200 && index.text.includes('<canvas id="map">'), 'the page is still served');
    const { browser, page, errors } = await launch();
    try {
      await page.goto(server.url);
      await waitFor(page, () => window.sgrlViewer && window.sgrlViewer.ready, 10000, 'the page to load');
      await waitFor(page, () => window.sgrlViewer.npcs().length === 3, 5000, 'the 3 NPCs on the page');
      check(errors.length === 0, 'no script errors: ' + errors.join('; '));
    } finally {
      await browser.close();
    }
    console.log(`answered ${answered} bad requests with errors`);
  } finally {
    const { code, signal } = await stopServe(server);
    check(code === 0 || signal === 'SIGTERM', `sgrl serve stopped cleanly on SIGTERM (code ${code}, signal ${signal})`);
  }
});
