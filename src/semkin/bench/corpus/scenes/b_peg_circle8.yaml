# A ring of eight holes (hole 0 at 12 o'clock in the image, clockwise), hole 0 filled, four loose
# pegs, a pink bowl and a cyan cube.
name: b_peg_circle8
description: circle-8 board (radius 7 cm), hole 0 filled, four loose pegs, pink bowl, cyan cube
objects:
  - id: ring
    kind: pegboard
    color: white
    layout: {type: circle, holes: 8, radius: 0.07}
    filled: [0]
    peg: {color: yellow}
    pose: [0.50, -0.15, 0.0, 0.0]
  - {id: peg_1, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.40, 0.12, 0.0, 0.0]}
  - {id: peg_2, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.47, 0.15, 0.0, 0.0]}
  - {id: peg_3, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.54, 0.12, 0.0, 0.0]}
  - {id: peg_4, kind: peg, color: yellow, size: [0.02, 0.02, 0.05], pose: [0.61, 0.15, 0.0, 0.0]}
  - {id: pink_bowl, kind: bowl, color: pink, size: [0.11, 0.11, 0.05], pose: [0.33, -0.30, 0.0, 0.0]}
  - {id: cyan_cube, kind: box, color: cyan, size: [0.035, 0.035, 0.035], pose: [0.66, 0.00, 0.0, 0.3]}
