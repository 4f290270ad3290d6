# Author b, class conditionals, split dev: 87 entries.
- id: b-cond-0001
  class: conditionals
  intent: blue-left-of-red-press-blue
  scene: b_desk_buttons
  command: "If the blue button is left of the red one, press it; otherwise press the red one."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
  note: "blue button y=0.20, red y=0.05: blue is left in the image"
- id: b-cond-0002
  class: conditionals
  intent: blue-left-of-red-press-blue
  scene: b_desk_buttons
  command: "if blue button is to the left of the red button press blue, else press red"
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
  note: "blue button y=0.20, red y=0.05: blue is left in the image"
- id: b-cond-0003
  class: conditionals
  intent: blue-left-of-red-press-blue
  scene: b_desk_buttons
  command: "Check whether the blue knob sits left of the red knob. If so, push it once, if not, push the red one."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
  note: "blue button y=0.20, red y=0.05: blue is left in the image"
- id: b-cond-0004
  class: conditionals
  intent: blue-left-of-red-press-blue
  scene: b_desk_buttons
  command: "Press the blue button if it's on the left of the red button, otherwise the red button."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
  note: "blue button y=0.20, red y=0.05: blue is left in the image"
- id: b-cond-0005
  class: conditionals
  intent: blue-left-of-red-press-blue
  scene: b_desk_buttons
  command: "When the blue button is further left than the red one, press the blue one. Otherwise press red."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
  note: "blue button y=0.20, red y=0.05: blue is left in the image"
- id: b-cond-0006
  class: conditionals
  intent: blue-left-of-red-press-blue
  scene: b_desk_buttons
  command: "Is the blue button left of the red one? Then press it. If not, press the red one instead."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
  note: "blue button y=0.20, red y=0.05: blue is left in the image"
- id: b-cond-0007
  class: conditionals
  intent: blue-left-of-red-press-blue
  scene: b_desk_buttons
  command: "Should the blue button be left of the red button, press it; failing that, press the red button."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
  note: "blue button y=0.20, red y=0.05: blue is left in the image"
- id: b-cond-0008
  class: conditionals
  intent: blue-left-of-red-press-blue
  scene: b_desk_buttons
  command: "blue buton left of red? press blue. not? press red"
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
  note: "blue button y=0.20, red y=0.05: blue is left in the image"
- id: b-cond-0009
  class: conditionals
  intent: blue-left-of-red-press-blue
  scene: b_desk_buttons
  command: "Press the red button unless the blue button is to its left, in which case press the blue one."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
  note: "blue button y=0.20, red y=0.05: blue is left in the image"
- id: b-cond-0010
  class: conditionals
  intent: blue-left-of-red-press-blue
  scene: b_desk_buttons
  command: "If the blue btn lies to the left of the red btn, hit the blue one, else hit the red."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
  note: "blue button y=0.20, red y=0.05: blue is left in the image"
- id: b-cond-0011
  class: conditionals
  intent: blue-left-of-red-press-blue
  scene: b_desk_buttons
  command: "Could you press the blue button, but only if it's left of the red one? Otherwise please press the red one."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
  note: "blue button y=0.20, red y=0.05: blue is left in the image"
- id: b-cond-0012
  class: conditionals
  intent: green-cube-exists-into-bowl
  scene: b_desk_buttons
  command: "If there is a green cube, put it in the bowl; otherwise press the green button."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: bowl}}
  ordered: false
  note: "the green cube exists, so the green button stays unpressed"
- id: b-cond-0013
  class: conditionals
  intent: green-cube-exists-into-bowl
  scene: b_desk_buttons
  command: "if you see a green block, drop it into the white bowl, else press the green button"
  expect: ok
  goal:
    - {'on': {object: green_cube, target: bowl}}
  ordered: false
  note: "the green cube exists, so the green button stays unpressed"
- id: b-cond-0014
  class: conditionals
  intent: green-cube-exists-into-bowl
  scene: b_desk_buttons
  command: "Is there a green cube on the table? If yes, place it in the bowl. If no, just press the green button."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: bowl}}
  ordered: false
  note: "the green cube exists, so the green button stays unpressed"
- id: b-cond-0015
  class: conditionals
  intent: green-cube-exists-into-bowl
  scene: b_desk_buttons
  command: "Put the green cube in the bowl if there is one, otherwise push the green knob."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: bowl}}
  ordered: false
  note: "the green cube exists, so the green button stays unpressed"
- id: b-cond-0016
  class: conditionals
  intent: green-cube-exists-into-bowl
  scene: b_desk_buttons
  command: "In case there's a green cube around, put it into the white dish; if there isn't, press the green button."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: bowl}}
  ordered: false
  note: "the green cube exists, so the green button stays unpressed"
- id: b-cond-0017
  class: conditionals
  intent: green-cube-exists-into-bowl
  scene: b_desk_buttons
  command: "Should you find a green cube, move it to the bowl. Otherwise press the button that is green."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: bowl}}
  ordered: false
  note: "the green cube exists, so the green button stays unpressed"
- id: b-cond-0018
  class: conditionals
  intent: green-cube-exists-into-bowl
  scene: b_desk_buttons
  command: "If a green cube exists, it goes in the bowl; if not, press the green button."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: bowl}}
  ordered: false
  note: "the green cube exists, so the green button stays unpressed"
- id: b-cond-0019
  class: conditionals
  intent: green-cube-exists-into-bowl
  scene: b_desk_buttons
  command: "theres a green cube? bowl it. no? then hit the green button"
  expect: ok
  goal:
    - {'on': {object: green_cube, target: bowl}}
  ordered: false
  note: "the green cube exists, so the green button stays unpressed"
- id: b-cond-0020
  class: conditionals
  intent: green-cube-exists-into-bowl
  scene: b_desk_buttons
  command: "Green cube present? Into the bowl with it. No green cube? Press the green button."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: bowl}}
  ordered: false
  note: "the green cube exists, so the green button stays unpressed"
- id: b-cond-0021
  class: conditionals
  intent: green-cube-exists-into-bowl
  scene: b_desk_buttons
  command: "Could you check for a green block: if there is one, place it in the bowl, otherwise press the green button, please."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: bowl}}
  ordered: false
  note: "the green cube exists, so the green button stays unpressed"
- id: b-cond-0022
  class: conditionals
  intent: green-cube-exists-into-bowl
  scene: b_desk_buttons
  command: "When there's a green cube on the desk, put it in the white bowl; else press the grene button."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: bowl}}
  ordered: false
  note: "the green cube exists, so the green button stays unpressed"
- id: b-cond-0023
  class: conditionals
  intent: more-than-two-cubes-press-once
  scene: b_kitchen
  command: "If there are more than two cubes on the table, press the orange button twice, otherwise press it once."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "exactly two cubes (green, yellow); the blue cylinder is not a cube"
- id: b-cond-0024
  class: conditionals
  intent: more-than-two-cubes-press-once
  scene: b_kitchen
  command: "if more than 2 cubes are on the counter press the orange button two times else one time"
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "exactly two cubes (green, yellow); the blue cylinder is not a cube"
- id: b-cond-0025
  class: conditionals
  intent: more-than-two-cubes-press-once
  scene: b_kitchen
  command: "Count the cubes. More than two? Press the orange button twice. Otherwise press it once."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "exactly two cubes (green, yellow); the blue cylinder is not a cube"
- id: b-cond-0026
  class: conditionals
  intent: more-than-two-cubes-press-once
  scene: b_kitchen
  command: "Press the orange button twice if there are three or more cubes, and just once if not."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "exactly two cubes (green, yellow); the blue cylinder is not a cube"
- id: b-cond-0027
  class: conditionals
  intent: more-than-two-cubes-press-once
  scene: b_kitchen
  command: "Should there be over two blocks on the table, press the orange knob 2 times; if not, press it a single time."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "exactly two cubes (green, yellow); the blue cylinder is not a cube"
- id: b-cond-0028
  class: conditionals
  intent: more-than-two-cubes-press-once
  scene: b_kitchen
  command: "If the table has more than two cubes press orange button twice otherwise once"
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "exactly two cubes (green, yellow); the blue cylinder is not a cube"
- id: b-cond-0029
  class: conditionals
  intent: more-than-two-cubes-press-once
  scene: b_kitchen
  command: "Press the orange button once, unless there are more than two cubes, in which case press it twice."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "exactly two cubes (green, yellow); the blue cylinder is not a cube"
- id: b-cond-0030
  class: conditionals
  intent: more-than-two-cubes-press-once
  scene: b_kitchen
  command: "How many cubes are there? If it's more than two, hit the orange button twice; otherwise hit it once."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "exactly two cubes (green, yellow); the blue cylinder is not a cube"
- id: b-cond-0031
  class: conditionals
  intent: more-than-two-cubes-press-once
  scene: b_kitchen
  command: "If you can see more than two cubes, press the orange button two times, else press it one time, please."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "exactly two cubes (green, yellow); the blue cylinder is not a cube"
- id: b-cond-0032
  class: conditionals
  intent: more-than-two-cubes-press-once
  scene: b_kitchen
  command: "Are there more than two blocks? Then double-press the orange button. If there aren't, just a single press."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "exactly two cubes (green, yellow); the blue cylinder is not a cube"
- id: b-cond-0033
  class: conditionals
  intent: more-than-two-cubes-press-once
  scene: b_kitchen
  command: "orange button: twice when theer are more than two cubes around, once when there aren't"
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "exactly two cubes (green, yellow); the blue cylinder is not a cube"
- id: b-cond-0034
  class: conditionals
  intent: green-bigger-than-small-red-stack
  scene: b_desk_buttons
  command: "If the green cube is bigger than the small red cube, put the small red cube on top of the green one; otherwise put the green one on the small red one."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: green_cube}}
  ordered: false
  note: "green 3.5 cm, small red 3 cm"
- id: b-cond-0035
  class: conditionals
  intent: green-bigger-than-small-red-stack
  scene: b_desk_buttons
  command: "if the green block is larger than the little red block stack the little red one on the green one, else the other way round"
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: green_cube}}
  ordered: false
  note: "green 3.5 cm, small red 3 cm"
- id: b-cond-0036
  class: conditionals
  intent: green-bigger-than-small-red-stack
  scene: b_desk_buttons
  command: "Compare the green cube with the small red cube: if the green is bigger, the small red one goes on top of it, otherwise the green one goes on top of the small red one."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: green_cube}}
  ordered: false
  note: "green 3.5 cm, small red 3 cm"
- id: b-cond-0037
  class: conditionals
  intent: green-bigger-than-small-red-stack
  scene: b_desk_buttons
  command: "Stack the small red cube onto the green cube if the green cube is the bigger of the two; if not, stack the green cube onto the small red one."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: green_cube}}
  ordered: false
  note: "green 3.5 cm, small red 3 cm"
- id: b-cond-0038
  class: conditionals
  intent: green-bigger-than-small-red-stack
  scene: b_desk_buttons
  command: "Is the green cube larger than the smaller red cube? If so, place the small red cube on it. Otherwise put the green cube on the small red cube."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: green_cube}}
  ordered: false
  note: "green 3.5 cm, small red 3 cm"
- id: b-cond-0039
  class: conditionals
  intent: green-bigger-than-small-red-stack
  scene: b_desk_buttons
  command: "If green cube > small red cube in size, put small red on green, else green on small red."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: green_cube}}
  ordered: false
  note: "green 3.5 cm, small red 3 cm"
- id: b-cond-0040
  class: conditionals
  intent: green-bigger-than-small-red-stack
  scene: b_desk_buttons
  command: "Put the little red cube on the green cube, but only if the green one is bigger; otherwise put the green cube on the little red one."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: green_cube}}
  ordered: false
  note: "green 3.5 cm, small red 3 cm"
- id: b-cond-0041
  class: conditionals
  intent: green-bigger-than-small-red-stack
  scene: b_desk_buttons
  command: "When the green block is the bigger one, set the tiny red block on top of it; otherwise set the green block on the tiny red one."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: green_cube}}
  ordered: false
  note: "green 3.5 cm, small red 3 cm"
- id: b-cond-0042
  class: conditionals
  intent: green-bigger-than-small-red-stack
  scene: b_desk_buttons
  command: "Small red cube on the green one if the green one is biger; the reverse if not."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: green_cube}}
  ordered: false
  note: "green 3.5 cm, small red 3 cm"
- id: b-cond-0043
  class: conditionals
  intent: green-bigger-than-small-red-stack
  scene: b_desk_buttons
  command: "Whichever of the green cube and the small red cube is smaller, put it on top of the other one."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: green_cube}}
  ordered: false
  note: "green 3.5 cm, small red 3 cm"
- id: b-cond-0044
  class: conditionals
  intent: green-bigger-than-small-red-stack
  scene: b_desk_buttons
  command: "if the green cube's bigger than the small red one, put the small red one on it, else put it on the small red one"
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: green_cube}}
  ordered: false
  note: "green 3.5 cm, small red 3 cm"
- id: b-cond-0045
  class: conditionals
  intent: square-centre-empty-fill
  scene: b_peg_two_boards
  command: "If the centre hole of the square board is empty, put a peg in it; otherwise fill its top-left corner."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 1]]}}
  ordered: false
  note: "square board centre [1, 1] is empty (only [0, 0] filled)"
- id: b-cond-0046
  class: conditionals
  intent: square-centre-empty-fill
  scene: b_peg_two_boards
  command: "if the middle hole of the square pegboard has no peg, fill it, else fill the top left corner"
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 1]]}}
  ordered: false
  note: "square board centre [1, 1] is empty (only [0, 0] filled)"
- id: b-cond-0047
  class: conditionals
  intent: square-centre-empty-fill
  scene: b_peg_two_boards
  command: "Check the centre of the 3x3 board: if it's empty, put a peg there. If not, put one in the top-left hole."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 1]]}}
  ordered: false
  note: "square board centre [1, 1] is empty (only [0, 0] filled)"
- id: b-cond-0048
  class: conditionals
  intent: square-centre-empty-fill
  scene: b_peg_two_boards
  command: "Put a peg in the center hole of the square board if that hole is free; otherwise use the top-left corner."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 1]]}}
  ordered: false
  note: "square board centre [1, 1] is empty (only [0, 0] filled)"
- id: b-cond-0049
  class: conditionals
  intent: square-centre-empty-fill
  scene: b_peg_two_boards
  command: "Is the middle of the square grid empty? Then peg it. Otherwise fill the upper left corner."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 1]]}}
  ordered: false
  note: "square board centre [1, 1] is empty (only [0, 0] filled)"
- id: b-cond-0050
  class: conditionals
  intent: square-centre-empty-fill
  scene: b_peg_two_boards
  command: "If the square board's center hole is still open, insert a peg into it, otherwise into the top-left one."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 1]]}}
  ordered: false
  note: "square board centre [1, 1] is empty (only [0, 0] filled)"
- id: b-cond-0051
  class: conditionals
  intent: square-centre-empty-fill
  scene: b_peg_two_boards
  command: "Should the centre hole on the square board be empty, fill it with a peg. If it isn't, fill the top left corner instead."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 1]]}}
  ordered: false
  note: "square board centre [1, 1] is empty (only [0, 0] filled)"
- id: b-cond-0052
  class: conditionals
  intent: square-centre-empty-fill
  scene: b_peg_two_boards
  command: "squre board: empty centre -> peg it; otherwise peg the top-left corner"
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 1]]}}
  ordered: false
  note: "square board centre [1, 1] is empty (only [0, 0] filled)"
- id: b-cond-0053
  class: conditionals
  intent: square-centre-empty-fill
  scene: b_peg_two_boards
  command: "Only if the middle hole of the three-by-three board is empty, stick a peg in it; otherwise put a peg in its top-left hole."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 1]]}}
  ordered: false
  note: "square board centre [1, 1] is empty (only [0, 0] filled)"
- id: b-cond-0054
  class: conditionals
  intent: square-centre-empty-fill
  scene: b_peg_two_boards
  command: "When the square board has an empty centre, fill that; else fill its top-left corner hole."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 1]]}}
  ordered: false
  note: "square board centre [1, 1] is empty (only [0, 0] filled)"
- id: b-cond-0055
  class: conditionals
  intent: square-centre-empty-fill
  scene: b_peg_two_boards
  command: "Could you put a peg in the centre of the square board if nothing's there, or else in its top-left corner?"
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 1]]}}
  ordered: false
  note: "square board centre [1, 1] is empty (only [0, 0] filled)"
- id: b-cond-0056
  class: conditionals
  intent: centre-filled-fill-neighbours
  scene: b_peg_grid5x5
  command: "If the centre hole already has a peg, fill the four holes around it; otherwise just fill the centre."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "centre [2, 2] is filled; 'four holes around' = the 4-neighbourhood"
- id: b-cond-0057
  class: conditionals
  intent: centre-filled-fill-neighbours
  scene: b_peg_grid5x5
  command: "if the middle hole is filled, put pegs in its four neighbours, else fill the middle hole"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "centre [2, 2] is filled; 'four holes around' = the 4-neighbourhood"
- id: b-cond-0058
  class: conditionals
  intent: centre-filled-fill-neighbours
  scene: b_peg_grid5x5
  command: "Is there a peg in the centre of the board? If yes, fill the holes directly above, below, left and right of it. If no, fill the centre."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "centre [2, 2] is filled; 'four holes around' = the 4-neighbourhood"
- id: b-cond-0059
  class: conditionals
  intent: centre-filled-fill-neighbours
  scene: b_peg_grid5x5
  command: "Fill the four neighbours of the centre hole if the centre is already taken; otherwise fill the centre itself."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "centre [2, 2] is filled; 'four holes around' = the 4-neighbourhood"
- id: b-cond-0060
  class: conditionals
  intent: centre-filled-fill-neighbours
  scene: b_peg_grid5x5
  command: "Should the center hole be occupied, fill the four holes next to it. Otherwise fill the center."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "centre [2, 2] is filled; 'four holes around' = the 4-neighbourhood"
- id: b-cond-0061
  class: conditionals
  intent: centre-filled-fill-neighbours
  scene: b_peg_grid5x5
  command: "When the middle of the 5x5 board has a peg, surround it with pegs in the four adjacent holes; when it doesn't, put a peg in the middle."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "centre [2, 2] is filled; 'four holes around' = the 4-neighbourhood"
- id: b-cond-0062
  class: conditionals
  intent: centre-filled-fill-neighbours
  scene: b_peg_grid5x5
  command: "if centre taken -> fill the 4 holes around the centre; if not -> fill the centre"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "centre [2, 2] is filled; 'four holes around' = the 4-neighbourhood"
- id: b-cond-0063
  class: conditionals
  intent: centre-filled-fill-neighbours
  scene: b_peg_grid5x5
  command: "If the center hole is full, fill the holes above, below, to the left and to the right of it, otherwise fill the center hole."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "centre [2, 2] is filled; 'four holes around' = the 4-neighbourhood"
- id: b-cond-0064
  class: conditionals
  intent: centre-filled-fill-neighbours
  scene: b_peg_grid5x5
  command: "In case the central hole already holds a peg, put pegs in the four holes touching it (not the diagonals); if it's empty, fill it."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "centre [2, 2] is filled; 'four holes around' = the 4-neighbourhood"
- id: b-cond-0065
  class: conditionals
  intent: centre-filled-fill-neighbours
  scene: b_peg_grid5x5
  command: "Fill the centre hole, unless it already has a peg, in which case fill the four holes next to it instead."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "centre [2, 2] is filled; 'four holes around' = the 4-neighbourhood"
- id: b-cond-0066
  class: conditionals
  intent: centre-filled-fill-neighbours
  scene: b_peg_grid5x5
  command: "If the centre hole is alredy pegged, fill the four holes adjacent to it; otherwise fill the centre."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "centre [2, 2] is filled; 'four holes around' = the 4-neighbourhood"
- id: b-cond-0067
  class: conditionals
  intent: left-bowl-yellow-cube-in
  scene: b_kitchen
  command: "If the bowl on the left is yellow, put the yellow cube in it; otherwise put the yellow cube in the pink bowl."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: yellow_bowl}}
  ordered: false
  note: "yellow bowl y=0.22 (left), pink bowl y=-0.22"
- id: b-cond-0068
  class: conditionals
  intent: left-bowl-yellow-cube-in
  scene: b_kitchen
  command: "if the left bowl is yellow drop the yellow block in it, else into the pink one"
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: yellow_bowl}}
  ordered: false
  note: "yellow bowl y=0.22 (left), pink bowl y=-0.22"
- id: b-cond-0069
  class: conditionals
  intent: left-bowl-yellow-cube-in
  scene: b_kitchen
  command: "Look at the bowl on the left. If it's yellow, the yellow cube goes in there; if not, it goes in the pink bowl."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: yellow_bowl}}
  ordered: false
  note: "yellow bowl y=0.22 (left), pink bowl y=-0.22"
- id: b-cond-0070
  class: conditionals
  intent: left-bowl-yellow-cube-in
  scene: b_kitchen
  command: "Put the yellow cube into the left bowl if that bowl is yellow, otherwise into the pink bowl."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: yellow_bowl}}
  ordered: false
  note: "yellow bowl y=0.22 (left), pink bowl y=-0.22"
- id: b-cond-0071
  class: conditionals
  intent: left-bowl-yellow-cube-in
  scene: b_kitchen
  command: "Is the left-hand dish yellow? If so, place the yellow cube in it. Otherwise place it in the pink dish."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: yellow_bowl}}
  ordered: false
  note: "yellow bowl y=0.22 (left), pink bowl y=-0.22"
- id: b-cond-0072
  class: conditionals
  intent: left-bowl-yellow-cube-in
  scene: b_kitchen
  command: "When the bowl on the left side is yellow, move the yellow cube into it; else move it to the pink bowl."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: yellow_bowl}}
  ordered: false
  note: "yellow bowl y=0.22 (left), pink bowl y=-0.22"
- id: b-cond-0073
  class: conditionals
  intent: left-bowl-yellow-cube-in
  scene: b_kitchen
  command: "If the leftmost bowl is the yellow one, put the yellow cube inside; if it's not, use the pink bowl."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: yellow_bowl}}
  ordered: false
  note: "yellow bowl y=0.22 (left), pink bowl y=-0.22"
- id: b-cond-0074
  class: conditionals
  intent: left-bowl-yellow-cube-in
  scene: b_kitchen
  command: "yellow cube -> left bowl (if that bowl is yellow) / pink bowl (if not)"
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: yellow_bowl}}
  ordered: false
  note: "yellow bowl y=0.22 (left), pink bowl y=-0.22"
- id: b-cond-0075
  class: conditionals
  intent: left-bowl-yellow-cube-in
  scene: b_kitchen
  command: "Should the bowl on the left be yellow, put the yellow cube in it, or else in the pink one."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: yellow_bowl}}
  ordered: false
  note: "yellow bowl y=0.22 (left), pink bowl y=-0.22"
- id: b-cond-0076
  class: conditionals
  intent: left-bowl-yellow-cube-in
  scene: b_kitchen
  command: "Does teh left bowl look yellow? Then the yellow cube belongs in it; otherwise it belongs in the pink one."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: yellow_bowl}}
  ordered: false
  note: "yellow bowl y=0.22 (left), pink bowl y=-0.22"
- id: b-cond-0077
  class: conditionals
  intent: left-bowl-yellow-cube-in
  scene: b_kitchen
  command: "Could you check if the left bowl is yellow? If it is, put the yellow cube in it, please; if it isn't, put it in the pink bowl."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: yellow_bowl}}
  ordered: false
  note: "yellow bowl y=0.22 (left), pink bowl y=-0.22"
- id: b-cond-0078
  class: conditionals
  intent: red-cube-left-of-green-button-ambiguous
  scene: b_desk_buttons
  command: "If the red cube is to the left of the green button, put it on the plate."
  expect: clarify
  ordered: false
  note: "two red cubes, both left of the green button (y=-0.10): which one is meant?"
- id: b-cond-0079
  class: conditionals
  intent: red-cube-left-of-green-button-ambiguous
  scene: b_desk_buttons
  command: "if the red block is left of the green button place it on the blue plate"
  expect: clarify
  ordered: false
  note: "two red cubes, both left of the green button (y=-0.10): which one is meant?"
- id: b-cond-0080
  class: conditionals
  intent: red-cube-left-of-green-button-ambiguous
  scene: b_desk_buttons
  command: "Is the red cube on the left of the green knob? If so, move it onto the plate."
  expect: clarify
  ordered: false
  note: "two red cubes, both left of the green button (y=-0.10): which one is meant?"
- id: b-cond-0081
  class: conditionals
  intent: red-cube-left-of-green-button-ambiguous
  scene: b_desk_buttons
  command: "Put the red cube on the blue plate if it's left of the green button."
  expect: clarify
  ordered: false
  note: "two red cubes, both left of the green button (y=-0.10): which one is meant?"
- id: b-cond-0082
  class: conditionals
  intent: red-cube-left-of-green-button-ambiguous
  scene: b_desk_buttons
  command: "Assuming the red cube lies on the green button's left, set it on the disc."
  expect: clarify
  ordered: false
  note: "two red cubes, both left of the green button (y=-0.10): which one is meant?"
- id: b-cond-0083
  class: conditionals
  intent: red-cube-left-of-green-button-ambiguous
  scene: b_desk_buttons
  command: "If the red cube is further left than the green button, put it onto the plate please."
  expect: clarify
  ordered: false
  note: "two red cubes, both left of the green button (y=-0.10): which one is meant?"
- id: b-cond-0084
  class: conditionals
  intent: red-cube-left-of-green-button-ambiguous
  scene: b_desk_buttons
  command: "Should the red cube be left of the green knob, place it on the blue plate."
  expect: clarify
  ordered: false
  note: "two red cubes, both left of the green button (y=-0.10): which one is meant?"
- id: b-cond-0085
  class: conditionals
  intent: red-cube-left-of-green-button-ambiguous
  scene: b_desk_buttons
  command: "if red cube left of green button -> red cube on plate"
  expect: clarify
  ordered: false
  note: "two red cubes, both left of the green button (y=-0.10): which one is meant?"
- id: b-cond-0086
  class: conditionals
  intent: red-cube-left-of-green-button-ambiguous
  scene: b_desk_buttons
  command: "red cube on the plate, provided it sits left of the grean button"
  expect: clarify
  ordered: false
  note: "two red cubes, both left of the green button (y=-0.10): which one is meant?"
- id: b-cond-0087
  class: conditionals
  intent: red-cube-left-of-green-button-ambiguous
  scene: b_desk_buttons
  command: "Could you put the red cube on the plate, but only if it is left of the green button?"
  expect: clarify
  ordered: false
  note: "two red cubes, both left of the green button (y=-0.10): which one is meant?"
