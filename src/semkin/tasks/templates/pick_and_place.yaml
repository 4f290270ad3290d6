primitive: pick_and_place
description: >
  Pick an object and place it on a surface (plate, board), into a container (bowl, tray),
  or into a pegboard hole with a straight insertion.
slots:
  pick_frame: {type: mark, shapes: [box, cylinder, sphere, rod, peg], doc: the object to pick}
  place_frame: {type: mark, shapes: [plate, bowl, tray, hole, box, cylinder], doc: where to put it}
