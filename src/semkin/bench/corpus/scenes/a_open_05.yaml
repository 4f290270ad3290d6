# An open table for placing things: a red and a yellow cube, a blue cylinder, a green plate and a
# white bowl, kept away from the corners, the edge middles and the centre.
name: a_open_05
description: red cube, yellow cube, blue cylinder, green plate, white bowl; named locations free
objects:
  - {id: red_cube,      kind: box,      color: red,    size: [0.035, 0.035, 0.035], pose: [0.42, 0.11, 0.0, 0.0]}
  - {id: yellow_cube,   kind: box,      color: yellow, size: [0.03, 0.03, 0.03],    pose: [0.56, 0.22, 0.0, 0.6]}
  - {id: blue_cylinder, kind: cylinder, color: blue,   size: [0.04, 0.04, 0.05],    pose: [0.58, -0.12, 0.0, 0.0]}
  - {id: green_plate,   kind: plate,    color: green,  size: [0.12, 0.12, 0.006],   pose: [0.62, 0.08, 0.0, 0.0]}
  - {id: white_bowl,    kind: bowl,     color: white,  size: [0.11, 0.11, 0.05],    pose: [0.38, -0.14, 0.0, 0.0]}
