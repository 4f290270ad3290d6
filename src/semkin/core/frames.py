"""A tf2-like frame tree: named frames with parents; ``lookup(target, source)`` gives target_T_source."""

from __future__ import annotations

from semkin.core.errors import FrameError, choices
from semkin.core.se3 import SE3


class FrameTree:
    """Frames with a single root (``world`` by default). Each frame stores parent_T_frame."""

    def __init__(self, root: str = "world") -> None:
        self.root = root
        self._parent: dict[str, str] = {}
        self._parent_T: dict[str, SE3] = {}

    def set(self, frame: str, parent: str, parent_T_frame: SE3) -> None:
        """Add or replace a frame. Cycles are rejected."""
        if frame == self.root:
            raise FrameError(f"cannot re-parent the root frame {self.root!r}")
        if parent != self.root and parent not in self._parent:
            raise FrameError(f"unknown parent frame {parent!r} for {frame!r}; known frames: {choices(self.frames())}")
        p: str | None = parent
        while p is not None and p != self.root:
            if p == frame:
                raise FrameError(f"setting {frame!r} under {parent!r} would make a cycle")
            p = self._parent.get(p)
        self._parent[frame] = parent
        self._parent_T[frame] = parent_T_frame

    def remove(self, frame: str) -> None:
        children = [f for f, p in self._parent.items() if p == frame]
        if children:
            raise FrameError(f"frame {frame!r} still has children: {choices(children)}")
        self._parent.pop(frame, None)
        self._parent_T.pop(frame, None)

    def frames(self) -> list[str]:
        return [self.root, *sorted(self._parent)]

    def __contains__(self, frame: str) -> bool:
        return frame == self.root or frame in self._parent

    def parent(self, frame: str) -> str:
        self._check(frame)
        return self._parent[frame]

    def root_T(self, frame: str) -> SE3:
        """root_T_frame."""
        self._check(frame)
        T = SE3.identity()
        f = frame
        while f != self.root:
            T = self._parent_T[f] @ T
            f = self._parent[f]
        return T

    def lookup(self, target: str, source: str) -> SE3:
        """target_T_source: maps coordinates in ``source`` to ``target``."""
        return self.root_T(target).inverse() @ self.root_T(source)

    def _check(self, frame: str) -> None:
        if frame not in self:
            raise FrameError(f"unknown frame {frame!r}; known frames: {choices(self.frames())}")
