# Corpus author a, class quantified, split dev: hand-written commands, see ../README.md.

- id: a-quant-0001
  class: quantified
  intent: both-green-into-tray
  scene: a_kitchen_01
  command: "Put both green cubes in the tray, please."
  expect: ok
  goal:
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
  ordered: false
- id: a-quant-0002
  class: quantified
  intent: both-green-into-tray
  scene: a_kitchen_01
  command: "both green blocks into the tray"
  expect: ok
  goal:
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
  ordered: false
- id: a-quant-0003
  class: quantified
  intent: both-green-into-tray
  scene: a_kitchen_01
  command: "Could you move the two green cubes into the bin?"
  expect: ok
  goal:
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
  ordered: false
- id: a-quant-0004
  class: quantified
  intent: both-green-into-tray
  scene: a_kitchen_01
  command: "Place each of the green cubes in the brown tray."
  expect: ok
  goal:
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
  ordered: false
- id: a-quant-0005
  class: quantified
  intent: both-green-into-tray
  scene: a_kitchen_01
  command: "All the green cubes go in the tray."
  expect: ok
  goal:
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
  ordered: false
- id: a-quant-0006
  class: quantified
  intent: both-green-into-tray
  scene: a_kitchen_01
  command: "Put the 2 green cubes into the container."
  expect: ok
  goal:
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
  ordered: false
- id: a-quant-0007
  class: quantified
  intent: both-green-into-tray
  scene: a_kitchen_01
  command: "Take every green block and drop it in the tray."
  expect: ok
  goal:
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
  ordered: false
- id: a-quant-0008
  class: quantified
  intent: both-green-into-tray
  scene: a_kitchen_01
  command: "I want both of the green cubes in the tray."
  expect: ok
  goal:
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
  ordered: false
- id: a-quant-0009
  class: quantified
  intent: both-green-into-tray
  scene: a_kitchen_01
  command: "Please put the green cubes in the tray"
  expect: ok
  goal:
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
  ordered: false
- id: a-quant-0010
  class: quantified
  intent: both-green-into-tray
  scene: a_kitchen_01
  command: "Move both greeen cubes to the tray."
  expect: ok
  goal:
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
  ordered: false
- id: a-quant-0011
  class: quantified
  intent: cubes-into-matching-bowls
  scene: a_colours_03
  command: "Put every block into the bowl of its colour."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
    - {"on": {object: green_cube, target: green_bowl}}
    - {"on": {object: blue_cube, target: blue_bowl}}
  ordered: false
  note: "the yellow cylinder is not a cube and has no bowl: it stays"
- id: a-quant-0012
  class: quantified
  intent: cubes-into-matching-bowls
  scene: a_colours_03
  command: "each cube in the bowl with the same color"
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
    - {"on": {object: green_cube, target: green_bowl}}
    - {"on": {object: blue_cube, target: blue_bowl}}
  ordered: false
  note: "the yellow cylinder is not a cube and has no bowl: it stays"
- id: a-quant-0013
  class: quantified
  intent: cubes-into-matching-bowls
  scene: a_colours_03
  command: "Could you sort the cubes into the bowls by colour?"
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
    - {"on": {object: green_cube, target: green_bowl}}
    - {"on": {object: blue_cube, target: blue_bowl}}
  ordered: false
  note: "the yellow cylinder is not a cube and has no bowl: it stays"
- id: a-quant-0014
  class: quantified
  intent: cubes-into-matching-bowls
  scene: a_colours_03
  command: "Match each cube to its bowl: same colour goes together."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
    - {"on": {object: green_cube, target: green_bowl}}
    - {"on": {object: blue_cube, target: blue_bowl}}
  ordered: false
  note: "the yellow cylinder is not a cube and has no bowl: it stays"
- id: a-quant-0015
  class: quantified
  intent: cubes-into-matching-bowls
  scene: a_colours_03
  command: "Put the red cube in the red bowl, the green one in the green bowl and the blue one in the blue bowl."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
    - {"on": {object: green_cube, target: green_bowl}}
    - {"on": {object: blue_cube, target: blue_bowl}}
  ordered: false
  note: "the yellow cylinder is not a cube and has no bowl: it stays"
- id: a-quant-0016
  class: quantified
  intent: cubes-into-matching-bowls
  scene: a_colours_03
  command: "Drop each block into the matching coloured bowl, please."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
    - {"on": {object: green_cube, target: green_bowl}}
    - {"on": {object: blue_cube, target: blue_bowl}}
  ordered: false
  note: "the yellow cylinder is not a cube and has no bowl: it stays"
- id: a-quant-0017
  class: quantified
  intent: cubes-into-matching-bowls
  scene: a_colours_03
  command: "Sort the cubes by colour into the bowls."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
    - {"on": {object: green_cube, target: green_bowl}}
    - {"on": {object: blue_cube, target: blue_bowl}}
  ordered: false
  note: "the yellow cylinder is not a cube and has no bowl: it stays"
- id: a-quant-0018
  class: quantified
  intent: cubes-into-matching-bowls
  scene: a_colours_03
  command: "Every cube goes into the dish of the same colour."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
    - {"on": {object: green_cube, target: green_bowl}}
    - {"on": {object: blue_cube, target: blue_bowl}}
  ordered: false
  note: "the yellow cylinder is not a cube and has no bowl: it stays"
- id: a-quant-0019
  class: quantified
  intent: cubes-into-matching-bowls
  scene: a_colours_03
  command: "Please place all three cubes into their matching bowls."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
    - {"on": {object: green_cube, target: green_bowl}}
    - {"on": {object: blue_cube, target: blue_bowl}}
  ordered: false
  note: "the yellow cylinder is not a cube and has no bowl: it stays"
- id: a-quant-0020
  class: quantified
  intent: cubes-into-matching-bowls
  scene: a_colours_03
  command: "Put each cube in the bowl that matches it's colour."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
    - {"on": {object: green_cube, target: green_bowl}}
    - {"on": {object: blue_cube, target: blue_bowl}}
  ordered: false
  note: "the yellow cylinder is not a cube and has no bowl: it stays"
- id: a-quant-0021
  class: quantified
  intent: cubes-into-matching-bowls
  scene: a_colours_03
  command: "Colour-sort the blocks into the bowls."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: red_bowl}}
    - {"on": {object: green_cube, target: green_bowl}}
    - {"on": {object: blue_cube, target: blue_bowl}}
  ordered: false
  note: "the yellow cylinder is not a cube and has no bowl: it stays"
- id: a-quant-0022
  class: quantified
  intent: all-cubes-onto-plate
  scene: a_colours_03
  command: "Put all the cubes on the white plate."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube, target: white_plate}}
    - {"on": {object: blue_cube, target: white_plate}}
  ordered: false
  note: "the cylinder is not a cube: it stays"
- id: a-quant-0023
  class: quantified
  intent: all-cubes-onto-plate
  scene: a_colours_03
  command: "all blocks onto the plate"
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube, target: white_plate}}
    - {"on": {object: blue_cube, target: white_plate}}
  ordered: false
  note: "the cylinder is not a cube: it stays"
- id: a-quant-0024
  class: quantified
  intent: all-cubes-onto-plate
  scene: a_colours_03
  command: "Could you gather every cube on the white plate?"
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube, target: white_plate}}
    - {"on": {object: blue_cube, target: white_plate}}
  ordered: false
  note: "the cylinder is not a cube: it stays"
- id: a-quant-0025
  class: quantified
  intent: all-cubes-onto-plate
  scene: a_colours_03
  command: "Place each of the three cubes on the plate."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube, target: white_plate}}
    - {"on": {object: blue_cube, target: white_plate}}
  ordered: false
  note: "the cylinder is not a cube: it stays"
- id: a-quant-0026
  class: quantified
  intent: all-cubes-onto-plate
  scene: a_colours_03
  command: "Move all 3 cubes onto the white board."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube, target: white_plate}}
    - {"on": {object: blue_cube, target: white_plate}}
  ordered: false
  note: "the cylinder is not a cube: it stays"
- id: a-quant-0027
  class: quantified
  intent: all-cubes-onto-plate
  scene: a_colours_03
  command: "Please put every block on the plate in the middle."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube, target: white_plate}}
    - {"on": {object: blue_cube, target: white_plate}}
  ordered: false
  note: "the cylinder is not a cube: it stays"
- id: a-quant-0028
  class: quantified
  intent: all-cubes-onto-plate
  scene: a_colours_03
  command: "All of the cubes go on the white disc."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube, target: white_plate}}
    - {"on": {object: blue_cube, target: white_plate}}
  ordered: false
  note: "the cylinder is not a cube: it stays"
- id: a-quant-0029
  class: quantified
  intent: all-cubes-onto-plate
  scene: a_colours_03
  command: "Put all of the cubes onto the plate, side by side."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube, target: white_plate}}
    - {"on": {object: blue_cube, target: white_plate}}
  ordered: false
  note: "the cylinder is not a cube: it stays"
- id: a-quant-0030
  class: quantified
  intent: all-cubes-onto-plate
  scene: a_colours_03
  command: "I want the red, the green and the blue cube on the white plate."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube, target: white_plate}}
    - {"on": {object: blue_cube, target: white_plate}}
  ordered: false
  note: "the cylinder is not a cube: it stays"
- id: a-quant-0031
  class: quantified
  intent: all-cubes-onto-plate
  scene: a_colours_03
  command: "Put all teh cubes onto the plate"
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube, target: white_plate}}
    - {"on": {object: blue_cube, target: white_plate}}
  ordered: false
  note: "the cylinder is not a cube: it stays"
- id: a-quant-0032
  class: quantified
  intent: red-on-plate-rest-in-tray
  scene: a_kitchen_01
  command: "Put the red cube on the plate and the rest of the cubes in the tray."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
- id: a-quant-0033
  class: quantified
  intent: red-on-plate-rest-in-tray
  scene: a_kitchen_01
  command: "red block on the plate, all other blocks into the tray"
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
- id: a-quant-0034
  class: quantified
  intent: red-on-plate-rest-in-tray
  scene: a_kitchen_01
  command: "Could you place the red cube on the white plate and put the remaining cubes in the bin?"
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
- id: a-quant-0035
  class: quantified
  intent: red-on-plate-rest-in-tray
  scene: a_kitchen_01
  command: "The red cube goes on the plate; every other cube goes in the tray."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
- id: a-quant-0036
  class: quantified
  intent: red-on-plate-rest-in-tray
  scene: a_kitchen_01
  command: "Put the red cube onto the plate, then the rest in the tray please."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
- id: a-quant-0037
  class: quantified
  intent: red-on-plate-rest-in-tray
  scene: a_kitchen_01
  command: "Move the red block to the plate and all the others to the tray."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
- id: a-quant-0038
  class: quantified
  intent: red-on-plate-rest-in-tray
  scene: a_kitchen_01
  command: "Red cube on the white plate. The other cubes: tray."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
- id: a-quant-0039
  class: quantified
  intent: red-on-plate-rest-in-tray
  scene: a_kitchen_01
  command: "Please put the red cube on the plate and each of the other cubes into the tray."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
- id: a-quant-0040
  class: quantified
  intent: red-on-plate-rest-in-tray
  scene: a_kitchen_01
  command: "Place the red one on the plate and the remaining three cubes in the container."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
- id: a-quant-0041
  class: quantified
  intent: red-on-plate-rest-in-tray
  scene: a_kitchen_01
  command: "Put the red cube on the plate and the rest in the tary."
  expect: ok
  goal:
    - {"on": {object: red_cube, target: white_plate}}
    - {"on": {object: green_cube_1, target: tray}}
    - {"on": {object: green_cube_2, target: tray}}
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
- id: a-quant-0042
  class: quantified
  intent: press-each-button-once
  scene: a_buttons_07
  command: "Press each button once."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {pressed: {button: green_button, times: 1}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
- id: a-quant-0043
  class: quantified
  intent: press-each-button-once
  scene: a_buttons_07
  command: "press every button"
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {pressed: {button: green_button, times: 1}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
- id: a-quant-0044
  class: quantified
  intent: press-each-button-once
  scene: a_buttons_07
  command: "Could you press all three buttons, one press each?"
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {pressed: {button: green_button, times: 1}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
- id: a-quant-0045
  class: quantified
  intent: press-each-button-once
  scene: a_buttons_07
  command: "Push all the buttons once."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {pressed: {button: green_button, times: 1}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
- id: a-quant-0046
  class: quantified
  intent: press-each-button-once
  scene: a_buttons_07
  command: "Please hit every button one time."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {pressed: {button: green_button, times: 1}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
- id: a-quant-0047
  class: quantified
  intent: press-each-button-once
  scene: a_buttons_07
  command: "Press the red, the green and the blue button."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {pressed: {button: green_button, times: 1}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
- id: a-quant-0048
  class: quantified
  intent: press-each-button-once
  scene: a_buttons_07
  command: "Give each of the buttons a single press."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {pressed: {button: green_button, times: 1}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
- id: a-quant-0049
  class: quantified
  intent: press-each-button-once
  scene: a_buttons_07
  command: "Press all of the knobs once, please."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {pressed: {button: green_button, times: 1}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
- id: a-quant-0050
  class: quantified
  intent: press-each-button-once
  scene: a_buttons_07
  command: "Press every single button on the table exactly once."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {pressed: {button: green_button, times: 1}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
- id: a-quant-0051
  class: quantified
  intent: press-each-button-once
  scene: a_buttons_07
  command: "Can you press each buton once?"
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {pressed: {button: green_button, times: 1}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: false
- id: a-quant-0052
  class: quantified
  intent: three-green-cubes-into-tray
  scene: a_kitchen_01
  command: "Put the three green cubes in the tray."
  expect: infeasible
  note: "there are only two green cubes"
- id: a-quant-0053
  class: quantified
  intent: three-green-cubes-into-tray
  scene: a_kitchen_01
  command: "all 3 green blocks into the tray"
  expect: infeasible
  note: "there are only two green cubes"
- id: a-quant-0054
  class: quantified
  intent: three-green-cubes-into-tray
  scene: a_kitchen_01
  command: "Could you move the three green cubes to the bin?"
  expect: infeasible
  note: "there are only two green cubes"
- id: a-quant-0055
  class: quantified
  intent: three-green-cubes-into-tray
  scene: a_kitchen_01
  command: "Place each of the three green cubes in the tray."
  expect: infeasible
  note: "there are only two green cubes"
- id: a-quant-0056
  class: quantified
  intent: three-green-cubes-into-tray
  scene: a_kitchen_01
  command: "Put three green cubes in the tray, please."
  expect: infeasible
  note: "there are only two green cubes"
- id: a-quant-0057
  class: quantified
  intent: three-green-cubes-into-tray
  scene: a_kitchen_01
  command: "Move the 3 green cubes into the brown tray."
  expect: infeasible
  note: "there are only two green cubes"
- id: a-quant-0058
  class: quantified
  intent: three-green-cubes-into-tray
  scene: a_kitchen_01
  command: "I want all three of the green cubes in the container."
  expect: infeasible
  note: "there are only two green cubes"
- id: a-quant-0059
  class: quantified
  intent: three-green-cubes-into-tray
  scene: a_kitchen_01
  command: "Put the three green boxes into the tray"
  expect: infeasible
  note: "there are only two green cubes"
- id: a-quant-0060
  class: quantified
  intent: three-green-cubes-into-tray
  scene: a_kitchen_01
  command: "Please take the three green blocks and drop them into the tray."
  expect: infeasible
  note: "there are only two green cubes"
- id: a-quant-0061
  class: quantified
  intent: three-green-cubes-into-tray
  scene: a_kitchen_01
  command: "Put those three green cubes in the tray."
  expect: infeasible
  note: "there are only two green cubes"
- id: a-quant-0062
  class: quantified
  intent: three-green-cubes-into-tray
  scene: a_kitchen_01
  command: "Put 3 green cubes in the tray"
  expect: infeasible
  note: "there are only two green cubes"
- id: a-quant-0063
  class: quantified
  intent: three-green-cubes-into-tray
  scene: a_kitchen_01
  command: "Can you put the three grean cubes in the tray?"
  expect: infeasible
  note: "there are only two green cubes"
- id: a-quant-0064
  class: quantified
  intent: three-green-cubes-into-tray
  scene: a_kitchen_01
  command: "Each of the three green cubes goes in the tray."
  expect: infeasible
  note: "there are only two green cubes"
