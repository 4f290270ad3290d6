# A dense 8x8 board (pitch 3.5 cm), holes [0, 0], [3, 4] and [7, 7] filled, eight loose pegs.
name: b_peg_grid8x8
description: 8x8 board (pitch 3.5 cm), [0, 0] [3, 4] [7, 7] filled, eight loose pegs
objects:
  - id: board
    kind: pegboard
    color: white
    layout: {type: grid, rows: 8, cols: 8, pitch: 0.035}
    filled: [[0, 0], [3, 4], [7, 7]]
    peg: {color: yellow}
    pose: [0.52, -0.15, 0.0, 0.0]
  - {id: peg_1,  kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.34, 0.12, 0.0, 0.0]}
  - {id: peg_2,  kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.40, 0.12, 0.0, 0.0]}
  - {id: peg_3,  kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.46, 0.12, 0.0, 0.0]}
  - {id: peg_4,  kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.52, 0.12, 0.0, 0.0]}
  - {id: peg_5,  kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.58, 0.12, 0.0, 0.0]}
  - {id: peg_6,  kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.34, 0.20, 0.0, 0.0]}
  - {id: peg_7,  kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.40, 0.20, 0.0, 0.0]}
  - {id: peg_8,  kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.46, 0.20, 0.0, 0.0]}
