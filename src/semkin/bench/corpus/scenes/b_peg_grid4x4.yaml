# A 4x4 board, holes [0, 3], [1, 0] and [2, 1] filled, six loose pegs and a blue button.
name: b_peg_grid4x4
description: 4x4 board (pitch 4 cm), [0, 3] [1, 0] [2, 1] filled, six loose pegs, blue button
objects:
  - id: board
    kind: pegboard
    color: white
    layout: {type: grid, rows: 4, cols: 4, pitch: 0.04}
    filled: [[0, 3], [1, 0], [2, 1]]
    peg: {color: yellow}
    pose: [0.52, -0.14, 0.0, 0.0]
  - {id: peg_1, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.36, 0.12, 0.0, 0.0]}
  - {id: peg_2, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.42, 0.16, 0.0, 0.0]}
  - {id: peg_3, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.48, 0.12, 0.0, 0.0]}
  - {id: peg_4, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.54, 0.16, 0.0, 0.0]}
  - {id: peg_5, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.60, 0.12, 0.0, 0.0]}
  - {id: peg_6, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.66, 0.16, 0.0, 0.0]}
  - {id: blue_button, kind: button, color: blue, size: [0.06, 0.06, 0.03], pose: [0.36, -0.30, 0.0, 0.0]}
