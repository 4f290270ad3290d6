# Colour sorting: three bowls along the top (red, green, blue), three cubes of the same colours
# scattered below, a large white plate and a yellow cylinder that matches no bowl.
name: a_colours_03
description: red, green and blue bowls, matching cubes, a large white plate, a yellow cylinder
objects:
  - {id: red_bowl,        kind: bowl,     color: red,    size: [0.10, 0.10, 0.05],    pose: [0.64, 0.18, 0.0, 0.0]}
  - {id: green_bowl,      kind: bowl,     color: green,  size: [0.10, 0.10, 0.05],    pose: [0.64, 0.00, 0.0, 0.0]}
  - {id: blue_bowl,       kind: bowl,     color: blue,   size: [0.10, 0.10, 0.05],    pose: [0.64, -0.18, 0.0, 0.0]}
  - {id: red_cube,        kind: box,      color: red,    size: [0.035, 0.035, 0.035], pose: [0.40, -0.17, 0.0, 0.5]}
  - {id: green_cube,      kind: box,      color: green,  size: [0.035, 0.035, 0.035], pose: [0.36, 0.20, 0.0, 0.0]}
  - {id: blue_cube,       kind: box,      color: blue,   size: [0.035, 0.035, 0.035], pose: [0.49, 0.12, 0.0, -0.2]}
  - {id: white_plate,     kind: plate,    color: white,  size: [0.16, 0.16, 0.006],   pose: [0.44, -0.02, 0.0, 0.0]}
  - {id: yellow_cylinder, kind: cylinder, color: yellow, size: [0.04, 0.04, 0.06],    pose: [0.31, 0.06, 0.0, 0.0]}
