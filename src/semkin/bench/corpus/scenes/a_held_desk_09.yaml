# A desk (held-out scene): a blue pen lying at an angle, a black bowl, a white cylinder, a big grey
# box, and orange, pink and brown cubes of three sizes.
name: a_held_desk_09
description: blue pen, black bowl, white cylinder, grey box, orange, pink and brown cubes
objects:
  - {id: pen,            kind: rod,      color: blue,   size: [0.15, 0.016, 0.016],  pose: [0.44, 0.17, 0.0, 1.2]}
  - {id: black_bowl,     kind: bowl,     color: black,  size: [0.12, 0.12, 0.06],    pose: [0.62, -0.17, 0.0, 0.0]}
  - {id: white_cylinder, kind: cylinder, color: white,  size: [0.04, 0.04, 0.06],    pose: [0.38, -0.12, 0.0, 0.0]}
  - {id: gray_box,       kind: box,      color: gray,   size: [0.07, 0.07, 0.05],    pose: [0.63, 0.12, 0.0, 0.0]}
  - {id: orange_cube,    kind: box,      color: orange, size: [0.035, 0.035, 0.035], pose: [0.34, 0.04, 0.0, 0.0]}
  - {id: pink_cube,      kind: box,      color: pink,   size: [0.04, 0.04, 0.04],    pose: [0.53, 0.02, 0.0, 0.3]}
  - {id: brown_cube,     kind: box,      color: brown,  size: [0.03, 0.03, 0.03],    pose: [0.32, 0.25, 0.0, 0.0]}
