# An open-world table: two buttons, three cubes of different sizes and colours, a pen-like rod,
# a white board (plate), a bowl and a tray. Ids are ground truth only: the pipeline never sees them.
name: open_world
description: buttons, cubes of three sizes, a pen, a white board, a bowl and a tray
objects:
  - {id: red_button,  kind: button,  color: red,    size: [0.06, 0.06, 0.03], pose: [0.62, 0.22, 0.0, 0.0]}
  - {id: blue_button, kind: button,  color: blue,   size: [0.06, 0.06, 0.03], pose: [0.62, 0.10, 0.0, 0.0]}
  - {id: small_cube,  kind: box,     color: green,  size: [0.025, 0.025, 0.025], pose: [0.36, 0.18, 0.0, 0.3]}
  - {id: medium_cube, kind: box,     color: orange, size: [0.035, 0.035, 0.035], pose: [0.44, 0.25, 0.0, -0.2]}
  - {id: large_cube,  kind: box,     color: yellow, size: [0.045, 0.045, 0.045], pose: [0.36, 0.05, 0.0, 0.0]}
  - {id: pen,         kind: rod,     color: purple, size: [0.14, 0.014, 0.014], pose: [0.48, 0.02, 0.0, 0.5]}
  - {id: white_board, kind: plate,   color: white,  size: [0.16, 0.12, 0.006], pose: [0.58, -0.16, 0.0, 0.0]}
  - {id: bowl,        kind: bowl,    color: pink,   size: [0.12, 0.12, 0.05], pose: [0.36, -0.10, 0.0, 0.0]}
  - {id: tray,        kind: tray,    color: brown,  size: [0.12, 0.09, 0.04], pose: [0.42, -0.25, 0.0, 0.0]}
