# A kitchen-like table: a tray, two bowls, a plate, four cubes (two green twins of one size,
# told apart only by place) and a yellow button.
name: a_kitchen_01
description: tray, red and blue bowls, white plate, green twin cubes, red and blue cubes, yellow button
objects:
  - {id: tray,          kind: tray,   color: brown,  size: [0.16, 0.11, 0.04],    pose: [0.62, -0.20, 0.0, 0.0]}
  - {id: red_bowl,      kind: bowl,   color: red,    size: [0.11, 0.11, 0.05],    pose: [0.36, -0.20, 0.0, 0.0]}
  - {id: blue_bowl,     kind: bowl,   color: blue,   size: [0.11, 0.11, 0.05],    pose: [0.36, 0.20, 0.0, 0.0]}
  - {id: white_plate,   kind: plate,  color: white,  size: [0.12, 0.12, 0.006],   pose: [0.42, 0.00, 0.0, 0.0]}
  - {id: red_cube,      kind: box,    color: red,    size: [0.035, 0.035, 0.035], pose: [0.54, -0.04, 0.0, 0.2]}
  - {id: blue_cube,     kind: box,    color: blue,   size: [0.03, 0.03, 0.03],    pose: [0.58, 0.07, 0.0, -0.3]}
  - {id: green_cube_1,  kind: box,    color: green,  size: [0.035, 0.035, 0.035], pose: [0.50, 0.15, 0.0, 0.0]}
  - {id: green_cube_2,  kind: box,    color: green,  size: [0.035, 0.035, 0.035], pose: [0.64, 0.21, 0.0, 0.4]}
  - {id: yellow_button, kind: button, color: yellow, size: [0.05, 0.05, 0.03],    pose: [0.67, 0.02, 0.0, 0.0]}
