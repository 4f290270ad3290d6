"""The shipped primitives: ``<name>.yaml`` (template) + ``<name>.py`` (effect, verification, events,
router hook) each. See ``semkin.library.registry`` for what a module defines."""
