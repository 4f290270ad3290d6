# A 3x4 pegboard (holes [0, 3] and [1, 1] filled), three loose blue pegs, a red cube and a tray.
name: a_pegs_08
description: 3x4 board with [0, 3] and [1, 1] filled, three loose pegs, red cube, tray
objects:
  - id: board
    kind: pegboard
    color: white
    layout: {type: grid, rows: 3, cols: 4, pitch: 0.045}
    filled: [[0, 3], [1, 1]]
    peg: {color: blue}
    pose: [0.54, -0.13, 0.0, 0.0]
  - {id: peg_1,    kind: peg,  color: blue,  size: [0.02, 0.02, 0.05],    pose: [0.38, 0.14, 0.0, 0.0]}
  - {id: peg_2,    kind: peg,  color: blue,  size: [0.02, 0.02, 0.05],    pose: [0.46, 0.20, 0.0, 0.0]}
  - {id: peg_3,    kind: peg,  color: blue,  size: [0.02, 0.02, 0.05],    pose: [0.56, 0.16, 0.0, 0.0]}
  - {id: red_cube, kind: box,  color: red,   size: [0.035, 0.035, 0.035], pose: [0.38, 0.02, 0.0, 0.0]}
  - {id: tray,     kind: tray, color: brown, size: [0.14, 0.10, 0.04],    pose: [0.34, -0.20, 0.0, 0.0]}
