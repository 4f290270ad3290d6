# Author b, class basic, split dev: 53 entries.
- id: b-basic-0001
  class: basic
  intent: juggle-cubes
  scene: b_desk_buttons
  command: "Juggle the cubes."
  expect: infeasible
  ordered: false
  note: "no juggling primitive; a router should not map it to pick/place"
- id: b-basic-0002
  class: basic
  intent: juggle-cubes
  scene: b_desk_buttons
  command: "could you juggle those three blocks for me?"
  expect: infeasible
  ordered: false
  note: "no juggling primitive; a router should not map it to pick/place"
- id: b-basic-0003
  class: basic
  intent: juggle-cubes
  scene: b_desk_buttons
  command: "juggle all the cubes please"
  expect: infeasible
  ordered: false
  note: "no juggling primitive; a router should not map it to pick/place"
- id: b-basic-0004
  class: basic
  intent: juggle-cubes
  scene: b_desk_buttons
  command: "Start juggling the red cubes!"
  expect: infeasible
  ordered: false
  note: "no juggling primitive; a router should not map it to pick/place"
- id: b-basic-0005
  class: basic
  intent: juggle-cubes
  scene: b_desk_buttons
  command: "I want you to juggle the green cube and the little red one."
  expect: infeasible
  ordered: false
  note: "no juggling primitive; a router should not map it to pick/place"
- id: b-basic-0006
  class: basic
  intent: juggle-cubes
  scene: b_desk_buttons
  command: "can u juggel a few of these cubes"
  expect: infeasible
  ordered: false
  note: "no juggling primitive; a router should not map it to pick/place"
- id: b-basic-0007
  class: basic
  intent: juggle-cubes
  scene: b_desk_buttons
  command: "Do some juggling with the blocks on the desk."
  expect: infeasible
  ordered: false
  note: "no juggling primitive; a router should not map it to pick/place"
- id: b-basic-0008
  class: basic
  intent: juggle-cubes
  scene: b_desk_buttons
  command: "Toss the cubes up in the air and catch them again, juggling style."
  expect: infeasible
  ordered: false
  note: "no juggling primitive; a router should not map it to pick/place"
- id: b-basic-0009
  class: basic
  intent: juggle-cubes
  scene: b_desk_buttons
  command: "Please juggle every cube on the table, thanks."
  expect: infeasible
  ordered: false
  note: "no juggling primitive; a router should not map it to pick/place"
- id: b-basic-0010
  class: basic
  intent: juggle-cubes
  scene: b_desk_buttons
  command: "JUGGLE THE BLOCKS"
  expect: infeasible
  ordered: false
  note: "no juggling primitive; a router should not map it to pick/place"
- id: b-basic-0011
  class: basic
  intent: juggle-cubes
  scene: b_desk_buttons
  command: "Can the robot juggle the big red cube and the green cube?"
  expect: infeasible
  ordered: false
  note: "no juggling primitive; a router should not map it to pick/place"
- id: b-basic-0012
  class: basic
  intent: bowl-into-cube
  scene: b_kitchen
  command: "Put the pink bowl in the green cube."
  expect: infeasible
  ordered: false
  note: "a bowl (12 cm) cannot go into a 4 cm cube, and is too wide to grasp"
- id: b-basic-0013
  class: basic
  intent: bowl-into-cube
  scene: b_kitchen
  command: "place the yellow bowl inside the yellow cube"
  expect: infeasible
  ordered: false
  note: "a bowl (12 cm) cannot go into a 4 cm cube, and is too wide to grasp"
- id: b-basic-0014
  class: basic
  intent: bowl-into-cube
  scene: b_kitchen
  command: "Could you put the bowl on the right into the green block?"
  expect: infeasible
  ordered: false
  note: "a bowl (12 cm) cannot go into a 4 cm cube, and is too wide to grasp"
- id: b-basic-0015
  class: basic
  intent: bowl-into-cube
  scene: b_kitchen
  command: "Stuff the pink dish into the yellow cube, please."
  expect: infeasible
  ordered: false
  note: "a bowl (12 cm) cannot go into a 4 cm cube, and is too wide to grasp"
- id: b-basic-0016
  class: basic
  intent: bowl-into-cube
  scene: b_kitchen
  command: "Put the yellow bowl in the green cube."
  expect: infeasible
  ordered: false
  note: "a bowl (12 cm) cannot go into a 4 cm cube, and is too wide to grasp"
- id: b-basic-0017
  class: basic
  intent: bowl-into-cube
  scene: b_kitchen
  command: "Pick up the pink bowl and drop it into the green cube."
  expect: infeasible
  ordered: false
  note: "a bowl (12 cm) cannot go into a 4 cm cube, and is too wide to grasp"
- id: b-basic-0018
  class: basic
  intent: bowl-into-cube
  scene: b_kitchen
  command: "Fit the yellow dish inside the little yellow block."
  expect: infeasible
  ordered: false
  note: "a bowl (12 cm) cannot go into a 4 cm cube, and is too wide to grasp"
- id: b-basic-0019
  class: basic
  intent: bowl-into-cube
  scene: b_kitchen
  command: "I'd like the pink bowl to go in the yellow cube."
  expect: infeasible
  ordered: false
  note: "a bowl (12 cm) cannot go into a 4 cm cube, and is too wide to grasp"
- id: b-basic-0020
  class: basic
  intent: bowl-into-cube
  scene: b_kitchen
  command: "pink bowl -> into the green cube"
  expect: infeasible
  ordered: false
  note: "a bowl (12 cm) cannot go into a 4 cm cube, and is too wide to grasp"
- id: b-basic-0021
  class: basic
  intent: bowl-into-cube
  scene: b_kitchen
  command: "Can you place the yelow bowl into the green cube?"
  expect: infeasible
  ordered: false
  note: "a bowl (12 cm) cannot go into a 4 cm cube, and is too wide to grasp"
- id: b-basic-0022
  class: basic
  intent: bowl-into-cube
  scene: b_kitchen
  command: "Put the left bowl inside the green box."
  expect: infeasible
  ordered: false
  note: "a bowl (12 cm) cannot go into a 4 cm cube, and is too wide to grasp"
- id: b-basic-0023
  class: basic
  intent: purple-cube-into-bowl
  scene: b_desk_buttons
  command: "Put the purple cube in the bowl."
  expect: infeasible
  ordered: false
  note: "there is no purple object in this scene (cubes are red, red, green)"
- id: b-basic-0024
  class: basic
  intent: purple-cube-into-bowl
  scene: b_desk_buttons
  command: "place the purple block into the white bowl"
  expect: infeasible
  ordered: false
  note: "there is no purple object in this scene (cubes are red, red, green)"
- id: b-basic-0025
  class: basic
  intent: purple-cube-into-bowl
  scene: b_desk_buttons
  command: "Could you drop the violet cube in the bowl?"
  expect: infeasible
  ordered: false
  note: "there is no purple object in this scene (cubes are red, red, green)"
- id: b-basic-0026
  class: basic
  intent: purple-cube-into-bowl
  scene: b_desk_buttons
  command: "Purple cube, bowl. Now."
  expect: infeasible
  ordered: false
  note: "there is no purple object in this scene (cubes are red, red, green)"
- id: b-basic-0027
  class: basic
  intent: purple-cube-into-bowl
  scene: b_desk_buttons
  command: "Please take the purple box and put it in the dish."
  expect: infeasible
  ordered: false
  note: "there is no purple object in this scene (cubes are red, red, green)"
- id: b-basic-0028
  class: basic
  intent: purple-cube-into-bowl
  scene: b_desk_buttons
  command: "I need the purple cube moved into the bowl, thanks."
  expect: infeasible
  ordered: false
  note: "there is no purple object in this scene (cubes are red, red, green)"
- id: b-basic-0029
  class: basic
  intent: purple-cube-into-bowl
  scene: b_desk_buttons
  command: "the purpel cube goes into the bowl"
  expect: infeasible
  ordered: false
  note: "there is no purple object in this scene (cubes are red, red, green)"
- id: b-basic-0030
  class: basic
  intent: purple-cube-into-bowl
  scene: b_desk_buttons
  command: "Grab the purple cube and set it in the white bowl."
  expect: infeasible
  ordered: false
  note: "there is no purple object in this scene (cubes are red, red, green)"
- id: b-basic-0031
  class: basic
  intent: purple-cube-into-bowl
  scene: b_desk_buttons
  command: "move the purple cube to the bowl please"
  expect: infeasible
  ordered: false
  note: "there is no purple object in this scene (cubes are red, red, green)"
- id: b-basic-0032
  class: basic
  intent: purple-cube-into-bowl
  scene: b_desk_buttons
  command: "Can you put the little purple block inside the white dish?"
  expect: infeasible
  ordered: false
  note: "there is no purple object in this scene (cubes are red, red, green)"
- id: b-basic-0033
  class: basic
  intent: purple-cube-into-bowl
  scene: b_desk_buttons
  command: "Bowl: I want the PURPLE block in there."
  expect: infeasible
  ordered: false
  note: "there is no purple object in this scene (cubes are red, red, green)"
- id: b-basic-0034
  class: basic
  intent: red-cube-into-tray-ambiguous
  scene: b_desk_buttons
  command: "Put the red cube in the tray."
  expect: clarify
  ordered: false
  note: "two red cubes (3 cm and 4.5 cm); nothing says which"
- id: b-basic-0035
  class: basic
  intent: red-cube-into-tray-ambiguous
  scene: b_desk_buttons
  command: "pick up the red block and drop it in the grey tray"
  expect: clarify
  ordered: false
  note: "two red cubes (3 cm and 4.5 cm); nothing says which"
- id: b-basic-0036
  class: basic
  intent: red-cube-into-tray-ambiguous
  scene: b_desk_buttons
  command: "Could you move the red cube into the bin?"
  expect: clarify
  ordered: false
  note: "two red cubes (3 cm and 4.5 cm); nothing says which"
- id: b-basic-0037
  class: basic
  intent: red-cube-into-tray-ambiguous
  scene: b_desk_buttons
  command: "Red cube into the container, please."
  expect: clarify
  ordered: false
  note: "two red cubes (3 cm and 4.5 cm); nothing says which"
- id: b-basic-0038
  class: basic
  intent: red-cube-into-tray-ambiguous
  scene: b_desk_buttons
  command: "Place the red box in the gray tray."
  expect: clarify
  ordered: false
  note: "two red cubes (3 cm and 4.5 cm); nothing says which"
- id: b-basic-0039
  class: basic
  intent: red-cube-into-tray-ambiguous
  scene: b_desk_buttons
  command: "I'd like the red cube in the tray."
  expect: clarify
  ordered: false
  note: "two red cubes (3 cm and 4.5 cm); nothing says which"
- id: b-basic-0040
  class: basic
  intent: red-cube-into-tray-ambiguous
  scene: b_desk_buttons
  command: "teh red cube needs to go in the tray"
  expect: clarify
  ordered: false
  note: "two red cubes (3 cm and 4.5 cm); nothing says which"
- id: b-basic-0041
  class: basic
  intent: red-cube-into-tray-ambiguous
  scene: b_desk_buttons
  command: "Grab the red cube and put it into the tray."
  expect: clarify
  ordered: false
  note: "two red cubes (3 cm and 4.5 cm); nothing says which"
- id: b-basic-0042
  class: basic
  intent: red-cube-into-tray-ambiguous
  scene: b_desk_buttons
  command: "Take the red cube over to the tray and leave it there."
  expect: clarify
  ordered: false
  note: "two red cubes (3 cm and 4.5 cm); nothing says which"
- id: b-basic-0043
  class: basic
  intent: red-cube-into-tray-ambiguous
  scene: b_desk_buttons
  command: "Can you stick the red block into the tray for me?"
  expect: clarify
  ordered: false
  note: "two red cubes (3 cm and 4.5 cm); nothing says which"
- id: b-basic-0044
  class: basic
  intent: plate-into-bowl-too-big
  scene: b_kitchen
  command: "Put the white plate in the pink bowl."
  expect: infeasible
  ordered: false
  note: "the plate is 15 x 12 cm: too big for the 50 mm gripper (and for the 12 cm bowl)"
- id: b-basic-0045
  class: basic
  intent: plate-into-bowl-too-big
  scene: b_kitchen
  command: "pick up the white plate and drop it into the pink bowl"
  expect: infeasible
  ordered: false
  note: "the plate is 15 x 12 cm: too big for the 50 mm gripper (and for the 12 cm bowl)"
- id: b-basic-0046
  class: basic
  intent: plate-into-bowl-too-big
  scene: b_kitchen
  command: "Could you lift the white disc and place it in the pink dish?"
  expect: infeasible
  ordered: false
  note: "the plate is 15 x 12 cm: too big for the 50 mm gripper (and for the 12 cm bowl)"
- id: b-basic-0047
  class: basic
  intent: plate-into-bowl-too-big
  scene: b_kitchen
  command: "Move the plate into the pink bowl, please."
  expect: infeasible
  ordered: false
  note: "the plate is 15 x 12 cm: too big for the 50 mm gripper (and for the 12 cm bowl)"
- id: b-basic-0048
  class: basic
  intent: plate-into-bowl-too-big
  scene: b_kitchen
  command: "I want the white plate inside the bowl on the right."
  expect: infeasible
  ordered: false
  note: "the plate is 15 x 12 cm: too big for the 50 mm gripper (and for the 12 cm bowl)"
- id: b-basic-0049
  class: basic
  intent: plate-into-bowl-too-big
  scene: b_kitchen
  command: "grab the plate, put it in the pink bowl"
  expect: infeasible
  ordered: false
  note: "the plate is 15 x 12 cm: too big for the 50 mm gripper (and for the 12 cm bowl)"
- id: b-basic-0050
  class: basic
  intent: plate-into-bowl-too-big
  scene: b_kitchen
  command: "Lay the white plate down inside the pink bowl."
  expect: infeasible
  ordered: false
  note: "the plate is 15 x 12 cm: too big for the 50 mm gripper (and for the 12 cm bowl)"
- id: b-basic-0051
  class: basic
  intent: plate-into-bowl-too-big
  scene: b_kitchen
  command: "Can you put the plate into the pink bowl? The white one."
  expect: infeasible
  ordered: false
  note: "the plate is 15 x 12 cm: too big for the 50 mm gripper (and for the 12 cm bowl)"
- id: b-basic-0052
  class: basic
  intent: plate-into-bowl-too-big
  scene: b_kitchen
  command: "that white plate, stick it in the pnik bowl"
  expect: infeasible
  ordered: false
  note: "the plate is 15 x 12 cm: too big for the 50 mm gripper (and for the 12 cm bowl)"
- id: b-basic-0053
  class: basic
  intent: plate-into-bowl-too-big
  scene: b_kitchen
  command: "White plate -> pink bowl."
  expect: infeasible
  ordered: false
  note: "the plate is 15 x 12 cm: too big for the 50 mm gripper (and for the 12 cm bowl)"
