primitive: pick_and_place
description: >
  Pick an object and place it on a surface (plate, board), into a container (bowl, tray),
  or into a pegboard hole with a straight insertion.
slots:
  pick_frame: {type: mark, shapes: [box, cylinder, sphere, rod, peg, object], doc: the object to pick}
  place_frame: {type: mark, shapes: [plate, bowl, tray, hole, box, cylinder], doc: where to put it}
# `{place_on: $place_frame, object: $pick_frame}` is the object's bottom-centre pose at the target:
# on top of a surface at its perceived height, dropped 1 cm above a container's rim, each at the
# free spot nearest the centre; or 2 mm above a hole's board top (the peg drops in). `when` keeps a stage only for the listed target shapes.
stages:
  - {type: Gripper, name: open hand, width_m: {pregrasp_width: $pick_frame}}
  - {type: Connect, name: move to pick}
  - type: SerialContainer
    name: pick
    stages:
      # The fingertips go down to 4 mm above the table to hold low objects below their middle.
      - {type: ModifyPlanningScene, name: allow gripper-object, allow: [[gripper, $pick_frame], [fingers, table]]}
      - {type: MoveRelative, name: approach, direction: [0, 0, -1], min_distance_m: 0.05, max_distance_m: 0.10, tcp_speed_mps: 0.15}
      - type: ComputeIK
        name: grasp pose IK
        generator: {type: GenerateGraspPose, name: grasp poses, object: $pick_frame, angle_delta_rad: 0.7854}
      - {type: Gripper, name: close, action: close, force_n: 60, object: $pick_frame, emits: grasp}
      # The object may be lifted off whatever it rests on or leans against (the table, a box, a plate).
      - {type: ModifyPlanningScene, name: attach object, attach: [$pick_frame], allow: {touching: $pick_frame}}
      - {type: MoveRelative, name: lift, direction: [0, 0, 1], min_distance_m: 0.05, max_distance_m: 0.10, tcp_speed_mps: 0.15}
      - {type: ModifyPlanningScene, name: forbid object-support, forbid: {touching: $pick_frame}}
      - {type: ModifyPlanningScene, name: forbid fingers-table, forbid: [[fingers, table]]}
  - {type: Connect, name: move to place}
  - type: SerialContainer
    name: place
    when: {slot: place_frame, shapes: [plate, bowl, tray]}
    stages:
      # Low objects are held close to their bottom: the fingertips come near the target's surface.
      - {type: ModifyPlanningScene, name: allow object-target, allow: [[$pick_frame, $place_frame], [fingers, $place_frame]]}
      - {type: MoveRelative, name: lower, direction: [0, 0, -1], min_distance_m: 0.04, max_distance_m: 0.10, tcp_speed_mps: 0.10}
      - type: ComputeIK
        name: place pose IK
        generator: {type: GeneratePlacePose, name: place poses, object: $pick_frame, pose: {place_on: $place_frame, object: $pick_frame}, angle_delta_rad: 1.5708}
      - {type: Gripper, name: release, width_m: {release_width: $pick_frame}, emits: release}
      - {type: ModifyPlanningScene, name: detach object, detach: [$pick_frame]}
      - {type: MoveRelative, name: retreat, direction: [0, 0, 1], min_distance_m: 0.04, max_distance_m: 0.10}
      - {type: ModifyPlanningScene, name: forbid gripper-object, forbid: [[gripper, $pick_frame], [$pick_frame, $place_frame], [fingers, $place_frame]]}
      # Let go above a container's rim, the object falls to its floor: a later object put in beside
      # it is held above it, not beside it at the same height (a bowl or tray: no-op on a plate).
      - {type: ModifyPlanningScene, name: drop into container, drop: {drop_into: $place_frame, object: $pick_frame}}
  - type: SerialContainer
    name: stack
    when: {slot: place_frame, shapes: [box, cylinder]}
    stages:
      # Stacking (towers of up to 4 cubes): the same place, slow and low. The carried object comes down
      # the last 4-6 cm at 3 cm/s onto the perceived top of the box below (the closed loop re-perceives
      # it after every step), is let go 1 mm above it (`place_on`), and the hand leaves at 4 cm/s, so
      # neither the landing nor the fingers sliding off tip the tower.
      - {type: ModifyPlanningScene, name: allow object-target, allow: [[$pick_frame, $place_frame], [fingers, $place_frame]]}
      - {type: MoveRelative, name: lower, direction: [0, 0, -1], min_distance_m: 0.04, max_distance_m: 0.06, tcp_speed_mps: 0.03}
      - type: ComputeIK
        name: place pose IK
        generator: {type: GeneratePlacePose, name: place poses, object: $pick_frame, pose: {place_on: $place_frame, object: $pick_frame}, angle_delta_rad: 1.5708}
      - {type: Gripper, name: release, width_m: {release_width: $pick_frame}, emits: release}
      - {type: ModifyPlanningScene, name: detach object, detach: [$pick_frame]}
      - {type: MoveRelative, name: retreat, direction: [0, 0, 1], min_distance_m: 0.04, max_distance_m: 0.10, tcp_speed_mps: 0.04}
      - {type: ModifyPlanningScene, name: forbid gripper-object, forbid: [[gripper, $pick_frame], [$pick_frame, $place_frame], [fingers, $place_frame]]}
  - type: SerialContainer
    name: insert
    when: {slot: place_frame, shapes: [hole]}
    stages:
      - {type: ModifyPlanningScene, name: allow peg-board, allow: [[$pick_frame, {board_of: $place_frame}]]}
      # Pegs seated in the neighbouring holes stand a few millimetres from the fingers.
      - {type: ModifyPlanningScene, name: allow fingers-neighbours, allow: {fingers_near: $place_frame, radius_m: 0.05}}
      - {type: MoveRelative, name: straight insertion, direction: [0, 0, -1], min_distance_m: 0.04, max_distance_m: 0.08, tcp_speed_mps: 0.04}
      - type: ComputeIK
        name: insertion pose IK
        generator: {type: GeneratePlacePose, name: insertion poses, object: $pick_frame, pose: {place_on: $place_frame}, angle_delta_rad: 1.5708}
      - {type: Gripper, name: release, width_m: {release_width: $pick_frame, margin_m: 0.008}, emits: insert}
      - {type: ModifyPlanningScene, name: detach peg, detach: [$pick_frame]}
      - {type: MoveRelative, name: retreat, direction: [0, 0, 1], min_distance_m: 0.04, max_distance_m: 0.08}
      - {type: ModifyPlanningScene, name: forbid gripper-peg, forbid: [[gripper, $pick_frame], [$pick_frame, {board_of: $place_frame}]]}
      - {type: ModifyPlanningScene, name: forbid fingers-neighbours, forbid: {fingers_near: $place_frame, radius_m: 0.05}}
