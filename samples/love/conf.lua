-- LÖVE settings of the sgrl sample game: one window, no audio or joystick modules.
function love.conf(t)
  t.identity = "sgrl-sample"
  t.window.title = "sgrl (LÖVE)"
  t.window.width = 800
  t.window.height = 800
  t.window.vsync = 1
  t.modules.audio = false
  t.modules.sound = false
  t.modules.joystick = false
  t.modules.physics = false
end
