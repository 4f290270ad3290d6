# Corpus author a, class quantified, split held: hand-written commands, see ../README.md.

- id: a-quant-0065
  class: quantified
  intent: cubes-into-other-colour-bowl
  scene: a_held_panel_11
  command: "Put each cube into a bowl of another colour."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: purple_bowl}}
    - {"on": {object: purple_cube, target: yellow_bowl}}
  ordered: false
  note: "two cubes, two bowls: 'another colour' leaves one way"
- id: a-quant-0066
  class: quantified
  intent: cubes-into-other-colour-bowl
  scene: a_held_panel_11
  command: "every cube into a bowl that's a different color"
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: purple_bowl}}
    - {"on": {object: purple_cube, target: yellow_bowl}}
  ordered: false
  note: "two cubes, two bowls: 'another colour' leaves one way"
- id: a-quant-0067
  class: quantified
  intent: cubes-into-other-colour-bowl
  scene: a_held_panel_11
  command: "Could you put each block in the bowl that does not match its colour?"
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: purple_bowl}}
    - {"on": {object: purple_cube, target: yellow_bowl}}
  ordered: false
  note: "two cubes, two bowls: 'another colour' leaves one way"
- id: a-quant-0068
  class: quantified
  intent: cubes-into-other-colour-bowl
  scene: a_held_panel_11
  command: "Swap them: each cube goes into the bowl of the other colour."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: purple_bowl}}
    - {"on": {object: purple_cube, target: yellow_bowl}}
  ordered: false
  note: "two cubes, two bowls: 'another colour' leaves one way"
- id: a-quant-0069
  class: quantified
  intent: cubes-into-other-colour-bowl
  scene: a_held_panel_11
  command: "Put the yellow cube in the purple bowl and the purple cube in the yellow bowl."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: purple_bowl}}
    - {"on": {object: purple_cube, target: yellow_bowl}}
  ordered: false
  note: "two cubes, two bowls: 'another colour' leaves one way"
- id: a-quant-0070
  class: quantified
  intent: cubes-into-other-colour-bowl
  scene: a_held_panel_11
  command: "Please place every cube in a dish of a different colour from its own."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: purple_bowl}}
    - {"on": {object: purple_cube, target: yellow_bowl}}
  ordered: false
  note: "two cubes, two bowls: 'another colour' leaves one way"
- id: a-quant-0071
  class: quantified
  intent: cubes-into-other-colour-bowl
  scene: a_held_panel_11
  command: "Each block into the non-matching bowl, please."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: purple_bowl}}
    - {"on": {object: purple_cube, target: yellow_bowl}}
  ordered: false
  note: "two cubes, two bowls: 'another colour' leaves one way"
- id: a-quant-0072
  class: quantified
  intent: cubes-into-other-colour-bowl
  scene: a_held_panel_11
  command: "Put both cubes in bowls of the opposite colour."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: purple_bowl}}
    - {"on": {object: purple_cube, target: yellow_bowl}}
  ordered: false
  note: "two cubes, two bowls: 'another colour' leaves one way"
- id: a-quant-0073
  class: quantified
  intent: cubes-into-other-colour-bowl
  scene: a_held_panel_11
  command: "Mismatch them: every cube into a bowl whose colour differs from the cube's."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: purple_bowl}}
    - {"on": {object: purple_cube, target: yellow_bowl}}
  ordered: false
  note: "two cubes, two bowls: 'another colour' leaves one way"
- id: a-quant-0074
  class: quantified
  intent: cubes-into-other-colour-bowl
  scene: a_held_panel_11
  command: "Put each cube into a bowl of a diferent colour."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: purple_bowl}}
    - {"on": {object: purple_cube, target: yellow_bowl}}
  ordered: false
  note: "two cubes, two bowls: 'another colour' leaves one way"
- id: a-quant-0075
  class: quantified
  intent: all-green-cubes-onto-blue-plate
  scene: a_held_stack_10
  command: "Put all the green cubes on the blue plate."
  expect: ok
  goal:
    - {"on": {object: green_large, target: blue_plate}}
    - {"on": {object: green_medium, target: blue_plate}}
    - {"on": {object: green_small, target: blue_plate}}
  ordered: false
  note: "the red cube is not green: it stays"
- id: a-quant-0076
  class: quantified
  intent: all-green-cubes-onto-blue-plate
  scene: a_held_stack_10
  command: "every green block onto the blue plate"
  expect: ok
  goal:
    - {"on": {object: green_large, target: blue_plate}}
    - {"on": {object: green_medium, target: blue_plate}}
    - {"on": {object: green_small, target: blue_plate}}
  ordered: false
  note: "the red cube is not green: it stays"
- id: a-quant-0077
  class: quantified
  intent: all-green-cubes-onto-blue-plate
  scene: a_held_stack_10
  command: "Could you move each of the green cubes onto the blue disc?"
  expect: ok
  goal:
    - {"on": {object: green_large, target: blue_plate}}
    - {"on": {object: green_medium, target: blue_plate}}
    - {"on": {object: green_small, target: blue_plate}}
  ordered: false
  note: "the red cube is not green: it stays"
- id: a-quant-0078
  class: quantified
  intent: all-green-cubes-onto-blue-plate
  scene: a_held_stack_10
  command: "Place the three green cubes on the blue plate, please."
  expect: ok
  goal:
    - {"on": {object: green_large, target: blue_plate}}
    - {"on": {object: green_medium, target: blue_plate}}
    - {"on": {object: green_small, target: blue_plate}}
  ordered: false
  note: "the red cube is not green: it stays"
- id: a-quant-0079
  class: quantified
  intent: all-green-cubes-onto-blue-plate
  scene: a_held_stack_10
  command: "All green cubes go on the blue plate."
  expect: ok
  goal:
    - {"on": {object: green_large, target: blue_plate}}
    - {"on": {object: green_medium, target: blue_plate}}
    - {"on": {object: green_small, target: blue_plate}}
  ordered: false
  note: "the red cube is not green: it stays"
- id: a-quant-0080
  class: quantified
  intent: all-green-cubes-onto-blue-plate
  scene: a_held_stack_10
  command: "Put every green cube, big and small, on the plate."
  expect: ok
  goal:
    - {"on": {object: green_large, target: blue_plate}}
    - {"on": {object: green_medium, target: blue_plate}}
    - {"on": {object: green_small, target: blue_plate}}
  ordered: false
  note: "the red cube is not green: it stays"
- id: a-quant-0081
  class: quantified
  intent: all-green-cubes-onto-blue-plate
  scene: a_held_stack_10
  command: "I'd like all 3 green blocks on the blue plate."
  expect: ok
  goal:
    - {"on": {object: green_large, target: blue_plate}}
    - {"on": {object: green_medium, target: blue_plate}}
    - {"on": {object: green_small, target: blue_plate}}
  ordered: false
  note: "the red cube is not green: it stays"
- id: a-quant-0082
  class: quantified
  intent: all-green-cubes-onto-blue-plate
  scene: a_held_stack_10
  command: "Please gather the green cubes on the blue plate."
  expect: ok
  goal:
    - {"on": {object: green_large, target: blue_plate}}
    - {"on": {object: green_medium, target: blue_plate}}
    - {"on": {object: green_small, target: blue_plate}}
  ordered: false
  note: "the red cube is not green: it stays"
- id: a-quant-0083
  class: quantified
  intent: all-green-cubes-onto-blue-plate
  scene: a_held_stack_10
  command: "Move all of the green boxes to the blue plate."
  expect: ok
  goal:
    - {"on": {object: green_large, target: blue_plate}}
    - {"on": {object: green_medium, target: blue_plate}}
    - {"on": {object: green_small, target: blue_plate}}
  ordered: false
  note: "the red cube is not green: it stays"
- id: a-quant-0084
  class: quantified
  intent: all-green-cubes-onto-blue-plate
  scene: a_held_stack_10
  command: "Put all green cubes on the blu plate"
  expect: ok
  goal:
    - {"on": {object: green_large, target: blue_plate}}
    - {"on": {object: green_medium, target: blue_plate}}
    - {"on": {object: green_small, target: blue_plate}}
  ordered: false
  note: "the red cube is not green: it stays"
