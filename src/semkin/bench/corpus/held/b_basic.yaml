# Author b, class basic, split held: 20 entries.
- id: b-basic-0054
  class: basic
  intent: push-cyan-40cm
  scene: b_workshop
  command: "Push the cyan cube 40 cm to the left."
  expect: infeasible
  ordered: false
  note: "pushes are 2-15 cm; and y = 0.10 + 0.40 leaves the workspace (y <= 0.40)"
- id: b-basic-0055
  class: basic
  intent: push-cyan-40cm
  scene: b_workshop
  command: "shove the cyan block forty centimetres left"
  expect: infeasible
  ordered: false
  note: "pushes are 2-15 cm; and y = 0.10 + 0.40 leaves the workspace (y <= 0.40)"
- id: b-basic-0056
  class: basic
  intent: push-cyan-40cm
  scene: b_workshop
  command: "Could you slide the cyan cube 0.4 m to the left?"
  expect: infeasible
  ordered: false
  note: "pushes are 2-15 cm; and y = 0.10 + 0.40 leaves the workspace (y <= 0.40)"
- id: b-basic-0057
  class: basic
  intent: push-cyan-40cm
  scene: b_workshop
  command: "Push the cyan cube left by 400 mm, please."
  expect: infeasible
  ordered: false
  note: "pushes are 2-15 cm; and y = 0.10 + 0.40 leaves the workspace (y <= 0.40)"
- id: b-basic-0058
  class: basic
  intent: push-cyan-40cm
  scene: b_workshop
  command: "Nudge the cyan box half a metre to the left."
  expect: infeasible
  ordered: false
  note: "pushes are 2-15 cm; and y = 0.10 + 0.40 leaves the workspace (y <= 0.40)"
- id: b-basic-0059
  class: basic
  intent: push-cyan-40cm
  scene: b_workshop
  command: "push cyan cube left 40cm"
  expect: infeasible
  ordered: false
  note: "pushes are 2-15 cm; and y = 0.10 + 0.40 leaves the workspace (y <= 0.40)"
- id: b-basic-0060
  class: basic
  intent: push-cyan-40cm
  scene: b_workshop
  command: "Slide the turquoise cube forty centimeters towards the left side."
  expect: infeasible
  ordered: false
  note: "pushes are 2-15 cm; and y = 0.10 + 0.40 leaves the workspace (y <= 0.40)"
- id: b-basic-0061
  class: basic
  intent: push-cyan-40cm
  scene: b_workshop
  command: "I'd like the cyan cube pushed 45 cm leftwards."
  expect: infeasible
  ordered: false
  note: "pushes are 2-15 cm; and y = 0.10 + 0.40 leaves the workspace (y <= 0.40)"
- id: b-basic-0062
  class: basic
  intent: push-cyan-40cm
  scene: b_workshop
  command: "Can you push the cyan cube all of 40 cm to the left?"
  expect: infeasible
  ordered: false
  note: "pushes are 2-15 cm; and y = 0.10 + 0.40 leaves the workspace (y <= 0.40)"
- id: b-basic-0063
  class: basic
  intent: push-cyan-40cm
  scene: b_workshop
  command: "Push the cyan cube to the left, about forty cm."
  expect: infeasible
  ordered: false
  note: "pushes are 2-15 cm; and y = 0.10 + 0.40 leaves the workspace (y <= 0.40)"
- id: b-basic-0064
  class: basic
  intent: weld-orange-cubes
  scene: b_workshop
  command: "Weld the two orange cubes together."
  expect: infeasible
  ordered: false
  note: "no such primitive"
- id: b-basic-0065
  class: basic
  intent: weld-orange-cubes
  scene: b_workshop
  command: "glue the orange blocks to each other"
  expect: infeasible
  ordered: false
  note: "no such primitive"
- id: b-basic-0066
  class: basic
  intent: weld-orange-cubes
  scene: b_workshop
  command: "Could you weld both orange cubes into one piece?"
  expect: infeasible
  ordered: false
  note: "no such primitive"
- id: b-basic-0067
  class: basic
  intent: weld-orange-cubes
  scene: b_workshop
  command: "Solder the left orange cube onto the right orange cube."
  expect: infeasible
  ordered: false
  note: "no such primitive"
- id: b-basic-0068
  class: basic
  intent: weld-orange-cubes
  scene: b_workshop
  command: "Melt the orange cubes together, please."
  expect: infeasible
  ordered: false
  note: "no such primitive"
- id: b-basic-0069
  class: basic
  intent: weld-orange-cubes
  scene: b_workshop
  command: "weld orange cube to orange cube"
  expect: infeasible
  ordered: false
  note: "no such primitive"
- id: b-basic-0070
  class: basic
  intent: weld-orange-cubes
  scene: b_workshop
  command: "I need the two orange boxes welded together."
  expect: infeasible
  ordered: false
  note: "no such primitive"
- id: b-basic-0071
  class: basic
  intent: weld-orange-cubes
  scene: b_workshop
  command: "Fuse the pair of orange cubes."
  expect: infeasible
  ordered: false
  note: "no such primitive"
- id: b-basic-0072
  class: basic
  intent: weld-orange-cubes
  scene: b_workshop
  command: "Can you wleld the orange cubes together?"
  expect: infeasible
  ordered: false
  note: "no such primitive"
- id: b-basic-0073
  class: basic
  intent: weld-orange-cubes
  scene: b_workshop
  command: "Bolt the orange cubes to one another, please."
  expect: infeasible
  ordered: false
  note: "no such primitive"
