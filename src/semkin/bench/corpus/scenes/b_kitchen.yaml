# Kitchen counter: a yellow bowl on the left, a pink bowl on the right, a green and a yellow cube,
# a short blue cylinder, a purple rod (pen), a white plate and an orange button.
name: b_kitchen
description: yellow and pink bowls, green and yellow cubes, blue cylinder, purple rod, white plate, orange button
objects:
  - {id: yellow_bowl,   kind: bowl,     color: yellow, size: [0.12, 0.12, 0.05], pose: [0.42, 0.22, 0.0, 0.0]}
  - {id: pink_bowl,     kind: bowl,     color: pink,   size: [0.12, 0.12, 0.05], pose: [0.42, -0.22, 0.0, 0.0]}
  - {id: green_cube,    kind: box,      color: green,  size: [0.04, 0.04, 0.04], pose: [0.55, 0.05, 0.0, 0.4]}
  - {id: yellow_cube,   kind: box,      color: yellow, size: [0.035, 0.035, 0.035], pose: [0.35, -0.02, 0.0, 0.0]}
  - {id: blue_cylinder, kind: cylinder, color: blue,   size: [0.04, 0.04, 0.04], pose: [0.60, -0.12, 0.0, 0.0]}
  - {id: purple_rod,    kind: rod,      color: purple, size: [0.14, 0.014, 0.014], pose: [0.68, 0.17, 0.0, 0.3]}
  - {id: white_plate,   kind: plate,    color: white,  size: [0.15, 0.12, 0.006], pose: [0.60, -0.30, 0.0, 0.0]}
  - {id: orange_button, kind: button,   color: orange, size: [0.06, 0.06, 0.03], pose: [0.70, -0.02, 0.0, 0.0]}
