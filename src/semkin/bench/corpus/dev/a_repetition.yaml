# Corpus author a, class repetition, split dev: hand-written commands, see ../README.md.

- id: a-rep-0001
  class: repetition
  intent: press-red-twice
  scene: a_buttons_07
  command: "Press the red button twice."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
  ordered: false
- id: a-rep-0002
  class: repetition
  intent: press-red-twice
  scene: a_buttons_07
  command: "press red button 2 times"
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
  ordered: false
- id: a-rep-0003
  class: repetition
  intent: press-red-twice
  scene: a_buttons_07
  command: "Could you press the red button two times?"
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
  ordered: false
- id: a-rep-0004
  class: repetition
  intent: press-red-twice
  scene: a_buttons_07
  command: "Hit the red button twice, please."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
  ordered: false
- id: a-rep-0005
  class: repetition
  intent: press-red-twice
  scene: a_buttons_07
  command: "Push the red knob 2x."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
  ordered: false
- id: a-rep-0006
  class: repetition
  intent: press-red-twice
  scene: a_buttons_07
  command: "Press the red button, two presses."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
  ordered: false
- id: a-rep-0007
  class: repetition
  intent: press-red-twice
  scene: a_buttons_07
  command: "Please give the red button two presses."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
  ordered: false
- id: a-rep-0008
  class: repetition
  intent: press-red-twice
  scene: a_buttons_07
  command: "Press the red buttn twice"
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
  ordered: false
- id: a-rep-0009
  class: repetition
  intent: press-red-twice
  scene: a_buttons_07
  command: "Double-press the red button."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
  ordered: false
- id: a-rep-0010
  class: repetition
  intent: press-red-twice
  scene: a_buttons_07
  command: "Press the red button two times in a row."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
  ordered: false
- id: a-rep-0011
  class: repetition
  intent: press-green-then-again
  scene: a_buttons_07
  command: "Press the green button. Then press it again."
  expect: ok
  goal:
    - {pressed: {button: green_button, times: 2}}
  ordered: false
- id: a-rep-0012
  class: repetition
  intent: press-green-then-again
  scene: a_buttons_07
  command: "press green, then once more"
  expect: ok
  goal:
    - {pressed: {button: green_button, times: 2}}
  ordered: false
- id: a-rep-0013
  class: repetition
  intent: press-green-then-again
  scene: a_buttons_07
  command: "Could you press the green button and then do it again?"
  expect: ok
  goal:
    - {pressed: {button: green_button, times: 2}}
  ordered: false
- id: a-rep-0014
  class: repetition
  intent: press-green-then-again
  scene: a_buttons_07
  command: "Push the green button, and afterwards push it one more time."
  expect: ok
  goal:
    - {pressed: {button: green_button, times: 2}}
  ordered: false
- id: a-rep-0015
  class: repetition
  intent: press-green-then-again
  scene: a_buttons_07
  command: "Press the green knob, then press it once more."
  expect: ok
  goal:
    - {pressed: {button: green_button, times: 2}}
  ordered: false
- id: a-rep-0016
  class: repetition
  intent: press-green-then-again
  scene: a_buttons_07
  command: "Hit the green button. Again."
  expect: ok
  goal:
    - {pressed: {button: green_button, times: 2}}
  ordered: false
- id: a-rep-0017
  class: repetition
  intent: press-green-then-again
  scene: a_buttons_07
  command: "Please press the green button and repeat that once."
  expect: ok
  goal:
    - {pressed: {button: green_button, times: 2}}
  ordered: false
- id: a-rep-0018
  class: repetition
  intent: press-green-then-again
  scene: a_buttons_07
  command: "Press the green button, then again"
  expect: ok
  goal:
    - {pressed: {button: green_button, times: 2}}
  ordered: false
- id: a-rep-0019
  class: repetition
  intent: press-green-then-again
  scene: a_buttons_07
  command: "Press the gren button and then press it a second time."
  expect: ok
  goal:
    - {pressed: {button: green_button, times: 2}}
  ordered: false
- id: a-rep-0020
  class: repetition
  intent: press-green-then-again
  scene: a_buttons_07
  command: "Press the green button; when you're done, press it again."
  expect: ok
  goal:
    - {pressed: {button: green_button, times: 2}}
  ordered: false
- id: a-rep-0021
  class: repetition
  intent: press-blue-three-times
  scene: a_buttons_07
  command: "Press the blue button three times."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 3}}
  ordered: false
- id: a-rep-0022
  class: repetition
  intent: press-blue-three-times
  scene: a_buttons_07
  command: "press blue button 3 times"
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 3}}
  ordered: false
- id: a-rep-0023
  class: repetition
  intent: press-blue-three-times
  scene: a_buttons_07
  command: "Could you press the blue button 3 times?"
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 3}}
  ordered: false
- id: a-rep-0024
  class: repetition
  intent: press-blue-three-times
  scene: a_buttons_07
  command: "Hit the blue button thrice."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 3}}
  ordered: false
- id: a-rep-0025
  class: repetition
  intent: press-blue-three-times
  scene: a_buttons_07
  command: "Push the blue knob three times, please."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 3}}
  ordered: false
- id: a-rep-0026
  class: repetition
  intent: press-blue-three-times
  scene: a_buttons_07
  command: "Press the blue button, then again, then once more."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 3}}
  ordered: false
- id: a-rep-0027
  class: repetition
  intent: press-blue-three-times
  scene: a_buttons_07
  command: "Please press the blue button three times in a row."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 3}}
  ordered: false
- id: a-rep-0028
  class: repetition
  intent: press-blue-three-times
  scene: a_buttons_07
  command: "Press the blue button once, and then twice more."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 3}}
  ordered: false
- id: a-rep-0029
  class: repetition
  intent: press-blue-three-times
  scene: a_buttons_07
  command: "Press the bleu button three times"
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 3}}
  ordered: false
- id: a-rep-0030
  class: repetition
  intent: press-blue-three-times
  scene: a_buttons_07
  command: "Give the blue button 3 presses."
  expect: ok
  goal:
    - {pressed: {button: blue_button, times: 3}}
  ordered: false
- id: a-rep-0031
  class: repetition
  intent: push-cube-up-4cm-twice
  scene: a_buttons_07
  command: "Push the yellow cube 4 cm up, twice."
  expect: ok
  goal:
    - {pushed: {object: yellow_cube, direction: up, distance_m: 0.08}}
  ordered: false
  note: "two pushes of 4 cm up: 8 cm up in all, from (0.40, 0.10) to about (0.48, 0.10)"
- id: a-rep-0032
  class: repetition
  intent: push-cube-up-4cm-twice
  scene: a_buttons_07
  command: "push yellow block up 4cm, then do it again"
  expect: ok
  goal:
    - {pushed: {object: yellow_cube, direction: up, distance_m: 0.08}}
  ordered: false
  note: "two pushes of 4 cm up: 8 cm up in all, from (0.40, 0.10) to about (0.48, 0.10)"
- id: a-rep-0033
  class: repetition
  intent: push-cube-up-4cm-twice
  scene: a_buttons_07
  command: "Could you push the yellow cube four centimetres up and then repeat that?"
  expect: ok
  goal:
    - {pushed: {object: yellow_cube, direction: up, distance_m: 0.08}}
  ordered: false
  note: "two pushes of 4 cm up: 8 cm up in all, from (0.40, 0.10) to about (0.48, 0.10)"
- id: a-rep-0034
  class: repetition
  intent: push-cube-up-4cm-twice
  scene: a_buttons_07
  command: "Push the yellow cube up by 4 cm. Then push it up 4 cm again."
  expect: ok
  goal:
    - {pushed: {object: yellow_cube, direction: up, distance_m: 0.08}}
  ordered: false
  note: "two pushes of 4 cm up: 8 cm up in all, from (0.40, 0.10) to about (0.48, 0.10)"
- id: a-rep-0035
  class: repetition
  intent: push-cube-up-4cm-twice
  scene: a_buttons_07
  command: "Nudge the yellow block 40 mm upwards two times."
  expect: ok
  goal:
    - {pushed: {object: yellow_cube, direction: up, distance_m: 0.08}}
  ordered: false
  note: "two pushes of 4 cm up: 8 cm up in all, from (0.40, 0.10) to about (0.48, 0.10)"
- id: a-rep-0036
  class: repetition
  intent: push-cube-up-4cm-twice
  scene: a_buttons_07
  command: "Please slide the yellow cube up 4 cm, and then once more."
  expect: ok
  goal:
    - {pushed: {object: yellow_cube, direction: up, distance_m: 0.08}}
  ordered: false
  note: "two pushes of 4 cm up: 8 cm up in all, from (0.40, 0.10) to about (0.48, 0.10)"
- id: a-rep-0037
  class: repetition
  intent: push-cube-up-4cm-twice
  scene: a_buttons_07
  command: "Push the yellow cube up four centimeters, and again."
  expect: ok
  goal:
    - {pushed: {object: yellow_cube, direction: up, distance_m: 0.08}}
  ordered: false
  note: "two pushes of 4 cm up: 8 cm up in all, from (0.40, 0.10) to about (0.48, 0.10)"
- id: a-rep-0038
  class: repetition
  intent: push-cube-up-4cm-twice
  scene: a_buttons_07
  command: "Twice: push the yellow cube 4 cm up."
  expect: ok
  goal:
    - {pushed: {object: yellow_cube, direction: up, distance_m: 0.08}}
  ordered: false
  note: "two pushes of 4 cm up: 8 cm up in all, from (0.40, 0.10) to about (0.48, 0.10)"
- id: a-rep-0039
  class: repetition
  intent: push-cube-up-4cm-twice
  scene: a_buttons_07
  command: "Push the yelow cube up 4 cm two times"
  expect: ok
  goal:
    - {pushed: {object: yellow_cube, direction: up, distance_m: 0.08}}
  ordered: false
  note: "two pushes of 4 cm up: 8 cm up in all, from (0.40, 0.10) to about (0.48, 0.10)"
- id: a-rep-0040
  class: repetition
  intent: push-cube-up-4cm-twice
  scene: a_buttons_07
  command: "Push the yellow box up 0.04 m and repeat it once."
  expect: ok
  goal:
    - {pushed: {object: yellow_cube, direction: up, distance_m: 0.08}}
  ordered: false
  note: "two pushes of 4 cm up: 8 cm up in all, from (0.40, 0.10) to about (0.48, 0.10)"
- id: a-rep-0041
  class: repetition
  intent: each-button-twice
  scene: a_buttons_07
  command: "Press each button twice."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
    - {pressed: {button: green_button, times: 2}}
    - {pressed: {button: blue_button, times: 2}}
  ordered: false
- id: a-rep-0042
  class: repetition
  intent: each-button-twice
  scene: a_buttons_07
  command: "press every button 2 times"
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
    - {pressed: {button: green_button, times: 2}}
    - {pressed: {button: blue_button, times: 2}}
  ordered: false
- id: a-rep-0043
  class: repetition
  intent: each-button-twice
  scene: a_buttons_07
  command: "Could you press all three buttons two times each?"
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
    - {pressed: {button: green_button, times: 2}}
    - {pressed: {button: blue_button, times: 2}}
  ordered: false
- id: a-rep-0044
  class: repetition
  intent: each-button-twice
  scene: a_buttons_07
  command: "Hit every button twice, please."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
    - {pressed: {button: green_button, times: 2}}
    - {pressed: {button: blue_button, times: 2}}
  ordered: false
- id: a-rep-0045
  class: repetition
  intent: each-button-twice
  scene: a_buttons_07
  command: "Press the red, green and blue buttons twice each."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
    - {pressed: {button: green_button, times: 2}}
    - {pressed: {button: blue_button, times: 2}}
  ordered: false
- id: a-rep-0046
  class: repetition
  intent: each-button-twice
  scene: a_buttons_07
  command: "Give each of the buttons two presses."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
    - {pressed: {button: green_button, times: 2}}
    - {pressed: {button: blue_button, times: 2}}
  ordered: false
- id: a-rep-0047
  class: repetition
  intent: each-button-twice
  scene: a_buttons_07
  command: "Press all the buttons once, then press them all again."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
    - {pressed: {button: green_button, times: 2}}
    - {pressed: {button: blue_button, times: 2}}
  ordered: false
- id: a-rep-0048
  class: repetition
  intent: each-button-twice
  scene: a_buttons_07
  command: "Please double-press every knob."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
    - {pressed: {button: green_button, times: 2}}
    - {pressed: {button: blue_button, times: 2}}
  ordered: false
- id: a-rep-0049
  class: repetition
  intent: each-button-twice
  scene: a_buttons_07
  command: "Press each buton two times"
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
    - {pressed: {button: green_button, times: 2}}
    - {pressed: {button: blue_button, times: 2}}
  ordered: false
- id: a-rep-0050
  class: repetition
  intent: each-button-twice
  scene: a_buttons_07
  command: "Push every button on the table twice."
  expect: ok
  goal:
    - {pressed: {button: red_button, times: 2}}
    - {pressed: {button: green_button, times: 2}}
    - {pressed: {button: blue_button, times: 2}}
  ordered: false
- id: a-rep-0051
  class: repetition
  intent: press-button-twice-ambiguous
  scene: a_buttons_07
  command: "Press the button twice."
  expect: clarify
  note: "three buttons; the command does not say which"
- id: a-rep-0052
  class: repetition
  intent: press-button-twice-ambiguous
  scene: a_buttons_07
  command: "press button 2 times"
  expect: clarify
  note: "three buttons; the command does not say which"
- id: a-rep-0053
  class: repetition
  intent: press-button-twice-ambiguous
  scene: a_buttons_07
  command: "Could you press the button two times?"
  expect: clarify
  note: "three buttons; the command does not say which"
- id: a-rep-0054
  class: repetition
  intent: press-button-twice-ambiguous
  scene: a_buttons_07
  command: "Hit the button twice, please."
  expect: clarify
  note: "three buttons; the command does not say which"
- id: a-rep-0055
  class: repetition
  intent: press-button-twice-ambiguous
  scene: a_buttons_07
  command: "Push the knob twice."
  expect: clarify
  note: "three buttons; the command does not say which"
- id: a-rep-0056
  class: repetition
  intent: press-button-twice-ambiguous
  scene: a_buttons_07
  command: "Please press the button, then press it again."
  expect: clarify
  note: "three buttons; the command does not say which"
- id: a-rep-0057
  class: repetition
  intent: press-button-twice-ambiguous
  scene: a_buttons_07
  command: "Press that button two times."
  expect: clarify
  note: "three buttons; the command does not say which"
- id: a-rep-0058
  class: repetition
  intent: press-button-twice-ambiguous
  scene: a_buttons_07
  command: "Double-press the button."
  expect: clarify
  note: "three buttons; the command does not say which"
- id: a-rep-0059
  class: repetition
  intent: press-button-twice-ambiguous
  scene: a_buttons_07
  command: "Press the buton twice"
  expect: clarify
  note: "three buttons; the command does not say which"
- id: a-rep-0060
  class: repetition
  intent: press-button-twice-ambiguous
  scene: a_buttons_07
  command: "Give the button two presses."
  expect: clarify
  note: "three buttons; the command does not say which"
