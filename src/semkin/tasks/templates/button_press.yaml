primitive: button_press
description: Press a button once with the closed gripper, straight down, and come back up.
slots:
  press: {type: mark, shapes: [button], doc: the button to press}
