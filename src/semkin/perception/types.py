"""What perception produces: marks (Set-of-Mark labels with 3D frames and attributes) and the scene.

These types are the contract between perception and the routers: a router sees ``PerceivedScene``
(facts table + SoM image), never the simulator.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from semkin.core.observation import Observation
from semkin.core.se3 import SE3

if TYPE_CHECKING:
    from semkin.perception.geometry import SceneGeometry

Shape = Literal["box", "cylinder", "sphere", "rod", "plate", "bowl", "tray", "button", "peg", "board", "hole", "object",
                "partial"]
#: "object": an irregular object no primitive class fits (a mug, a bottle, an L-block, a ring, ...).
#: "partial": a workspace scan saw the object only cut by the image border, in every view that saw
#: it (``semkin.perception.fusion``): no shape is claimed for it.
SHAPES: tuple[str, ...] = ("box", "cylinder", "sphere", "rod", "plate", "bowl", "tray", "button", "peg", "board", "hole", "object",
                           "partial")
#: Shapes that hold what is put in them (an object inside may be seen only in part).
CONTAINERS: tuple[str, ...] = ("bowl", "tray")


@dataclass(frozen=True, eq=False)
class Mark:
    """One Set-of-Mark label and what perception estimated about the region under it.

    ``box_xyxy``: the mask's bounding box (x0, y0, x1, y1), pixels, end-exclusive; ``label_xy``: the
    (x, y) pixel where the label sits, inside the mask (the deepest point unless another label took it).
    ``world_T_mark``: origin at the centre of the object's top surface, z up, x along its long axis.
    ``extents_m``: (long side, short side, height) in metres. For holes, ``board`` is the board's
    mark id, ``index`` the (row, col) on a grid board or (clock index,) on a circular one, and
    ``filled`` whether a peg stands in it.
    """

    id: int
    mask: NDArray[np.bool_] = field(repr=False)
    box_xyxy: tuple[int, int, int, int]
    label_xy: tuple[int, int]
    world_T_mark: SE3
    extents_m: tuple[float, float, float]
    color: str
    shape: str
    board: int | None = None
    index: tuple[int, ...] | None = None
    filled: bool | None = None
    #: For boards: {"type": "grid", "rows": R, "cols": C} or {"type": "circle", "holes": N}.
    layout: dict[str, Any] | None = None
    #: How sure the colour name is, 0..1 (``semkin.perception.colors``: 1 - nearest / second distance).
    color_confidence: float = 1.0
    #: True when a workspace scan saw the object only cut by the image border (shape "partial"; its
    #: frame and extents are those of the part seen).
    partial: bool = False

    @property
    def frame(self) -> str:
        return f"mark_{self.id}"

    @property
    def position(self) -> NDArray[np.float64]:
        return self.world_T_mark.t


@dataclass(frozen=True)
class OrthoGrid:
    """An orthographic top-down image of the table: pixel (row, col) covers world
    x in [x_max - (row + 1) px, x_max - row px), y in [y_max - (col + 1) px, y_max - col px)
    (image-up = +x, image-right = -y, as the observe view)."""

    x_m: tuple[float, float]
    y_m: tuple[float, float]
    pixel_m: float

    @property
    def shape(self) -> tuple[int, int]:
        """(height, width) in pixels."""
        return (int(round((self.x_m[1] - self.x_m[0]) / self.pixel_m)), int(round((self.y_m[1] - self.y_m[0]) / self.pixel_m)))

    def pixels(self, x: ArrayLike, y: ArrayLike) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
        """(row, col) of world points (may lie outside the image)."""
        r = np.floor((self.x_m[1] - np.asarray(x, float)) / self.pixel_m).astype(np.intp)
        c = np.floor((self.y_m[1] - np.asarray(y, float)) / self.pixel_m).astype(np.intp)
        return r, c

    def world_xy(self, row: ArrayLike, col: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """World (x, y) of pixel centres (row, col)."""
        return (self.x_m[1] - (np.asarray(row, float) + 0.5) * self.pixel_m,
                self.y_m[1] - (np.asarray(col, float) + 0.5) * self.pixel_m)


@dataclass(frozen=True, eq=False)
class PerceivedScene:
    """Marks of one observation, with the marked (SoM) image drawn over the observation's RGB."""

    observation: Observation
    marks: tuple[Mark, ...]
    som_image: NDArray[np.uint8] = field(repr=False)
    #: Label box (x0, y0, x1, y1, end-exclusive pixels) of each mark id in ``som_image``.
    label_boxes: dict[int, tuple[int, int, int, int]] = field(default_factory=dict)
    #: "numbers" or "letters": how the labels in ``som_image`` are written (see ``label``).
    label_style: str = "numbers"
    #: Seconds: wall time per stage (geometry, segment, marks, labels, draw), ``total``, and
    #: ``cpu_total`` (CPU time of the calling thread).
    timings_s: dict[str, float] = field(default_factory=dict)
    #: A fused workspace scan (``semkin.perception.fusion``): the per-view scenes it was fused from
    #: (empty for one view), ...
    views: tuple[PerceivedScene, ...] = ()
    #: ... per fused mark id the (view index, view mark id) sightings, the one measured from first ...
    sources: dict[int, tuple[tuple[int, int], ...]] = field(default_factory=dict)
    #: ... and the top-down grid of ``observation`` (an orthographic image; see ``OrthoGrid``).
    ortho: OrthoGrid | None = None
    #: The frame geometry ``perceive`` measured from (``semkin.perception.geometry.SceneGeometry``;
    #: fusion reuses it instead of recomputing it). Only on a scene fresh from ``perceive``: a fused
    #: scene's views do not keep it (five frames' point images are megabytes).
    geometry: SceneGeometry | None = field(default=None, repr=False, compare=False)

    def label(self, mark_id: int) -> str:
        """The text drawn for a mark: its id, or letters (1 -> A, 27 -> AA)."""
        from semkin.perception.som import label_text

        return label_text(mark_id, self.label_style)

    def mark(self, mark_id: int) -> Mark:
        for m in self.marks:
            if m.id == mark_id:
                return m
        from semkin.core.errors import SemkinError, choices

        raise SemkinError(f"unknown mark {mark_id}; marks: {choices(m.id for m in self.marks)}")
