# Corpus author a, class basic, split held: hand-written commands, see ../README.md.

- id: a-basic-0065
  class: basic
  intent: white-cylinder-into-black-bowl
  scene: a_held_desk_09
  command: "Put the white cylinder in the black bowl."
  expect: ok
  goal:
    - {"on": {object: white_cylinder, target: black_bowl}}
  ordered: false
  note: "one bowl; 'can', 'tube' used for the cylinder"
- id: a-basic-0066
  class: basic
  intent: white-cylinder-into-black-bowl
  scene: a_held_desk_09
  command: "white cylinder into black bowl"
  expect: ok
  goal:
    - {"on": {object: white_cylinder, target: black_bowl}}
  ordered: false
  note: "one bowl; 'can', 'tube' used for the cylinder"
- id: a-basic-0067
  class: basic
  intent: white-cylinder-into-black-bowl
  scene: a_held_desk_09
  command: "Could you place the white can in the black dish?"
  expect: ok
  goal:
    - {"on": {object: white_cylinder, target: black_bowl}}
  ordered: false
  note: "one bowl; 'can', 'tube' used for the cylinder"
- id: a-basic-0068
  class: basic
  intent: white-cylinder-into-black-bowl
  scene: a_held_desk_09
  command: "Please drop the white cylinder into the bowl."
  expect: ok
  goal:
    - {"on": {object: white_cylinder, target: black_bowl}}
  ordered: false
  note: "one bowl; 'can', 'tube' used for the cylinder"
- id: a-basic-0069
  class: basic
  intent: white-cylinder-into-black-bowl
  scene: a_held_desk_09
  command: "Pick up the white cylinder and put it inside the black bowl."
  expect: ok
  goal:
    - {"on": {object: white_cylinder, target: black_bowl}}
  ordered: false
  note: "one bowl; 'can', 'tube' used for the cylinder"
- id: a-basic-0070
  class: basic
  intent: white-cylinder-into-black-bowl
  scene: a_held_desk_09
  command: "I'd like the white cylinder moved into the black bowl."
  expect: ok
  goal:
    - {"on": {object: white_cylinder, target: black_bowl}}
  ordered: false
  note: "one bowl; 'can', 'tube' used for the cylinder"
- id: a-basic-0071
  class: basic
  intent: white-cylinder-into-black-bowl
  scene: a_held_desk_09
  command: "Place the white tube in the black bowl, please."
  expect: ok
  goal:
    - {"on": {object: white_cylinder, target: black_bowl}}
  ordered: false
  note: "one bowl; 'can', 'tube' used for the cylinder"
- id: a-basic-0072
  class: basic
  intent: white-cylinder-into-black-bowl
  scene: a_held_desk_09
  command: "Can you put the white cylindre in the black bowl?"
  expect: ok
  goal:
    - {"on": {object: white_cylinder, target: black_bowl}}
  ordered: false
  note: "one bowl; 'can', 'tube' used for the cylinder"
- id: a-basic-0073
  class: basic
  intent: white-cylinder-into-black-bowl
  scene: a_held_desk_09
  command: "Move the white cylinder over to the black bowl and drop it in."
  expect: ok
  goal:
    - {"on": {object: white_cylinder, target: black_bowl}}
  ordered: false
  note: "one bowl; 'can', 'tube' used for the cylinder"
- id: a-basic-0074
  class: basic
  intent: white-cylinder-into-black-bowl
  scene: a_held_desk_09
  command: "white cylinder -> black bowl, thanks"
  expect: ok
  goal:
    - {"on": {object: white_cylinder, target: black_bowl}}
  ordered: false
  note: "one bowl; 'can', 'tube' used for the cylinder"
- id: a-basic-0075
  class: basic
  intent: push-pink-cube-up-10cm
  scene: a_held_desk_09
  command: "Push the pink cube 10 cm up."
  expect: ok
  goal:
    - {pushed: {object: pink_cube, direction: up, distance_m: 0.1}}
  ordered: false
  note: "up = image-up = world +x (away from the robot)"
- id: a-basic-0076
  class: basic
  intent: push-pink-cube-up-10cm
  scene: a_held_desk_09
  command: "push pink block up 10cm"
  expect: ok
  goal:
    - {pushed: {object: pink_cube, direction: up, distance_m: 0.1}}
  ordered: false
  note: "up = image-up = world +x (away from the robot)"
- id: a-basic-0077
  class: basic
  intent: push-pink-cube-up-10cm
  scene: a_held_desk_09
  command: "Could you slide the pink cube ten centimetres upwards in the picture?"
  expect: ok
  goal:
    - {pushed: {object: pink_cube, direction: up, distance_m: 0.1}}
  ordered: false
  note: "up = image-up = world +x (away from the robot)"
- id: a-basic-0078
  class: basic
  intent: push-pink-cube-up-10cm
  scene: a_held_desk_09
  command: "Shove the pink cube 10 cm away from the robot."
  expect: ok
  goal:
    - {pushed: {object: pink_cube, direction: up, distance_m: 0.1}}
  ordered: false
  note: "up = image-up = world +x (away from the robot)"
- id: a-basic-0079
  class: basic
  intent: push-pink-cube-up-10cm
  scene: a_held_desk_09
  command: "Nudge the pink block up by 100 mm, please."
  expect: ok
  goal:
    - {pushed: {object: pink_cube, direction: up, distance_m: 0.1}}
  ordered: false
  note: "up = image-up = world +x (away from the robot)"
- id: a-basic-0080
  class: basic
  intent: push-pink-cube-up-10cm
  scene: a_held_desk_09
  command: "Push the pink cube towards the top of the image, about 10 centimeters."
  expect: ok
  goal:
    - {pushed: {object: pink_cube, direction: up, distance_m: 0.1}}
  ordered: false
  note: "up = image-up = world +x (away from the robot)"
- id: a-basic-0081
  class: basic
  intent: push-pink-cube-up-10cm
  scene: a_held_desk_09
  command: "Please push the pink box 0.1 m up."
  expect: ok
  goal:
    - {pushed: {object: pink_cube, direction: up, distance_m: 0.1}}
  ordered: false
  note: "up = image-up = world +x (away from the robot)"
- id: a-basic-0082
  class: basic
  intent: push-pink-cube-up-10cm
  scene: a_held_desk_09
  command: "Give the pink cube a 10 cm push upward."
  expect: ok
  goal:
    - {pushed: {object: pink_cube, direction: up, distance_m: 0.1}}
  ordered: false
  note: "up = image-up = world +x (away from the robot)"
- id: a-basic-0083
  class: basic
  intent: push-pink-cube-up-10cm
  scene: a_held_desk_09
  command: "Push the pink cube up ten cm"
  expect: ok
  goal:
    - {pushed: {object: pink_cube, direction: up, distance_m: 0.1}}
  ordered: false
  note: "up = image-up = world +x (away from the robot)"
- id: a-basic-0084
  class: basic
  intent: push-pink-cube-up-10cm
  scene: a_held_desk_09
  command: "Can you push the pnik cube up by ten centimetres?"
  expect: ok
  goal:
    - {pushed: {object: pink_cube, direction: up, distance_m: 0.1}}
  ordered: false
  note: "up = image-up = world +x (away from the robot)"
