primitive: place_at
description: >
  Pick an object and put it down on the table at a position: a named workspace location (centre, the
  edge middles left, right, forward, back, the corners forward_left, forward_right, back_left,
  back_right), 'xy X Y' in world metres, 'DIRECTION DISTANCE_M of MARK' (an image direction and metres
  from a mark) or 'between A B' (two marks). The object goes to the nearest free, reachable table spot
  within 8 cm of that point.
slots:
  object: {type: mark, shapes: [box, cylinder, sphere, rod, peg, object], doc: the object to move}
  position: {type: position, doc: where on the table to put it}
# The pick is pick_and_place's; the object is put down with its bottom 1 mm above the table.
stages:
  - {type: Gripper, name: open hand, width_m: {pregrasp_width: $object}}
  - {type: Connect, name: move to pick}
  - type: SerialContainer
    name: pick
    stages:
      - {type: ModifyPlanningScene, name: allow gripper-object, allow: [[gripper, $object], [fingers, table]]}
      - {type: MoveRelative, name: approach, direction: [0, 0, -1], min_distance_m: 0.05, max_distance_m: 0.10, tcp_speed_mps: 0.15}
      - type: ComputeIK
        name: grasp pose IK
        generator: {type: GenerateGraspPose, name: grasp poses, object: $object, angle_delta_rad: 0.7854}
      - {type: Gripper, name: close, action: close, force_n: 60, object: $object, emits: grasp}
      - {type: ModifyPlanningScene, name: attach object, attach: [$object], allow: {touching: $object}}
      - {type: MoveRelative, name: lift, direction: [0, 0, 1], min_distance_m: 0.05, max_distance_m: 0.10, tcp_speed_mps: 0.15}
      - {type: ModifyPlanningScene, name: forbid object-support, forbid: {touching: $object}}
      - {type: ModifyPlanningScene, name: forbid fingers-table, forbid: [[fingers, table]]}
  - {type: Connect, name: move to place}
  - type: SerialContainer
    name: place
    stages:
      - {type: ModifyPlanningScene, name: allow object-table, allow: [[$object, table], [fingers, table]]}
      - {type: MoveRelative, name: lower, direction: [0, 0, -1], min_distance_m: 0.04, max_distance_m: 0.10, tcp_speed_mps: 0.10}
      - type: ComputeIK
        name: place pose IK
        generator: {type: GeneratePlacePose, name: place poses, object: $object, pose: {place_at: $position, object: $object}, angle_delta_rad: 1.5708}
      - {type: Gripper, name: release, width_m: {release_width: $object}, emits: release}
      - {type: ModifyPlanningScene, name: detach object, detach: [$object]}
      - {type: MoveRelative, name: retreat, direction: [0, 0, 1], min_distance_m: 0.04, max_distance_m: 0.10}
      - {type: ModifyPlanningScene, name: forbid gripper-object, forbid: [[gripper, $object], [$object, table], [fingers, table]]}
