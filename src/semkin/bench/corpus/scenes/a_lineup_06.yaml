# Filters: five cubes (two red ones of different sizes), a blue button in the middle, a grey
# tray at the right and a pink bowl at the lower left.
name: a_lineup_06
description: five cubes (red 3.5 cm, red 4.5 cm, blue, green, yellow), blue button, grey tray, pink bowl
objects:
  - {id: red_small,   kind: box,    color: red,    size: [0.035, 0.035, 0.035], pose: [0.42, 0.23, 0.0, 0.0]}
  - {id: blue_cube,   kind: box,    color: blue,   size: [0.03, 0.03, 0.03],    pose: [0.57, 0.14, 0.0, 0.4]}
  - {id: red_large,   kind: box,    color: red,    size: [0.045, 0.045, 0.045], pose: [0.36, -0.05, 0.0, 0.0]}
  - {id: green_cube,  kind: box,    color: green,  size: [0.04, 0.04, 0.04],    pose: [0.63, -0.08, 0.0, -0.2]}
  - {id: yellow_cube, kind: box,    color: yellow, size: [0.035, 0.035, 0.035], pose: [0.48, -0.21, 0.0, 0.0]}
  - {id: button,      kind: button, color: blue,   size: [0.05, 0.05, 0.03],    pose: [0.50, 0.04, 0.0, 0.0]}
  - {id: tray,        kind: tray,   color: gray,   size: [0.14, 0.10, 0.04],    pose: [0.64, -0.25, 0.0, 0.0]}
  - {id: pink_bowl,   kind: bowl,   color: pink,   size: [0.10, 0.10, 0.05],    pose: [0.33, 0.11, 0.0, 0.0]}
