# Author b, class discourse, split dev: 98 entries.
- id: b-disc-0001
  class: discourse
  intent: press-red-green-bowl-home
  scene: b_desk_buttons
  command: "First press the red button. Then put the green cube in the bowl. Finally go home."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: true
- id: b-disc-0002
  class: discourse
  intent: press-red-green-bowl-home
  scene: b_desk_buttons
  command: "press the red button, then move the green block into the white bowl and finally return home"
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: true
- id: b-disc-0003
  class: discourse
  intent: press-red-green-bowl-home
  scene: b_desk_buttons
  command: "Start by pressing the red knob; after that, drop the green cube into the bowl; end at the home position."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: true
- id: b-disc-0004
  class: discourse
  intent: press-red-green-bowl-home
  scene: b_desk_buttons
  command: "Could you first push the red button, then place the green cube in the bowl, and go back home at the end?"
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: true
- id: b-disc-0005
  class: discourse
  intent: press-red-green-bowl-home
  scene: b_desk_buttons
  command: "Red button first. Next, green cube into the bowl. Last, home."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: true
- id: b-disc-0006
  class: discourse
  intent: press-red-green-bowl-home
  scene: b_desk_buttons
  command: "Please press the red button, afterwards put the green cube into the dish, and then go to home."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: true
- id: b-disc-0007
  class: discourse
  intent: press-red-green-bowl-home
  scene: b_desk_buttons
  command: "First, press the red button. Second, put the green block in the bowl. Third, return to the home pose."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: true
- id: b-disc-0008
  class: discourse
  intent: press-red-green-bowl-home
  scene: b_desk_buttons
  command: "press red button > green cube in bowl > home"
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: true
- id: b-disc-0009
  class: discourse
  intent: press-red-green-bowl-home
  scene: b_desk_buttons
  command: "Frist the red button, after it the green block into the bowl, home at the end."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: true
- id: b-disc-0010
  class: discourse
  intent: press-red-green-bowl-home
  scene: b_desk_buttons
  command: "I'd like you to hit the red button, then put the green cube in the white bowl; once that's done, head home."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: true
- id: b-disc-0011
  class: discourse
  intent: press-red-green-bowl-home
  scene: b_desk_buttons
  command: "After pressing the red button, put the green cube in the bowl, and finish by going home."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 1}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: true
- id: b-disc-0012
  class: discourse
  intent: home-first-small-red-on-plate
  scene: b_desk_buttons
  command: "Go home first, then put the small red cube on the plate."
  expect: ok
  goal:
    - {home: first}
    - {'on': {object: red_cube_small, target: plate}}
  ordered: true
- id: b-disc-0013
  class: discourse
  intent: home-first-small-red-on-plate
  scene: b_desk_buttons
  command: "go to home position and then place the little red block on the blue plate"
  expect: ok
  goal:
    - {home: first}
    - {'on': {object: red_cube_small, target: plate}}
  ordered: true
- id: b-disc-0014
  class: discourse
  intent: home-first-small-red-on-plate
  scene: b_desk_buttons
  command: "Before anything else, return home. After that, move the small red cube onto the plate."
  expect: ok
  goal:
    - {home: first}
    - {'on': {object: red_cube_small, target: plate}}
  ordered: true
- id: b-disc-0015
  class: discourse
  intent: home-first-small-red-on-plate
  scene: b_desk_buttons
  command: "Start from the home pose, then put the smaller red cube on the blue disc."
  expect: ok
  goal:
    - {home: first}
    - {'on': {object: red_cube_small, target: plate}}
  ordered: true
- id: b-disc-0016
  class: discourse
  intent: home-first-small-red-on-plate
  scene: b_desk_buttons
  command: "Home first please. Then the small red cube goes on the plate."
  expect: ok
  goal:
    - {home: first}
    - {'on': {object: red_cube_small, target: plate}}
  ordered: true
- id: b-disc-0017
  class: discourse
  intent: home-first-small-red-on-plate
  scene: b_desk_buttons
  command: "First go home; next, set the small red cube on the plate."
  expect: ok
  goal:
    - {home: first}
    - {'on': {object: red_cube_small, target: plate}}
  ordered: true
- id: b-disc-0018
  class: discourse
  intent: home-first-small-red-on-plate
  scene: b_desk_buttons
  command: "Could you go back home and afterwards put the tiny red cube onto the blue plate?"
  expect: ok
  goal:
    - {home: first}
    - {'on': {object: red_cube_small, target: plate}}
  ordered: true
- id: b-disc-0019
  class: discourse
  intent: home-first-small-red-on-plate
  scene: b_desk_buttons
  command: "home, then small red cube on plate"
  expect: ok
  goal:
    - {home: first}
    - {'on': {object: red_cube_small, target: plate}}
  ordered: true
- id: b-disc-0020
  class: discourse
  intent: home-first-small-red-on-plate
  scene: b_desk_buttons
  command: "go back hom before you put the small red cube on the blue plate"
  expect: ok
  goal:
    - {home: first}
    - {'on': {object: red_cube_small, target: plate}}
  ordered: true
- id: b-disc-0021
  class: discourse
  intent: home-first-small-red-on-plate
  scene: b_desk_buttons
  command: "Begin at home. Once you're there, pick up the small red block and place it on the plate."
  expect: ok
  goal:
    - {home: first}
    - {'on': {object: red_cube_small, target: plate}}
  ordered: true
- id: b-disc-0022
  class: discourse
  intent: home-first-small-red-on-plate
  scene: b_desk_buttons
  command: "Return to the home position first, then take the smaller of the red cubes and put it on the plate."
  expect: ok
  goal:
    - {home: first}
    - {'on': {object: red_cube_small, target: plate}}
  ordered: true
- id: b-disc-0023
  class: discourse
  intent: big-red-tray-then-blue
  scene: b_desk_buttons
  command: "Pick up the big red cube. Put it in the tray. Then press the blue button."
  expect: ok
  goal:
    - {'on': {object: red_cube_big, target: tray}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: true
  note: "anaphora 'it' = the big red cube; the biggest cube is the 4.5 cm red one"
- id: b-disc-0024
  class: discourse
  intent: big-red-tray-then-blue
  scene: b_desk_buttons
  command: "grab the large red block and drop it in the grey tray, after that press the blue button"
  expect: ok
  goal:
    - {'on': {object: red_cube_big, target: tray}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: true
  note: "anaphora 'it' = the big red cube; the biggest cube is the 4.5 cm red one"
- id: b-disc-0025
  class: discourse
  intent: big-red-tray-then-blue
  scene: b_desk_buttons
  command: "Take the bigger red cube and place it in the tray; once it's there, press the blue knob."
  expect: ok
  goal:
    - {'on': {object: red_cube_big, target: tray}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: true
  note: "anaphora 'it' = the big red cube; the biggest cube is the 4.5 cm red one"
- id: b-disc-0026
  class: discourse
  intent: big-red-tray-then-blue
  scene: b_desk_buttons
  command: "Pick the big red cube up, put it into the bin, and then push the blue button."
  expect: ok
  goal:
    - {'on': {object: red_cube_big, target: tray}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: true
  note: "anaphora 'it' = the big red cube; the biggest cube is the 4.5 cm red one"
- id: b-disc-0027
  class: discourse
  intent: big-red-tray-then-blue
  scene: b_desk_buttons
  command: "The large red cube: put it in the tray. Afterwards, press the blue button."
  expect: ok
  goal:
    - {'on': {object: red_cube_big, target: tray}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: true
  note: "anaphora 'it' = the big red cube; the biggest cube is the 4.5 cm red one"
- id: b-disc-0028
  class: discourse
  intent: big-red-tray-then-blue
  scene: b_desk_buttons
  command: "First take the big one of the two red cubes and put it in the tray. Then press blue."
  expect: ok
  goal:
    - {'on': {object: red_cube_big, target: tray}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: true
  note: "anaphora 'it' = the big red cube; the biggest cube is the 4.5 cm red one"
- id: b-disc-0029
  class: discourse
  intent: big-red-tray-then-blue
  scene: b_desk_buttons
  command: "Lift the biggest cube, set it down in the tray, and press the blue button after that."
  expect: ok
  goal:
    - {'on': {object: red_cube_big, target: tray}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: true
  note: "anaphora 'it' = the big red cube; the biggest cube is the 4.5 cm red one"
- id: b-disc-0030
  class: discourse
  intent: big-red-tray-then-blue
  scene: b_desk_buttons
  command: "big red cube -> trya, then blue button"
  expect: ok
  goal:
    - {'on': {object: red_cube_big, target: tray}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: true
  note: "anaphora 'it' = the big red cube; the biggest cube is the 4.5 cm red one"
- id: b-disc-0031
  class: discourse
  intent: big-red-tray-then-blue
  scene: b_desk_buttons
  command: "Could you move the large red block into the gray container and then press the blue button, please?"
  expect: ok
  goal:
    - {'on': {object: red_cube_big, target: tray}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: true
  note: "anaphora 'it' = the big red cube; the biggest cube is the 4.5 cm red one"
- id: b-disc-0032
  class: discourse
  intent: big-red-tray-then-blue
  scene: b_desk_buttons
  command: "Put the big red cube in the tray. When it's in, press the blue button."
  expect: ok
  goal:
    - {'on': {object: red_cube_big, target: tray}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: true
  note: "anaphora 'it' = the big red cube; the biggest cube is the 4.5 cm red one"
- id: b-disc-0033
  class: discourse
  intent: big-red-tray-then-blue
  scene: b_desk_buttons
  command: "Take the big red block. Drop it into the tray. Now press the blue button."
  expect: ok
  goal:
    - {'on': {object: red_cube_big, target: tray}}
    - {pressed: {button: blue_button, times: 1}}
  ordered: true
  note: "anaphora 'it' = the big red cube; the biggest cube is the 4.5 cm red one"
- id: b-disc-0034
  class: discourse
  intent: yellow-then-green-into-pink-bowl
  scene: b_kitchen
  command: "Put the yellow cube in the pink bowl, and after that put the green one in there too."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: pink_bowl}}
    - {'on': {object: green_cube, target: pink_bowl}}
  ordered: true
  note: "'in it too' / 'there' = the pink bowl (right bowl)"
- id: b-disc-0035
  class: discourse
  intent: yellow-then-green-into-pink-bowl
  scene: b_kitchen
  command: "first drop the yellow block into the pink bowl, then the green block into the same bowl"
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: pink_bowl}}
    - {'on': {object: green_cube, target: pink_bowl}}
  ordered: true
  note: "'in it too' / 'there' = the pink bowl (right bowl)"
- id: b-disc-0036
  class: discourse
  intent: yellow-then-green-into-pink-bowl
  scene: b_kitchen
  command: "Place the yellow cube in the pink dish. Then put the green cube in it as well."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: pink_bowl}}
    - {'on': {object: green_cube, target: pink_bowl}}
  ordered: true
  note: "'in it too' / 'there' = the pink bowl (right bowl)"
- id: b-disc-0037
  class: discourse
  intent: yellow-then-green-into-pink-bowl
  scene: b_kitchen
  command: "Start with the yellow cube: into the pink bowl. Next the green cube, same bowl."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: pink_bowl}}
    - {'on': {object: green_cube, target: pink_bowl}}
  ordered: true
  note: "'in it too' / 'there' = the pink bowl (right bowl)"
- id: b-disc-0038
  class: discourse
  intent: yellow-then-green-into-pink-bowl
  scene: b_kitchen
  command: "Could you put the yellow cube in the pink bowl and afterwards the green cube in the same bowl?"
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: pink_bowl}}
    - {'on': {object: green_cube, target: pink_bowl}}
  ordered: true
  note: "'in it too' / 'there' = the pink bowl (right bowl)"
- id: b-disc-0039
  class: discourse
  intent: yellow-then-green-into-pink-bowl
  scene: b_kitchen
  command: "yellow cube into pink bowl, then green cube into it too"
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: pink_bowl}}
    - {'on': {object: green_cube, target: pink_bowl}}
  ordered: true
  note: "'in it too' / 'there' = the pink bowl (right bowl)"
- id: b-disc-0040
  class: discourse
  intent: yellow-then-green-into-pink-bowl
  scene: b_kitchen
  command: "Put the yellow cube into the pink bowl. Once that's done, put the green cube into that bowl too."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: pink_bowl}}
    - {'on': {object: green_cube, target: pink_bowl}}
  ordered: true
  note: "'in it too' / 'there' = the pink bowl (right bowl)"
- id: b-disc-0041
  class: discourse
  intent: yellow-then-green-into-pink-bowl
  scene: b_kitchen
  command: "Move the yellow cube into the pink bowl first; the green cube follows it into the same bowl."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: pink_bowl}}
    - {'on': {object: green_cube, target: pink_bowl}}
  ordered: true
  note: "'in it too' / 'there' = the pink bowl (right bowl)"
- id: b-disc-0042
  class: discourse
  intent: yellow-then-green-into-pink-bowl
  scene: b_kitchen
  command: "The pink bowl should get the yellow cube first and the gren cube second."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: pink_bowl}}
    - {'on': {object: green_cube, target: pink_bowl}}
  ordered: true
  note: "'in it too' / 'there' = the pink bowl (right bowl)"
- id: b-disc-0043
  class: discourse
  intent: yellow-then-green-into-pink-bowl
  scene: b_kitchen
  command: "First the yellow block goes into the pink bowl, then the green block joins it there."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: pink_bowl}}
    - {'on': {object: green_cube, target: pink_bowl}}
  ordered: true
  note: "'in it too' / 'there' = the pink bowl (right bowl)"
- id: b-disc-0044
  class: discourse
  intent: yellow-then-green-into-pink-bowl
  scene: b_kitchen
  command: "Please place the yellow cube in the bowl on the right, and then put the green cube in that bowl as well."
  expect: ok
  goal:
    - {'on': {object: yellow_cube, target: pink_bowl}}
    - {'on': {object: green_cube, target: pink_bowl}}
  ordered: true
  note: "'in it too' / 'there' = the pink bowl (right bowl)"
- id: b-disc-0045
  class: discourse
  intent: push-cylinder-then-press-twice
  scene: b_kitchen
  command: "Push the blue cylinder 5 cm to the right. Afterwards press the orange button twice."
  expect: ok
  goal:
    - {pushed: {direction: right, distance_m: 0.05, object: blue_cylinder}}
    - {pressed: {button: orange_button, times: 2}}
  ordered: true
- id: b-disc-0046
  class: discourse
  intent: push-cylinder-then-press-twice
  scene: b_kitchen
  command: "shove the blue cylinder five centimetres right, then press the orange button two times"
  expect: ok
  goal:
    - {pushed: {direction: right, distance_m: 0.05, object: blue_cylinder}}
    - {pressed: {button: orange_button, times: 2}}
  ordered: true
- id: b-disc-0047
  class: discourse
  intent: push-cylinder-then-press-twice
  scene: b_kitchen
  command: "First slide the blue cylinder 50 mm to the right; after that, hit the orange knob twice."
  expect: ok
  goal:
    - {pushed: {direction: right, distance_m: 0.05, object: blue_cylinder}}
    - {pressed: {button: orange_button, times: 2}}
  ordered: true
- id: b-disc-0048
  class: discourse
  intent: push-cylinder-then-press-twice
  scene: b_kitchen
  command: "Could you push the blue cylinder right by 0.05 m and then press the orange button 2 times?"
  expect: ok
  goal:
    - {pushed: {direction: right, distance_m: 0.05, object: blue_cylinder}}
    - {pressed: {button: orange_button, times: 2}}
  ordered: true
- id: b-disc-0049
  class: discourse
  intent: push-cylinder-then-press-twice
  scene: b_kitchen
  command: "Blue cylinder: push it right 5cm. Then orange button, two presses."
  expect: ok
  goal:
    - {pushed: {direction: right, distance_m: 0.05, object: blue_cylinder}}
    - {pressed: {button: orange_button, times: 2}}
  ordered: true
- id: b-disc-0050
  class: discourse
  intent: push-cylinder-then-press-twice
  scene: b_kitchen
  command: "Push the blue cylinder five centimeters to the right and, once done, press the orange button twice."
  expect: ok
  goal:
    - {pushed: {direction: right, distance_m: 0.05, object: blue_cylinder}}
    - {pressed: {button: orange_button, times: 2}}
  ordered: true
- id: b-disc-0051
  class: discourse
  intent: push-cylinder-then-press-twice
  scene: b_kitchen
  command: "Nudge the blue cylinder 5 cm rightwards, then double-press the orange button."
  expect: ok
  goal:
    - {pushed: {direction: right, distance_m: 0.05, object: blue_cylinder}}
    - {pressed: {button: orange_button, times: 2}}
  ordered: true
- id: b-disc-0052
  class: discourse
  intent: push-cylinder-then-press-twice
  scene: b_kitchen
  command: "blue cyllinder: push right 5cm; orange button: press 2x, in that order"
  expect: ok
  goal:
    - {pushed: {direction: right, distance_m: 0.05, object: blue_cylinder}}
    - {pressed: {button: orange_button, times: 2}}
  ordered: true
- id: b-disc-0053
  class: discourse
  intent: push-cylinder-then-press-twice
  scene: b_kitchen
  command: "Start by pushing the blue cylinder to the right by five cm. Follow that with two presses of the orange button."
  expect: ok
  goal:
    - {pushed: {direction: right, distance_m: 0.05, object: blue_cylinder}}
    - {pressed: {button: orange_button, times: 2}}
  ordered: true
- id: b-disc-0054
  class: discourse
  intent: push-cylinder-then-press-twice
  scene: b_kitchen
  command: "The blue can wants pushing 5 cm to the right; when it has moved, give the orange button two presses."
  expect: ok
  goal:
    - {pushed: {direction: right, distance_m: 0.05, object: blue_cylinder}}
    - {pressed: {button: orange_button, times: 2}}
  ordered: true
- id: b-disc-0055
  class: discourse
  intent: push-cylinder-then-press-twice
  scene: b_kitchen
  command: "Move the blue cylinder right by pushing it 5 centimetres, then press the orange button twice."
  expect: ok
  goal:
    - {pushed: {direction: right, distance_m: 0.05, object: blue_cylinder}}
    - {pressed: {button: orange_button, times: 2}}
  ordered: true
- id: b-disc-0056
  class: discourse
  intent: green-on-plate-yellow-on-green
  scene: b_kitchen
  command: "Put the green cube on the plate. Then put the yellow cube on top of it."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: white_plate}}
    - {'on': {object: yellow_cube, target: green_cube}}
  ordered: true
  note: "'it' = the green cube (now on the plate)"
- id: b-disc-0057
  class: discourse
  intent: green-on-plate-yellow-on-green
  scene: b_kitchen
  command: "place the green block on the white plate and then stack the yellow block on it"
  expect: ok
  goal:
    - {'on': {object: green_cube, target: white_plate}}
    - {'on': {object: yellow_cube, target: green_cube}}
  ordered: true
  note: "'it' = the green cube (now on the plate)"
- id: b-disc-0058
  class: discourse
  intent: green-on-plate-yellow-on-green
  scene: b_kitchen
  command: "First the green cube goes onto the white plate; after that, the yellow cube goes on the green one."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: white_plate}}
    - {'on': {object: yellow_cube, target: green_cube}}
  ordered: true
  note: "'it' = the green cube (now on the plate)"
- id: b-disc-0059
  class: discourse
  intent: green-on-plate-yellow-on-green
  scene: b_kitchen
  command: "Could you build a little tower on the white plate: green cube at the bottom, yellow cube on it?"
  expect: ok
  goal:
    - {'on': {object: green_cube, target: white_plate}}
    - {'on': {object: yellow_cube, target: green_cube}}
  ordered: true
  note: "'it' = the green cube (now on the plate)"
- id: b-disc-0060
  class: discourse
  intent: green-on-plate-yellow-on-green
  scene: b_kitchen
  command: "Green cube onto the plate. Yellow cube onto the green cube."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: white_plate}}
    - {'on': {object: yellow_cube, target: green_cube}}
  ordered: true
  note: "'it' = the green cube (now on the plate)"
- id: b-disc-0061
  class: discourse
  intent: green-on-plate-yellow-on-green
  scene: b_kitchen
  command: "Move the green cube to the white disc, then place the yellow cube on it."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: white_plate}}
    - {'on': {object: yellow_cube, target: green_cube}}
  ordered: true
  note: "'it' = the green cube (now on the plate)"
- id: b-disc-0062
  class: discourse
  intent: green-on-plate-yellow-on-green
  scene: b_kitchen
  command: "Put the green cube on the white plate; once it's there, stack the yellow cube on top."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: white_plate}}
    - {'on': {object: yellow_cube, target: green_cube}}
  ordered: true
  note: "'it' = the green cube (now on the plate)"
- id: b-disc-0063
  class: discourse
  intent: green-on-plate-yellow-on-green
  scene: b_kitchen
  command: "white plate gets the green cube, and then the yelow cube sits on the green cube"
  expect: ok
  goal:
    - {'on': {object: green_cube, target: white_plate}}
    - {'on': {object: yellow_cube, target: green_cube}}
  ordered: true
  note: "'it' = the green cube (now on the plate)"
- id: b-disc-0064
  class: discourse
  intent: green-on-plate-yellow-on-green
  scene: b_kitchen
  command: "Take the green block to the plate. Afterwards, the yellow block goes on top of that green block."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: white_plate}}
    - {'on': {object: yellow_cube, target: green_cube}}
  ordered: true
  note: "'it' = the green cube (now on the plate)"
- id: b-disc-0065
  class: discourse
  intent: green-on-plate-yellow-on-green
  scene: b_kitchen
  command: "Start by putting the green cube on the white plate, and then put the yellow one on it."
  expect: ok
  goal:
    - {'on': {object: green_cube, target: white_plate}}
    - {'on': {object: yellow_cube, target: green_cube}}
  ordered: true
  note: "'it' = the green cube (now on the plate)"
- id: b-disc-0066
  class: discourse
  intent: green-on-plate-yellow-on-green
  scene: b_kitchen
  command: "green cube on the plate, then yellow cube on it"
  expect: ok
  goal:
    - {'on': {object: green_cube, target: white_plate}}
    - {'on': {object: yellow_cube, target: green_cube}}
  ordered: true
  note: "'it' = the green cube (now on the plate)"
- id: b-disc-0067
  class: discourse
  intent: ring-three-then-nine-oclock
  scene: b_peg_circle8
  command: "First put a peg in the hole at 3 o'clock, then one in the hole at 9 o'clock."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 6]}}
  ordered: true
  note: "8 holes: 3 o'clock = hole 2, 9 o'clock = hole 6"
- id: b-disc-0068
  class: discourse
  intent: ring-three-then-nine-oclock
  scene: b_peg_circle8
  command: "fill the three o'clock hole first and then the nine o'clock hole"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 6]}}
  ordered: true
  note: "8 holes: 3 o'clock = hole 2, 9 o'clock = hole 6"
- id: b-disc-0069
  class: discourse
  intent: ring-three-then-nine-oclock
  scene: b_peg_circle8
  command: "Start with the hole at 3 o'clock on the ring; after that, the hole at 9 o'clock."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 6]}}
  ordered: true
  note: "8 holes: 3 o'clock = hole 2, 9 o'clock = hole 6"
- id: b-disc-0070
  class: discourse
  intent: ring-three-then-nine-oclock
  scene: b_peg_circle8
  command: "Put a peg in the right-most hole, then another one in the left-most hole."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 6]}}
  ordered: true
  note: "8 holes: 3 o'clock = hole 2, 9 o'clock = hole 6"
- id: b-disc-0071
  class: discourse
  intent: ring-three-then-nine-oclock
  scene: b_peg_circle8
  command: "Could you peg the 3 o'clock hole, and afterwards the 9 o'clock hole?"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 6]}}
  ordered: true
  note: "8 holes: 3 o'clock = hole 2, 9 o'clock = hole 6"
- id: b-disc-0072
  class: discourse
  intent: ring-three-then-nine-oclock
  scene: b_peg_circle8
  command: "3 o'clock hole first, 9 o'clock hole second."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 6]}}
  ordered: true
  note: "8 holes: 3 o'clock = hole 2, 9 o'clock = hole 6"
- id: b-disc-0073
  class: discourse
  intent: ring-three-then-nine-oclock
  scene: b_peg_circle8
  command: "Insert a peg at three o'clock. Then insert one at nine o'clock."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 6]}}
  ordered: true
  note: "8 holes: 3 o'clock = hole 2, 9 o'clock = hole 6"
- id: b-disc-0074
  class: discourse
  intent: ring-three-then-nine-oclock
  scene: b_peg_circle8
  command: "First fill the hole at 3 o'clock, then fill the one at 9 o'cock."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 6]}}
  ordered: true
  note: "8 holes: 3 o'clock = hole 2, 9 o'clock = hole 6"
- id: b-disc-0075
  class: discourse
  intent: ring-three-then-nine-oclock
  scene: b_peg_circle8
  command: "Put a peg into the ring's 3 o'clock hole, and when that's done, into its 9 o'clock hole."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 6]}}
  ordered: true
  note: "8 holes: 3 o'clock = hole 2, 9 o'clock = hole 6"
- id: b-disc-0076
  class: discourse
  intent: ring-three-then-nine-oclock
  scene: b_peg_circle8
  command: "Begin at the 3 o'clock hole with a peg, then do the 9 o'clock one."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 6]}}
  ordered: true
  note: "8 holes: 3 o'clock = hole 2, 9 o'clock = hole 6"
- id: b-disc-0077
  class: discourse
  intent: ring-three-then-nine-oclock
  scene: b_peg_circle8
  command: "Peg the hole at three o'clock on the round board; next, peg the one at nine."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 6]}}
  ordered: true
  note: "8 holes: 3 o'clock = hole 2, 9 o'clock = hole 6"
- id: b-disc-0078
  class: discourse
  intent: small-red-and-green-into-bowl-them-then-home
  scene: b_desk_buttons
  command: "Pick up the small red cube and the green cube and put them both in the bowl. Afterwards go home."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: bowl}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: false
  note: "'them' = the two cubes; the order between the cubes is free, home is last"
- id: b-disc-0079
  class: discourse
  intent: small-red-and-green-into-bowl-them-then-home
  scene: b_desk_buttons
  command: "take the little red block and the green block, drop them in the white bowl, then return home"
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: bowl}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: false
  note: "'them' = the two cubes; the order between the cubes is free, home is last"
- id: b-disc-0080
  class: discourse
  intent: small-red-and-green-into-bowl-them-then-home
  scene: b_desk_buttons
  command: "The small red cube and the green cube: put them into the bowl. When you're done with them, go home."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: bowl}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: false
  note: "'them' = the two cubes; the order between the cubes is free, home is last"
- id: b-disc-0081
  class: discourse
  intent: small-red-and-green-into-bowl-them-then-home
  scene: b_desk_buttons
  command: "Could you gather the green cube and the smaller red cube, place them in the bowl, and then head back home?"
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: bowl}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: false
  note: "'them' = the two cubes; the order between the cubes is free, home is last"
- id: b-disc-0082
  class: discourse
  intent: small-red-and-green-into-bowl-them-then-home
  scene: b_desk_buttons
  command: "Green cube and small red cube -> bowl. Then home."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: bowl}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: false
  note: "'them' = the two cubes; the order between the cubes is free, home is last"
- id: b-disc-0083
  class: discourse
  intent: small-red-and-green-into-bowl-them-then-home
  scene: b_desk_buttons
  command: "I'd like the small red cube and the green one in the white dish; after they're both in, go back to the home position."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: bowl}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: false
  note: "'them' = the two cubes; the order between the cubes is free, home is last"
- id: b-disc-0084
  class: discourse
  intent: small-red-and-green-into-bowl-them-then-home
  scene: b_desk_buttons
  command: "Put those two, the green cube and the tiny red one, into the bowl, and finish at home."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: bowl}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: false
  note: "'them' = the two cubes; the order between the cubes is free, home is last"
- id: b-disc-0085
  class: discourse
  intent: small-red-and-green-into-bowl-them-then-home
  scene: b_desk_buttons
  command: "Move the small red cube and the green cube into the bowl and then go hone."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: bowl}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: false
  note: "'them' = the two cubes; the order between the cubes is free, home is last"
- id: b-disc-0086
  class: discourse
  intent: small-red-and-green-into-bowl-them-then-home
  scene: b_desk_buttons
  command: "First get the small red and the green cubes into the bowl (any order), then go home."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: bowl}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: false
  note: "'them' = the two cubes; the order between the cubes is free, home is last"
- id: b-disc-0087
  class: discourse
  intent: small-red-and-green-into-bowl-them-then-home
  scene: b_desk_buttons
  command: "Both of them, the green block and the small red block, go in the bowl; home afterwards, please."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: bowl}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: false
  note: "'them' = the two cubes; the order between the cubes is free, home is last"
- id: b-disc-0088
  class: discourse
  intent: small-red-and-green-into-bowl-them-then-home
  scene: b_desk_buttons
  command: "Put the small red cube in the bowl, and the green cube too; once both are there, return home."
  expect: ok
  goal:
    - {'on': {object: red_cube_small, target: bowl}}
    - {'on': {object: green_cube, target: bowl}}
    - {home: last}
  ordered: false
  note: "'them' = the two cubes; the order between the cubes is free, home is last"
- id: b-disc-0089
  class: discourse
  intent: cube-into-yellow-bowl-ambiguous
  scene: b_kitchen
  command: "Put the cube in the yellow bowl, then press the button."
  expect: clarify
  ordered: false
  note: "two cubes (green, yellow): 'the cube' is ambiguous"
- id: b-disc-0090
  class: discourse
  intent: cube-into-yellow-bowl-ambiguous
  scene: b_kitchen
  command: "first drop the cube into the yellow bowl and then press the button"
  expect: clarify
  ordered: false
  note: "two cubes (green, yellow): 'the cube' is ambiguous"
- id: b-disc-0091
  class: discourse
  intent: cube-into-yellow-bowl-ambiguous
  scene: b_kitchen
  command: "Take the cube, put it in the yellow dish. After that press the orange button."
  expect: clarify
  ordered: false
  note: "two cubes (green, yellow): 'the cube' is ambiguous"
- id: b-disc-0092
  class: discourse
  intent: cube-into-yellow-bowl-ambiguous
  scene: b_kitchen
  command: "Could you put the block in the yellow bowl and afterwards hit the button?"
  expect: clarify
  ordered: false
  note: "two cubes (green, yellow): 'the cube' is ambiguous"
- id: b-disc-0093
  class: discourse
  intent: cube-into-yellow-bowl-ambiguous
  scene: b_kitchen
  command: "Cube into the yellow bowl, then button."
  expect: clarify
  ordered: false
  note: "two cubes (green, yellow): 'the cube' is ambiguous"
- id: b-disc-0094
  class: discourse
  intent: cube-into-yellow-bowl-ambiguous
  scene: b_kitchen
  command: "Pick up the cube. Put it in the left bowl. Then press the orange button."
  expect: clarify
  ordered: false
  note: "two cubes (green, yellow): 'the cube' is ambiguous"
- id: b-disc-0095
  class: discourse
  intent: cube-into-yellow-bowl-ambiguous
  scene: b_kitchen
  command: "Start by placing the cube in the yellow bowl; finish by pressing the button."
  expect: clarify
  ordered: false
  note: "two cubes (green, yellow): 'the cube' is ambiguous"
- id: b-disc-0096
  class: discourse
  intent: cube-into-yellow-bowl-ambiguous
  scene: b_kitchen
  command: "teh cube into the yellow dish and the button after that"
  expect: clarify
  ordered: false
  note: "two cubes (green, yellow): 'the cube' is ambiguous"
- id: b-disc-0097
  class: discourse
  intent: cube-into-yellow-bowl-ambiguous
  scene: b_kitchen
  command: "Move the cube over to the yellow bowl and then push the orange knob."
  expect: clarify
  ordered: false
  note: "two cubes (green, yellow): 'the cube' is ambiguous"
- id: b-disc-0098
  class: discourse
  intent: cube-into-yellow-bowl-ambiguous
  scene: b_kitchen
  command: "Please put the cube in the yellow bowl first, and then press the button once."
  expect: clarify
  ordered: false
  note: "two cubes (green, yellow): 'the cube' is ambiguous"
