primitive: button_press
description: >
  Press a button once with the closed gripper, straight down, and come back up. To press a button N
  times, repeat the step N times (the rules router turns "twice" or "3 times" into repeated steps):
  each press is planned with the whole task and verified on its own, from the depth the fingertips
  reached (the joint positions at the bottom of the press) against the cap's perceived height.
slots:
  press: {type: mark, shapes: [button], doc: the button to press}
# The fingertips hover 6 cm above the button's perceived top, travel 6 cm + 12 mm down and come back
# up. 12 mm = a full 8 mm stroke + the 4 mm sensing budget (button_press.SENSING_BUDGET_M): a cap
# perceived up to 4 mm too high is still pressed to the bottom of its travel; one perceived too low
# stops the fingers on the housing (a stall well inside the arm's tracking tolerance). The press
# depth is button_press.PLANNED_DEPTH_M (a test checks the two agree).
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
      - {type: MoveRelative, name: push down, direction: [0, 0, -1], max_distance_m: 0.072, tcp_speed_mps: 0.05, emits: press}
      - {type: MoveRelative, name: come up, direction: [0, 0, 1], max_distance_m: 0.072, tcp_speed_mps: 0.10}
      - {type: ModifyPlanningScene, name: forbid fingers-button, forbid: [[fingers, $press]]}
