# A circular board of 12 holes (index 0 at 12 o'clock in the image, clockwise), holes 0 and 5
# filled, four loose pegs.
name: pegboard_circle12
description: circle-12 board, holes 0 and 5 filled, four loose pegs
objects:
  - id: board
    kind: pegboard
    color: white
    layout: {type: circle, holes: 12, radius: 0.085}
    filled: [0, 5]
    peg: {color: yellow}
    pose: [0.50, -0.09, 0.0, 0.0]
  - {id: peg_1, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.38, 0.17, 0.0, 0.0]}
  - {id: peg_2, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.46, 0.19, 0.0, 0.0]}
  - {id: peg_3, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.54, 0.19, 0.0, 0.0]}
  - {id: peg_4, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.62, 0.17, 0.0, 0.0]}
