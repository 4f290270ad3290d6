# Held-out board: a ring of six holes (radius 6 cm), hole 3 (6 o'clock) filled, three loose pegs
# and a grey tray.
name: b_peg_circle6
description: circle-6 board (radius 6 cm), hole 3 filled, three loose pegs, grey tray
objects:
  - id: ring
    kind: pegboard
    color: white
    layout: {type: circle, holes: 6, radius: 0.06}
    filled: [3]
    peg: {color: yellow}
    pose: [0.52, -0.12, 0.0, 0.0]
  - {id: peg_1, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.42, 0.14, 0.0, 0.0]}
  - {id: peg_2, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.50, 0.17, 0.0, 0.0]}
  - {id: peg_3, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.58, 0.14, 0.0, 0.0]}
  - {id: tray, kind: tray, color: gray, size: [0.14, 0.10, 0.04], pose: [0.36, -0.28, 0.0, 0.0]}
