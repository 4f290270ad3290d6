# A 5x5 pegboard (the paper's dense-reasoning board) with two holes filled and five loose pegs.
name: pegboard_5x5
description: 5x5 board, holes [0, 0] and [3, 2] filled, five loose pegs
objects:
  - id: board
    kind: pegboard
    color: white
    layout: {type: grid, rows: 5, cols: 5, pitch: 0.04}
    filled: [[0, 0], [3, 2]]
    peg: {color: yellow}
    pose: [0.50, -0.10, 0.0, 0.0]
  - {id: peg_1, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.36, 0.15, 0.0, 0.0]}
  - {id: peg_2, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.43, 0.17, 0.0, 0.0]}
  - {id: peg_3, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.50, 0.18, 0.0, 0.0]}
  - {id: peg_4, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.57, 0.17, 0.0, 0.0]}
  - {id: peg_5, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.64, 0.15, 0.0, 0.0]}
