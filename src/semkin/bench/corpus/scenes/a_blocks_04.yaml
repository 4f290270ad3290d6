# Building blocks: four cubes of four sizes and colours in the middle of the table (corners and
# edges left free), an orange cylinder and a white plate.
name: a_blocks_04
description: red 4.5 cm, blue 4 cm, green 3.5 cm and yellow 3 cm cubes, orange cylinder, white plate
objects:
  - {id: red_cube,        kind: box,      color: red,    size: [0.045, 0.045, 0.045], pose: [0.42, 0.12, 0.0, 0.0]}
  - {id: blue_cube,       kind: box,      color: blue,   size: [0.04, 0.04, 0.04],    pose: [0.54, -0.12, 0.0, 0.3]}
  - {id: green_cube,      kind: box,      color: green,  size: [0.035, 0.035, 0.035], pose: [0.56, 0.14, 0.0, -0.4]}
  - {id: yellow_cube,     kind: box,      color: yellow, size: [0.03, 0.03, 0.03],    pose: [0.40, -0.10, 0.0, 0.0]}
  - {id: orange_cylinder, kind: cylinder, color: orange, size: [0.04, 0.04, 0.05],    pose: [0.48, 0.02, 0.0, 0.0]}
  - {id: white_plate,     kind: plate,    color: white,  size: [0.10, 0.10, 0.006],   pose: [0.62, -0.02, 0.0, 0.0]}
