# A ring of sixteen holes (radius 12.5 cm), holes 0, 4 and 8 (12, 3 and 6 o'clock) filled, six loose pegs.
name: b_peg_circle16
description: circle-16 board (radius 12.5 cm), holes 0 4 8 filled, six loose pegs
objects:
  - id: ring
    kind: pegboard
    color: white
    layout: {type: circle, holes: 16, radius: 0.125}
    filled: [0, 4, 8]
    peg: {color: yellow}
    pose: [0.52, -0.14, 0.0, 0.0]
  - {id: peg_1, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.36, 0.16, 0.0, 0.0]}
  - {id: peg_2, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.42, 0.20, 0.0, 0.0]}
  - {id: peg_3, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.48, 0.16, 0.0, 0.0]}
  - {id: peg_4, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.54, 0.20, 0.0, 0.0]}
  - {id: peg_5, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.60, 0.16, 0.0, 0.0]}
  - {id: peg_6, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.66, 0.20, 0.0, 0.0]}
