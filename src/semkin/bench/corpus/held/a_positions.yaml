# Corpus author a, class positions, split held: hand-written commands, see ../README.md.

- id: a-pos-0065
  class: positions
  intent: red-cube-to-centre
  scene: a_held_stack_10
  command: "Put the red cube in the centre of the table."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: centre}}
  ordered: false
- id: a-pos-0066
  class: positions
  intent: red-cube-to-centre
  scene: a_held_stack_10
  command: "red block to the center"
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: centre}}
  ordered: false
- id: a-pos-0067
  class: positions
  intent: red-cube-to-centre
  scene: a_held_stack_10
  command: "Could you move the red cube to the middle of the workspace?"
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: centre}}
  ordered: false
- id: a-pos-0068
  class: positions
  intent: red-cube-to-centre
  scene: a_held_stack_10
  command: "Place the red cube at the centre."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: centre}}
  ordered: false
- id: a-pos-0069
  class: positions
  intent: red-cube-to-centre
  scene: a_held_stack_10
  command: "Please put the red box right in the middle of the table."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: centre}}
  ordered: false
- id: a-pos-0070
  class: positions
  intent: red-cube-to-centre
  scene: a_held_stack_10
  command: "Red cube: centre of the workspace."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: centre}}
  ordered: false
- id: a-pos-0071
  class: positions
  intent: red-cube-to-centre
  scene: a_held_stack_10
  command: "Move the red cube to the center of the table, please."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: centre}}
  ordered: false
- id: a-pos-0072
  class: positions
  intent: red-cube-to-centre
  scene: a_held_stack_10
  command: "Set the red block down in the middle."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: centre}}
  ordered: false
- id: a-pos-0073
  class: positions
  intent: red-cube-to-centre
  scene: a_held_stack_10
  command: "Put the red cube in the centr of the table"
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: centre}}
  ordered: false
- id: a-pos-0074
  class: positions
  intent: red-cube-to-centre
  scene: a_held_stack_10
  command: "I'd like the red cube placed at the centre of the work area."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: centre}}
  ordered: false
- id: a-pos-0075
  class: positions
  intent: small-green-8cm-left-of-cylinder
  scene: a_held_stack_10
  command: "Put the small green cube 8 cm to the left of the yellow cylinder."
  expect: ok
  goal:
    - {at_offset: {object: green_small, from: yellow_cylinder, direction: left, distance_m: 0.08}}
  ordered: false
  note: "left = image-left = world +y; from (0.62, -0.02) to about (0.62, 0.06)"
- id: a-pos-0076
  class: positions
  intent: small-green-8cm-left-of-cylinder
  scene: a_held_stack_10
  command: "smallest green block 8cm left of the cylinder"
  expect: ok
  goal:
    - {at_offset: {object: green_small, from: yellow_cylinder, direction: left, distance_m: 0.08}}
  ordered: false
  note: "left = image-left = world +y; from (0.62, -0.02) to about (0.62, 0.06)"
- id: a-pos-0077
  class: positions
  intent: small-green-8cm-left-of-cylinder
  scene: a_held_stack_10
  command: "Could you place the little green cube eight centimetres to the left of the yellow cylinder?"
  expect: ok
  goal:
    - {at_offset: {object: green_small, from: yellow_cylinder, direction: left, distance_m: 0.08}}
  ordered: false
  note: "left = image-left = world +y; from (0.62, -0.02) to about (0.62, 0.06)"
- id: a-pos-0078
  class: positions
  intent: small-green-8cm-left-of-cylinder
  scene: a_held_stack_10
  command: "Move the smallest green cube so it ends up 80 mm left of the yellow can."
  expect: ok
  goal:
    - {at_offset: {object: green_small, from: yellow_cylinder, direction: left, distance_m: 0.08}}
  ordered: false
  note: "left = image-left = world +y; from (0.62, -0.02) to about (0.62, 0.06)"
- id: a-pos-0079
  class: positions
  intent: small-green-8cm-left-of-cylinder
  scene: a_held_stack_10
  command: "Please set the small green block down 8 centimeters to the left of the yellow cylinder."
  expect: ok
  goal:
    - {at_offset: {object: green_small, from: yellow_cylinder, direction: left, distance_m: 0.08}}
  ordered: false
  note: "left = image-left = world +y; from (0.62, -0.02) to about (0.62, 0.06)"
- id: a-pos-0080
  class: positions
  intent: small-green-8cm-left-of-cylinder
  scene: a_held_stack_10
  command: "Small green cube, 0.08 m left of the yellow cylinder."
  expect: ok
  goal:
    - {at_offset: {object: green_small, from: yellow_cylinder, direction: left, distance_m: 0.08}}
  ordered: false
  note: "left = image-left = world +y; from (0.62, -0.02) to about (0.62, 0.06)"
- id: a-pos-0081
  class: positions
  intent: small-green-8cm-left-of-cylinder
  scene: a_held_stack_10
  command: "Place the tiny green cube on the left of the yellow cylinder, 8 cm from it."
  expect: ok
  goal:
    - {at_offset: {object: green_small, from: yellow_cylinder, direction: left, distance_m: 0.08}}
  ordered: false
  note: "left = image-left = world +y; from (0.62, -0.02) to about (0.62, 0.06)"
- id: a-pos-0082
  class: positions
  intent: small-green-8cm-left-of-cylinder
  scene: a_held_stack_10
  command: "Put the small green cube 8 cm left of the yelow cylinder"
  expect: ok
  goal:
    - {at_offset: {object: green_small, from: yellow_cylinder, direction: left, distance_m: 0.08}}
  ordered: false
  note: "left = image-left = world +y; from (0.62, -0.02) to about (0.62, 0.06)"
- id: a-pos-0083
  class: positions
  intent: small-green-8cm-left-of-cylinder
  scene: a_held_stack_10
  command: "I want the smallest of the green cubes eight cm to the left of the yellow cylinder."
  expect: ok
  goal:
    - {at_offset: {object: green_small, from: yellow_cylinder, direction: left, distance_m: 0.08}}
  ordered: false
  note: "left = image-left = world +y; from (0.62, -0.02) to about (0.62, 0.06)"
- id: a-pos-0084
  class: positions
  intent: small-green-8cm-left-of-cylinder
  scene: a_held_stack_10
  command: "Put the little green box 8 cm to the left of the yellow cylinder in the image."
  expect: ok
  goal:
    - {at_offset: {object: green_small, from: yellow_cylinder, direction: left, distance_m: 0.08}}
  ordered: false
  note: "left = image-left = world +y; from (0.62, -0.02) to about (0.62, 0.06)"
