primitive: home
description: Move the arm to its named home configuration.
slots: {}
stages:
  - {type: MoveTo, name: move home, goal: home, solver: ompl, emits: home}
