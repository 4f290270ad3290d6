# Held-out scene: three green cubes of three sizes, a red cube, a yellow cylinder and a blue plate.
name: a_held_stack_10
description: green cubes 4.5, 3.8 and 3 cm, red cube, yellow cylinder, blue plate
objects:
  - {id: green_large,     kind: box,      color: green,  size: [0.045, 0.045, 0.045], pose: [0.44, 0.20, 0.0, 0.0]}
  - {id: green_medium,    kind: box,      color: green,  size: [0.038, 0.038, 0.038], pose: [0.58, -0.18, 0.0, 0.5]}
  - {id: green_small,     kind: box,      color: green,  size: [0.03, 0.03, 0.03],    pose: [0.36, -0.12, 0.0, 0.0]}
  - {id: red_cube,        kind: box,      color: red,    size: [0.035, 0.035, 0.035], pose: [0.60, 0.16, 0.0, -0.3]}
  - {id: yellow_cylinder, kind: cylinder, color: yellow, size: [0.035, 0.035, 0.05],  pose: [0.62, -0.02, 0.0, 0.0]}
  - {id: blue_plate,      kind: plate,    color: blue,   size: [0.12, 0.12, 0.006],   pose: [0.46, -0.16, 0.0, 0.0]}
