# A workbench: a big grey box (too wide to grasp), two orange cubes of different sizes, a purple
# cube, a black pen lying along the image's vertical, a pink bowl and two buttons.
name: a_workbench_02
description: big grey box, small and large orange cubes, purple cube, black pen, pink bowl, green and red buttons
objects:
  - {id: big_box,      kind: box,    color: gray,   size: [0.08, 0.08, 0.06],    pose: [0.40, -0.20, 0.0, 0.0]}
  - {id: small_orange, kind: box,    color: orange, size: [0.03, 0.03, 0.03],    pose: [0.36, 0.10, 0.0, 0.0]}
  - {id: large_orange, kind: box,    color: orange, size: [0.045, 0.045, 0.045], pose: [0.50, 0.20, 0.0, 0.3]}
  - {id: purple_cube,  kind: box,    color: purple, size: [0.035, 0.035, 0.035], pose: [0.56, -0.07, 0.0, 0.0]}
  - {id: pen,          kind: rod,    color: black,  size: [0.14, 0.014, 0.014],  pose: [0.48, 0.03, 0.0, 0.0]}
  - {id: pink_bowl,    kind: bowl,   color: pink,   size: [0.10, 0.10, 0.05],    pose: [0.34, -0.06, 0.0, 0.0]}
  - {id: green_button, kind: button, color: green,  size: [0.05, 0.05, 0.03],    pose: [0.64, 0.14, 0.0, 0.0]}
  - {id: red_button,   kind: button, color: red,    size: [0.05, 0.05, 0.03],    pose: [0.64, -0.18, 0.0, 0.0]}
