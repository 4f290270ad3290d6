# Workshop bench (held-out scene): a black and a yellow button, a cyan cube, two equal orange
# cubes told apart by place, a green ball, a brown tray and a grey plate.
name: b_workshop
description: black and yellow buttons, cyan cube, two orange cubes (left/right), green ball, brown tray, grey plate
objects:
  - {id: black_button,       kind: button, color: black,  size: [0.06, 0.06, 0.03], pose: [0.65, -0.05, 0.0, 0.0]}
  - {id: yellow_button,      kind: button, color: yellow, size: [0.06, 0.06, 0.03], pose: [0.65, 0.15, 0.0, 0.0]}
  - {id: cyan_cube,          kind: box,    color: cyan,   size: [0.04, 0.04, 0.04], pose: [0.42, 0.10, 0.0, 0.0]}
  - {id: orange_cube_left,   kind: box,    color: orange, size: [0.035, 0.035, 0.035], pose: [0.46, 0.26, 0.0, 0.3]}
  - {id: orange_cube_right,  kind: box,    color: orange, size: [0.035, 0.035, 0.035], pose: [0.48, -0.06, 0.0, -0.2]}
  - {id: green_ball,         kind: sphere, color: green,  size: [0.04, 0.04, 0.04], pose: [0.32, -0.02, 0.0, 0.0]}
  - {id: brown_tray,         kind: tray,   color: brown,  size: [0.15, 0.11, 0.05], pose: [0.38, -0.25, 0.0, 0.0]}
  - {id: gray_plate,         kind: plate,  color: gray,   size: [0.14, 0.14, 0.006], pose: [0.62, -0.27, 0.0, 0.0]}
