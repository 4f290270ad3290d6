# A button panel: red, green and blue buttons along the top, a yellow cube and a grey bowl below.
name: a_buttons_07
description: red, green, blue buttons in a row; yellow cube; grey bowl
objects:
  - {id: red_button,   kind: button, color: red,    size: [0.05, 0.05, 0.03],    pose: [0.62, 0.16, 0.0, 0.0]}
  - {id: green_button, kind: button, color: green,  size: [0.05, 0.05, 0.03],    pose: [0.62, -0.01, 0.0, 0.0]}
  - {id: blue_button,  kind: button, color: blue,   size: [0.05, 0.05, 0.03],    pose: [0.62, -0.18, 0.0, 0.0]}
  - {id: yellow_cube,  kind: box,    color: yellow, size: [0.035, 0.035, 0.035], pose: [0.40, 0.10, 0.0, 0.0]}
  - {id: gray_bowl,    kind: bowl,   color: gray,   size: [0.10, 0.10, 0.05],    pose: [0.40, -0.14, 0.0, 0.0]}
