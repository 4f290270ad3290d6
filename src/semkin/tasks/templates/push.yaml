primitive: push
description: Push an object along the table in an image direction for a distance, gripper closed and low.
slots:
  object: {type: mark, shapes: [box, cylinder, sphere, rod, peg, plate, bowl, tray], doc: the object to push}
  direction: {type: enum, values: [left, right, forward, back], doc: "image directions: left = +y, right = -y, forward = +x (away from the robot), back = -x"}
  distance: {type: number, min: 0.01, max: 0.25, unit: m, doc: how far to push}
