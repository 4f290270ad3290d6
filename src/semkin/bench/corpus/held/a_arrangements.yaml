# Corpus author a, class arrangements, split held: hand-written commands, see ../README.md.

- id: a-arr-0052
  class: arrangements
  intent: tower-green-biggest-first
  scene: a_held_stack_10
  command: "Stack the green cubes biggest first."
  expect: ok
  goal:
    - {stacked: [green_large, green_medium, green_small]}
  ordered: false
  note: "sizes 4.5, 3.8, 3 cm; the red cube is not green"
- id: a-arr-0053
  class: arrangements
  intent: tower-green-biggest-first
  scene: a_held_stack_10
  command: "tower of the green blocks, largest at the bottom"
  expect: ok
  goal:
    - {stacked: [green_large, green_medium, green_small]}
  ordered: false
  note: "sizes 4.5, 3.8, 3 cm; the red cube is not green"
- id: a-arr-0054
  class: arrangements
  intent: tower-green-biggest-first
  scene: a_held_stack_10
  command: "Could you build a tower out of the three green cubes with the biggest one at the base?"
  expect: ok
  goal:
    - {stacked: [green_large, green_medium, green_small]}
  ordered: false
  note: "sizes 4.5, 3.8, 3 cm; the red cube is not green"
- id: a-arr-0055
  class: arrangements
  intent: tower-green-biggest-first
  scene: a_held_stack_10
  command: "Pile the green cubes up by size, big to small."
  expect: ok
  goal:
    - {stacked: [green_large, green_medium, green_small]}
  ordered: false
  note: "sizes 4.5, 3.8, 3 cm; the red cube is not green"
- id: a-arr-0056
  class: arrangements
  intent: tower-green-biggest-first
  scene: a_held_stack_10
  command: "Make a stack of all the green blocks, largest on the bottom, smallest on top."
  expect: ok
  goal:
    - {stacked: [green_large, green_medium, green_small]}
  ordered: false
  note: "sizes 4.5, 3.8, 3 cm; the red cube is not green"
- id: a-arr-0057
  class: arrangements
  intent: tower-green-biggest-first
  scene: a_held_stack_10
  command: "Please put the medium green cube on the big one and the small green cube on top."
  expect: ok
  goal:
    - {stacked: [green_large, green_medium, green_small]}
  ordered: false
  note: "sizes 4.5, 3.8, 3 cm; the red cube is not green"
- id: a-arr-0058
  class: arrangements
  intent: tower-green-biggest-first
  scene: a_held_stack_10
  command: "Green cubes into one tower, sorted by size, the big one lowest."
  expect: ok
  goal:
    - {stacked: [green_large, green_medium, green_small]}
  ordered: false
  note: "sizes 4.5, 3.8, 3 cm; the red cube is not green"
- id: a-arr-0059
  class: arrangements
  intent: tower-green-biggest-first
  scene: a_held_stack_10
  command: "Build a biggest-first tower from the green cubes."
  expect: ok
  goal:
    - {stacked: [green_large, green_medium, green_small]}
  ordered: false
  note: "sizes 4.5, 3.8, 3 cm; the red cube is not green"
- id: a-arr-0060
  class: arrangements
  intent: tower-green-biggest-first
  scene: a_held_stack_10
  command: "Stack the three green boxes so the smallest ends up on top."
  expect: ok
  goal:
    - {stacked: [green_large, green_medium, green_small]}
  ordered: false
  note: "sizes 4.5, 3.8, 3 cm; the red cube is not green"
- id: a-arr-0061
  class: arrangements
  intent: tower-green-biggest-first
  scene: a_held_stack_10
  command: "Stack the green cubes, biggest at the bottom and the smalest on top"
  expect: ok
  goal:
    - {stacked: [green_large, green_medium, green_small]}
  ordered: false
  note: "sizes 4.5, 3.8, 3 cm; the red cube is not green"
- id: a-arr-0062
  class: arrangements
  intent: row-right-of-large-green
  scene: a_held_stack_10
  command: "Make a horizontal row to the right of the big green cube: the red cube 7 cm from it, then the yellow cylinder 7 cm further."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: green_large, direction: right, distance_m: 0.07}}
    - {at_offset: {object: yellow_cylinder, from: green_large, direction: right, distance_m: 0.14}}
  ordered: false
  note: "right = image-right = world -y; offsets measured from the large green cube, which stays"
- id: a-arr-0063
  class: arrangements
  intent: row-right-of-large-green
  scene: a_held_stack_10
  command: "red block 7 cm right of the large green block, yellow cylinder 14 cm right of it"
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: green_large, direction: right, distance_m: 0.07}}
    - {at_offset: {object: yellow_cylinder, from: green_large, direction: right, distance_m: 0.14}}
  ordered: false
  note: "right = image-right = world -y; offsets measured from the large green cube, which stays"
- id: a-arr-0064
  class: arrangements
  intent: row-right-of-large-green
  scene: a_held_stack_10
  command: "Could you line up the red cube and the yellow cylinder to the right of the largest green cube, 7 cm apart?"
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: green_large, direction: right, distance_m: 0.07}}
    - {at_offset: {object: yellow_cylinder, from: green_large, direction: right, distance_m: 0.14}}
  ordered: false
  note: "right = image-right = world -y; offsets measured from the large green cube, which stays"
- id: a-arr-0065
  class: arrangements
  intent: row-right-of-large-green
  scene: a_held_stack_10
  command: "Put the red cube seven centimetres to the right of the big green cube and the yellow cylinder seven centimetres right of the red cube."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: green_large, direction: right, distance_m: 0.07}}
    - {at_offset: {object: yellow_cylinder, from: green_large, direction: right, distance_m: 0.14}}
  ordered: false
  note: "right = image-right = world -y; offsets measured from the large green cube, which stays"
- id: a-arr-0066
  class: arrangements
  intent: row-right-of-large-green
  scene: a_held_stack_10
  command: "Row across the image starting at the big green cube: green, red, yellow cylinder, 7 cm spacing."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: green_large, direction: right, distance_m: 0.07}}
    - {at_offset: {object: yellow_cylinder, from: green_large, direction: right, distance_m: 0.14}}
  ordered: false
  note: "right = image-right = world -y; offsets measured from the large green cube, which stays"
- id: a-arr-0067
  class: arrangements
  intent: row-right-of-large-green
  scene: a_held_stack_10
  command: "Please place the red cube 70 mm right of the largest green block and the cylinder another 70 mm along."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: green_large, direction: right, distance_m: 0.07}}
    - {at_offset: {object: yellow_cylinder, from: green_large, direction: right, distance_m: 0.14}}
  ordered: false
  note: "right = image-right = world -y; offsets measured from the large green cube, which stays"
- id: a-arr-0068
  class: arrangements
  intent: row-right-of-large-green
  scene: a_held_stack_10
  command: "Arrange the big green cube, the red cube and the yellow cylinder in a left-to-right line, 7cm apart, keeping the green one in place."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: green_large, direction: right, distance_m: 0.07}}
    - {at_offset: {object: yellow_cylinder, from: green_large, direction: right, distance_m: 0.14}}
  ordered: false
  note: "right = image-right = world -y; offsets measured from the large green cube, which stays"
- id: a-arr-0069
  class: arrangements
  intent: row-right-of-large-green
  scene: a_held_stack_10
  command: "Red cube at 7 cm and yellow cylinder at 14 cm to the right of the large green cube."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: green_large, direction: right, distance_m: 0.07}}
    - {at_offset: {object: yellow_cylinder, from: green_large, direction: right, distance_m: 0.14}}
  ordered: false
  note: "right = image-right = world -y; offsets measured from the large green cube, which stays"
- id: a-arr-0070
  class: arrangements
  intent: row-right-of-large-green
  scene: a_held_stack_10
  command: "Line up red and yellow to the rigth of the big green block, seven cm between each."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: green_large, direction: right, distance_m: 0.07}}
    - {at_offset: {object: yellow_cylinder, from: green_large, direction: right, distance_m: 0.14}}
  ordered: false
  note: "right = image-right = world -y; offsets measured from the large green cube, which stays"
- id: a-arr-0071
  class: arrangements
  intent: row-right-of-large-green
  scene: a_held_stack_10
  command: "Put the red cube 0.07 m and the yellow cylinder 0.14 m to the right of the biggest green cube, in one row."
  expect: ok
  goal:
    - {at_offset: {object: red_cube, from: green_large, direction: right, distance_m: 0.07}}
    - {at_offset: {object: yellow_cylinder, from: green_large, direction: right, distance_m: 0.14}}
  ordered: false
  note: "right = image-right = world -y; offsets measured from the large green cube, which stays"
- id: a-arr-0072
  class: arrangements
  intent: green-on-red-ambiguous
  scene: a_held_stack_10
  command: "Stack the green cube on the red cube."
  expect: clarify
  note: "three green cubes of different sizes; the command names none of them"
- id: a-arr-0073
  class: arrangements
  intent: green-on-red-ambiguous
  scene: a_held_stack_10
  command: "green block on top of the red block"
  expect: clarify
  note: "three green cubes of different sizes; the command names none of them"
- id: a-arr-0074
  class: arrangements
  intent: green-on-red-ambiguous
  scene: a_held_stack_10
  command: "Could you put the green cube on the red one?"
  expect: clarify
  note: "three green cubes of different sizes; the command names none of them"
- id: a-arr-0075
  class: arrangements
  intent: green-on-red-ambiguous
  scene: a_held_stack_10
  command: "Please place the green cube on top of the red cube."
  expect: clarify
  note: "three green cubes of different sizes; the command names none of them"
- id: a-arr-0076
  class: arrangements
  intent: green-on-red-ambiguous
  scene: a_held_stack_10
  command: "Build a tower: red cube at the bottom, green cube on it."
  expect: clarify
  note: "three green cubes of different sizes; the command names none of them"
- id: a-arr-0077
  class: arrangements
  intent: green-on-red-ambiguous
  scene: a_held_stack_10
  command: "Put the green box on the red box."
  expect: clarify
  note: "three green cubes of different sizes; the command names none of them"
- id: a-arr-0078
  class: arrangements
  intent: green-on-red-ambiguous
  scene: a_held_stack_10
  command: "Stack green on red."
  expect: clarify
  note: "three green cubes of different sizes; the command names none of them"
- id: a-arr-0079
  class: arrangements
  intent: green-on-red-ambiguous
  scene: a_held_stack_10
  command: "Can you set the green cube onto the red cube, please?"
  expect: clarify
  note: "three green cubes of different sizes; the command names none of them"
- id: a-arr-0080
  class: arrangements
  intent: green-on-red-ambiguous
  scene: a_held_stack_10
  command: "Make a two-cube tower with the green cube above the red cube."
  expect: clarify
  note: "three green cubes of different sizes; the command names none of them"
- id: a-arr-0081
  class: arrangements
  intent: green-on-red-ambiguous
  scene: a_held_stack_10
  command: "Put the gren cube on the red cube."
  expect: clarify
  note: "three green cubes of different sizes; the command names none of them"
- id: a-arr-0082
  class: arrangements
  intent: green-on-red-ambiguous
  scene: a_held_stack_10
  command: "Pop the green block onto the red one, would you?"
  expect: clarify
  note: "three green cubes of different sizes; the command names none of them"
- id: a-arr-0083
  class: arrangements
  intent: green-on-red-ambiguous
  scene: a_held_stack_10
  command: "Red cube on the bottom, green cube on top of it, please."
  expect: clarify
  note: "three green cubes of different sizes; the command names none of them"
- id: a-arr-0084
  class: arrangements
  intent: green-on-red-ambiguous
  scene: a_held_stack_10
  command: "Could the green cube go on top of the red cube?"
  expect: clarify
  note: "three green cubes of different sizes; the command names none of them"
