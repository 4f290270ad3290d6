"""The primitive library: each primitive is one unit (template YAML + one Python module with its
symbolic effect, verification, declared events and router hook), in a registry everything
dispatches through.

    from semkin.library import load_library, default_library, PRIMITIVES_DIR
    lib = default_library()                       # the shipped primitives
    lib = load_library(PRIMITIVES_DIR, "my_prims") # plus your own directory of <name>.yaml + <name>.py
    world = SymbolicWorld.from_scene(scene).apply(instance.steps, lib)
"""

from semkin.library.events import EventContext, PipelineEvent
from semkin.library.goals import (
    AllOf,
    AtHome,
    FilledHoles,
    Goal,
    InOrder,
    PlacedOn,
    Pressed,
    Pushed,
    check_goal,
    reaches,
)
from semkin.library.registry import (
    PRIMITIVES_DIR,
    Library,
    Primitive,
    RouterHook,
    as_library,
    default_library,
    load_library,
    load_primitive,
)
from semkin.library.symbolic import Event, SymbolicError, SymbolicWorld, SymObject, SymStep
from semkin.library.template import Slot, Template
from semkin.library.verification import StepCheck, Verdict

__all__ = [
    "PRIMITIVES_DIR", "Library", "Primitive", "RouterHook", "Slot", "Template", "as_library", "default_library",
    "load_library", "load_primitive", "Event", "SymbolicError", "SymbolicWorld", "SymObject", "SymStep",
    "StepCheck", "Verdict", "EventContext", "PipelineEvent",
    "Goal", "AllOf", "AtHome", "FilledHoles", "InOrder", "PlacedOn", "Pressed", "Pushed", "check_goal", "reaches",
]
