# Held-out board: a long 3x7 grid (3 rows across the image, 7 columns), holes [0, 0] and [1, 3]
# filled, four loose pegs, a pink button and a purple cylinder.
name: b_peg_grid3x7
description: 3x7 board (pitch 4 cm), [0, 0] [1, 3] filled, four loose pegs, pink button, purple cylinder
objects:
  - id: board
    kind: pegboard
    color: white
    layout: {type: grid, rows: 3, cols: 7, pitch: 0.04}
    filled: [[0, 0], [1, 3]]
    peg: {color: yellow}
    pose: [0.50, -0.12, 0.0, 0.0]
  - {id: peg_1, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.40, 0.14, 0.0, 0.0]}
  - {id: peg_2, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.47, 0.17, 0.0, 0.0]}
  - {id: peg_3, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.54, 0.14, 0.0, 0.0]}
  - {id: peg_4, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.61, 0.17, 0.0, 0.0]}
  - {id: pink_button, kind: button, color: pink, size: [0.06, 0.06, 0.03], pose: [0.68, -0.10, 0.0, 0.0]}
  - {id: purple_cylinder, kind: cylinder, color: purple, size: [0.04, 0.04, 0.05], pose: [0.33, -0.25, 0.0, 0.0]}
