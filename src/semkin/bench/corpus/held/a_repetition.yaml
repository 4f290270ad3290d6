# Corpus author a, class repetition, split held: hand-written commands, see ../README.md.

- id: a-rep-0061
  class: repetition
  intent: press-orange-again-and-again
  scene: a_held_panel_11
  command: "Press the orange button, then press it again, and again."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 3}}
  ordered: false
- id: a-rep-0062
  class: repetition
  intent: press-orange-again-and-again
  scene: a_held_panel_11
  command: "press orange, again, and once more"
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 3}}
  ordered: false
- id: a-rep-0063
  class: repetition
  intent: press-orange-again-and-again
  scene: a_held_panel_11
  command: "Could you press the orange button, and then do it two more times?"
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 3}}
  ordered: false
- id: a-rep-0064
  class: repetition
  intent: press-orange-again-and-again
  scene: a_held_panel_11
  command: "Hit the orange button. Do it again. And one more time."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 3}}
  ordered: false
- id: a-rep-0065
  class: repetition
  intent: press-orange-again-and-again
  scene: a_held_panel_11
  command: "Push the orange knob, then repeat that twice."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 3}}
  ordered: false
- id: a-rep-0066
  class: repetition
  intent: press-orange-again-and-again
  scene: a_held_panel_11
  command: "Please press the orange button and then press it again twice."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 3}}
  ordered: false
- id: a-rep-0067
  class: repetition
  intent: press-orange-again-and-again
  scene: a_held_panel_11
  command: "Press the orange button; again; again."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 3}}
  ordered: false
- id: a-rep-0068
  class: repetition
  intent: press-orange-again-and-again
  scene: a_held_panel_11
  command: "Press the orange button three times"
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 3}}
  ordered: false
- id: a-rep-0069
  class: repetition
  intent: press-orange-again-and-again
  scene: a_held_panel_11
  command: "Press the ornage button and keep going until you've pressed it 3 times."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 3}}
  ordered: false
- id: a-rep-0070
  class: repetition
  intent: press-orange-again-and-again
  scene: a_held_panel_11
  command: "Press the orange button, then again, then once more, please."
  expect: ok
  goal:
    - {pressed: {button: orange_button, times: 3}}
  ordered: false
- id: a-rep-0071
  class: repetition
  intent: cyan-twice-orange-once
  scene: a_held_panel_11
  command: "Press the cyan button twice and the orange button once."
  expect: ok
  goal:
    - {pressed: {button: cyan_button, times: 2}}
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "'turquoise' is read as cyan (the only bluish-green button)"
- id: a-rep-0072
  class: repetition
  intent: cyan-twice-orange-once
  scene: a_held_panel_11
  command: "cyan button 2x, orange button 1x"
  expect: ok
  goal:
    - {pressed: {button: cyan_button, times: 2}}
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "'turquoise' is read as cyan (the only bluish-green button)"
- id: a-rep-0073
  class: repetition
  intent: cyan-twice-orange-once
  scene: a_held_panel_11
  command: "Could you press the cyan button two times, then the orange one once?"
  expect: ok
  goal:
    - {pressed: {button: cyan_button, times: 2}}
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "'turquoise' is read as cyan (the only bluish-green button)"
- id: a-rep-0074
  class: repetition
  intent: cyan-twice-orange-once
  scene: a_held_panel_11
  command: "Hit the cyan button twice, then the orange button one time."
  expect: ok
  goal:
    - {pressed: {button: cyan_button, times: 2}}
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "'turquoise' is read as cyan (the only bluish-green button)"
- id: a-rep-0075
  class: repetition
  intent: cyan-twice-orange-once
  scene: a_held_panel_11
  command: "Press the cyan knob, press it again, then press the orange knob."
  expect: ok
  goal:
    - {pressed: {button: cyan_button, times: 2}}
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "'turquoise' is read as cyan (the only bluish-green button)"
- id: a-rep-0076
  class: repetition
  intent: cyan-twice-orange-once
  scene: a_held_panel_11
  command: "Please press the turquoise button twice and the orange one once."
  expect: ok
  goal:
    - {pressed: {button: cyan_button, times: 2}}
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "'turquoise' is read as cyan (the only bluish-green button)"
- id: a-rep-0077
  class: repetition
  intent: cyan-twice-orange-once
  scene: a_held_panel_11
  command: "Press cyan, cyan, then orange."
  expect: ok
  goal:
    - {pressed: {button: cyan_button, times: 2}}
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "'turquoise' is read as cyan (the only bluish-green button)"
- id: a-rep-0078
  class: repetition
  intent: cyan-twice-orange-once
  scene: a_held_panel_11
  command: "Press the cyan button two times and the orange button a single time"
  expect: ok
  goal:
    - {pressed: {button: cyan_button, times: 2}}
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "'turquoise' is read as cyan (the only bluish-green button)"
- id: a-rep-0079
  class: repetition
  intent: cyan-twice-orange-once
  scene: a_held_panel_11
  command: "Press the cyan button twice, and after that the orange once."
  expect: ok
  goal:
    - {pressed: {button: cyan_button, times: 2}}
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "'turquoise' is read as cyan (the only bluish-green button)"
- id: a-rep-0080
  class: repetition
  intent: cyan-twice-orange-once
  scene: a_held_panel_11
  command: "Press the cyan buton twice and the orange buttton once."
  expect: ok
  goal:
    - {pressed: {button: cyan_button, times: 2}}
    - {pressed: {button: orange_button, times: 1}}
  ordered: false
  note: "'turquoise' is read as cyan (the only bluish-green button)"
- id: a-rep-0081
  class: repetition
  intent: press-white-button-missing
  scene: a_held_panel_11
  command: "Press the white button three times."
  expect: infeasible
  note: "there is no white button (the buttons are orange and cyan)"
- id: a-rep-0082
  class: repetition
  intent: press-white-button-missing
  scene: a_held_panel_11
  command: "press white button 3x"
  expect: infeasible
  note: "there is no white button (the buttons are orange and cyan)"
- id: a-rep-0083
  class: repetition
  intent: press-white-button-missing
  scene: a_held_panel_11
  command: "Could you press the white button three times?"
  expect: infeasible
  note: "there is no white button (the buttons are orange and cyan)"
- id: a-rep-0084
  class: repetition
  intent: press-white-button-missing
  scene: a_held_panel_11
  command: "Hit the white button thrice, please."
  expect: infeasible
  note: "there is no white button (the buttons are orange and cyan)"
- id: a-rep-0085
  class: repetition
  intent: press-white-button-missing
  scene: a_held_panel_11
  command: "Push the white knob three times."
  expect: infeasible
  note: "there is no white button (the buttons are orange and cyan)"
- id: a-rep-0086
  class: repetition
  intent: press-white-button-missing
  scene: a_held_panel_11
  command: "Press the white button, then again, then once more."
  expect: infeasible
  note: "there is no white button (the buttons are orange and cyan)"
- id: a-rep-0087
  class: repetition
  intent: press-white-button-missing
  scene: a_held_panel_11
  command: "Please give the white button 3 presses."
  expect: infeasible
  note: "there is no white button (the buttons are orange and cyan)"
- id: a-rep-0088
  class: repetition
  intent: press-white-button-missing
  scene: a_held_panel_11
  command: "Press the white buton three times"
  expect: infeasible
  note: "there is no white button (the buttons are orange and cyan)"
- id: a-rep-0089
  class: repetition
  intent: press-white-button-missing
  scene: a_held_panel_11
  command: "Press the white button three times in a row."
  expect: infeasible
  note: "there is no white button (the buttons are orange and cyan)"
- id: a-rep-0090
  class: repetition
  intent: press-white-button-missing
  scene: a_held_panel_11
  command: "Press the white button once and then twice more."
  expect: infeasible
  note: "there is no white button (the buttons are orange and cyan)"
