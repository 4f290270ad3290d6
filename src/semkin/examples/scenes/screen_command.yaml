# A command shown on a screen (semkin run --scene screen_command --from-screen): a tablet-like display
# lying on the table shows the command; a sign (a printed plate) and a labelled box show other text,
# which is never taken as a command. Ids are ground truth only: the pipeline never sees them.
name: screen_command
description: a display showing the command, a distracting sign and a labelled box, two buttons and cubes
objects:
  - {id: display,     kind: screen,  size: [0.13, 0.24, 0.012], pose: [0.60, 0.0, 0.0, 0.0],
     text: press the blue button}
  - {id: sign,        kind: plate,   color: white,  size: [0.08, 0.16, 0.006], pose: [0.40, -0.19, 0.0, 0.0],
     text: go home}
  - {id: label_box,   kind: box,     color: yellow, size: [0.05, 0.05, 0.04], pose: [0.48, 0.16, 0.0, 0.0],
     text: red}
  - {id: red_button,  kind: button,  color: red,    size: [0.06, 0.06, 0.03], pose: [0.38, 0.24, 0.0, 0.0]}
  - {id: blue_button, kind: button,  color: blue,   size: [0.06, 0.06, 0.03], pose: [0.38, 0.07, 0.0, 0.0]}
  - {id: green_cube,  kind: box,     color: green,  size: [0.035, 0.035, 0.035], pose: [0.55, -0.22, 0.0, 0.3]}
