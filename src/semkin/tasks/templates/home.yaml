primitive: home
description: Move the arm to its named home configuration.
slots: {}
