# Held-out board: 6x6 (pitch 4 cm) turned by a small yaw (0.15 rad), corners [0, 5] and [5, 0]
# filled, seven loose pegs and a green cube.
name: b_peg_grid6x6
description: 6x6 board (pitch 4 cm, yaw 0.15), [0, 5] [5, 0] filled, seven loose pegs, green cube
objects:
  - id: board
    kind: pegboard
    color: white
    layout: {type: grid, rows: 6, cols: 6, pitch: 0.04}
    filled: [[0, 5], [5, 0]]
    peg: {color: yellow}
    pose: [0.52, -0.15, 0.0, 0.15]
  - {id: peg_1, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.36, 0.14, 0.0, 0.0]}
  - {id: peg_2, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.42, 0.18, 0.0, 0.0]}
  - {id: peg_3, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.48, 0.14, 0.0, 0.0]}
  - {id: peg_4, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.54, 0.18, 0.0, 0.0]}
  - {id: peg_5, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.60, 0.14, 0.0, 0.0]}
  - {id: peg_6, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.66, 0.18, 0.0, 0.0]}
  - {id: peg_7, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.40, 0.26, 0.0, 0.0]}
  - {id: green_cube, kind: box, color: green, size: [0.035, 0.035, 0.035], pose: [0.32, -0.05, 0.0, 0.0]}
