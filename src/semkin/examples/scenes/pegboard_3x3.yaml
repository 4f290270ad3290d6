# A 3x3 pegboard with one hole filled and three loose pegs beside it.
name: pegboard_3x3
description: 3x3 board, hole [1, 1] filled, three loose pegs
objects:
  - id: board
    kind: pegboard
    color: white
    layout: {type: grid, rows: 3, cols: 3, pitch: 0.045}
    filled: [[1, 1]]
    peg: {color: yellow}
    pose: [0.50, -0.08, 0.0, 0.0]
  - {id: peg_1, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.40, 0.12, 0.0, 0.0]}
  - {id: peg_2, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.48, 0.14, 0.0, 0.0]}
  - {id: peg_3, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.56, 0.12, 0.0, 0.0]}
