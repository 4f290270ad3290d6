# Desk: three buttons in a row at the far edge, two red cubes told apart by size, a green cube,
# a white bowl, a grey tray and a blue plate.
name: b_desk_buttons
description: red/blue/green buttons, small and big red cubes, green cube, bowl, tray, plate
objects:
  - {id: red_button,     kind: button, color: red,   size: [0.06, 0.06, 0.03], pose: [0.62, 0.05, 0.0, 0.0]}
  - {id: blue_button,    kind: button, color: blue,  size: [0.06, 0.06, 0.03], pose: [0.62, 0.20, 0.0, 0.0]}
  - {id: green_button,   kind: button, color: green, size: [0.06, 0.06, 0.03], pose: [0.62, -0.10, 0.0, 0.0]}
  - {id: red_cube_small, kind: box,    color: red,   size: [0.03, 0.03, 0.03], pose: [0.40, 0.15, 0.0, 0.2]}
  - {id: red_cube_big,   kind: box,    color: red,   size: [0.045, 0.045, 0.045], pose: [0.45, -0.05, 0.0, -0.3]}
  - {id: green_cube,     kind: box,    color: green, size: [0.035, 0.035, 0.035], pose: [0.34, 0.02, 0.0, 0.0]}
  - {id: bowl,           kind: bowl,   color: white, size: [0.12, 0.12, 0.05], pose: [0.40, -0.22, 0.0, 0.0]}
  - {id: tray,           kind: tray,   color: gray,  size: [0.14, 0.10, 0.04], pose: [0.58, -0.28, 0.0, 0.0]}
  - {id: plate,          kind: plate,  color: blue,  size: [0.12, 0.12, 0.006], pose: [0.50, 0.30, 0.0, 0.0]}
