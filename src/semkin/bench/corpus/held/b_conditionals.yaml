# Author b, class conditionals, split held: 43 entries.
- id: b-cond-0088
  class: conditionals
  intent: button-nearest-tray-black-press3
  scene: b_workshop
  command: "If the button nearest the tray is black, press it three times; otherwise press the yellow button once."
  expect: ok
  goal:
    - {pressed: {button: black_button, times: 3}}
  ordered: false
  note: "tray (0.38,-0.25): black button 0.33 m away, yellow 0.47 m"
- id: b-cond-0089
  class: conditionals
  intent: button-nearest-tray-black-press3
  scene: b_workshop
  command: "if the button closest to the brown tray is the black one, press it 3 times, else press the yellow one once"
  expect: ok
  goal:
    - {pressed: {button: black_button, times: 3}}
  ordered: false
  note: "tray (0.38,-0.25): black button 0.33 m away, yellow 0.47 m"
- id: b-cond-0090
  class: conditionals
  intent: button-nearest-tray-black-press3
  scene: b_workshop
  command: "Which button is closest to the tray? If it's the black one, press it three times. If not, press the yellow button once."
  expect: ok
  goal:
    - {pressed: {button: black_button, times: 3}}
  ordered: false
  note: "tray (0.38,-0.25): black button 0.33 m away, yellow 0.47 m"
- id: b-cond-0091
  class: conditionals
  intent: button-nearest-tray-black-press3
  scene: b_workshop
  command: "Press the black button three times if it's the one nearest the tray; otherwise give the yellow button a single press."
  expect: ok
  goal:
    - {pressed: {button: black_button, times: 3}}
  ordered: false
  note: "tray (0.38,-0.25): black button 0.33 m away, yellow 0.47 m"
- id: b-cond-0092
  class: conditionals
  intent: button-nearest-tray-black-press3
  scene: b_workshop
  command: "Should the black knob be the closest button to the bin, hit it thrice; otherwise hit the yellow knob once."
  expect: ok
  goal:
    - {pressed: {button: black_button, times: 3}}
  ordered: false
  note: "tray (0.38,-0.25): black button 0.33 m away, yellow 0.47 m"
- id: b-cond-0093
  class: conditionals
  intent: button-nearest-tray-black-press3
  scene: b_workshop
  command: "When the black button is nearer to the tray than the yellow one, press the black one 3x; else press yellow once."
  expect: ok
  goal:
    - {pressed: {button: black_button, times: 3}}
  ordered: false
  note: "tray (0.38,-0.25): black button 0.33 m away, yellow 0.47 m"
- id: b-cond-0094
  class: conditionals
  intent: button-nearest-tray-black-press3
  scene: b_workshop
  command: "If the nearest button to the tray is black press it three times otherwise press the yellow one one time"
  expect: ok
  goal:
    - {pressed: {button: black_button, times: 3}}
  ordered: false
  note: "tray (0.38,-0.25): black button 0.33 m away, yellow 0.47 m"
- id: b-cond-0095
  class: conditionals
  intent: button-nearest-tray-black-press3
  scene: b_workshop
  command: "In case the button nearest to the tray is black, push it three times, or else push the yellow one once."
  expect: ok
  goal:
    - {pressed: {button: black_button, times: 3}}
  ordered: false
  note: "tray (0.38,-0.25): black button 0.33 m away, yellow 0.47 m"
- id: b-cond-0096
  class: conditionals
  intent: button-nearest-tray-black-press3
  scene: b_workshop
  command: "black button closest to the tray? thre presses on it. if it isn't, one press on the yellow button"
  expect: ok
  goal:
    - {pressed: {button: black_button, times: 3}}
  ordered: false
  note: "tray (0.38,-0.25): black button 0.33 m away, yellow 0.47 m"
- id: b-cond-0097
  class: conditionals
  intent: button-nearest-tray-black-press3
  scene: b_workshop
  command: "Could you press the button nearest the brown tray three times if it's black, and otherwise just press the yellow button once?"
  expect: ok
  goal:
    - {pressed: {button: black_button, times: 3}}
  ordered: false
  note: "tray (0.38,-0.25): black button 0.33 m away, yellow 0.47 m"
- id: b-cond-0098
  class: conditionals
  intent: button-nearest-tray-black-press3
  scene: b_workshop
  command: "Press the yellow button once, unless the button nearest the tray is black; then press that one three times."
  expect: ok
  goal:
    - {pressed: {button: black_button, times: 3}}
  ordered: false
  note: "tray (0.38,-0.25): black button 0.33 m away, yellow 0.47 m"
- id: b-cond-0099
  class: conditionals
  intent: ball-exists-into-tray
  scene: b_workshop
  command: "If there's a ball on the table, put it in the tray; otherwise put the cyan cube in the tray."
  expect: ok
  goal:
    - {'on': {object: green_ball, target: brown_tray}}
  ordered: false
  note: "the green ball exists; the cyan cube stays"
- id: b-cond-0100
  class: conditionals
  intent: ball-exists-into-tray
  scene: b_workshop
  command: "if you see a ball drop it in the brown tray, else the cyan cube"
  expect: ok
  goal:
    - {'on': {object: green_ball, target: brown_tray}}
  ordered: false
  note: "the green ball exists; the cyan cube stays"
- id: b-cond-0101
  class: conditionals
  intent: ball-exists-into-tray
  scene: b_workshop
  command: "Is there a sphere anywhere? Then place it in the tray. If not, place the cyan cube in the tray."
  expect: ok
  goal:
    - {'on': {object: green_ball, target: brown_tray}}
  ordered: false
  note: "the green ball exists; the cyan cube stays"
- id: b-cond-0102
  class: conditionals
  intent: ball-exists-into-tray
  scene: b_workshop
  command: "Put the ball in the tray if there is one; if there isn't, put the cyan block in there instead."
  expect: ok
  goal:
    - {'on': {object: green_ball, target: brown_tray}}
  ordered: false
  note: "the green ball exists; the cyan cube stays"
- id: b-cond-0103
  class: conditionals
  intent: ball-exists-into-tray
  scene: b_workshop
  command: "Should there be a ball on the bench, move it into the brown bin. Otherwise move the cyan cube into it."
  expect: ok
  goal:
    - {'on': {object: green_ball, target: brown_tray}}
  ordered: false
  note: "the green ball exists; the cyan cube stays"
- id: b-cond-0104
  class: conditionals
  intent: ball-exists-into-tray
  scene: b_workshop
  command: "When a ball is present, it goes into the tray; when not, the cyan cube does."
  expect: ok
  goal:
    - {'on': {object: green_ball, target: brown_tray}}
  ordered: false
  note: "the green ball exists; the cyan cube stays"
- id: b-cond-0105
  class: conditionals
  intent: ball-exists-into-tray
  scene: b_workshop
  command: "ball on table? -> ball into tray. no ball? -> cyan cube into tray."
  expect: ok
  goal:
    - {'on': {object: green_ball, target: brown_tray}}
  ordered: false
  note: "the green ball exists; the cyan cube stays"
- id: b-cond-0106
  class: conditionals
  intent: ball-exists-into-tray
  scene: b_workshop
  command: "If there is a round ball, put it into the container, otherwise put the cyan cube in the container."
  expect: ok
  goal:
    - {'on': {object: green_ball, target: brown_tray}}
  ordered: false
  note: "the green ball exists; the cyan cube stays"
- id: b-cond-0107
  class: conditionals
  intent: ball-exists-into-tray
  scene: b_workshop
  command: "If theres a ball, put it in the tray, otherwise the cyan cube."
  expect: ok
  goal:
    - {'on': {object: green_ball, target: brown_tray}}
  ordered: false
  note: "the green ball exists; the cyan cube stays"
- id: b-cond-0108
  class: conditionals
  intent: ball-exists-into-tray
  scene: b_workshop
  command: "Could you put the ball in the tray if you can find one, and otherwise the cyan cube, please?"
  expect: ok
  goal:
    - {'on': {object: green_ball, target: brown_tray}}
  ordered: false
  note: "the green ball exists; the cyan cube stays"
- id: b-cond-0109
  class: conditionals
  intent: ball-exists-into-tray
  scene: b_workshop
  command: "If a sphere is lying on the table, place it in the tray; else the cyan cube goes in the trya."
  expect: ok
  goal:
    - {'on': {object: green_ball, target: brown_tray}}
  ordered: false
  note: "the green ball exists; the cyan cube stays"
- id: b-cond-0110
  class: conditionals
  intent: top-row-has-peg-fill-bottom
  scene: b_peg_grid6x6
  command: "If the top row has a peg in it, fill the bottom row; otherwise fill the top row."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[5, 1], [5, 2], [5, 3], [5, 4], [5, 5]]}}
  ordered: false
  note: "[0, 5] is filled; bottom row has [5, 0] filled already, so 5 new pegs (7 loose)"
- id: b-cond-0111
  class: conditionals
  intent: top-row-has-peg-fill-bottom
  scene: b_peg_grid6x6
  command: "if there's a peg in the top row fill the bottom row, else fill the top row"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[5, 1], [5, 2], [5, 3], [5, 4], [5, 5]]}}
  ordered: false
  note: "[0, 5] is filled; bottom row has [5, 0] filled already, so 5 new pegs (7 loose)"
- id: b-cond-0112
  class: conditionals
  intent: top-row-has-peg-fill-bottom
  scene: b_peg_grid6x6
  command: "Look at the first row: if any hole there is filled, fill up the last row. If none is, fill the first row."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[5, 1], [5, 2], [5, 3], [5, 4], [5, 5]]}}
  ordered: false
  note: "[0, 5] is filled; bottom row has [5, 0] filled already, so 5 new pegs (7 loose)"
- id: b-cond-0113
  class: conditionals
  intent: top-row-has-peg-fill-bottom
  scene: b_peg_grid6x6
  command: "Fill the bottom row if the top row already contains a peg, otherwise fill the top row."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[5, 1], [5, 2], [5, 3], [5, 4], [5, 5]]}}
  ordered: false
  note: "[0, 5] is filled; bottom row has [5, 0] filled already, so 5 new pegs (7 loose)"
- id: b-cond-0114
  class: conditionals
  intent: top-row-has-peg-fill-bottom
  scene: b_peg_grid6x6
  command: "Should the top row of the board have a peg, fill all of the bottom row; if not, fill the top row."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[5, 1], [5, 2], [5, 3], [5, 4], [5, 5]]}}
  ordered: false
  note: "[0, 5] is filled; bottom row has [5, 0] filled already, so 5 new pegs (7 loose)"
- id: b-cond-0115
  class: conditionals
  intent: top-row-has-peg-fill-bottom
  scene: b_peg_grid6x6
  command: "When row 1 already holds a peg, fill row 6; otherwise fill row 1."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[5, 1], [5, 2], [5, 3], [5, 4], [5, 5]]}}
  ordered: false
  note: "[0, 5] is filled; bottom row has [5, 0] filled already, so 5 new pegs (7 loose)"
- id: b-cond-0116
  class: conditionals
  intent: top-row-has-peg-fill-bottom
  scene: b_peg_grid6x6
  command: "If any peg is in the upper row, put pegs in the lower row, otherwise in the upper row."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[5, 1], [5, 2], [5, 3], [5, 4], [5, 5]]}}
  ordered: false
  note: "[0, 5] is filled; bottom row has [5, 0] filled already, so 5 new pegs (7 loose)"
- id: b-cond-0117
  class: conditionals
  intent: top-row-has-peg-fill-bottom
  scene: b_peg_grid6x6
  command: "Is the top row empty? If it is, fill it. If it isn't, fill the bottom row instead."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[5, 1], [5, 2], [5, 3], [5, 4], [5, 5]]}}
  ordered: false
  note: "[0, 5] is filled; bottom row has [5, 0] filled already, so 5 new pegs (7 loose)"
- id: b-cond-0118
  class: conditionals
  intent: top-row-has-peg-fill-bottom
  scene: b_peg_grid6x6
  command: "botom row gets filled if the top row already has a peg, otherwise the top row does"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[5, 1], [5, 2], [5, 3], [5, 4], [5, 5]]}}
  ordered: false
  note: "[0, 5] is filled; bottom row has [5, 0] filled already, so 5 new pegs (7 loose)"
- id: b-cond-0119
  class: conditionals
  intent: top-row-has-peg-fill-bottom
  scene: b_peg_grid6x6
  command: "Could you fill the bottom row if there's already a peg somewhere in the top row, and the top row otherwise?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[5, 1], [5, 2], [5, 3], [5, 4], [5, 5]]}}
  ordered: false
  note: "[0, 5] is filled; bottom row has [5, 0] filled already, so 5 new pegs (7 loose)"
- id: b-cond-0120
  class: conditionals
  intent: top-row-has-peg-fill-bottom
  scene: b_peg_grid6x6
  command: "top row has a peg? then fill the bottom row. else fill the top one."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[5, 1], [5, 2], [5, 3], [5, 4], [5, 5]]}}
  ordered: false
  note: "[0, 5] is filled; bottom row has [5, 0] filled already, so 5 new pegs (7 loose)"
- id: b-cond-0121
  class: conditionals
  intent: orange-cube-left-of-tray-ambiguous
  scene: b_workshop
  command: "If the orange cube is left of the tray, put it on the grey plate."
  expect: clarify
  ordered: false
  note: "two equal orange cubes, both left of the tray"
- id: b-cond-0122
  class: conditionals
  intent: orange-cube-left-of-tray-ambiguous
  scene: b_workshop
  command: "if the orange block is to the left of the brown tray put it on the plate"
  expect: clarify
  ordered: false
  note: "two equal orange cubes, both left of the tray"
- id: b-cond-0123
  class: conditionals
  intent: orange-cube-left-of-tray-ambiguous
  scene: b_workshop
  command: "Is the orange cube on the left of the tray? Then move it onto the grey plate."
  expect: clarify
  ordered: false
  note: "two equal orange cubes, both left of the tray"
- id: b-cond-0124
  class: conditionals
  intent: orange-cube-left-of-tray-ambiguous
  scene: b_workshop
  command: "Put the orange cube on the plate if it's to the left of the tray."
  expect: clarify
  ordered: false
  note: "two equal orange cubes, both left of the tray"
- id: b-cond-0125
  class: conditionals
  intent: orange-cube-left-of-tray-ambiguous
  scene: b_workshop
  command: "When the orange cube lies left of the bin, place it on the gray plate."
  expect: clarify
  ordered: false
  note: "two equal orange cubes, both left of the tray"
- id: b-cond-0126
  class: conditionals
  intent: orange-cube-left-of-tray-ambiguous
  scene: b_workshop
  command: "Should the orange cube be left of the tray, set it on the plate, please."
  expect: clarify
  ordered: false
  note: "two equal orange cubes, both left of the tray"
- id: b-cond-0127
  class: conditionals
  intent: orange-cube-left-of-tray-ambiguous
  scene: b_workshop
  command: "orange cube left of tray? -> put it on the plate"
  expect: clarify
  ordered: false
  note: "two equal orange cubes, both left of the tray"
- id: b-cond-0128
  class: conditionals
  intent: orange-cube-left-of-tray-ambiguous
  scene: b_workshop
  command: "orange box left of the tray -> onto the plaet with it"
  expect: clarify
  ordered: false
  note: "two equal orange cubes, both left of the tray"
- id: b-cond-0129
  class: conditionals
  intent: orange-cube-left-of-tray-ambiguous
  scene: b_workshop
  command: "Could you check whether the orange cube is left of the tray and, if so, put it on the grey plate?"
  expect: clarify
  ordered: false
  note: "two equal orange cubes, both left of the tray"
- id: b-cond-0130
  class: conditionals
  intent: orange-cube-left-of-tray-ambiguous
  scene: b_workshop
  command: "If the orange cube sits to the left of the brown tray, move it to the grey plate."
  expect: clarify
  ordered: false
  note: "two equal orange cubes, both left of the tray"
