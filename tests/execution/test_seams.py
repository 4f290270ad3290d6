"""The Backend and Camera base classes: the guard, the context manager, idempotent connect and
disconnect; SimBackend and SimCamera over one real SimWorld; the backend registry."""

from __future__ import annotations

import numpy as np
import pytest

from semkin.core.errors import SemkinError
from semkin.execution import (
    BACKENDS,
    Backend,
    Camera,
    ExecutionReport,
    NotConnectedError,
    RobotState,
    SimBackend,
    SimBackendConfig,
    SimCamera,
)
from semkin.motion.solution import Solution
from semkin.sim import SimWorld, parse_scene


class Recorder(Backend):
    """A backend that records the verbs the base class lets through (no device behind it)."""

    name = "recorder"

    def __init__(self, fail_connect: bool = False) -> None:
        self.calls: list[str] = []
        self.fail_connect = fail_connect

    def _connect(self) -> None:
        self.calls.append("connect")
        if self.fail_connect:
            raise SemkinError("recorder: controller at 192.0.2.1 refused the connection")

    def _disconnect(self) -> None:
        self.calls.append("disconnect")

    def _state(self) -> RobotState:
        self.calls.append("state")
        return RobotState(np.zeros(6), 0.05, 0.0)

    def _execute(self, solution: Solution) -> ExecutionReport:
        self.calls.append("execute")
        return ExecutionReport(True)

    def _stop(self) -> None:
        self.calls.append("stop")


def test_backend_guard_names_the_backend_and_the_verb() -> None:
    b = Recorder()
    assert not b.is_connected
    with pytest.raises(NotConnectedError, match=r"recorder backend: state\(\) while not connected; call connect\(\) first"):
        b.state()
    with pytest.raises(NotConnectedError, match=r"recorder backend: execute\(\) while not connected"):
        b.execute(None)  # type: ignore[arg-type]
    assert b.calls == []  # the guard stops before the device is touched


def test_context_manager_connects_once_and_always_disconnects() -> None:
    b = Recorder()
    with pytest.raises(RuntimeError), b as same:
        assert same is b and b.is_connected
        b.connect()  # idempotent
        assert b.state().gripper_m == 0.05
        raise RuntimeError("boom")
    assert not b.is_connected and b.calls == ["connect", "state", "disconnect"]
    b.disconnect()  # a no-op when not connected
    assert b.calls == ["connect", "state", "disconnect"]
    with pytest.raises(NotConnectedError):
        b.state()


def test_a_failed_connect_leaves_it_disconnected() -> None:
    b = Recorder(fail_connect=True)
    with pytest.raises(SemkinError, match="refused"):
        b.connect()
    assert not b.is_connected
    with pytest.raises(NotConnectedError):
        b.state()


def test_a_subclass_must_write_every_verb() -> None:
    class Half(Backend):
        def _connect(self) -> None: ...

        def _disconnect(self) -> None: ...

    with pytest.raises(TypeError, match="abstract"):
        Half()  # type: ignore[abstract]
    with pytest.raises(TypeError, match="abstract"):
        Camera()  # type: ignore[abstract]


def test_an_unnamed_backend_is_named_by_its_class() -> None:
    class Unnamed(Recorder):
        name = ""

    with pytest.raises(NotConnectedError, match=r"^Unnamed backend: state\(\) while not connected"):
        Unnamed().state()


@pytest.fixture(scope="module")
def world() -> SimWorld:
    w = SimWorld(parse_scene({"name": "seams", "objects": [
        {"id": "cube", "kind": "box", "color": "red", "size": [0.04, 0.04, 0.04], "pose": [0.5, 0.05, 0.0, 0.0]}]}))
    yield w
    w.close()


def test_sim_camera_is_its_own_seam_with_the_same_guard(world: SimWorld) -> None:
    camera = SimCamera(world)
    assert isinstance(camera, Camera) and not isinstance(camera, Backend)
    with pytest.raises(NotConnectedError, match=r"sim camera: observe\(\) while not connected; call connect\(\) first"):
        camera.observe()
    with camera:
        obs = camera.observe()
    assert obs.rgb.shape == (480, 640, 3) and obs.depth.shape == (480, 640)
    assert not camera.is_connected


def test_sim_backend_from_the_registry(world: SimWorld) -> None:
    backend = BACKENDS.create("sim", BACKENDS.config("sim", tracking_tolerance_rad=0.07), world=world)
    assert isinstance(backend, SimBackend) and isinstance(backend, Backend) and not isinstance(backend, Camera)
    assert backend.config == SimBackendConfig(tracking_tolerance_rad=0.07)
    with pytest.raises(NotConnectedError, match=r"sim backend: state\(\)"):
        backend.state()
    with backend:
        s = backend.state()
    np.testing.assert_allclose(s.q, world.arm_q())
    assert s.time_s == world.time


def test_stop_latches_until_the_next_connect() -> None:
    b = Recorder()
    b.stop()  # not connected: nothing to stop, but it latches
    assert b.calls == [] and b.stop_requested
    with b:
        assert not b.stop_requested  # a fresh connection clears it
        b.stop()
        assert b.calls == ["connect", "stop"]
        rep = b.execute(Solution(()))
        assert "execute" not in b.calls  # nothing reaches the device after stop()
        assert rep.stopped and not rep.success and rep.parts_done == 0
