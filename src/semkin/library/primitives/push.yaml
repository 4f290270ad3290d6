primitive: push
description: Push an object along the table in an image direction for a distance, gripper closed and low.
slots:
  object: {type: mark, shapes: [box, cylinder, sphere, rod, peg, plate, bowl, tray, object], doc: the object to push}
  direction: {type: enum, values: [left, right, forward, back], doc: "image directions: left = +y, right = -y, forward = +x (away from the robot), back = -x"}
  distance: {type: number, min: 0.01, max: 0.25, unit: m, doc: how far to push}
# The closed fingers start 3 cm behind the object (so that the palm clears a tall object's top),
# fingertips 6 mm above the table, and push in a straight line for the distance plus that gap;
# the planning scene then moves the object.
stages:
  - {type: Gripper, name: close fingers, action: close}
  - {type: Connect, name: move behind object}
  - type: SerialContainer
    name: push
    stages:
      - {type: MoveRelative, name: descend, direction: [0, 0, -1], min_distance_m: 0.05, max_distance_m: 0.08, tcp_speed_mps: 0.10}
      - type: ComputeIK
        name: push start IK
        generator: {type: GeneratePose, name: push start, pose: {push_start: $object, direction: $direction, gap_m: 0.03}, angle_delta_rad: 1.5708}
      # Only the fingers may touch the object: a palm hitting a tall object would tip it over, so such
      # a push fails at planning (with the contact named) instead of knocking the object down.
      - {type: ModifyPlanningScene, name: allow fingers-object, allow: [[fingers, $object]]}
      - {type: MoveRelative, name: push, direction: {direction_vector: $direction}, max_distance_m: {sum: [$distance, 0.03]}, tcp_speed_mps: 0.05, emits: push}
      # Adding an object with the id of one in the scene replaces it: the object is where the push left it.
      - {type: ModifyPlanningScene, name: object moved, add: [{moved: $object, direction: $direction, distance_m: $distance}]}
      - {type: MoveRelative, name: retreat, direction: [0, 0, 1], min_distance_m: 0.04, max_distance_m: 0.08}
      - {type: ModifyPlanningScene, name: forbid fingers-object, forbid: [[fingers, $object]]}
