primitive: button_press
description: >
  Press a button once with the closed gripper, straight down, and come back up. To press a button N
  times, repeat the step N times (the rules router turns "twice" or "3 times" into repeated steps):
  each press is planned with the whole task and verified on its own, from the depth the fingertips
  reached (the joint positions at the bottom of the press) against the cap's perceived height.
slots:
  press: {type: mark, shapes: [button], doc: the button to press}
# The fingertips hover 6 cm above the button's top, travel 6 cm + 7.5 mm down (past 70 % of an
# 8 mm stroke, the cap's travel perceived from its top) and come back up.
stages:
  - {type: Gripper, name: close fingers, action: close}
  - {type: Connect, name: move above button}
  - type: SerialContainer
    name: press
    stages:
      - type: ComputeIK
        name: hover IK
        generator: {type: GeneratePose, name: hover pose, pose: {above: $press, fingertips_m: 0.06}, angle_delta_rad: 1.5708}
      - {type: ModifyPlanningScene, name: allow fingers-button, allow: [[fingers, $press]]}
      - {type: MoveRelative, name: push down, direction: [0, 0, -1], max_distance_m: 0.0675, tcp_speed_mps: 0.05, emits: press}
      - {type: MoveRelative, name: come up, direction: [0, 0, 1], max_distance_m: 0.0675, tcp_speed_mps: 0.10}
      - {type: ModifyPlanningScene, name: forbid fingers-button, forbid: [[fingers, $press]]}
