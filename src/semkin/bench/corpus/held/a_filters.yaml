# Corpus author a, class filters, split held: hand-written commands, see ../README.md.

- id: a-filt-0065
  class: filters
  intent: cube-nearest-grey-box-into-bowl
  scene: a_held_desk_09
  command: "Put the cube closest to the grey box into the black bowl."
  expect: ok
  goal:
    - {"on": {object: pink_cube, target: black_bowl}}
  ordered: false
  note: "distances to the grey box: pink 0.14, orange 0.30, brown 0.34 m; the grey box itself is not a graspable cube"
- id: a-filt-0066
  class: filters
  intent: cube-nearest-grey-box-into-bowl
  scene: a_held_desk_09
  command: "block nearest the gray box -> black bowl"
  expect: ok
  goal:
    - {"on": {object: pink_cube, target: black_bowl}}
  ordered: false
  note: "distances to the grey box: pink 0.14, orange 0.30, brown 0.34 m; the grey box itself is not a graspable cube"
- id: a-filt-0067
  class: filters
  intent: cube-nearest-grey-box-into-bowl
  scene: a_held_desk_09
  command: "Could you put the cube that's nearest to the grey box in the black bowl?"
  expect: ok
  goal:
    - {"on": {object: pink_cube, target: black_bowl}}
  ordered: false
  note: "distances to the grey box: pink 0.14, orange 0.30, brown 0.34 m; the grey box itself is not a graspable cube"
- id: a-filt-0068
  class: filters
  intent: cube-nearest-grey-box-into-bowl
  scene: a_held_desk_09
  command: "Take whichever cube is closest to the big grey box and drop it into the bowl."
  expect: ok
  goal:
    - {"on": {object: pink_cube, target: black_bowl}}
  ordered: false
  note: "distances to the grey box: pink 0.14, orange 0.30, brown 0.34 m; the grey box itself is not a graspable cube"
- id: a-filt-0069
  class: filters
  intent: cube-nearest-grey-box-into-bowl
  scene: a_held_desk_09
  command: "Please drop the cube with the smallest distance to the grey box into the black dish."
  expect: ok
  goal:
    - {"on": {object: pink_cube, target: black_bowl}}
  ordered: false
  note: "distances to the grey box: pink 0.14, orange 0.30, brown 0.34 m; the grey box itself is not a graspable cube"
- id: a-filt-0070
  class: filters
  intent: cube-nearest-grey-box-into-bowl
  scene: a_held_desk_09
  command: "The cube nearest the gray box goes in the black bowl."
  expect: ok
  goal:
    - {"on": {object: pink_cube, target: black_bowl}}
  ordered: false
  note: "distances to the grey box: pink 0.14, orange 0.30, brown 0.34 m; the grey box itself is not a graspable cube"
- id: a-filt-0071
  class: filters
  intent: cube-nearest-grey-box-into-bowl
  scene: a_held_desk_09
  command: "Find the block closest to the grey box and put it in the black bowl."
  expect: ok
  goal:
    - {"on": {object: pink_cube, target: black_bowl}}
  ordered: false
  note: "distances to the grey box: pink 0.14, orange 0.30, brown 0.34 m; the grey box itself is not a graspable cube"
- id: a-filt-0072
  class: filters
  intent: cube-nearest-grey-box-into-bowl
  scene: a_held_desk_09
  command: "Put the cube closest to the grey box in the bowl"
  expect: ok
  goal:
    - {"on": {object: pink_cube, target: black_bowl}}
  ordered: false
  note: "distances to the grey box: pink 0.14, orange 0.30, brown 0.34 m; the grey box itself is not a graspable cube"
- id: a-filt-0073
  class: filters
  intent: cube-nearest-grey-box-into-bowl
  scene: a_held_desk_09
  command: "Put the cube that is the least far from the grey box into the black bowl."
  expect: ok
  goal:
    - {"on": {object: pink_cube, target: black_bowl}}
  ordered: false
  note: "distances to the grey box: pink 0.14, orange 0.30, brown 0.34 m; the grey box itself is not a graspable cube"
- id: a-filt-0074
  class: filters
  intent: cube-nearest-grey-box-into-bowl
  scene: a_held_desk_09
  command: "Put the cube clostest to the grey box in the black bowl."
  expect: ok
  goal:
    - {"on": {object: pink_cube, target: black_bowl}}
  ordered: false
  note: "distances to the grey box: pink 0.14, orange 0.30, brown 0.34 m; the grey box itself is not a graspable cube"
- id: a-filt-0075
  class: filters
  intent: smallest-cube-onto-grey-box
  scene: a_held_desk_09
  command: "Put the smallest cube on the grey box."
  expect: ok
  goal:
    - {"on": {object: brown_cube, target: gray_box}}
  ordered: false
  note: "cubes: brown 3, orange 3.5, pink 4 cm; the grey box is 7 cm and the target"
- id: a-filt-0076
  class: filters
  intent: smallest-cube-onto-grey-box
  scene: a_held_desk_09
  command: "smallest block onto the gray box"
  expect: ok
  goal:
    - {"on": {object: brown_cube, target: gray_box}}
  ordered: false
  note: "cubes: brown 3, orange 3.5, pink 4 cm; the grey box is 7 cm and the target"
- id: a-filt-0077
  class: filters
  intent: smallest-cube-onto-grey-box
  scene: a_held_desk_09
  command: "Could you place the tiniest cube on top of the grey box?"
  expect: ok
  goal:
    - {"on": {object: brown_cube, target: gray_box}}
  ordered: false
  note: "cubes: brown 3, orange 3.5, pink 4 cm; the grey box is 7 cm and the target"
- id: a-filt-0078
  class: filters
  intent: smallest-cube-onto-grey-box
  scene: a_held_desk_09
  command: "Take the littlest cube and set it on the big grey box."
  expect: ok
  goal:
    - {"on": {object: brown_cube, target: gray_box}}
  ordered: false
  note: "cubes: brown 3, orange 3.5, pink 4 cm; the grey box is 7 cm and the target"
- id: a-filt-0079
  class: filters
  intent: smallest-cube-onto-grey-box
  scene: a_held_desk_09
  command: "Please put the smallest of the cubes on the grey box."
  expect: ok
  goal:
    - {"on": {object: brown_cube, target: gray_box}}
  ordered: false
  note: "cubes: brown 3, orange 3.5, pink 4 cm; the grey box is 7 cm and the target"
- id: a-filt-0080
  class: filters
  intent: smallest-cube-onto-grey-box
  scene: a_held_desk_09
  command: "The smallest block goes on top of the gray box."
  expect: ok
  goal:
    - {"on": {object: brown_cube, target: gray_box}}
  ordered: false
  note: "cubes: brown 3, orange 3.5, pink 4 cm; the grey box is 7 cm and the target"
- id: a-filt-0081
  class: filters
  intent: smallest-cube-onto-grey-box
  scene: a_held_desk_09
  command: "Find the smallest cube and stack it on the grey box."
  expect: ok
  goal:
    - {"on": {object: brown_cube, target: gray_box}}
  ordered: false
  note: "cubes: brown 3, orange 3.5, pink 4 cm; the grey box is 7 cm and the target"
- id: a-filt-0082
  class: filters
  intent: smallest-cube-onto-grey-box
  scene: a_held_desk_09
  command: "Put the smallest cube on top of the grey box"
  expect: ok
  goal:
    - {"on": {object: brown_cube, target: gray_box}}
  ordered: false
  note: "cubes: brown 3, orange 3.5, pink 4 cm; the grey box is 7 cm and the target"
- id: a-filt-0083
  class: filters
  intent: smallest-cube-onto-grey-box
  scene: a_held_desk_09
  command: "Put the smalest cube onto the grey box."
  expect: ok
  goal:
    - {"on": {object: brown_cube, target: gray_box}}
  ordered: false
  note: "cubes: brown 3, orange 3.5, pink 4 cm; the grey box is 7 cm and the target"
- id: a-filt-0084
  class: filters
  intent: smallest-cube-onto-grey-box
  scene: a_held_desk_09
  command: "Place the cube that's smaller than all the others on the grey box."
  expect: ok
  goal:
    - {"on": {object: brown_cube, target: gray_box}}
  ordered: false
  note: "cubes: brown 3, orange 3.5, pink 4 cm; the grey box is 7 cm and the target"
