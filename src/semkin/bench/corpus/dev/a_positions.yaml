# Corpus author a, class positions, split dev: hand-written commands, see ../README.md.

- id: a-pos-0001
  class: positions
  intent: red-cube-to-top-right
  scene: a_open_05
  command: "Put the red cube in the top right corner."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_right}}
  ordered: false
- id: a-pos-0002
  class: positions
  intent: red-cube-to-top-right
  scene: a_open_05
  command: "red block to the top-right corner"
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_right}}
  ordered: false
- id: a-pos-0003
  class: positions
  intent: red-cube-to-top-right
  scene: a_open_05
  command: "Could you move the red cube to the upper right corner of the table?"
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_right}}
  ordered: false
- id: a-pos-0004
  class: positions
  intent: red-cube-to-top-right
  scene: a_open_05
  command: "Place the red cube at the top right."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_right}}
  ordered: false
- id: a-pos-0005
  class: positions
  intent: red-cube-to-top-right
  scene: a_open_05
  command: "Please take the red box and set it down in the top-right corner."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_right}}
  ordered: false
- id: a-pos-0006
  class: positions
  intent: red-cube-to-top-right
  scene: a_open_05
  command: "Red cube: top right corner, please."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_right}}
  ordered: false
- id: a-pos-0007
  class: positions
  intent: red-cube-to-top-right
  scene: a_open_05
  command: "Move the red block into the far right corner at the top of the picture."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_right}}
  ordered: false
- id: a-pos-0008
  class: positions
  intent: red-cube-to-top-right
  scene: a_open_05
  command: "I'd like the red cube put in the upper-right corner."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_right}}
  ordered: false
- id: a-pos-0009
  class: positions
  intent: red-cube-to-top-right
  scene: a_open_05
  command: "Put the red cube in the top rigth corner"
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_right}}
  ordered: false
- id: a-pos-0010
  class: positions
  intent: red-cube-to-top-right
  scene: a_open_05
  command: "Carry the red cube over to the top right of the workspace and leave it there."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_right}}
  ordered: false
- id: a-pos-0011
  class: positions
  intent: red-cube-to-top-right
  scene: a_open_05
  command: "Can you place the red cube in the corner at the top right?"
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_right}}
  ordered: false
- id: a-pos-0012
  class: positions
  intent: yellow-10cm-below-plate
  scene: a_open_05
  command: "Put the yellow cube ten centimetres below the green plate in the picture."
  expect: ok
  goal:
    - {at_offset: {object: yellow_cube, from: green_plate, direction: down, distance_m: 0.1}}
  ordered: false
  note: "below = image-down = world -x, measured from the plate's centre; lands at about (0.52, 0.08)"
- id: a-pos-0013
  class: positions
  intent: yellow-10cm-below-plate
  scene: a_open_05
  command: "yellow block 10 cm below the green plate"
  expect: ok
  goal:
    - {at_offset: {object: yellow_cube, from: green_plate, direction: down, distance_m: 0.1}}
  ordered: false
  note: "below = image-down = world -x, measured from the plate's centre; lands at about (0.52, 0.08)"
- id: a-pos-0014
  class: positions
  intent: yellow-10cm-below-plate
  scene: a_open_05
  command: "Could you place the yellow cube 10 cm under the green plate, as seen in the image?"
  expect: ok
  goal:
    - {at_offset: {object: yellow_cube, from: green_plate, direction: down, distance_m: 0.1}}
  ordered: false
  note: "below = image-down = world -x, measured from the plate's centre; lands at about (0.52, 0.08)"
- id: a-pos-0015
  class: positions
  intent: yellow-10cm-below-plate
  scene: a_open_05
  command: "Move the yellow cube so it sits 100 mm beneath the green plate in the image."
  expect: ok
  goal:
    - {at_offset: {object: yellow_cube, from: green_plate, direction: down, distance_m: 0.1}}
  ordered: false
  note: "below = image-down = world -x, measured from the plate's centre; lands at about (0.52, 0.08)"
- id: a-pos-0016
  class: positions
  intent: yellow-10cm-below-plate
  scene: a_open_05
  command: "Please set the yellow cube down 10 centimeters below the green disc."
  expect: ok
  goal:
    - {at_offset: {object: yellow_cube, from: green_plate, direction: down, distance_m: 0.1}}
  ordered: false
  note: "below = image-down = world -x, measured from the plate's centre; lands at about (0.52, 0.08)"
- id: a-pos-0017
  class: positions
  intent: yellow-10cm-below-plate
  scene: a_open_05
  command: "Yellow cube: 0.1 m below the green plate."
  expect: ok
  goal:
    - {at_offset: {object: yellow_cube, from: green_plate, direction: down, distance_m: 0.1}}
  ordered: false
  note: "below = image-down = world -x, measured from the plate's centre; lands at about (0.52, 0.08)"
- id: a-pos-0018
  class: positions
  intent: yellow-10cm-below-plate
  scene: a_open_05
  command: "Place the yellow box ten cm lower than the green plate in the picture."
  expect: ok
  goal:
    - {at_offset: {object: yellow_cube, from: green_plate, direction: down, distance_m: 0.1}}
  ordered: false
  note: "below = image-down = world -x, measured from the plate's centre; lands at about (0.52, 0.08)"
- id: a-pos-0019
  class: positions
  intent: yellow-10cm-below-plate
  scene: a_open_05
  command: "Put the yellow cube 10cm down from the green plate."
  expect: ok
  goal:
    - {at_offset: {object: yellow_cube, from: green_plate, direction: down, distance_m: 0.1}}
  ordered: false
  note: "below = image-down = world -x, measured from the plate's centre; lands at about (0.52, 0.08)"
- id: a-pos-0020
  class: positions
  intent: yellow-10cm-below-plate
  scene: a_open_05
  command: "I want the yellow cube ten centimetres below the plate."
  expect: ok
  goal:
    - {at_offset: {object: yellow_cube, from: green_plate, direction: down, distance_m: 0.1}}
  ordered: false
  note: "below = image-down = world -x, measured from the plate's centre; lands at about (0.52, 0.08)"
- id: a-pos-0021
  class: positions
  intent: yellow-10cm-below-plate
  scene: a_open_05
  command: "Put the yelow cube 10 cm below the green plate, on the table."
  expect: ok
  goal:
    - {at_offset: {object: yellow_cube, from: green_plate, direction: down, distance_m: 0.1}}
  ordered: false
  note: "below = image-down = world -x, measured from the plate's centre; lands at about (0.52, 0.08)"
- id: a-pos-0022
  class: positions
  intent: cylinder-between-red-cube-and-bowl
  scene: a_open_05
  command: "Put the blue cylinder between the red cube and the white bowl."
  expect: ok
  goal:
    - {between: {object: blue_cylinder, a: red_cube, b: white_bowl}}
  ordered: false
  note: "midpoint of (0.42, 0.11) and (0.38, -0.14), about (0.40, -0.015): free"
- id: a-pos-0023
  class: positions
  intent: cylinder-between-red-cube-and-bowl
  scene: a_open_05
  command: "blue cylinder in between red cube and bowl"
  expect: ok
  goal:
    - {between: {object: blue_cylinder, a: red_cube, b: white_bowl}}
  ordered: false
  note: "midpoint of (0.42, 0.11) and (0.38, -0.14), about (0.40, -0.015): free"
- id: a-pos-0024
  class: positions
  intent: cylinder-between-red-cube-and-bowl
  scene: a_open_05
  command: "Could you place the blue cylinder halfway between the red cube and the white bowl?"
  expect: ok
  goal:
    - {between: {object: blue_cylinder, a: red_cube, b: white_bowl}}
  ordered: false
  note: "midpoint of (0.42, 0.11) and (0.38, -0.14), about (0.40, -0.015): free"
- id: a-pos-0025
  class: positions
  intent: cylinder-between-red-cube-and-bowl
  scene: a_open_05
  command: "Move the blue can to the midpoint of the red block and the white dish."
  expect: ok
  goal:
    - {between: {object: blue_cylinder, a: red_cube, b: white_bowl}}
  ordered: false
  note: "midpoint of (0.42, 0.11) and (0.38, -0.14), about (0.40, -0.015): free"
- id: a-pos-0026
  class: positions
  intent: cylinder-between-red-cube-and-bowl
  scene: a_open_05
  command: "Please set the blue cylinder down midway between the red cube and the bowl."
  expect: ok
  goal:
    - {between: {object: blue_cylinder, a: red_cube, b: white_bowl}}
  ordered: false
  note: "midpoint of (0.42, 0.11) and (0.38, -0.14), about (0.40, -0.015): free"
- id: a-pos-0027
  class: positions
  intent: cylinder-between-red-cube-and-bowl
  scene: a_open_05
  command: "Blue cylinder goes between the red cube and the white bowl."
  expect: ok
  goal:
    - {between: {object: blue_cylinder, a: red_cube, b: white_bowl}}
  ordered: false
  note: "midpoint of (0.42, 0.11) and (0.38, -0.14), about (0.40, -0.015): free"
- id: a-pos-0028
  class: positions
  intent: cylinder-between-red-cube-and-bowl
  scene: a_open_05
  command: "Put the blue cylinder in the middle between the bowl and the red cube."
  expect: ok
  goal:
    - {between: {object: blue_cylinder, a: red_cube, b: white_bowl}}
  ordered: false
  note: "midpoint of (0.42, 0.11) and (0.38, -0.14), about (0.40, -0.015): free"
- id: a-pos-0029
  class: positions
  intent: cylinder-between-red-cube-and-bowl
  scene: a_open_05
  command: "Place the blue cylindr between the red cube and the white bowl"
  expect: ok
  goal:
    - {between: {object: blue_cylinder, a: red_cube, b: white_bowl}}
  ordered: false
  note: "midpoint of (0.42, 0.11) and (0.38, -0.14), about (0.40, -0.015): free"
- id: a-pos-0030
  class: positions
  intent: cylinder-between-red-cube-and-bowl
  scene: a_open_05
  command: "I'd like the blue cylinder exactly between the red block and the white bowl."
  expect: ok
  goal:
    - {between: {object: blue_cylinder, a: red_cube, b: white_bowl}}
  ordered: false
  note: "midpoint of (0.42, 0.11) and (0.38, -0.14), about (0.40, -0.015): free"
- id: a-pos-0031
  class: positions
  intent: cylinder-between-red-cube-and-bowl
  scene: a_open_05
  command: "Can you move the blue cylinder so it's in between the red cube and the bowl?"
  expect: ok
  goal:
    - {between: {object: blue_cylinder, a: red_cube, b: white_bowl}}
  ordered: false
  note: "midpoint of (0.42, 0.11) and (0.38, -0.14), about (0.40, -0.015): free"
- id: a-pos-0032
  class: positions
  intent: lift-cylinder-and-put-back
  scene: a_open_05
  command: "Pick up the blue cylinder and put it back where it was."
  expect: ok
  goal:
    - {returned: {object: blue_cylinder}}
  ordered: false
- id: a-pos-0033
  class: positions
  intent: lift-cylinder-and-put-back
  scene: a_open_05
  command: "lift the blue cylinder, then put it back"
  expect: ok
  goal:
    - {returned: {object: blue_cylinder}}
  ordered: false
- id: a-pos-0034
  class: positions
  intent: lift-cylinder-and-put-back
  scene: a_open_05
  command: "Could you pick the blue cylinder up and set it down again in the same spot?"
  expect: ok
  goal:
    - {returned: {object: blue_cylinder}}
  ordered: false
- id: a-pos-0035
  class: positions
  intent: lift-cylinder-and-put-back
  scene: a_open_05
  command: "Raise the blue cylinder and return it to its place."
  expect: ok
  goal:
    - {returned: {object: blue_cylinder}}
  ordered: false
- id: a-pos-0036
  class: positions
  intent: lift-cylinder-and-put-back
  scene: a_open_05
  command: "Please lift the blue can and put it back exactly where you found it."
  expect: ok
  goal:
    - {returned: {object: blue_cylinder}}
  ordered: false
- id: a-pos-0037
  class: positions
  intent: lift-cylinder-and-put-back
  scene: a_open_05
  command: "Pick up the blue cylinder. Now put it back."
  expect: ok
  goal:
    - {returned: {object: blue_cylinder}}
  ordered: false
- id: a-pos-0038
  class: positions
  intent: lift-cylinder-and-put-back
  scene: a_open_05
  command: "Grab the blue cylinder and place it back in its original position."
  expect: ok
  goal:
    - {returned: {object: blue_cylinder}}
  ordered: false
- id: a-pos-0039
  class: positions
  intent: lift-cylinder-and-put-back
  scene: a_open_05
  command: "Lift the blue cylinder up and then return it to where it started."
  expect: ok
  goal:
    - {returned: {object: blue_cylinder}}
  ordered: false
- id: a-pos-0040
  class: positions
  intent: lift-cylinder-and-put-back
  scene: a_open_05
  command: "Pick up the blue cylinder and put it back again"
  expect: ok
  goal:
    - {returned: {object: blue_cylinder}}
  ordered: false
- id: a-pos-0041
  class: positions
  intent: lift-cylinder-and-put-back
  scene: a_open_05
  command: "Can you lift the blue cylnder and then put it back down where it was?"
  expect: ok
  goal:
    - {returned: {object: blue_cylinder}}
  ordered: false
- id: a-pos-0042
  class: positions
  intent: red-cube-10cm-right-of-bowl
  scene: a_open_05
  command: "Put the red cube 10 cm to the right of the bowl."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: white_bowl, direction: right, distance_m: 0.1}}
  ordered: false
  note: "right = image-right = world -y; lands at about (0.38, -0.24)"
- id: a-pos-0043
  class: positions
  intent: red-cube-10cm-right-of-bowl
  scene: a_open_05
  command: "red block ten centimetres right of the white bowl"
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: white_bowl, direction: right, distance_m: 0.1}}
  ordered: false
  note: "right = image-right = world -y; lands at about (0.38, -0.24)"
- id: a-pos-0044
  class: positions
  intent: red-cube-10cm-right-of-bowl
  scene: a_open_05
  command: "Could you place the red cube 10 cm to the right of the white dish?"
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: white_bowl, direction: right, distance_m: 0.1}}
  ordered: false
  note: "right = image-right = world -y; lands at about (0.38, -0.24)"
- id: a-pos-0045
  class: positions
  intent: red-cube-10cm-right-of-bowl
  scene: a_open_05
  command: "Move the red cube so it's 100 mm right of the bowl."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: white_bowl, direction: right, distance_m: 0.1}}
  ordered: false
  note: "right = image-right = world -y; lands at about (0.38, -0.24)"
- id: a-pos-0046
  class: positions
  intent: red-cube-10cm-right-of-bowl
  scene: a_open_05
  command: "Please put the red cube ten centimeters to the right of the white bowl."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: white_bowl, direction: right, distance_m: 0.1}}
  ordered: false
  note: "right = image-right = world -y; lands at about (0.38, -0.24)"
- id: a-pos-0047
  class: positions
  intent: red-cube-10cm-right-of-bowl
  scene: a_open_05
  command: "Red cube, 0.1 m to the right of the bowl."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: white_bowl, direction: right, distance_m: 0.1}}
  ordered: false
  note: "right = image-right = world -y; lands at about (0.38, -0.24)"
- id: a-pos-0048
  class: positions
  intent: red-cube-10cm-right-of-bowl
  scene: a_open_05
  command: "Set the red box down 10 cm right of the white bowl in the picture."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: white_bowl, direction: right, distance_m: 0.1}}
  ordered: false
  note: "right = image-right = world -y; lands at about (0.38, -0.24)"
- id: a-pos-0049
  class: positions
  intent: red-cube-10cm-right-of-bowl
  scene: a_open_05
  command: "Place the red cube on the right of the bowl, 10 cm away from its centre."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: white_bowl, direction: right, distance_m: 0.1}}
  ordered: false
  note: "right = image-right = world -y; lands at about (0.38, -0.24)"
- id: a-pos-0050
  class: positions
  intent: red-cube-10cm-right-of-bowl
  scene: a_open_05
  command: "Put the red cube 10cm to the rihgt of the bowl"
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: white_bowl, direction: right, distance_m: 0.1}}
  ordered: false
  note: "right = image-right = world -y; lands at about (0.38, -0.24)"
- id: a-pos-0051
  class: positions
  intent: red-cube-10cm-right-of-bowl
  scene: a_open_05
  command: "I want the red cube ten cm to the right of the white bowl."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: white_bowl, direction: right, distance_m: 0.1}}
  ordered: false
  note: "right = image-right = world -y; lands at about (0.38, -0.24)"
- id: a-pos-0052
  class: positions
  intent: cube-into-corner-ambiguous
  scene: a_open_05
  command: "Put the cube in the corner."
  expect: clarify
  note: "two cubes (red, yellow) and four corners: neither is named"
- id: a-pos-0053
  class: positions
  intent: cube-into-corner-ambiguous
  scene: a_open_05
  command: "cube to the corner"
  expect: clarify
  note: "two cubes (red, yellow) and four corners: neither is named"
- id: a-pos-0054
  class: positions
  intent: cube-into-corner-ambiguous
  scene: a_open_05
  command: "Could you move the cube into the corner?"
  expect: clarify
  note: "two cubes (red, yellow) and four corners: neither is named"
- id: a-pos-0055
  class: positions
  intent: cube-into-corner-ambiguous
  scene: a_open_05
  command: "Please place the cube in a corner."
  expect: clarify
  note: "two cubes (red, yellow) and four corners: neither is named"
- id: a-pos-0056
  class: positions
  intent: cube-into-corner-ambiguous
  scene: a_open_05
  command: "Put the block in the corner of the table."
  expect: clarify
  note: "two cubes (red, yellow) and four corners: neither is named"
- id: a-pos-0057
  class: positions
  intent: cube-into-corner-ambiguous
  scene: a_open_05
  command: "Move the cube to the corner, please."
  expect: clarify
  note: "two cubes (red, yellow) and four corners: neither is named"
- id: a-pos-0058
  class: positions
  intent: cube-into-corner-ambiguous
  scene: a_open_05
  command: "Set the cube down in the corner."
  expect: clarify
  note: "two cubes (red, yellow) and four corners: neither is named"
- id: a-pos-0059
  class: positions
  intent: cube-into-corner-ambiguous
  scene: a_open_05
  command: "Shove the cube over into the corner."
  expect: clarify
  note: "two cubes (red, yellow) and four corners: neither is named"
- id: a-pos-0060
  class: positions
  intent: cube-into-corner-ambiguous
  scene: a_open_05
  command: "Take the cube and put it in the corner."
  expect: clarify
  note: "two cubes (red, yellow) and four corners: neither is named"
- id: a-pos-0061
  class: positions
  intent: cube-into-corner-ambiguous
  scene: a_open_05
  command: "Can you put the box in the corner?"
  expect: clarify
  note: "two cubes (red, yellow) and four corners: neither is named"
- id: a-pos-0062
  class: positions
  intent: cube-into-corner-ambiguous
  scene: a_open_05
  command: "The cube should go to the corner."
  expect: clarify
  note: "two cubes (red, yellow) and four corners: neither is named"
- id: a-pos-0063
  class: positions
  intent: cube-into-corner-ambiguous
  scene: a_open_05
  command: "Put the cube in the cornr."
  expect: clarify
  note: "two cubes (red, yellow) and four corners: neither is named"
- id: a-pos-0064
  class: positions
  intent: cube-into-corner-ambiguous
  scene: a_open_05
  command: "Cube in the corner, thanks."
  expect: clarify
  note: "two cubes (red, yellow) and four corners: neither is named"
