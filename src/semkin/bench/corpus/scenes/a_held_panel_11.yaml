# Held-out scene: an orange and a cyan button, a yellow and a purple bowl, a yellow and a purple
# cube (each cube lies next to the bowl of the other colour).
name: a_held_panel_11
description: orange and cyan buttons, yellow and purple bowls, yellow and purple cubes
objects:
  - {id: orange_button, kind: button, color: orange, size: [0.05, 0.05, 0.03],    pose: [0.64, 0.20, 0.0, 0.0]}
  - {id: cyan_button,   kind: button, color: cyan,   size: [0.05, 0.05, 0.03],    pose: [0.64, 0.04, 0.0, 0.0]}
  - {id: yellow_bowl,   kind: bowl,   color: yellow, size: [0.10, 0.10, 0.05],    pose: [0.38, 0.18, 0.0, 0.0]}
  - {id: purple_bowl,   kind: bowl,   color: purple, size: [0.10, 0.10, 0.05],    pose: [0.38, -0.16, 0.0, 0.0]}
  - {id: yellow_cube,   kind: box,    color: yellow, size: [0.035, 0.035, 0.035], pose: [0.52, -0.12, 0.0, 0.0]}
  - {id: purple_cube,   kind: box,    color: purple, size: [0.035, 0.035, 0.035], pose: [0.52, 0.12, 0.0, 0.0]}
