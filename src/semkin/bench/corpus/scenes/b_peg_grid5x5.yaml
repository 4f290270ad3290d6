# A 5x5 board with only the centre hole [2, 2] filled, five loose pegs, a yellow cube and a tray.
name: b_peg_grid5x5
description: 5x5 board (pitch 4 cm), centre [2, 2] filled, five loose pegs, yellow cube, tray
objects:
  - id: board
    kind: pegboard
    color: white
    layout: {type: grid, rows: 5, cols: 5, pitch: 0.04}
    filled: [[2, 2]]
    peg: {color: yellow}
    pose: [0.52, -0.15, 0.0, 0.0]
  - {id: peg_1, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.38, 0.14, 0.0, 0.0]}
  - {id: peg_2, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.45, 0.17, 0.0, 0.0]}
  - {id: peg_3, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.52, 0.14, 0.0, 0.0]}
  - {id: peg_4, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.59, 0.17, 0.0, 0.0]}
  - {id: peg_5, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.66, 0.14, 0.0, 0.0]}
  - {id: yellow_cube, kind: box, color: yellow, size: [0.04, 0.04, 0.04], pose: [0.32, 0.02, 0.0, 0.5]}
  - {id: tray, kind: tray, color: brown, size: [0.12, 0.09, 0.04], pose: [0.30, -0.22, 0.0, 0.0]}
