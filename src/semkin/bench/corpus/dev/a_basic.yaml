# Corpus author a, class basic, split dev: hand-written commands, see ../README.md.

- id: a-basic-0001
  class: basic
  intent: red-cube-into-red-bowl
  scene: a_kitchen_01
  command: "Put the red cube in the red bowl."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
  ordered: false
- id: a-basic-0002
  class: basic
  intent: red-cube-into-red-bowl
  scene: a_kitchen_01
  command: "put red block into red bowl"
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
  ordered: false
- id: a-basic-0003
  class: basic
  intent: red-cube-into-red-bowl
  scene: a_kitchen_01
  command: "Could you drop the red cube into the red dish, please?"
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
  ordered: false
- id: a-basic-0004
  class: basic
  intent: red-cube-into-red-bowl
  scene: a_kitchen_01
  command: "Pick up the red cube and place it in the red bowl"
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
  ordered: false
- id: a-basic-0005
  class: basic
  intent: red-cube-into-red-bowl
  scene: a_kitchen_01
  command: "red cube -> red bowl"
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
  ordered: false
- id: a-basic-0006
  class: basic
  intent: red-cube-into-red-bowl
  scene: a_kitchen_01
  command: "Please move the red block over to the red bowl and put it inside."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
  ordered: false
- id: a-basic-0007
  class: basic
  intent: red-cube-into-red-bowl
  scene: a_kitchen_01
  command: "I'd like the red cube in the red bowl."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
  ordered: false
- id: a-basic-0008
  class: basic
  intent: red-cube-into-red-bowl
  scene: a_kitchen_01
  command: "Place the red cube inside the bowl that's red."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
  ordered: false
- id: a-basic-0009
  class: basic
  intent: red-cube-into-red-bowl
  scene: a_kitchen_01
  command: "Grab the rde cube and put it in the red bowl."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
  ordered: false
- id: a-basic-0010
  class: basic
  intent: red-cube-into-red-bowl
  scene: a_kitchen_01
  command: "Can you put the little red box into the red bowl on the right?"
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
  ordered: false
- id: a-basic-0011
  class: basic
  intent: red-cube-into-red-bowl
  scene: a_kitchen_01
  command: "Take the red cube and drop it in the red bowl, thanks!"
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
  ordered: false
- id: a-basic-0012
  class: basic
  intent: press-yellow-button
  scene: a_kitchen_01
  command: "Press the yellow button."
  expect: ok
  goal:
    - {pressed: {button: yellow_button, times: 1}}
  ordered: false
  note: "only one button in the scene, so 'the button' is unambiguous"
- id: a-basic-0013
  class: basic
  intent: press-yellow-button
  scene: a_kitchen_01
  command: "press yellow button"
  expect: ok
  goal:
    - {pressed: {button: yellow_button, times: 1}}
  ordered: false
  note: "only one button in the scene, so 'the button' is unambiguous"
- id: a-basic-0014
  class: basic
  intent: press-yellow-button
  scene: a_kitchen_01
  command: "Could you push the yellow knob for me?"
  expect: ok
  goal:
    - {pressed: {button: yellow_button, times: 1}}
  ordered: false
  note: "only one button in the scene, so 'the button' is unambiguous"
- id: a-basic-0015
  class: basic
  intent: press-yellow-button
  scene: a_kitchen_01
  command: "Hit the yellow button once."
  expect: ok
  goal:
    - {pressed: {button: yellow_button, times: 1}}
  ordered: false
  note: "only one button in the scene, so 'the button' is unambiguous"
- id: a-basic-0016
  class: basic
  intent: press-yellow-button
  scene: a_kitchen_01
  command: "Please press the button."
  expect: ok
  goal:
    - {pressed: {button: yellow_button, times: 1}}
  ordered: false
  note: "only one button in the scene, so 'the button' is unambiguous"
- id: a-basic-0017
  class: basic
  intent: press-yellow-button
  scene: a_kitchen_01
  command: "Give the yellow button a press."
  expect: ok
  goal:
    - {pressed: {button: yellow_button, times: 1}}
  ordered: false
  note: "only one button in the scene, so 'the button' is unambiguous"
- id: a-basic-0018
  class: basic
  intent: press-yellow-button
  scene: a_kitchen_01
  command: "Press the yelow button please"
  expect: ok
  goal:
    - {pressed: {button: yellow_button, times: 1}}
  ordered: false
  note: "only one button in the scene, so 'the button' is unambiguous"
- id: a-basic-0019
  class: basic
  intent: press-yellow-button
  scene: a_kitchen_01
  command: "Can you press down on the yellow switch?"
  expect: ok
  goal:
    - {pressed: {button: yellow_button, times: 1}}
  ordered: false
  note: "only one button in the scene, so 'the button' is unambiguous"
- id: a-basic-0020
  class: basic
  intent: press-yellow-button
  scene: a_kitchen_01
  command: "Tap the yellow button at the top."
  expect: ok
  goal:
    - {pressed: {button: yellow_button, times: 1}}
  ordered: false
  note: "only one button in the scene, so 'the button' is unambiguous"
- id: a-basic-0021
  class: basic
  intent: press-yellow-button
  scene: a_kitchen_01
  command: "PRESS THE YELLOW BUTTON"
  expect: ok
  goal:
    - {pressed: {button: yellow_button, times: 1}}
  ordered: false
  note: "only one button in the scene, so 'the button' is unambiguous"
- id: a-basic-0022
  class: basic
  intent: purple-cube-into-pink-bowl
  scene: a_workbench_02
  command: "Put the purple cube into the pink bowl."
  expect: ok
  goal:
    - {"on": {object: purple_cube, target: pink_bowl}}
  ordered: false
  note: "one bowl only; 'violet' is a synonym of purple"
- id: a-basic-0023
  class: basic
  intent: purple-cube-into-pink-bowl
  scene: a_workbench_02
  command: "purple block in the pink bowl pls"
  expect: ok
  goal:
    - {"on": {object: purple_cube, target: pink_bowl}}
  ordered: false
  note: "one bowl only; 'violet' is a synonym of purple"
- id: a-basic-0024
  class: basic
  intent: purple-cube-into-pink-bowl
  scene: a_workbench_02
  command: "Would you mind placing the purple cube in the pink dish?"
  expect: ok
  goal:
    - {"on": {object: purple_cube, target: pink_bowl}}
  ordered: false
  note: "one bowl only; 'violet' is a synonym of purple"
- id: a-basic-0025
  class: basic
  intent: purple-cube-into-pink-bowl
  scene: a_workbench_02
  command: "Move the purple box to the pink bowl."
  expect: ok
  goal:
    - {"on": {object: purple_cube, target: pink_bowl}}
  ordered: false
  note: "one bowl only; 'violet' is a synonym of purple"
- id: a-basic-0026
  class: basic
  intent: purple-cube-into-pink-bowl
  scene: a_workbench_02
  command: "Pick the purple cube up and drop it into the pink bowl."
  expect: ok
  goal:
    - {"on": {object: purple_cube, target: pink_bowl}}
  ordered: false
  note: "one bowl only; 'violet' is a synonym of purple"
- id: a-basic-0027
  class: basic
  intent: purple-cube-into-pink-bowl
  scene: a_workbench_02
  command: "Place the violet cube in the pink bowl."
  expect: ok
  goal:
    - {"on": {object: purple_cube, target: pink_bowl}}
  ordered: false
  note: "one bowl only; 'violet' is a synonym of purple"
- id: a-basic-0028
  class: basic
  intent: purple-cube-into-pink-bowl
  scene: a_workbench_02
  command: "I want the purple cube inside the pink bowl."
  expect: ok
  goal:
    - {"on": {object: purple_cube, target: pink_bowl}}
  ordered: false
  note: "one bowl only; 'violet' is a synonym of purple"
- id: a-basic-0029
  class: basic
  intent: purple-cube-into-pink-bowl
  scene: a_workbench_02
  command: "Can you put the purple cube in the bowl?"
  expect: ok
  goal:
    - {"on": {object: purple_cube, target: pink_bowl}}
  ordered: false
  note: "one bowl only; 'violet' is a synonym of purple"
- id: a-basic-0030
  class: basic
  intent: purple-cube-into-pink-bowl
  scene: a_workbench_02
  command: "Transfer the purple block into the pink bowl, please."
  expect: ok
  goal:
    - {"on": {object: purple_cube, target: pink_bowl}}
  ordered: false
  note: "one bowl only; 'violet' is a synonym of purple"
- id: a-basic-0031
  class: basic
  intent: purple-cube-into-pink-bowl
  scene: a_workbench_02
  command: "Put teh purple cube in the pink bowl"
  expect: ok
  goal:
    - {"on": {object: purple_cube, target: pink_bowl}}
  ordered: false
  note: "one bowl only; 'violet' is a synonym of purple"
- id: a-basic-0032
  class: basic
  intent: push-red-cube-left-5cm
  scene: a_kitchen_01
  command: "Push the red cube 5 cm to the left."
  expect: ok
  goal:
    - {pushed: {object: red_cube, direction: left, distance_m: 0.05}}
  ordered: false
- id: a-basic-0033
  class: basic
  intent: push-red-cube-left-5cm
  scene: a_kitchen_01
  command: "push red block left 5cm"
  expect: ok
  goal:
    - {pushed: {object: red_cube, direction: left, distance_m: 0.05}}
  ordered: false
- id: a-basic-0034
  class: basic
  intent: push-red-cube-left-5cm
  scene: a_kitchen_01
  command: "Could you nudge the red cube five centimetres to the left?"
  expect: ok
  goal:
    - {pushed: {object: red_cube, direction: left, distance_m: 0.05}}
  ordered: false
- id: a-basic-0035
  class: basic
  intent: push-red-cube-left-5cm
  scene: a_kitchen_01
  command: "Slide the red cube leftwards by 5 cm."
  expect: ok
  goal:
    - {pushed: {object: red_cube, direction: left, distance_m: 0.05}}
  ordered: false
- id: a-basic-0036
  class: basic
  intent: push-red-cube-left-5cm
  scene: a_kitchen_01
  command: "Shove the red block 50 mm to the left, please."
  expect: ok
  goal:
    - {pushed: {object: red_cube, direction: left, distance_m: 0.05}}
  ordered: false
- id: a-basic-0037
  class: basic
  intent: push-red-cube-left-5cm
  scene: a_kitchen_01
  command: "Push the red cube to the left by about five centimeters."
  expect: ok
  goal:
    - {pushed: {object: red_cube, direction: left, distance_m: 0.05}}
  ordered: false
- id: a-basic-0038
  class: basic
  intent: push-red-cube-left-5cm
  scene: a_kitchen_01
  command: "Move the red cube 0.05 m left by pushing it."
  expect: ok
  goal:
    - {pushed: {object: red_cube, direction: left, distance_m: 0.05}}
  ordered: false
- id: a-basic-0039
  class: basic
  intent: push-red-cube-left-5cm
  scene: a_kitchen_01
  command: "Please push the red box left, 5 centimetres."
  expect: ok
  goal:
    - {pushed: {object: red_cube, direction: left, distance_m: 0.05}}
  ordered: false
- id: a-basic-0040
  class: basic
  intent: push-red-cube-left-5cm
  scene: a_kitchen_01
  command: "Give the red cube a push to the left, 5 cm or so."
  expect: ok
  goal:
    - {pushed: {object: red_cube, direction: left, distance_m: 0.05}}
  ordered: false
- id: a-basic-0041
  class: basic
  intent: push-red-cube-left-5cm
  scene: a_kitchen_01
  command: "Pussh the red cube five cm left."
  expect: ok
  goal:
    - {pushed: {object: red_cube, direction: left, distance_m: 0.05}}
  ordered: false
- id: a-basic-0042
  class: basic
  intent: peg-into-top-left-hole
  scene: a_pegs_08
  command: "Put a peg in the top-left hole of the board."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0]]}}
  ordered: false
  note: "any loose peg will do; row 1 column 1 = [0, 0]"
- id: a-basic-0043
  class: basic
  intent: peg-into-top-left-hole
  scene: a_pegs_08
  command: "peg into top left hole"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0]]}}
  ordered: false
  note: "any loose peg will do; row 1 column 1 = [0, 0]"
- id: a-basic-0044
  class: basic
  intent: peg-into-top-left-hole
  scene: a_pegs_08
  command: "Could you insert one of the pegs into the upper left hole?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0]]}}
  ordered: false
  note: "any loose peg will do; row 1 column 1 = [0, 0]"
- id: a-basic-0045
  class: basic
  intent: peg-into-top-left-hole
  scene: a_pegs_08
  command: "Fill the hole in the top left corner of the pegboard with a peg."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0]]}}
  ordered: false
  note: "any loose peg will do; row 1 column 1 = [0, 0]"
- id: a-basic-0046
  class: basic
  intent: peg-into-top-left-hole
  scene: a_pegs_08
  command: "Take a blue peg and stick it in the top-left hole."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0]]}}
  ordered: false
  note: "any loose peg will do; row 1 column 1 = [0, 0]"
- id: a-basic-0047
  class: basic
  intent: peg-into-top-left-hole
  scene: a_pegs_08
  command: "Place a peg into the hole at row 1, column 1."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0]]}}
  ordered: false
  note: "any loose peg will do; row 1 column 1 = [0, 0]"
- id: a-basic-0048
  class: basic
  intent: peg-into-top-left-hole
  scene: a_pegs_08
  command: "Please put one peg in the first hole of the first row."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0]]}}
  ordered: false
  note: "any loose peg will do; row 1 column 1 = [0, 0]"
- id: a-basic-0049
  class: basic
  intent: peg-into-top-left-hole
  scene: a_pegs_08
  command: "Plug the top left hole with a peg."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0]]}}
  ordered: false
  note: "any loose peg will do; row 1 column 1 = [0, 0]"
- id: a-basic-0050
  class: basic
  intent: peg-into-top-left-hole
  scene: a_pegs_08
  command: "Put a peg in the upper-left hole, thanks."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0]]}}
  ordered: false
  note: "any loose peg will do; row 1 column 1 = [0, 0]"
- id: a-basic-0051
  class: basic
  intent: peg-into-top-left-hole
  scene: a_pegs_08
  command: "Insert a peg in the board's top left hole"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0]]}}
  ordered: false
  note: "any loose peg will do; row 1 column 1 = [0, 0]"
- id: a-basic-0052
  class: basic
  intent: green-cube-into-tray-ambiguous
  scene: a_kitchen_01
  command: "Put the green cube in the tray."
  expect: clarify
  note: "two green cubes of the same size, nothing in the command picks one"
- id: a-basic-0053
  class: basic
  intent: green-cube-into-tray-ambiguous
  scene: a_kitchen_01
  command: "green cube into the tray"
  expect: clarify
  note: "two green cubes of the same size, nothing in the command picks one"
- id: a-basic-0054
  class: basic
  intent: green-cube-into-tray-ambiguous
  scene: a_kitchen_01
  command: "Could you put the green block in the bin?"
  expect: clarify
  note: "two green cubes of the same size, nothing in the command picks one"
- id: a-basic-0055
  class: basic
  intent: green-cube-into-tray-ambiguous
  scene: a_kitchen_01
  command: "Please move the green cube to the tray."
  expect: clarify
  note: "two green cubes of the same size, nothing in the command picks one"
- id: a-basic-0056
  class: basic
  intent: green-cube-into-tray-ambiguous
  scene: a_kitchen_01
  command: "Place the green box into the container."
  expect: clarify
  note: "two green cubes of the same size, nothing in the command picks one"
- id: a-basic-0057
  class: basic
  intent: green-cube-into-tray-ambiguous
  scene: a_kitchen_01
  command: "Pick up the green cube and drop it in the tray."
  expect: clarify
  note: "two green cubes of the same size, nothing in the command picks one"
- id: a-basic-0058
  class: basic
  intent: green-cube-into-tray-ambiguous
  scene: a_kitchen_01
  command: "I need the green cube in the brown tray."
  expect: clarify
  note: "two green cubes of the same size, nothing in the command picks one"
- id: a-basic-0059
  class: basic
  intent: green-cube-into-tray-ambiguous
  scene: a_kitchen_01
  command: "Put the green cube in the tray please"
  expect: clarify
  note: "two green cubes of the same size, nothing in the command picks one"
- id: a-basic-0060
  class: basic
  intent: green-cube-into-tray-ambiguous
  scene: a_kitchen_01
  command: "Grab the green block and put it into the tray."
  expect: clarify
  note: "two green cubes of the same size, nothing in the command picks one"
- id: a-basic-0061
  class: basic
  intent: green-cube-into-tray-ambiguous
  scene: a_kitchen_01
  command: "Can you place the green cube in the tray?"
  expect: clarify
  note: "two green cubes of the same size, nothing in the command picks one"
- id: a-basic-0062
  class: basic
  intent: green-cube-into-tray-ambiguous
  scene: a_kitchen_01
  command: "Drop the gren cube in the tray."
  expect: clarify
  note: "two green cubes of the same size, nothing in the command picks one"
- id: a-basic-0063
  class: basic
  intent: green-cube-into-tray-ambiguous
  scene: a_kitchen_01
  command: "The green cube goes in the tray."
  expect: clarify
  note: "two green cubes of the same size, nothing in the command picks one"
- id: a-basic-0064
  class: basic
  intent: green-cube-into-tray-ambiguous
  scene: a_kitchen_01
  command: "Move the green one into the tray."
  expect: clarify
  note: "two green cubes of the same size, nothing in the command picks one"
