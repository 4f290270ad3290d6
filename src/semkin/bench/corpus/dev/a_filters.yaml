# Corpus author a, class filters, split dev: hand-written commands, see ../README.md.

- id: a-filt-0001
  class: filters
  intent: cubes-left-of-button-into-bowl
  scene: a_lineup_06
  command: "Put the blocks that are left of the button into the pink bowl."
  expect: ok
  goal:
    - {"on": {object: red_small, target: pink_bowl}}
    - {"on": {object: blue_cube, target: pink_bowl}}
  ordered: false
  note: "left of the button (y > 0.04): red_small and blue_cube"
- id: a-filt-0002
  class: filters
  intent: cubes-left-of-button-into-bowl
  scene: a_lineup_06
  command: "cubes left of the button -> pink bowl"
  expect: ok
  goal:
    - {"on": {object: red_small, target: pink_bowl}}
    - {"on": {object: blue_cube, target: pink_bowl}}
  ordered: false
  note: "left of the button (y > 0.04): red_small and blue_cube"
- id: a-filt-0003
  class: filters
  intent: cubes-left-of-button-into-bowl
  scene: a_lineup_06
  command: "Could you put every cube lying to the left of the button in the pink bowl?"
  expect: ok
  goal:
    - {"on": {object: red_small, target: pink_bowl}}
    - {"on": {object: blue_cube, target: pink_bowl}}
  ordered: false
  note: "left of the button (y > 0.04): red_small and blue_cube"
- id: a-filt-0004
  class: filters
  intent: cubes-left-of-button-into-bowl
  scene: a_lineup_06
  command: "Move all the cubes on the left side of the button into the pink dish."
  expect: ok
  goal:
    - {"on": {object: red_small, target: pink_bowl}}
    - {"on": {object: blue_cube, target: pink_bowl}}
  ordered: false
  note: "left of the button (y > 0.04): red_small and blue_cube"
- id: a-filt-0005
  class: filters
  intent: cubes-left-of-button-into-bowl
  scene: a_lineup_06
  command: "Please place each block that's left of the blue button in the bowl."
  expect: ok
  goal:
    - {"on": {object: red_small, target: pink_bowl}}
    - {"on": {object: blue_cube, target: pink_bowl}}
  ordered: false
  note: "left of the button (y > 0.04): red_small and blue_cube"
- id: a-filt-0006
  class: filters
  intent: cubes-left-of-button-into-bowl
  scene: a_lineup_06
  command: "The cubes to the left of the button go into the pink bowl."
  expect: ok
  goal:
    - {"on": {object: red_small, target: pink_bowl}}
    - {"on": {object: blue_cube, target: pink_bowl}}
  ordered: false
  note: "left of the button (y > 0.04): red_small and blue_cube"
- id: a-filt-0007
  class: filters
  intent: cubes-left-of-button-into-bowl
  scene: a_lineup_06
  command: "Every cube which is further left than the button: into the pink bowl."
  expect: ok
  goal:
    - {"on": {object: red_small, target: pink_bowl}}
    - {"on": {object: blue_cube, target: pink_bowl}}
  ordered: false
  note: "left of the button (y > 0.04): red_small and blue_cube"
- id: a-filt-0008
  class: filters
  intent: cubes-left-of-button-into-bowl
  scene: a_lineup_06
  command: "Take the cubes left of the knob and drop them in the pink bowl."
  expect: ok
  goal:
    - {"on": {object: red_small, target: pink_bowl}}
    - {"on": {object: blue_cube, target: pink_bowl}}
  ordered: false
  note: "left of the button (y > 0.04): red_small and blue_cube"
- id: a-filt-0009
  class: filters
  intent: cubes-left-of-button-into-bowl
  scene: a_lineup_06
  command: "Put the cubes that are to the left of the button in the pink bowl"
  expect: ok
  goal:
    - {"on": {object: red_small, target: pink_bowl}}
    - {"on": {object: blue_cube, target: pink_bowl}}
  ordered: false
  note: "left of the button (y > 0.04): red_small and blue_cube"
- id: a-filt-0010
  class: filters
  intent: cubes-left-of-button-into-bowl
  scene: a_lineup_06
  command: "Put the blocks left of teh button in the pink bowl, please."
  expect: ok
  goal:
    - {"on": {object: red_small, target: pink_bowl}}
    - {"on": {object: blue_cube, target: pink_bowl}}
  ordered: false
  note: "left of the button (y > 0.04): red_small and blue_cube"
- id: a-filt-0011
  class: filters
  intent: cubes-left-of-button-into-bowl
  scene: a_lineup_06
  command: "Can you move whichever cubes are left of the button into the bowl?"
  expect: ok
  goal:
    - {"on": {object: red_small, target: pink_bowl}}
    - {"on": {object: blue_cube, target: pink_bowl}}
  ordered: false
  note: "left of the button (y > 0.04): red_small and blue_cube"
- id: a-filt-0012
  class: filters
  intent: rightmost-cube-into-bowl
  scene: a_lineup_06
  command: "Put the cube furthest to the right into the pink bowl."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: pink_bowl}}
  ordered: false
  note: "cubes by y: yellow -0.21 is the rightmost (the tray is not a cube)"
- id: a-filt-0013
  class: filters
  intent: rightmost-cube-into-bowl
  scene: a_lineup_06
  command: "rightmost block into the pink bowl"
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: pink_bowl}}
  ordered: false
  note: "cubes by y: yellow -0.21 is the rightmost (the tray is not a cube)"
- id: a-filt-0014
  class: filters
  intent: rightmost-cube-into-bowl
  scene: a_lineup_06
  command: "Could you put the right-most cube in the pink bowl?"
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: pink_bowl}}
  ordered: false
  note: "cubes by y: yellow -0.21 is the rightmost (the tray is not a cube)"
- id: a-filt-0015
  class: filters
  intent: rightmost-cube-into-bowl
  scene: a_lineup_06
  command: "Take the cube that's farthest right and drop it in the pink dish."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: pink_bowl}}
  ordered: false
  note: "cubes by y: yellow -0.21 is the rightmost (the tray is not a cube)"
- id: a-filt-0016
  class: filters
  intent: rightmost-cube-into-bowl
  scene: a_lineup_06
  command: "Please move the cube on the far right into the bowl."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: pink_bowl}}
  ordered: false
  note: "cubes by y: yellow -0.21 is the rightmost (the tray is not a cube)"
- id: a-filt-0017
  class: filters
  intent: rightmost-cube-into-bowl
  scene: a_lineup_06
  command: "The block furthest to the right goes in the pink bowl."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: pink_bowl}}
  ordered: false
  note: "cubes by y: yellow -0.21 is the rightmost (the tray is not a cube)"
- id: a-filt-0018
  class: filters
  intent: rightmost-cube-into-bowl
  scene: a_lineup_06
  command: "Put the cube nearest the right edge in the pink bowl."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: pink_bowl}}
  ordered: false
  note: "cubes by y: yellow -0.21 is the rightmost (the tray is not a cube)"
- id: a-filt-0019
  class: filters
  intent: rightmost-cube-into-bowl
  scene: a_lineup_06
  command: "Find the cube furthest right in the picture and put it in the pink bowl."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: pink_bowl}}
  ordered: false
  note: "cubes by y: yellow -0.21 is the rightmost (the tray is not a cube)"
- id: a-filt-0020
  class: filters
  intent: rightmost-cube-into-bowl
  scene: a_lineup_06
  command: "Move the right most cube into the pink bowl"
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: pink_bowl}}
  ordered: false
  note: "cubes by y: yellow -0.21 is the rightmost (the tray is not a cube)"
- id: a-filt-0021
  class: filters
  intent: rightmost-cube-into-bowl
  scene: a_lineup_06
  command: "Put the cube that is the most to the rigth into the bowl."
  expect: ok
  goal:
    - {"on": {object: yellow_cube, target: pink_bowl}}
  ordered: false
  note: "cubes by y: yellow -0.21 is the rightmost (the tray is not a cube)"
- id: a-filt-0022
  class: filters
  intent: second-cube-from-bottom-push-down
  scene: a_lineup_06
  command: "Push the second cube from the bottom 5 cm down."
  expect: ok
  goal:
    - {pushed: {object: red_small, direction: down, distance_m: 0.05}}
  ordered: false
  note: "cubes by x ascending: red_large 0.36, red_small 0.42 -> red_small; down = world -x"
- id: a-filt-0023
  class: filters
  intent: second-cube-from-bottom-push-down
  scene: a_lineup_06
  command: "second block from the bottom: push it down 5cm"
  expect: ok
  goal:
    - {pushed: {object: red_small, direction: down, distance_m: 0.05}}
  ordered: false
  note: "cubes by x ascending: red_large 0.36, red_small 0.42 -> red_small; down = world -x"
- id: a-filt-0024
  class: filters
  intent: second-cube-from-bottom-push-down
  scene: a_lineup_06
  command: "Could you push the second-lowest cube five centimetres downwards?"
  expect: ok
  goal:
    - {pushed: {object: red_small, direction: down, distance_m: 0.05}}
  ordered: false
  note: "cubes by x ascending: red_large 0.36, red_small 0.42 -> red_small; down = world -x"
- id: a-filt-0025
  class: filters
  intent: second-cube-from-bottom-push-down
  scene: a_lineup_06
  command: "Take the cube that's second from the bottom of the picture and push it 5 cm down."
  expect: ok
  goal:
    - {pushed: {object: red_small, direction: down, distance_m: 0.05}}
  ordered: false
  note: "cubes by x ascending: red_large 0.36, red_small 0.42 -> red_small; down = world -x"
- id: a-filt-0026
  class: filters
  intent: second-cube-from-bottom-push-down
  scene: a_lineup_06
  command: "Please nudge the second cube from the bottom down by 50 mm."
  expect: ok
  goal:
    - {pushed: {object: red_small, direction: down, distance_m: 0.05}}
  ordered: false
  note: "cubes by x ascending: red_large 0.36, red_small 0.42 -> red_small; down = world -x"
- id: a-filt-0027
  class: filters
  intent: second-cube-from-bottom-push-down
  scene: a_lineup_06
  command: "Slide the next-to-lowest cube 5 cm towards the bottom."
  expect: ok
  goal:
    - {pushed: {object: red_small, direction: down, distance_m: 0.05}}
  ordered: false
  note: "cubes by x ascending: red_large 0.36, red_small 0.42 -> red_small; down = world -x"
- id: a-filt-0028
  class: filters
  intent: second-cube-from-bottom-push-down
  scene: a_lineup_06
  command: "Push the 2nd cube from the bottom down five centimeters."
  expect: ok
  goal:
    - {pushed: {object: red_small, direction: down, distance_m: 0.05}}
  ordered: false
  note: "cubes by x ascending: red_large 0.36, red_small 0.42 -> red_small; down = world -x"
- id: a-filt-0029
  class: filters
  intent: second-cube-from-bottom-push-down
  scene: a_lineup_06
  command: "The second block counting from the bottom: push it down 5 cm."
  expect: ok
  goal:
    - {pushed: {object: red_small, direction: down, distance_m: 0.05}}
  ordered: false
  note: "cubes by x ascending: red_large 0.36, red_small 0.42 -> red_small; down = world -x"
- id: a-filt-0030
  class: filters
  intent: second-cube-from-bottom-push-down
  scene: a_lineup_06
  command: "Push the second cube from the botom down 5 cm"
  expect: ok
  goal:
    - {pushed: {object: red_small, direction: down, distance_m: 0.05}}
  ordered: false
  note: "cubes by x ascending: red_large 0.36, red_small 0.42 -> red_small; down = world -x"
- id: a-filt-0031
  class: filters
  intent: second-cube-from-bottom-push-down
  scene: a_lineup_06
  command: "Counting cubes from the bottom of the image, push the second one 0.05 m down."
  expect: ok
  goal:
    - {pushed: {object: red_small, direction: down, distance_m: 0.05}}
  ordered: false
  note: "cubes by x ascending: red_large 0.36, red_small 0.42 -> red_small; down = world -x"
- id: a-filt-0032
  class: filters
  intent: same-colour-as-button-into-tray
  scene: a_lineup_06
  command: "Put the cube that has the same colour as the button in the tray."
  expect: ok
  goal:
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
  note: "the button is blue; the only blue cube is blue_cube"
- id: a-filt-0033
  class: filters
  intent: same-colour-as-button-into-tray
  scene: a_lineup_06
  command: "cube same color as the button into the tray"
  expect: ok
  goal:
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
  note: "the button is blue; the only blue cube is blue_cube"
- id: a-filt-0034
  class: filters
  intent: same-colour-as-button-into-tray
  scene: a_lineup_06
  command: "Could you put the block that matches the button's colour into the grey tray?"
  expect: ok
  goal:
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
  note: "the button is blue; the only blue cube is blue_cube"
- id: a-filt-0035
  class: filters
  intent: same-colour-as-button-into-tray
  scene: a_lineup_06
  command: "Move the cube whose colour is the same as the button's to the tray."
  expect: ok
  goal:
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
  note: "the button is blue; the only blue cube is blue_cube"
- id: a-filt-0036
  class: filters
  intent: same-colour-as-button-into-tray
  scene: a_lineup_06
  command: "Please drop the cube that's the same colour as the knob into the bin."
  expect: ok
  goal:
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
  note: "the button is blue; the only blue cube is blue_cube"
- id: a-filt-0037
  class: filters
  intent: same-colour-as-button-into-tray
  scene: a_lineup_06
  command: "The block matching the button in colour goes in the tray."
  expect: ok
  goal:
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
  note: "the button is blue; the only blue cube is blue_cube"
- id: a-filt-0038
  class: filters
  intent: same-colour-as-button-into-tray
  scene: a_lineup_06
  command: "Put the cube coloured like the button into the tray."
  expect: ok
  goal:
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
  note: "the button is blue; the only blue cube is blue_cube"
- id: a-filt-0039
  class: filters
  intent: same-colour-as-button-into-tray
  scene: a_lineup_06
  command: "Put the cube with the same colour as the button in the gray tray"
  expect: ok
  goal:
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
  note: "the button is blue; the only blue cube is blue_cube"
- id: a-filt-0040
  class: filters
  intent: same-colour-as-button-into-tray
  scene: a_lineup_06
  command: "Find the cube that is the button's colour and put it in the tray."
  expect: ok
  goal:
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
  note: "the button is blue; the only blue cube is blue_cube"
- id: a-filt-0041
  class: filters
  intent: same-colour-as-button-into-tray
  scene: a_lineup_06
  command: "Put the cube of the same colur as the button in the tray."
  expect: ok
  goal:
    - {"on": {object: blue_cube, target: tray}}
  ordered: false
  note: "the button is blue; the only blue cube is blue_cube"
- id: a-filt-0042
  class: filters
  intent: smaller-orange-into-bowl
  scene: a_workbench_02
  command: "Put the smaller orange cube into the pink bowl."
  expect: ok
  goal:
    - {"on": {object: small_orange, target: pink_bowl}}
  ordered: false
  note: "orange cubes are 3 cm (small_orange) and 4.5 cm (large_orange)"
- id: a-filt-0043
  class: filters
  intent: smaller-orange-into-bowl
  scene: a_workbench_02
  command: "smaller of the two orange blocks -> pink bowl"
  expect: ok
  goal:
    - {"on": {object: small_orange, target: pink_bowl}}
  ordered: false
  note: "orange cubes are 3 cm (small_orange) and 4.5 cm (large_orange)"
- id: a-filt-0044
  class: filters
  intent: smaller-orange-into-bowl
  scene: a_workbench_02
  command: "Could you put the little orange cube in the pink bowl?"
  expect: ok
  goal:
    - {"on": {object: small_orange, target: pink_bowl}}
  ordered: false
  note: "orange cubes are 3 cm (small_orange) and 4.5 cm (large_orange)"
- id: a-filt-0045
  class: filters
  intent: smaller-orange-into-bowl
  scene: a_workbench_02
  command: "Take the smaller orange cube and drop it in the pink dish."
  expect: ok
  goal:
    - {"on": {object: small_orange, target: pink_bowl}}
  ordered: false
  note: "orange cubes are 3 cm (small_orange) and 4.5 cm (large_orange)"
- id: a-filt-0046
  class: filters
  intent: smaller-orange-into-bowl
  scene: a_workbench_02
  command: "Please move the less big of the orange cubes into the bowl."
  expect: ok
  goal:
    - {"on": {object: small_orange, target: pink_bowl}}
  ordered: false
  note: "orange cubes are 3 cm (small_orange) and 4.5 cm (large_orange)"
- id: a-filt-0047
  class: filters
  intent: smaller-orange-into-bowl
  scene: a_workbench_02
  command: "The smallest orange block goes in the pink bowl."
  expect: ok
  goal:
    - {"on": {object: small_orange, target: pink_bowl}}
  ordered: false
  note: "orange cubes are 3 cm (small_orange) and 4.5 cm (large_orange)"
- id: a-filt-0048
  class: filters
  intent: smaller-orange-into-bowl
  scene: a_workbench_02
  command: "Put the orange cube that is smaller into the pink bowl"
  expect: ok
  goal:
    - {"on": {object: small_orange, target: pink_bowl}}
  ordered: false
  note: "orange cubes are 3 cm (small_orange) and 4.5 cm (large_orange)"
- id: a-filt-0049
  class: filters
  intent: smaller-orange-into-bowl
  scene: a_workbench_02
  command: "Of the two orange cubes, put the small one in the pink bowl."
  expect: ok
  goal:
    - {"on": {object: small_orange, target: pink_bowl}}
  ordered: false
  note: "orange cubes are 3 cm (small_orange) and 4.5 cm (large_orange)"
- id: a-filt-0050
  class: filters
  intent: smaller-orange-into-bowl
  scene: a_workbench_02
  command: "Put the smaler orange cube in the bowl."
  expect: ok
  goal:
    - {"on": {object: small_orange, target: pink_bowl}}
  ordered: false
  note: "orange cubes are 3 cm (small_orange) and 4.5 cm (large_orange)"
- id: a-filt-0051
  class: filters
  intent: smaller-orange-into-bowl
  scene: a_workbench_02
  command: "Place the tinier orange block inside the pink bowl."
  expect: ok
  goal:
    - {"on": {object: small_orange, target: pink_bowl}}
  ordered: false
  note: "orange cubes are 3 cm (small_orange) and 4.5 cm (large_orange)"
- id: a-filt-0052
  class: filters
  intent: yellow-cube-left-of-button-missing
  scene: a_lineup_06
  command: "Put the yellow cube that is left of the button into the tray."
  expect: infeasible
  note: "the only yellow cube is right of the button; no yellow cube lies left of it"
- id: a-filt-0053
  class: filters
  intent: yellow-cube-left-of-button-missing
  scene: a_lineup_06
  command: "yellow block left of the button -> tray"
  expect: infeasible
  note: "the only yellow cube is right of the button; no yellow cube lies left of it"
- id: a-filt-0054
  class: filters
  intent: yellow-cube-left-of-button-missing
  scene: a_lineup_06
  command: "Could you put the yellow cube to the left of the button in the tray?"
  expect: infeasible
  note: "the only yellow cube is right of the button; no yellow cube lies left of it"
- id: a-filt-0055
  class: filters
  intent: yellow-cube-left-of-button-missing
  scene: a_lineup_06
  command: "Move the yellow cube on the left side of the button into the bin."
  expect: infeasible
  note: "the only yellow cube is right of the button; no yellow cube lies left of it"
- id: a-filt-0056
  class: filters
  intent: yellow-cube-left-of-button-missing
  scene: a_lineup_06
  command: "Please drop the yellow block lying left of the button into the grey tray."
  expect: infeasible
  note: "the only yellow cube is right of the button; no yellow cube lies left of it"
- id: a-filt-0057
  class: filters
  intent: yellow-cube-left-of-button-missing
  scene: a_lineup_06
  command: "The yellow cube left of the button goes in the tray."
  expect: infeasible
  note: "the only yellow cube is right of the button; no yellow cube lies left of it"
- id: a-filt-0058
  class: filters
  intent: yellow-cube-left-of-button-missing
  scene: a_lineup_06
  command: "Take the yellow cube that's to the button's left and put it in the tray."
  expect: infeasible
  note: "the only yellow cube is right of the button; no yellow cube lies left of it"
- id: a-filt-0059
  class: filters
  intent: yellow-cube-left-of-button-missing
  scene: a_lineup_06
  command: "Put the yellow cube which is on the left of the button in the tray"
  expect: infeasible
  note: "the only yellow cube is right of the button; no yellow cube lies left of it"
- id: a-filt-0060
  class: filters
  intent: yellow-cube-left-of-button-missing
  scene: a_lineup_06
  command: "Find the yellow box left of the knob and put it in the tray."
  expect: infeasible
  note: "the only yellow cube is right of the button; no yellow cube lies left of it"
- id: a-filt-0061
  class: filters
  intent: yellow-cube-left-of-button-missing
  scene: a_lineup_06
  command: "Put the yelow cube left of the button in the tray."
  expect: infeasible
  note: "the only yellow cube is right of the button; no yellow cube lies left of it"
- id: a-filt-0062
  class: filters
  intent: yellow-cube-left-of-button-missing
  scene: a_lineup_06
  command: "The yellow cube left of the blue button: into the tray, please."
  expect: infeasible
  note: "the only yellow cube is right of the button; no yellow cube lies left of it"
- id: a-filt-0063
  class: filters
  intent: yellow-cube-left-of-button-missing
  scene: a_lineup_06
  command: "Grab the yellow block that sits left of the button and drop it in the tray."
  expect: infeasible
  note: "the only yellow cube is right of the button; no yellow cube lies left of it"
- id: a-filt-0064
  class: filters
  intent: yellow-cube-left-of-button-missing
  scene: a_lineup_06
  command: "Can you move the yellow cube, the one left of the button, into the tray?"
  expect: infeasible
  note: "the only yellow cube is right of the button; no yellow cube lies left of it"
