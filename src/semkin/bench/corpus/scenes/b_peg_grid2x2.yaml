# A small 2x2 board, bottom-right hole [1, 1] filled, three loose pegs, a red cube and a green button.
name: b_peg_grid2x2
description: 2x2 board (pitch 5 cm), [1, 1] filled, three loose pegs, red cube, green button
objects:
  - id: board
    kind: pegboard
    color: white
    layout: {type: grid, rows: 2, cols: 2, pitch: 0.05}
    filled: [[1, 1]]
    peg: {color: yellow}
    pose: [0.50, -0.15, 0.0, 0.0]
  - {id: peg_1, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.42, 0.12, 0.0, 0.0]}
  - {id: peg_2, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.50, 0.14, 0.0, 0.0]}
  - {id: peg_3, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.58, 0.12, 0.0, 0.0]}
  - {id: red_cube, kind: box, color: red, size: [0.035, 0.035, 0.035], pose: [0.35, -0.02, 0.0, 0.0]}
  - {id: green_button, kind: button, color: green, size: [0.06, 0.06, 0.03], pose: [0.66, 0.02, 0.0, 0.0]}
