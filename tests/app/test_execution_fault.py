"""A tracking fault during a run, in real physics: the arm stops at the first fault, the step is
reported as partly executed with the tracking error, and a press that happened is reported."""

from __future__ import annotations

import numpy as np

from semkin.app.orchestrator import Orchestrator
from semkin.examples import scene_path
from semkin.execution.sim import SimBackend, SimCamera
from semkin.semantics import RulesRouter
from semkin.sim.scene_file import load_scene
from semkin.sim.world import SimWorld

TOL = 0.05  # SimBackendConfig's default tracking tolerance, rad


def test_a_fault_after_the_press_stops_the_run_and_the_press_is_reported() -> None:
    world = SimWorld(load_scene(scene_path("open_world")))
    # The test harness (not the pipeline) reads ground truth to inject the fault at the right time:
    # once the button went down, the shoulder loses 99.5 % of its PD gains (real physics: it sags).
    injected: list[float] = []

    def weaken_after_press(w: SimWorld) -> None:
        if not injected and w.buttons["red_button"].presses:
            a = w.model.actuator("shoulder_lift_joint").id
            w.model.actuator_gainprm[a, 0] *= 0.005
            w.model.actuator_biasprm[a, 1:3] *= 0.005
            injected.append(w.time)

    world.add_step_hook(weaken_after_press, 0.01)
    backend, camera = SimBackend(world), SimCamera(world)
    try:
        with backend, camera:
            report = Orchestrator(backend, camera, RulesRouter()).run("press the red button, then return home")
        world.flush_events()
        assert injected, "the button was never pressed"
        press, home = report.steps
        assert report.status == "failed" and report.failure is not None and report.failure.gate == "execution"
        assert "tracking error" in report.failure.message and "step 1 (button_press)" in report.failure.message
        # step 1: partly executed, exactly up to the fault, with the tracking error
        assert press.execution == "partial" and not press.executed
        assert "push down" in press.segments and press.fault is not None and press.fault.reason == "tracking"
        assert press.fault.stage not in press.segments
        assert press.fault.max_tracking_error_rad is not None and press.fault.max_tracking_error_rad > TOL
        assert press.max_tracking_error_rad == press.fault.max_tracking_error_rad
        assert "the arm is held" in press.message
        # the press happened and the pipeline reports it (from the segments that ran)
        assert [e.type for e in report.events] == ["press"]
        assert world.buttons["red_button"].presses == 1
        # nothing after the fault ran: step 2 never started, the arm is not home, and the joints that
        # still have their gains are held at rest (the weakened shoulder cannot hold against gravity)
        assert home.execution == "none" and not home.segments and home.fault is None
        assert not world.world_state()["robot"]["at_home"]
        assert float(np.abs(np.delete(world.arm_qd(), 1)).max()) < 0.05
    finally:
        world.close()
