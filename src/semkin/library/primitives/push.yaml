primitive: push
description: >
  Push an object along the table in an image direction (the four sides and the four diagonals) for a
  distance, gripper closed and low: a round object (cylinder, sphere, bowl) in one straight push
  through its centre, a box or a tray in at most two pushes square to its faces.
slots:
  object: {type: mark, shapes: [box, cylinder, sphere, rod, peg, plate, bowl, tray, object], doc: the object to push}
  direction: {type: enum, values: [left, right, forward, back, forward_left, forward_right, back_left, back_right], doc: "image directions: left = +y, right = -y, forward = +x (away from the robot), back = -x, and the four diagonals between them"}
  distance: {type: number, min: 0.01, max: 0.25, unit: m, doc: how far to push}
# Each leg: the fingers (across the push: the start pose turns by half turns only) start 3 cm behind the object (so that the palm clears a tall object's
# top), fingertips low (6 mm, or higher so the palm clears a bowl's wall), and push in a straight line
# for the leg plus that gap; the planning scene then moves the object. The first leg is there only
# when the push has two (a box pushed other than square to a face).
stages:
  # Closed fingers for a flat face; a round object is pushed between the fingertips, opened a little.
  - {type: Gripper, name: close fingers, width_m: {push_opening: $object}}
  - {type: Connect, name: move behind object for the first leg, when: {test: {two_leg_push: $object, direction: $direction, distance_m: $distance}}}
  - type: SerialContainer
    name: push first leg
    when: {test: {two_leg_push: $object, direction: $direction, distance_m: $distance}}
    stages:
      - {type: MoveRelative, name: descend first, direction: [0, 0, -1], min_distance_m: 0.05, max_distance_m: 0.08, tcp_speed_mps: 0.10}
      - type: ComputeIK
        name: first push start IK
        generator: {type: GeneratePose, name: first push start, pose: {push_start: $object, direction: $direction, distance_m: $distance, leg: first, gap_m: 0.03}, angle_delta_rad: 3.1416}
      - {type: ModifyPlanningScene, name: allow fingers-object first, allow: [[fingers, $object]]}
      - {type: MoveRelative, name: push first leg, direction: {push_vector: $object, direction: $direction, distance_m: $distance, leg: first}, max_distance_m: {push_length: $object, direction: $direction, distance_m: $distance, leg: first, plus_m: 0.03}, tcp_speed_mps: 0.05}
      - {type: ModifyPlanningScene, name: object moved first, add: [{moved: $object, direction: $direction, distance_m: $distance, leg: first}]}
      - {type: MoveRelative, name: back off first, direction: {push_vector: $object, direction: $direction, distance_m: $distance, leg: first, back: true}, max_distance_m: 0.008, tcp_speed_mps: 0.05}
      - {type: MoveRelative, name: retreat first, direction: [0, 0, 1], min_distance_m: 0.04, max_distance_m: 0.08}
      - {type: ModifyPlanningScene, name: forbid fingers-object first, forbid: [[fingers, $object]]}
  - {type: Connect, name: move behind object}
  - type: SerialContainer
    name: push
    stages:
      - {type: MoveRelative, name: descend, direction: [0, 0, -1], min_distance_m: 0.05, max_distance_m: 0.08, tcp_speed_mps: 0.10}
      - type: ComputeIK
        name: push start IK
        generator: {type: GeneratePose, name: push start, pose: {push_start: $object, direction: $direction, distance_m: $distance, gap_m: 0.03}, angle_delta_rad: 3.1416}
      # Only the fingers may touch the object: a palm hitting a tall object would tip it over, so such
      # a push fails at planning (with the contact named) instead of knocking the object down.
      - {type: ModifyPlanningScene, name: allow fingers-object, allow: [[fingers, $object]]}
      - {type: MoveRelative, name: push, direction: {push_vector: $object, direction: $direction, distance_m: $distance}, max_distance_m: {push_length: $object, direction: $direction, distance_m: $distance, plus_m: 0.03}, tcp_speed_mps: 0.05, emits: push}
      # Adding an object with the id of one in the scene replaces it: the object is where the push left it.
      - {type: ModifyPlanningScene, name: object moved, add: [{moved: $object, direction: $direction, distance_m: $distance}]}
      # Back off before going up: fingers still pressed on the object would drag it up and tip it.
      - {type: MoveRelative, name: back off, direction: {push_vector: $object, direction: $direction, distance_m: $distance, back: true}, max_distance_m: 0.008, tcp_speed_mps: 0.05}
      - {type: MoveRelative, name: retreat, direction: [0, 0, 1], min_distance_m: 0.04, max_distance_m: 0.08}
      - {type: ModifyPlanningScene, name: forbid fingers-object, forbid: [[fingers, $object]]}
