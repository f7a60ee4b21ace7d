-- A LÖVE 11 game that embeds sgrl through its C plugin and LuaJIT's FFI (issue 15;
-- docs/lua.md). The same scene and controls as samples/sdl_game:
--   left click   set the selected NPC's goal (click on an NPC to select it)
--   right click  drop a box
--   N            spawn 10 NPCs with random goals
--   R            toggle re-planning of stuck NPCs (those spawned from then on) and repair
--                (boxes dropped from then on are written into planning)
--   space        pause;  Esc quits
-- Usage: love samples/love LEVEL.nav [--frames N --screenshot out.png]
-- With --frames: N frames of 1/30 s with scripted input, the last one saved with LÖVE's
-- own capture, and a log line the tests read. SGRL_PLUGIN_LIBRARY names the library.
local ffi = require("ffi")
local sgrl = require("sgrl_ffi")
local C

local game = {
  npcs = {},           -- {id, x, y, heading, radius, selected, flashUntil}
  boxes = {},          -- {x, y, half}
  paused = false,
  replan = true,
  arrived = 0, stuck = 0, blocked = 0, overlaps = 0,
  frame = 0,
  frames = 0,          -- 0: interactive
  screenshot = nil,
  rng = nil,
}
local world, map, scale, mapCanvas, blockedCells, planningCells
local state = ffi.new("sgrl_agent_state")
local stepInfo = ffi.new("sgrl_step_info")
local events = ffi.new("sgrl_event[256]")
local pathPoints = ffi.new("sgrl_point[1024]")
local count = ffi.new("size_t[1]")

-- A headless run must end, with a non-zero status, on an error (LÖVE's own handler shows
-- the error on screen and waits for the player).
local headlessRun = false
for _, a in ipairs(arg or {}) do
  if a == "--frames" then headlessRun = true end
end
local defaultErrorHandler = love.errorhandler
function love.errorhandler(message)
  if not headlessRun then return defaultErrorHandler(message) end
  io.stderr:write("error: " .. tostring(message) .. "\n" .. debug.traceback() .. "\n")
  os.exit(1)
end

local NPC_COLOUR = {230 / 255, 80 / 255, 30 / 255}
local PATH_COLOUR = {40 / 255, 110 / 255, 230 / 255}

local function toScreen(x, y)
  return (x - map.origin_x) * scale, (map.height * map.cell_size - (y - map.origin_y)) * scale
end

local function toWorld(sx, sy)
  return map.origin_x + sx / scale, map.origin_y + map.height * map.cell_size - sy / scale
end

local function cellBlocked(cells, x, y)
  if x < 0 or y < 0 or x >= map.width or y >= map.height then return true end
  return cells[y * map.width + x] ~= 0
end

local function readCells(layer)
  C.sgrl_world_get_map_cells(world, layer, nil, 0, count)  -- asks for the count
  local cells = ffi.new("uint8_t[?]", count[0])
  sgrl.check(C.sgrl_world_get_map_cells(world, layer, cells, count[0], count), "map cells")
  return cells
end

local function randomFreePoint()
  while true do
    local x, y = game.rng:random(0, map.width - 1), game.rng:random(0, map.height - 1)
    if not cellBlocked(planningCells, x, y) then
      return map.origin_x + (x + 0.5) * map.cell_size, map.origin_y + (y + 0.5) * map.cell_size
    end
  end
end

local function spawnNpc(x, y, gx, gy)
  local def = ffi.new("sgrl_agent_def")
  sgrl.check(C.sgrl_agent_def_default(def), "agent def")
  def.x, def.y = x, y
  def.user_data = #game.npcs + 1
  def.replan_when_stuck = game.replan and 1 or 0
  local id = ffi.new("sgrl_agent_id")
  if C.sgrl_agent_add(world, def, id) ~= 0 then
    print("spawn refused: " .. ffi.string(C.sgrl_last_error()))
    return
  end
  table.insert(game.npcs, {id = id, x = x, y = y, heading = 0, radius = def.radius, selected = false, flashUntil = 0})
  C.sgrl_agent_set_goal(world, id, gx, gy)
end

local function spawnRandomNpcs(n)
  for _ = 1, n do
    local x, y = randomFreePoint()
    local gx, gy = randomFreePoint()
    spawnNpc(x, y, gx, gy)
  end
end

local function dropBox(x, y)
  local id = ffi.new("sgrl_obstacle_id")
  if C.sgrl_obstacle_add_box(world, x, y, 0.6, 0.6, 0, id) ~= 0 then
    print("box refused: " .. ffi.string(C.sgrl_last_error()))
    return
  end
  table.insert(game.boxes, {x = x, y = y, half = 0.6})
  print(("box dropped at %.1f,%.1f"):format(x, y))
end

-- The game's own check that no NPC overlaps a wall, a box or another NPC.
local function overlapsSomething(npc)
  local slack = 1e-3
  local s = map.cell_size
  local cx, cy = math.floor((npc.x - map.origin_x) / s), math.floor((npc.y - map.origin_y) / s)
  local reach = math.ceil(npc.radius / s) + 1
  for y = cy - reach, cy + reach do
    for x = cx - reach, cx + reach do
      if cellBlocked(blockedCells, x, y) then
        local x0, y0 = map.origin_x + x * s, map.origin_y + y * s
        local ex = math.max(x0 - npc.x, 0, npc.x - (x0 + s))
        local ey = math.max(y0 - npc.y, 0, npc.y - (y0 + s))
        if math.sqrt(ex * ex + ey * ey) < npc.radius - slack then return true end
      end
    end
  end
  for _, box in ipairs(game.boxes) do
    local ex = math.max(math.abs(npc.x - box.x) - box.half, 0)
    local ey = math.max(math.abs(npc.y - box.y) - box.half, 0)
    if math.sqrt(ex * ex + ey * ey) < npc.radius - slack then return true end
  end
  for _, other in ipairs(game.npcs) do
    if other ~= npc and math.sqrt((other.x - npc.x) ^ 2 + (other.y - npc.y) ^ 2) < npc.radius + other.radius - slack then
      return true
    end
  end
  return false
end

-- The scripted input of a --frames run: the SDL game's script.
local function scriptedInput(frame)
  if frame == 0 then
    spawnNpc(3.5, 3.5, 12.5, 3.5)
    spawnNpc(44.5, 24.5, 5.5, 24.5)
    spawnNpc(25.5, 45.5, 25.5, 3.5)
    spawnNpc(12.5, 30.5, 40.5, 10.5)
  end
  if frame == 90 then dropBox(25.5, 30.0) end
  if frame == 300 then spawnRandomNpcs(4) end
end

local function readEvents(now)
  sgrl.check(C.sgrl_world_get_events(world, events, 256, count), "events")
  for i = 0, tonumber(count[0]) - 1 do
    local e = events[i]
    local npc = game.npcs[tonumber(e.user_data)]
    if e.kind == sgrl.EVENT_GOAL_REACHED then
      game.arrived = game.arrived + 1
      npc.flashUntil = now + 0.5
      print(("t=%.1f npc %d reached its goal"):format(stepInfo.simulated_seconds, tonumber(e.user_data)))
    elseif e.kind == sgrl.EVENT_STUCK then
      game.stuck = game.stuck + 1
      print(("t=%.1f npc %d is stuck"):format(stepInfo.simulated_seconds, tonumber(e.user_data)))
    elseif e.kind == sgrl.EVENT_BLOCKED_MOVE then
      game.blocked = game.blocked + 1
    end
  end
end

function love.load(args)
  local level
  local i = 1
  while i <= #args do
    if args[i] == "--frames" then
      game.frames = tonumber(args[i + 1]); i = i + 2
    elseif args[i] == "--screenshot" then
      game.screenshot = args[i + 1]; i = i + 2
    else
      level = args[i]; i = i + 1
    end
  end
  assert(level, "usage: love samples/love LEVEL.nav [--frames N --screenshot out.png]")
  C = sgrl.load()
  game.rng = love.math.newRandomGenerator(7)
  local out = ffi.new("sgrl_world*[1]")
  sgrl.check(C.sgrl_world_create(level, out), "loading " .. level)
  world = ffi.gc(out[0], C.sgrl_world_destroy)
  sgrl.check(C.sgrl_world_set_obstacle_planning(world, 1), "obstacle planning")  -- repair on, as R shows
  map = ffi.new("sgrl_map_info")
  sgrl.check(C.sgrl_world_get_map_info(world, map), "map info")
  blockedCells, planningCells = readCells(sgrl.MAP_BLOCKED), readCells(sgrl.MAP_PLANNING)
  scale = math.floor(800 / (map.width * map.cell_size))
  love.window.setMode(math.floor(map.width * map.cell_size * scale), math.floor(map.height * map.cell_size * scale))
  love.graphics.setLineStyle("rough")
  -- The map never changes: draw it once into a canvas.
  mapCanvas = love.graphics.newCanvas(love.graphics.getWidth(), love.graphics.getHeight())
  love.graphics.setCanvas(mapCanvas)
  love.graphics.clear(250 / 255, 250 / 255, 245 / 255)
  for y = 0, map.height - 1 do
    for x = 0, map.width - 1 do
      if cellBlocked(blockedCells, x, y) then
        love.graphics.setColor(30 / 255, 30 / 255, 35 / 255)
      elseif cellBlocked(planningCells, x, y) then
        love.graphics.setColor(250 / 255, 232 / 255, 150 / 255)
      end
      if cellBlocked(planningCells, x, y) then
        local sx, sy = toScreen(map.origin_x + x * map.cell_size, map.origin_y + (y + 1) * map.cell_size)
        love.graphics.rectangle("fill", sx, sy, map.cell_size * scale, map.cell_size * scale)
      end
    end
  end
  love.graphics.setCanvas()
end

function love.update(dt)
  local headless = game.frames > 0
  if headless then
    dt = 1 / 30
    scriptedInput(game.frame)
  end
  if not game.paused then
    sgrl.check(C.sgrl_world_step(world, dt), "step")
    sgrl.check(C.sgrl_world_get_step_info(world, stepInfo), "step info")
    readEvents(love.timer.getTime())
  end
  -- Where to draw each NPC: between its last two fixed-step poses.
  local alpha = stepInfo.alpha
  for _, npc in ipairs(game.npcs) do
    if C.sgrl_agent_get_state(world, npc.id, state) == 0 then
      npc.x = state.previous_x + alpha * (state.x - state.previous_x)
      npc.y = state.previous_y + alpha * (state.y - state.previous_y)
      local turn = (state.theta - state.previous_theta + math.pi) % (2 * math.pi) - math.pi
      npc.heading = state.previous_theta + alpha * turn
      npc.moving = state.status == sgrl.AGENT_MOVING
      npc.subgoal = tonumber(state.subgoal_index)
    end
  end
  for _, npc in ipairs(game.npcs) do
    if overlapsSomething(npc) then game.overlaps = game.overlaps + 1 end
  end
  if headless and game.frame + 1 == game.frames then
    if game.screenshot then
      love.graphics.captureScreenshot(function(image)
        local file = assert(io.open(game.screenshot, "wb"))
        file:write(image:encode("png"):getString())
        file:close()
        print(("screenshot %s (%d x %d)"):format(game.screenshot, image:getWidth(), image:getHeight()))
      end)
    end
  end
  if headless and game.frame == game.frames then  -- one frame after the capture was asked for
    print(("npcs %d, arrived %d, stuck %d, blocked moves %d, overlaps %d, %.1f s simulated"):format(#game.npcs,
      game.arrived, game.stuck, game.blocked, game.overlaps, stepInfo.simulated_seconds))
    love.event.quit(0)
  end
  game.frame = game.frame + 1
end

function love.draw()
  love.graphics.setColor(1, 1, 1)
  love.graphics.draw(mapCanvas)
  love.graphics.setColor(0.47, 0.47, 0.47)
  for _, box in ipairs(game.boxes) do
    local sx, sy = toScreen(box.x - box.half, box.y + box.half)
    love.graphics.rectangle("fill", sx, sy, 2 * box.half * scale, 2 * box.half * scale)
  end
  love.graphics.setColor(PATH_COLOUR)
  love.graphics.setLineWidth(3)
  for _, npc in ipairs(game.npcs) do
    if npc.moving and C.sgrl_agent_get_path(world, npc.id, pathPoints, 1024, count) == 0 then
      local line = {toScreen(npc.x, npc.y)}
      for i = npc.subgoal, tonumber(count[0]) - 1 do
        local sx, sy = toScreen(pathPoints[i].x, pathPoints[i].y)
        line[#line + 1], line[#line + 2] = sx, sy
      end
      if #line >= 4 then love.graphics.line(line) end
    end
  end
  local now = love.timer.getTime()
  for _, npc in ipairs(game.npcs) do
    local sx, sy = toScreen(npc.x, npc.y)
    if npc.selected then
      love.graphics.setColor(60 / 255, 200 / 255, 90 / 255)
      love.graphics.circle("fill", sx, sy, npc.radius * 1.5 * scale)
    end
    if now < npc.flashUntil then love.graphics.setColor(60 / 255, 200 / 255, 90 / 255) else love.graphics.setColor(NPC_COLOUR) end
    love.graphics.circle("fill", sx, sy, math.max(2, npc.radius * scale))
    love.graphics.setColor(20 / 255, 20 / 255, 20 / 255)
    love.graphics.setLineWidth(1)
    local hx, hy = toScreen(npc.x + math.cos(npc.heading) * npc.radius, npc.y + math.sin(npc.heading) * npc.radius)
    love.graphics.line(sx, sy, hx, hy)
    love.graphics.setLineWidth(3)
  end
end

function love.mousepressed(sx, sy, button)
  local x, y = toWorld(sx, sy)
  if button == 2 then return dropBox(x, y) end
  for _, npc in ipairs(game.npcs) do
    if math.sqrt((npc.x - x) ^ 2 + (npc.y - y) ^ 2) <= npc.radius * 1.5 then
      for _, other in ipairs(game.npcs) do other.selected = false end
      npc.selected = true
      return
    end
  end
  for _, npc in ipairs(game.npcs) do
    if npc.selected then C.sgrl_agent_set_goal(world, npc.id, x, y) end
  end
end

function love.keypressed(key)
  if key == "escape" then love.event.quit(0) end
  if key == "space" then game.paused = not game.paused end
  if key == "r" then
    game.replan = not game.replan
    sgrl.check(C.sgrl_world_set_obstacle_planning(world, game.replan and 1 or 0), "obstacle planning")
    print("re-planning and repair " .. (game.replan and "on" or "off"))
  end
  if key == "n" then spawnRandomNpcs(10) end
end
