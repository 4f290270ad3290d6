# Two boards: a round one of twelve holes (0 and 6 filled) near the robot on the right, a square
# 3x3 one (corner [0, 0] filled) further away; five loose pegs on the left.
name: b_peg_two_boards
description: circle-12 board (holes 0 6 filled) and 3x3 grid board ([0, 0] filled), five loose pegs
objects:
  - id: round_board
    kind: pegboard
    color: white
    layout: {type: circle, holes: 12, radius: 0.085}
    filled: [0, 6]
    peg: {color: yellow}
    pose: [0.42, -0.20, 0.0, 0.0]
  - id: square_board
    kind: pegboard
    color: white
    layout: {type: grid, rows: 3, cols: 3, pitch: 0.045}
    filled: [[0, 0]]
    peg: {color: yellow}
    pose: [0.64, 0.00, 0.0, 0.0]
  - {id: peg_1, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.34, 0.16, 0.0, 0.0]}
  - {id: peg_2, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.40, 0.20, 0.0, 0.0]}
  - {id: peg_3, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.46, 0.16, 0.0, 0.0]}
  - {id: peg_4, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.52, 0.20, 0.0, 0.0]}
  - {id: peg_5, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.58, 0.24, 0.0, 0.0]}
