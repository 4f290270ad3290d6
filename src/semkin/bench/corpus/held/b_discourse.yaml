# Author b, class discourse, split held: 43 entries.
- id: b-disc-0099
  class: discourse
  intent: home-yellow-cyan-tray-home
  scene: b_workshop
  command: "Go home, press the yellow button, then move the cyan cube into the tray and go home again."
  expect: ok
  goal:
    - {home: first}
    - {pressed: {button: yellow_button, times: 1}}
    - {'on': {object: cyan_cube, target: brown_tray}}
    - {home: last}
  ordered: true
- id: b-disc-0100
  class: discourse
  intent: home-yellow-cyan-tray-home
  scene: b_workshop
  command: "start at home, press yellow, put the cyan block in the brown tray, finish at home"
  expect: ok
  goal:
    - {home: first}
    - {pressed: {button: yellow_button, times: 1}}
    - {'on': {object: cyan_cube, target: brown_tray}}
    - {home: last}
  ordered: true
- id: b-disc-0101
  class: discourse
  intent: home-yellow-cyan-tray-home
  scene: b_workshop
  command: "First go to the home position. Then press the yellow button. Then put the cyan cube in the tray. Finally return home."
  expect: ok
  goal:
    - {home: first}
    - {pressed: {button: yellow_button, times: 1}}
    - {'on': {object: cyan_cube, target: brown_tray}}
    - {home: last}
  ordered: true
- id: b-disc-0102
  class: discourse
  intent: home-yellow-cyan-tray-home
  scene: b_workshop
  command: "Could you go home first, then push the yellow knob, then drop the cyan cube in the bin, and at the end go back home?"
  expect: ok
  goal:
    - {home: first}
    - {pressed: {button: yellow_button, times: 1}}
    - {'on': {object: cyan_cube, target: brown_tray}}
    - {home: last}
  ordered: true
- id: b-disc-0103
  class: discourse
  intent: home-yellow-cyan-tray-home
  scene: b_workshop
  command: "Home. Yellow button. Cyan cube into the tray. Home again."
  expect: ok
  goal:
    - {home: first}
    - {pressed: {button: yellow_button, times: 1}}
    - {'on': {object: cyan_cube, target: brown_tray}}
    - {home: last}
  ordered: true
- id: b-disc-0104
  class: discourse
  intent: home-yellow-cyan-tray-home
  scene: b_workshop
  command: "Begin and end at home; in between, press the yellow button and after that put the cyan cube in the tray."
  expect: ok
  goal:
    - {home: first}
    - {pressed: {button: yellow_button, times: 1}}
    - {'on': {object: cyan_cube, target: brown_tray}}
    - {home: last}
  ordered: true
- id: b-disc-0105
  class: discourse
  intent: home-yellow-cyan-tray-home
  scene: b_workshop
  command: "Please return home, press the yellow button, place the cyan cube in the brown tray, and go back home afterwards."
  expect: ok
  goal:
    - {home: first}
    - {pressed: {button: yellow_button, times: 1}}
    - {'on': {object: cyan_cube, target: brown_tray}}
    - {home: last}
  ordered: true
- id: b-disc-0106
  class: discourse
  intent: home-yellow-cyan-tray-home
  scene: b_workshop
  command: "Go home frist, press the yellow button, put the cyan cube in the tray, then home."
  expect: ok
  goal:
    - {home: first}
    - {pressed: {button: yellow_button, times: 1}}
    - {'on': {object: cyan_cube, target: brown_tray}}
    - {home: last}
  ordered: true
- id: b-disc-0107
  class: discourse
  intent: home-yellow-cyan-tray-home
  scene: b_workshop
  command: "After going home, press the yellow button; next put the cyan cube into the tray; lastly go home."
  expect: ok
  goal:
    - {home: first}
    - {pressed: {button: yellow_button, times: 1}}
    - {'on': {object: cyan_cube, target: brown_tray}}
    - {home: last}
  ordered: true
- id: b-disc-0108
  class: discourse
  intent: home-yellow-cyan-tray-home
  scene: b_workshop
  command: "Move to home, hit the yellow button, then the turquoise cube goes in the tray, and then home again."
  expect: ok
  goal:
    - {home: first}
    - {pressed: {button: yellow_button, times: 1}}
    - {'on': {object: cyan_cube, target: brown_tray}}
    - {home: last}
  ordered: true
- id: b-disc-0109
  class: discourse
  intent: home-yellow-cyan-tray-home
  scene: b_workshop
  command: "Home first! Then the yellow button, then the cyan cube into the tray, then home once more."
  expect: ok
  goal:
    - {home: first}
    - {pressed: {button: yellow_button, times: 1}}
    - {'on': {object: cyan_cube, target: brown_tray}}
    - {home: last}
  ordered: true
- id: b-disc-0110
  class: discourse
  intent: right-orange-plate-left-orange-tray-home
  scene: b_workshop
  command: "Put the right orange cube on the grey plate; after that, take the left orange cube and put it in the tray; then come back home."
  expect: ok
  goal:
    - {'on': {object: orange_cube_right, target: gray_plate}}
    - {'on': {object: orange_cube_left, target: brown_tray}}
    - {home: last}
  ordered: true
  note: "twins by place: orange_cube_left y=0.26, orange_cube_right y=-0.06"
- id: b-disc-0111
  class: discourse
  intent: right-orange-plate-left-orange-tray-home
  scene: b_workshop
  command: "place the orange block on the right on the gray plate, then the left orange block in the brown tray, then go home"
  expect: ok
  goal:
    - {'on': {object: orange_cube_right, target: gray_plate}}
    - {'on': {object: orange_cube_left, target: brown_tray}}
    - {home: last}
  ordered: true
  note: "twins by place: orange_cube_left y=0.26, orange_cube_right y=-0.06"
- id: b-disc-0112
  class: discourse
  intent: right-orange-plate-left-orange-tray-home
  scene: b_workshop
  command: "First the right-hand orange cube goes on the plate. Next, the orange cube on the left goes into the tray. Finally, home."
  expect: ok
  goal:
    - {'on': {object: orange_cube_right, target: gray_plate}}
    - {'on': {object: orange_cube_left, target: brown_tray}}
    - {home: last}
  ordered: true
  note: "twins by place: orange_cube_left y=0.26, orange_cube_right y=-0.06"
- id: b-disc-0113
  class: discourse
  intent: right-orange-plate-left-orange-tray-home
  scene: b_workshop
  command: "Could you set the rightmost orange cube on the grey plate, then drop the left-hand one in the tray, and return home at the end?"
  expect: ok
  goal:
    - {'on': {object: orange_cube_right, target: gray_plate}}
    - {'on': {object: orange_cube_left, target: brown_tray}}
    - {home: last}
  ordered: true
  note: "twins by place: orange_cube_left y=0.26, orange_cube_right y=-0.06"
- id: b-disc-0114
  class: discourse
  intent: right-orange-plate-left-orange-tray-home
  scene: b_workshop
  command: "Right orange cube onto the plate; left orange cube into the bin; then home."
  expect: ok
  goal:
    - {'on': {object: orange_cube_right, target: gray_plate}}
    - {'on': {object: orange_cube_left, target: brown_tray}}
    - {home: last}
  ordered: true
  note: "twins by place: orange_cube_left y=0.26, orange_cube_right y=-0.06"
- id: b-disc-0115
  class: discourse
  intent: right-orange-plate-left-orange-tray-home
  scene: b_workshop
  command: "Move the orange cube that's on the right to the grey plate. Afterwards put the other orange cube, the left one, into the tray. Go home when you're done."
  expect: ok
  goal:
    - {'on': {object: orange_cube_right, target: gray_plate}}
    - {'on': {object: orange_cube_left, target: brown_tray}}
    - {home: last}
  ordered: true
  note: "twins by place: orange_cube_left y=0.26, orange_cube_right y=-0.06"
- id: b-disc-0116
  class: discourse
  intent: right-orange-plate-left-orange-tray-home
  scene: b_workshop
  command: "Put the right orange cube on the plate, then put the left orange cube in the tray, then go home."
  expect: ok
  goal:
    - {'on': {object: orange_cube_right, target: gray_plate}}
    - {'on': {object: orange_cube_left, target: brown_tray}}
    - {home: last}
  ordered: true
  note: "twins by place: orange_cube_left y=0.26, orange_cube_right y=-0.06"
- id: b-disc-0117
  class: discourse
  intent: right-orange-plate-left-orange-tray-home
  scene: b_workshop
  command: "grey plate <- right orange cube; tray <- left orange cube; then hmoe"
  expect: ok
  goal:
    - {'on': {object: orange_cube_right, target: gray_plate}}
    - {'on': {object: orange_cube_left, target: brown_tray}}
    - {home: last}
  ordered: true
  note: "twins by place: orange_cube_left y=0.26, orange_cube_right y=-0.06"
- id: b-disc-0118
  class: discourse
  intent: right-orange-plate-left-orange-tray-home
  scene: b_workshop
  command: "Start with the orange cube on the right side: onto the grey plate. Then the orange cube on the left side: into the brown tray. End at home."
  expect: ok
  goal:
    - {'on': {object: orange_cube_right, target: gray_plate}}
    - {'on': {object: orange_cube_left, target: brown_tray}}
    - {home: last}
  ordered: true
  note: "twins by place: orange_cube_left y=0.26, orange_cube_right y=-0.06"
- id: b-disc-0119
  class: discourse
  intent: right-orange-plate-left-orange-tray-home
  scene: b_workshop
  command: "Please put the right orange block on the gray plate, and once that's done, put the left orange block in the tray and head home."
  expect: ok
  goal:
    - {'on': {object: orange_cube_right, target: gray_plate}}
    - {'on': {object: orange_cube_left, target: brown_tray}}
    - {home: last}
  ordered: true
  note: "twins by place: orange_cube_left y=0.26, orange_cube_right y=-0.06"
- id: b-disc-0120
  class: discourse
  intent: right-orange-plate-left-orange-tray-home
  scene: b_workshop
  command: "Orange cube (right) on grey plate, orange cube (left) in tray, home."
  expect: ok
  goal:
    - {'on': {object: orange_cube_right, target: gray_plate}}
    - {'on': {object: orange_cube_left, target: brown_tray}}
    - {home: last}
  ordered: true
  note: "twins by place: orange_cube_left y=0.26, orange_cube_right y=-0.06"
- id: b-disc-0121
  class: discourse
  intent: corner-then-below-it-then-below-that
  scene: b_peg_grid6x6
  command: "First fill the top-left corner. After that, fill the hole right below it. Then the one below that."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0], [2, 0]]}}
  ordered: true
  note: "board yaw 0.15 rad; 'it' / 'that one' chain down column 0"
- id: b-disc-0122
  class: discourse
  intent: corner-then-below-it-then-below-that
  scene: b_peg_grid6x6
  command: "put a peg in the top left corner, then in the hole under it, then in the hole under that one"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0], [2, 0]]}}
  ordered: true
  note: "board yaw 0.15 rad; 'it' / 'that one' chain down column 0"
- id: b-disc-0123
  class: discourse
  intent: corner-then-below-it-then-below-that
  scene: b_peg_grid6x6
  command: "Start with the upper-left corner hole. Next, the hole just beneath it. Finally, the hole beneath that."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0], [2, 0]]}}
  ordered: true
  note: "board yaw 0.15 rad; 'it' / 'that one' chain down column 0"
- id: b-disc-0124
  class: discourse
  intent: corner-then-below-it-then-below-that
  scene: b_peg_grid6x6
  command: "Could you peg the top-left corner first, then the hole directly below it, and then the next one down?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0], [2, 0]]}}
  ordered: true
  note: "board yaw 0.15 rad; 'it' / 'that one' chain down column 0"
- id: b-disc-0125
  class: discourse
  intent: corner-then-below-it-then-below-that
  scene: b_peg_grid6x6
  command: "Top-left corner first; then the one under it; then the one under that."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0], [2, 0]]}}
  ordered: true
  note: "board yaw 0.15 rad; 'it' / 'that one' chain down column 0"
- id: b-disc-0126
  class: discourse
  intent: corner-then-below-it-then-below-that
  scene: b_peg_grid6x6
  command: "Fill the hole in the top-left corner. Once it has a peg, fill the hole below it, and after that the hole below that one."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0], [2, 0]]}}
  ordered: true
  note: "board yaw 0.15 rad; 'it' / 'that one' chain down column 0"
- id: b-disc-0127
  class: discourse
  intent: corner-then-below-it-then-below-that
  scene: b_peg_grid6x6
  command: "Peg the top-left corner, then go one hole down and peg that, then one more down and peg that too."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0], [2, 0]]}}
  ordered: true
  note: "board yaw 0.15 rad; 'it' / 'that one' chain down column 0"
- id: b-disc-0128
  class: discourse
  intent: corner-then-below-it-then-below-that
  scene: b_peg_grid6x6
  command: "Fill the top-left corner, then the hole below it, then the one belwo that."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0], [2, 0]]}}
  ordered: true
  note: "board yaw 0.15 rad; 'it' / 'that one' chain down column 0"
- id: b-disc-0129
  class: discourse
  intent: corner-then-below-it-then-below-that
  scene: b_peg_grid6x6
  command: "Begin at the top-left corner and work down the first column: that hole, then the next, then the next."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0], [2, 0]]}}
  ordered: true
  note: "board yaw 0.15 rad; 'it' / 'that one' chain down column 0"
- id: b-disc-0130
  class: discourse
  intent: corner-then-below-it-then-below-that
  scene: b_peg_grid6x6
  command: "Put pegs in the left column from the top: first the corner, then the hole under it, then the third hole."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0], [2, 0]]}}
  ordered: true
  note: "board yaw 0.15 rad; 'it' / 'that one' chain down column 0"
- id: b-disc-0131
  class: discourse
  intent: corner-then-below-it-then-below-that
  scene: b_peg_grid6x6
  command: "Fill the top left corner hole. Then fill the one right under it. Then fill the one under that one."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0], [2, 0]]}}
  ordered: true
  note: "board yaw 0.15 rad; 'it' / 'that one' chain down column 0"
- id: b-disc-0132
  class: discourse
  intent: press-black-then-plate-into-tray
  scene: b_workshop
  command: "First press the black button. Then pick up the grey plate and put it in the tray."
  expect: infeasible
  ordered: false
  note: "the plate is 14 x 14 cm: too wide to grasp and wider than the tray; the whole command is refused"
- id: b-disc-0133
  class: discourse
  intent: press-black-then-plate-into-tray
  scene: b_workshop
  command: "press the black button and afterwards put the gray plate into the brown tray"
  expect: infeasible
  ordered: false
  note: "the plate is 14 x 14 cm: too wide to grasp and wider than the tray; the whole command is refused"
- id: b-disc-0134
  class: discourse
  intent: press-black-then-plate-into-tray
  scene: b_workshop
  command: "Start by pushing the black knob; then lift the grey plate and drop it in the bin."
  expect: infeasible
  ordered: false
  note: "the plate is 14 x 14 cm: too wide to grasp and wider than the tray; the whole command is refused"
- id: b-disc-0135
  class: discourse
  intent: press-black-then-plate-into-tray
  scene: b_workshop
  command: "Could you press the black button, and after that move the grey plate into the tray?"
  expect: infeasible
  ordered: false
  note: "the plate is 14 x 14 cm: too wide to grasp and wider than the tray; the whole command is refused"
- id: b-disc-0136
  class: discourse
  intent: press-black-then-plate-into-tray
  scene: b_workshop
  command: "Black button, then grey plate into the tray."
  expect: infeasible
  ordered: false
  note: "the plate is 14 x 14 cm: too wide to grasp and wider than the tray; the whole command is refused"
- id: b-disc-0137
  class: discourse
  intent: press-black-then-plate-into-tray
  scene: b_workshop
  command: "Hit the black button first. Next, place the plate inside the tray."
  expect: infeasible
  ordered: false
  note: "the plate is 14 x 14 cm: too wide to grasp and wider than the tray; the whole command is refused"
- id: b-disc-0138
  class: discourse
  intent: press-black-then-plate-into-tray
  scene: b_workshop
  command: "Press the black button, then put the grey plate in the tray, then go home."
  expect: infeasible
  ordered: false
  note: "the plate is 14 x 14 cm: too wide to grasp and wider than the tray; the whole command is refused"
- id: b-disc-0139
  class: discourse
  intent: press-black-then-plate-into-tray
  scene: b_workshop
  command: "blakc button first, and after it the grey plate goes into the tray"
  expect: infeasible
  ordered: false
  note: "the plate is 14 x 14 cm: too wide to grasp and wider than the tray; the whole command is refused"
- id: b-disc-0140
  class: discourse
  intent: press-black-then-plate-into-tray
  scene: b_workshop
  command: "Please press the black button and then stash the gray plate in the brown tray."
  expect: infeasible
  ordered: false
  note: "the plate is 14 x 14 cm: too wide to grasp and wider than the tray; the whole command is refused"
- id: b-disc-0141
  class: discourse
  intent: press-black-then-plate-into-tray
  scene: b_workshop
  command: "After pressing the black button, put the grey plate into the tray."
  expect: infeasible
  ordered: false
  note: "the plate is 14 x 14 cm: too wide to grasp and wider than the tray; the whole command is refused"
