// The sgrl viewer page (docs/viewer.md). Live: polls `sgrl serve` for the world's state
// and sends the user's NPCs, goals and boxes to it. Replay: plays the frames embedded in
// window.SGRL_REPLAY (written by the record button or `sgrl run --html`), with no server.
// Both draw with the same code: a map image made once per level, then every animation
// frame the plans, trails, boxes and NPCs, interpolated between the last two states.
(function () {
  'use strict';

  const replay = window.SGRL_REPLAY;
  const live = !replay;
  const $ = (id) => document.getElementById(id);
  const canvas = $('map');
  const ctx = canvas.getContext('2d');

  const STATUS = ['idle', 'moving', 'arrived', 'unreachable', 'stuck'];
  const POLICY = { '-1': 'none', 0: 'SA', 1: 'OA' };
  // Colours: the paper's figures (obstacles black, alert areas light yellow, subgoals light
  // blue, edges red, SSG path blue, boxes grey) plus an orange trail for the driven path.
  const COLOR = {
    blocked: [0, 0, 0],
    free: [255, 255, 255],
    alert: [255, 236, 139],
    subgoal: '#87cefa',
    edge: 'rgba(220, 30, 30, 0.55)',
    plan: '#1e5ae6',
    trail: '#ff8c00',
    box: '#787878',
    boxRepair: '#505050',
    goal: '#c81414',
    status: ['#78909c', '#1e9e3c', '#009696', '#b000b0', '#d50000'],
    rayFar: 'rgba(0, 150, 200, 0.8)',
    rayNear: 'rgba(220, 0, 0, 0.9)',
  };
  const LAYERS = [
    ['cells', 'grid', false],
    ['distance', 'distance', false],
    ['alert', 'alert areas', true],
    ['subgoals', 'subgoals', false],
    ['edges', 'graph edges', false],
    ['plans', 'plans', true],
    ['trails', 'trails', true],
    ['rays', 'rays', true],
  ];
  const layers = {};

  let level = null;
  let mapImage = null;
  let edgePath = null;
  let subgoalPath = null;
  const view = { scale: 10, x: 0, y: 0 };  // screen = (x + wx * scale, y - wy * scale)

  // What is drawn: NPCs by id ({x, y, theta, status, policy}), interpolated from `from` to `to`.
  let from = new Map();
  let to = new Map();
  let fromAt = 0;
  let toAt = 0;
  let boxes = [];  // rows [id, x, y, hw, hh, repair]
  const plans = new Map();   // id -> [x, y, ...]
  const trails = new Map();  // id -> {points: [x, y, ...], path: Path2D}
  let selected = 0;
  let awaitingGoal = false;
  let details = null;
  let playing = true;
  let speed = 1;
  let simTime = 0;

  // ---------------------------------------------------------------- helpers

  const fmt = (v, digits = 2) => (typeof v === 'number' ? v.toFixed(digits) : '');
  function message(text) { $('message').textContent = text || ''; }

  function toScreen(x, y) { return [view.x + x * view.scale, view.y - y * view.scale]; }
  function toWorld(sx, sy) { return [(sx - view.x) / view.scale, (view.y - sy) / view.scale]; }

  function cellAt(x, y) {
    const cx = Math.floor((x - level.origin[0]) / level.cellSize);
    const cy = Math.floor((y - level.origin[1]) / level.cellSize);
    if (cx < 0 || cy < 0 || cx >= level.width || cy >= level.height) return null;
    return [cx, cy, cy * level.width + cx];
  }

  function lerpAngle(a, b, t) {
    let d = b - a;
    while (d > Math.PI) d -= 2 * Math.PI;
    while (d < -Math.PI) d += 2 * Math.PI;
    return a + d * t;
  }

  function rowsToMap(rows) {
    const m = new Map();
    for (const r of rows) m.set(r[0], { x: r[1], y: r[2], theta: r[3], status: r[4], policy: r[5] });
    return m;
  }

  // ---------------------------------------------------------------- the map image

  function heat(t) {  // distance heat map: dark blue (at obstacles) -> teal -> yellow (far)
    const stops = [[20, 30, 110], [30, 150, 150], [250, 230, 80]];
    const s = Math.min(1, Math.max(0, t)) * (stops.length - 1);
    const i = Math.min(stops.length - 2, Math.floor(s));
    const f = s - i;
    return stops[i].map((c, k) => Math.round(c + (stops[i + 1][k] - c) * f));
  }

  function buildMapImage() {
    const w = level.width;
    const h = level.height;
    const image = document.createElement('canvas');
    image.width = w;
    image.height = h;
    const g = image.getContext('2d');
    const data = g.createImageData(w, h);
    const maxD = level.maxDistance > 0 ? level.maxDistance : 1;
    for (let cy = 0; cy < h; ++cy) {
      for (let cx = 0; cx < w; ++cx) {
        const cell = cy * w + cx;
        const code = level.cells.charCodeAt(cell) - 48;
        let c = COLOR.free;
        if (code === 1) c = COLOR.blocked;
        else if (code === 2 && layers.alert) c = COLOR.alert;
        else if (layers.distance) c = heat(level.distance[cell] / maxD);
        const o = ((h - 1 - cy) * w + cx) * 4;  // image rows top-down, cells bottom-up
        data.data[o] = c[0];
        data.data[o + 1] = c[1];
        data.data[o + 2] = c[2];
        data.data[o + 3] = 255;
      }
    }
    g.putImageData(data, 0, 0);
    mapImage = image;
  }

  function buildGraphPaths() {
    edgePath = new Path2D();
    const e = level.edges;
    for (let i = 0; i + 3 < e.length; i += 4) {
      edgePath.moveTo(e[i], e[i + 1]);
      edgePath.lineTo(e[i + 2], e[i + 3]);
    }
    subgoalPath = new Path2D();
    const s = level.subgoals;
    const r = level.cellSize * 0.35;
    for (let i = 0; i + 1 < s.length; i += 2) {
      subgoalPath.moveTo(s[i] + r, s[i + 1]);
      subgoalPath.arc(s[i], s[i + 1], r, 0, 2 * Math.PI);
    }
  }

  function fitView() {
    const w = level.width * level.cellSize;
    const h = level.height * level.cellSize;
    view.scale = Math.min(canvas.width / w, canvas.height / h) * 0.96;
    view.x = (canvas.width - w * view.scale) / 2 - level.origin[0] * view.scale;
    view.y = (canvas.height + h * view.scale) / 2 + level.origin[1] * view.scale;
  }

  function setLevel(newLevel) {
    level = newLevel;
    $('title').textContent = 'sgrl · ' + (replay ? replay.title : level.name);
    buildMapImage();
    buildGraphPaths();
  }

  // ---------------------------------------------------------------- state in

  function appendTrail(id, points) {
    let t = trails.get(id);
    if (!t) {
      t = { points: [], path: new Path2D() };
      trails.set(id, t);
    }
    for (let i = 0; i + 1 < points.length; i += 2) {
      if (t.points.length === 0) t.path.moveTo(points[i], points[i + 1]);
      else t.path.lineTo(points[i], points[i + 1]);
      t.points.push(points[i], points[i + 1]);
    }
  }

  function shownNow(now) {  // the interpolated NPCs at time now
    const t = toAt > fromAt ? Math.min(1, Math.max(0, (now - toAt) / (toAt - fromAt))) : 1;
    const shown = new Map();
    for (const [id, b] of to) {
      const a = from.get(id);
      if (!a) { shown.set(id, b); continue; }
      shown.set(id, { x: a.x + (b.x - a.x) * t, y: a.y + (b.y - a.y) * t,
        theta: lerpAngle(a.theta, b.theta, t), status: b.status, policy: b.policy });
    }
    return shown;
  }

  // New agent rows: motion continues from what is shown now, so late or early states never jump.
  function receiveAgents(rows, now) {
    from = shownNow(now);
    fromAt = toAt || now;
    to = rowsToMap(rows);
    toAt = now;
    if (toAt - fromAt > 1000 || toAt - fromAt < 1) fromAt = toAt - 100;
    for (const id of [...plans.keys()]) if (!to.has(id)) plans.delete(id);
    for (const id of [...trails.keys()]) if (!to.has(id)) trails.delete(id);
    if (selected && !to.has(selected)) select(0);
  }

  // ---------------------------------------------------------------- live mode

  let revision = 0;
  let planningRevision = 0;
  let levelPending = false;

  async function post(path, body) {
    try {
      const response = await fetch(path, { method: 'POST', headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify(body) });
      const answer = await response.json();
      if (!response.ok) { message(answer.error || ('error ' + response.status)); return null; }
      message('');
      return answer;
    } catch (e) {
      message('the server does not answer: ' + e);
      return null;
    }
  }

  async function refreshLevel() {
    if (levelPending) return;
    levelPending = true;
    try {
      const answer = await fetch('/api/level');
      if (answer.ok) setLevel(await answer.json());
    } finally { levelPending = false; }
  }

  function applyState(state) {
    const now = performance.now();
    if (state.rev !== revision) receiveAgents(state.agents, now);
    revision = state.rev;
    boxes = state.obstacles;
    for (const id in state.plans) plans.set(Number(id), state.plans[id]);
    for (const id in state.trails) appendTrail(Number(id), state.trails[id]);
    details = state.selected || null;
    playing = state.playing;
    speed = state.speed;
    simTime = state.t;
    $('play').textContent = playing ? 'pause' : 'play';
    $('speed').value = String(speed);
    $('repair').checked = state.repair;
    const rec = $('record');
    rec.textContent = state.recording ? 'stop recording (' + state.recordedFrames + ')' : 'record';
    rec.classList.toggle('on', state.recording);
    if (state.planningRev !== planningRevision) {
      if (planningRevision !== 0) refreshLevel();
      planningRevision = state.planningRev;
    }
    showDetails();
  }

  async function poll() {
    try {
      const response = await fetch('/api/state?since=' + revision + '&selected=' + selected);
      if (response.ok) applyState(await response.json());
    } catch (e) {
      message('the server does not answer: ' + e);
    }
    setTimeout(poll, 100);
  }

  async function startLive() {
    document.body.classList.add('live');
    const response = await fetch('/api/level');
    setLevel(await response.json());
    resize();
    fitView();
    poll();
  }

  // ---------------------------------------------------------------- replay mode

  const player = { time: 0, frame: -1, ended: false };

  function replayFrameAt(k) {  // brings trails and plans up to frame k
    const frames = replay.frames;
    while (player.frame < k) {
      player.frame += 1;
      const f = frames[player.frame];
      if (f.p) for (const id in f.p) plans.set(Number(id), f.p[id]);
      for (const r of f.a) {
        const t = trails.get(r[0]);
        const n = t ? t.points.length : 0;
        if (n >= 2 && Math.hypot(r[1] - t.points[n - 2], r[2] - t.points[n - 1]) < 0.05) continue;
        appendTrail(r[0], [r[1], r[2]]);
      }
    }
  }

  function restartReplay() {
    plans.clear();
    trails.clear();
    player.time = 0;
    player.frame = -1;
    player.ended = false;
    playing = true;
  }

  function advanceReplay(dt) {
    const frames = replay.frames;
    const step = replay.fixedStep;
    const last = frames.length - 1;
    if (playing) player.time = Math.min(player.time + dt * speed, last * step);
    const k = Math.min(last, Math.floor(player.time / step + 1e-9));
    replayFrameAt(k);
    const a = frames[k];
    const b = frames[Math.min(last, k + 1)];
    const t = Math.min(1, Math.max(0, player.time / step - k));
    from = rowsToMap(a.a);
    to = rowsToMap(b.a);
    fromAt = 0;
    toAt = 1;
    // shownNow(now) with now = 1 + t interpolates by t between the two frames.
    replayBlend = 1 + t;
    boxes = a.o;
    simTime = a.t + (b.t - a.t) * t;
    if (k === last && !player.ended) {
      player.ended = true;
      playing = false;
    }
    $('replay-status').textContent = player.ended ? 'ended' : (playing ? 'playing' : 'paused');
    $('replay-status').dataset.frame = String(k);
    $('play').textContent = playing ? 'pause' : 'play';
    if (selected) {
      const r = to.get(selected);
      details = r ? { status: STATUS[r.status], policy: POLICY[r.policy], pose: [r.x, r.y, r.theta] } : null;
      showDetails();
    }
  }
  let replayBlend = 1;

  function startReplay() {
    document.body.classList.add('replay');
    setLevel(replay.level);
    resize();
    fitView();
    const hash = new URLSearchParams(location.hash.slice(1));
    if (hash.has('speed')) speed = Number(hash.get('speed')) || 1;
    $('speed').value = String(speed);
    restartReplay();
  }

  // ---------------------------------------------------------------- drawing

  function draw(now) {
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    if (!level) return;
    const cs = level.cellSize;
    const [left, top] = toScreen(level.origin[0], level.origin[1] + level.height * cs);
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(mapImage, left, top, level.width * cs * view.scale, level.height * cs * view.scale);

    // World units from here on (y up); a line `px` pixels wide is px / scale units.
    ctx.setTransform(view.scale, 0, 0, -view.scale, view.x, view.y);
    const px = 1 / view.scale;
    if (layers.cells && cs * view.scale >= 6) {
      ctx.beginPath();
      for (let x = 0; x <= level.width; ++x) {
        ctx.moveTo(level.origin[0] + x * cs, level.origin[1]);
        ctx.lineTo(level.origin[0] + x * cs, level.origin[1] + level.height * cs);
      }
      for (let y = 0; y <= level.height; ++y) {
        ctx.moveTo(level.origin[0], level.origin[1] + y * cs);
        ctx.lineTo(level.origin[0] + level.width * cs, level.origin[1] + y * cs);
      }
      ctx.strokeStyle = 'rgba(128, 128, 128, 0.35)';
      ctx.lineWidth = px;
      ctx.stroke();
    }
    if (layers.edges) {
      ctx.strokeStyle = COLOR.edge;
      ctx.lineWidth = px;
      ctx.stroke(edgePath);
    }
    if (layers.subgoals) {
      ctx.fillStyle = COLOR.subgoal;
      ctx.fill(subgoalPath);
    }
    if (layers.plans) {
      ctx.strokeStyle = COLOR.plan;
      ctx.lineWidth = 2 * px;
      for (const [id, p] of plans) {
        if (p.length < 4) continue;
        ctx.beginPath();
        ctx.moveTo(p[0], p[1]);
        for (let i = 2; i + 1 < p.length; i += 2) ctx.lineTo(p[i], p[i + 1]);
        ctx.stroke();
        ctx.beginPath();
        ctx.arc(p[p.length - 2], p[p.length - 1], Math.max(0.4, 5 * px), 0, 2 * Math.PI);
        ctx.strokeStyle = COLOR.goal;
        ctx.stroke();
        ctx.strokeStyle = COLOR.plan;
        if (id === selected) {
          ctx.fillStyle = COLOR.plan;
          for (let i = 2; i + 1 < p.length - 2; i += 2) ctx.fillRect(p[i] - 3 * px, p[i + 1] - 3 * px, 6 * px, 6 * px);
        }
      }
    }
    if (layers.trails) {
      ctx.strokeStyle = COLOR.trail;
      ctx.lineWidth = 2.5 * px;
      ctx.lineJoin = 'round';
      for (const t of trails.values()) ctx.stroke(t.path);
    }
    // Boxes over the plans: a plan made before its box was dropped runs through it.
    for (const b of boxes) {
      ctx.fillStyle = b[5] ? COLOR.boxRepair : COLOR.box;
      ctx.fillRect(b[1] - b[3], b[2] - b[4], 2 * b[3], 2 * b[4]);
    }
    const shown = live ? shownNow(now) : shownNow(replayBlend);
    const radius = level.agentRadius > 0 ? level.agentRadius : cs / 2;
    for (const [id, a] of shown) {
      ctx.beginPath();
      ctx.arc(a.x, a.y, Math.max(radius, 3 * px), 0, 2 * Math.PI);
      ctx.fillStyle = COLOR.status[a.status] || '#000';
      ctx.fill();
      ctx.lineWidth = (id === selected ? 3 : 1) * px;
      ctx.strokeStyle = id === selected ? '#000' : '#fff';
      ctx.stroke();
      const r = Math.max(radius, 3 * px) * 1.4;
      ctx.beginPath();
      ctx.moveTo(a.x, a.y);
      ctx.lineTo(a.x + Math.cos(a.theta) * r, a.y + Math.sin(a.theta) * r);
      ctx.strokeStyle = '#000';
      ctx.lineWidth = 1.5 * px;
      ctx.stroke();
    }
    if (layers.rays && details && details.rays && shown.has(selected)) {
      const a = shown.get(selected);
      details.rays.forEach(([angle, reading]) => {
        ctx.beginPath();
        ctx.moveTo(a.x, a.y);
        ctx.lineTo(a.x + Math.cos(angle) * reading, a.y + Math.sin(angle) * reading);
        ctx.strokeStyle = reading < details.safeDistance ? COLOR.rayNear : COLOR.rayFar;
        ctx.lineWidth = 1.5 * px;
        ctx.stroke();
      });
    }
    $('clock').textContent = 't = ' + simTime.toFixed(1) + ' s · ' + speed + 'x';
    $('counts').textContent = shown.size + ' NPCs, ' + boxes.length + ' boxes';
  }

  let lastFrame = performance.now();
  function frame(now) {
    // The first timestamp of requestAnimationFrame may be earlier than performance.now() was.
    if (!live) advanceReplay(Math.min(0.25, Math.max(0, (now - lastFrame) / 1000)));
    lastFrame = now;
    draw(now);
    requestAnimationFrame(frame);
  }

  function resize() {
    const r = canvas.getBoundingClientRect();
    canvas.width = Math.max(1, Math.round(r.width));
    canvas.height = Math.max(1, Math.round(r.height));
  }

  // ---------------------------------------------------------------- the selected NPC panel

  function select(id) {
    selected = id;
    details = null;
    showDetails();
  }

  function showDetails() {
    $('sel-id').textContent = selected ? '#' + selected : '';
    const d = details;
    const set = (id, text) => { $(id).textContent = text; };
    if (!selected || !d) {
      set('sel-status', selected ? '…' : 'none selected');
      for (const id of ['sel-action', 'sel-policy', 'sel-subgoal', 'sel-switching', 'sel-length', 'sel-blocked']) set(id, '');
      $('sel-rays').innerHTML = '';
      return;
    }
    set('sel-status', d.status + (awaitingGoal ? ' (click its goal)' : '') + (d.turningInPlace ? ', turning in place' : ''));
    set('sel-action', d.action || '');
    set('sel-policy', d.policy || '');
    set('sel-subgoal', d.subgoal ? (d.subgoalIndex + 1) + ' of ' + d.subgoalCount + ' at (' + fmt(d.subgoal[0]) + ', ' +
      fmt(d.subgoal[1]) + '), ' + fmt(d.remaining) + ' to go' : (d.subgoalCount !== undefined ? 'none' : ''));
    set('sel-switching', d.decisions !== undefined ? fmt(d.switching, 3) + ' (' + d.actionChanges + ' changes in ' +
      d.decisions + ' decisions, OA ' + d.avoidingDecisions + ')' : '');
    set('sel-length', d.travelled !== undefined ? 'driven ' + fmt(d.travelled) + ' / SSG ' + fmt(d.ssgLength) +
      (d.ssgLength > 0 ? ' (' + fmt(d.travelled / d.ssgLength, 3) + ')' : '') : '');
    set('sel-blocked', d.blockedMoves !== undefined ? d.blockedMoves + ', re-plans ' + d.replans : '');
    const rays = $('sel-rays');
    rays.innerHTML = '';
    (d.rays || []).forEach(([, reading], i) => {
      const row = rays.insertRow();
      row.insertCell().textContent = 'S' + (i + 1);
      const cell = row.insertCell();
      cell.textContent = fmt(reading);
      if (reading < d.safeDistance) cell.className = 'near';
    });
  }

  // ---------------------------------------------------------------- input

  function tool() { return document.querySelector('input[name=tool]:checked').value; }

  function npcAt(x, y) {
    const radius = Math.max(level.agentRadius, 6 / view.scale);
    let best = 0;
    let bestD = Infinity;
    for (const [id, a] of shownNow(live ? performance.now() : replayBlend)) {
      const d = Math.hypot(a.x - x, a.y - y);
      if (d <= radius * 1.5 && d < bestD) { best = id; bestD = d; }
    }
    return best;
  }

  function boxAt(x, y) {
    for (let i = boxes.length - 1; i >= 0; --i) {
      const b = boxes[i];
      if (Math.abs(x - b[1]) <= b[3] && Math.abs(y - b[2]) <= b[4]) return b;
    }
    return null;
  }

  async function click(x, y) {
    const npc = npcAt(x, y);
    if (npc) {
      select(npc);
      awaitingGoal = live && tool() === 'npc';
      showDetails();
      return;
    }
    if (!live) { select(0); return; }
    if (tool() === 'npc') {
      if (selected && awaitingGoal) {
        awaitingGoal = false;
        await post('/api/agents/goal', { id: selected, x, y });
      } else {
        const answer = await post('/api/agents', { x, y });
        if (answer) { select(answer.id); awaitingGoal = true; showDetails(); }
      }
    } else if (!boxAt(x, y)) {
      await post('/api/obstacles', { x, y, w: Number($('box-w').value), h: Number($('box-h').value) });
    }
  }

  let press = null;
  let moveInFlight = false;

  canvas.addEventListener('mousedown', (e) => {
    if (e.button !== 0 || !level) return;
    const [x, y] = toWorld(e.offsetX, e.offsetY);
    const box = live && tool() === 'box' ? boxAt(x, y) : null;
    press = { sx: e.offsetX, sy: e.offsetY, vx: view.x, vy: view.y, moved: false, box,
      dx: box ? box[1] - x : 0, dy: box ? box[2] - y : 0 };
  });

  canvas.addEventListener('mousemove', (e) => {
    if (!level) return;
    const [x, y] = toWorld(e.offsetX, e.offsetY);
    showHover(x, y);
    if (!press) return;
    if (Math.hypot(e.offsetX - press.sx, e.offsetY - press.sy) > 4) press.moved = true;
    if (!press.moved) return;
    if (press.box) {
      press.box[1] = x + press.dx;  // drawn where the mouse is until the server answers
      press.box[2] = y + press.dy;
      if (!moveInFlight) {
        moveInFlight = true;
        post('/api/obstacles/move', { id: press.box[0], x: press.box[1], y: press.box[2] })
          .finally(() => { moveInFlight = false; });
      }
    } else {
      view.x = press.vx + e.offsetX - press.sx;
      view.y = press.vy + e.offsetY - press.sy;
    }
  });

  window.addEventListener('mouseup', (e) => {
    if (!press) return;
    const p = press;
    press = null;
    const r = canvas.getBoundingClientRect();
    const [x, y] = toWorld(e.clientX - r.left, e.clientY - r.top);
    if (!p.moved) click(x, y);
    else if (p.box) post('/api/obstacles/move', { id: p.box[0], x: x + p.dx, y: y + p.dy });
  });

  canvas.addEventListener('contextmenu', (e) => {
    e.preventDefault();
    if (!live || !level) return;
    const [x, y] = toWorld(e.offsetX, e.offsetY);
    const npc = npcAt(x, y);
    if (npc) { post('/api/agents/remove', { id: npc }); return; }
    const box = boxAt(x, y);
    if (box) post('/api/obstacles/remove', { id: box[0] });
  });

  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const factor = Math.exp(-e.deltaY * 0.0015);
    const [x, y] = toWorld(e.offsetX, e.offsetY);
    view.scale = Math.min(400, Math.max(0.05, view.scale * factor));
    view.x = e.offsetX - x * view.scale;
    view.y = e.offsetY + y * view.scale;
  }, { passive: false });

  function showHover(x, y) {
    const c = cellAt(x, y);
    if (!c) { $('hover').textContent = 'outside the map'; return; }
    const code = level.cells.charCodeAt(c[2]) - 48;
    const d = level.distance[c[2]];
    $('hover').textContent = 'cell (' + c[0] + ', ' + c[1] + ') at (' + fmt(x) + ', ' + fmt(y) + '); distance ' +
      (d < 0 ? 'no obstacle' : fmt(d)) + '; ' + (code === 1 ? 'blocked' : code === 2 ? 'alert area: not plannable' :
      'plannable');
  }

  window.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') return;
    if (e.key === ' ') { e.preventDefault(); $('play').click(); }
    if (e.key === 's') $('step').click();
    if ((e.key === 'Delete' || e.key === 'Backspace') && selected && live) post('/api/agents/remove', { id: selected });
    if (e.key === 'Escape') { awaitingGoal = false; select(0); }
  });

  $('play').addEventListener('click', () => {
    if (live) post('/api/control', { playing: !playing });
    else if (player.ended) restartReplay();
    else playing = !playing;
  });
  $('step').addEventListener('click', () => {
    if (live) { post('/api/control', { playing: false, step: true }); return; }
    playing = false;
    player.time = Math.min(player.time + replay.fixedStep, (replay.frames.length - 1) * replay.fixedStep);
  });
  $('speed').addEventListener('change', () => {
    const value = Number($('speed').value);
    if (live) post('/api/control', { speed: value });
    else speed = value;
  });
  $('restart').addEventListener('click', restartReplay);
  $('repair').addEventListener('change', () => post('/api/control', { repair: $('repair').checked }));
  $('spawn').addEventListener('click', () => post('/api/agents/spawn', { count: Number($('spawn-count').value) }));
  $('clear').addEventListener('click', () => { select(0); post('/api/control', { clear: true }); });
  $('record').addEventListener('click', async () => {
    const recording = $('record').classList.contains('on');
    const answer = await post('/api/record', { on: !recording });
    if (answer && recording) {  // stopped: save the replay
      const link = document.createElement('a');
      link.href = '/api/replay.html';
      link.download = 'sgrl-replay.html';
      document.body.appendChild(link);
      link.click();
      link.remove();
    }
  });

  for (const [key, label, on] of LAYERS) {
    layers[key] = on;
    const box = document.createElement('label');
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.checked = on;
    input.id = 'layer-' + key;
    input.addEventListener('change', () => {
      layers[key] = input.checked;
      if (level && (key === 'distance' || key === 'alert')) buildMapImage();
    });
    box.append(input, ' ' + label);
    $('layers').appendChild(box);
  }

  window.addEventListener('resize', () => { resize(); });

  // For the browser tests and the curious: where things are on screen, and what is shown.
  window.sgrlViewer = {
    worldToScreen: (x, y) => toScreen(x, y),
    level: () => level,
    npcs: () => [...to.entries()].map(([id, a]) => ({ id, x: a.x, y: a.y, status: STATUS[a.status] })),
    trail: (id) => (trails.has(id) ? trails.get(id).points.slice() : []),
    plan: (id) => (plans.has(id) ? plans.get(id).slice() : []),
    boxes: () => boxes.map((b) => ({ id: b[0], x: b[1], y: b[2], hw: b[3], hh: b[4] })),
    selected: () => selected,
    details: () => details,
    replayFrame: () => player.frame,
    ready: false,
  };

  (live ? startLive() : Promise.resolve(startReplay())).then(() => {
    window.sgrlViewer.ready = true;
    requestAnimationFrame(frame);
  }).catch((e) => message('the level could not be loaded: ' + e));
})();
