"""Typed, locked perception options (unknown keys fail). Units are in the field names and docs."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class RegionOfInterest(_Strict):
    """The workspace marks may go on: a box on the table in world coordinates, within the arm's reach.

    Pixels whose back-projected point lies outside are ignored by segmentation, so no marks land on
    the robot, the table edge or the floor."""

    x_m: tuple[float, float] = Field(default=(0.10, 0.95), description="world x range, m")
    y_m: tuple[float, float] = Field(default=(-0.60, 0.60), description="world y range, m")
    max_height_m: float = Field(default=0.35, gt=0, description="highest point above the table plane, m")
    reach_m: float = Field(default=0.85, gt=0, description="horizontal distance from the base axis, m")
    #: Optional image box (x0, y0, x1, y1) in pixels; also the box prompt given to FastSAM.
    image_box_xyxy: tuple[int, int, int, int] | None = None


class RGBDConfig(_Strict):
    """The embedded RGB-D segmenter (``segmenter="rgbd"``) has no options of its own: its thresholds
    (``min_height_m``, ``fragment_px``, ``min_object_px``, ``plate_max_height_m``) are
    :class:`PerceptionConfig` fields, shared with measuring and classifying the marks."""


class FastSAMConfig(_Strict):
    """The optional FastSAM backend (``pip install semkin[fastsam]``). Weights are never downloaded."""

    weights: Path | None = Field(default=None, description="path to a FastSAM .pt file (e.g. FastSAM-s.pt)")
    imgsz: int = Field(default=640, ge=32, description="inference size, px")
    conf: float = Field(default=0.4, gt=0, le=1)
    iou: float = Field(default=0.9, gt=0, le=1)
    device: str = Field(default="cpu", description="torch device, e.g. 'cpu' or 'cuda:0'")
    min_area_px: int = Field(default=60, ge=1)


class PerceptionConfig(_Strict):
    """Options of ``perceive``. Defaults suit the 640x480 wrist camera at the observe pose."""

    segmenter: str = Field(default="rgbd", description="the segmenter by name, one of "
                           "semkin.perception.registry.SEGMENTERS (rgbd, fastsam)")
    #: Options of ``segmenter="fastsam"``. A segmenter's options live in the field named like it.
    fastsam: FastSAMConfig = FastSAMConfig()
    roi: RegionOfInterest = RegionOfInterest()
    labels: Literal["numbers", "letters"] = Field(default="numbers", description="how SoM labels are written")
    pixel_offset_px: float = Field(default=0.5, description="pixel-centre offset of K (0.5 OpenGL/sim, 0 OpenCV)")
    # --- depth and table plane ---
    depth_median_px: int = Field(default=3, ge=0, le=5, description="median filter of depth, px (3 or 5; 0 = none)")
    edge_range_m: float = Field(default=0.008, gt=0, description="depth spread in 3x3 above which a pixel is on an "
                                "edge: segmented but not measured (flying pixels), m")
    level_table: bool = Field(default=True, description="the table is the world plane z = 0: correct the camera "
                              "pose's tilt and height by the fitted plane (absorbs hand-eye tilt error)")
    plane_inlier_m: float = Field(default=0.003, gt=0, description="RANSAC inlier distance to the table plane, m")
    min_height_m: float = Field(default=0.0025, gt=0, description="foreground: height above the table plane, m")
    # --- colour ---
    color_naming: Literal["reflectance", "calibrated"] = Field(
        default="reflectance", description="reflectance: palette colour under the light measured on the table "
        "(no calibration); calibrated: nearest colour of the shipped renderer calibration")
    white_balance: bool = Field(default=True, description="white-balance pixels to the calibration's table "
                                "colour before colour classes (exposure and white-balance drift)")
    # --- regions ---
    min_object_px: int = Field(default=60, ge=1, description="smallest region kept as an object, px")
    min_object_width_m: float = Field(default=0.004, ge=0, description="narrowest footprint kept as an object, m")
    cut_border_px: int = Field(default=1, ge=-1, description="an object whose mask comes this close to the image "
                               "border may go on beyond it: it is marked partial (shape 'partial', no class claimed "
                               "for what was not seen); -1: never")
    fragment_px: int = Field(default=40, ge=1, description="colour fragments smaller than this merge into a neighbour, px")
    support_min_m: float = Field(default=0.003, gt=0,
                                 description="a surface this high above the table can carry objects (plate, box, bowl floor), m")
    # --- shapes (geometric conventions, metres) ---
    peg_max_diameter_m: float = Field(default=0.026, gt=0, description="a standing cylinder at most this wide is a peg")
    plate_max_height_m: float = Field(default=0.012, gt=0, description="flat objects at most this tall are plates")
    hole_min_depth_m: float = Field(default=0.006, gt=0, description="a pit this deep in a board top is a hole")
    # --- Set-of-Mark drawing ---
    label_font_scale: float = Field(default=0.45, gt=0)
    label_pad_px: int = Field(default=2, ge=0)
    outline_px: int = Field(default=2, ge=1)

    @field_validator("segmenter")
    @classmethod
    def _known_segmenter(cls, name: str) -> str:
        from semkin.core.errors import ConfigError
        from semkin.perception.registry import SEGMENTERS

        try:
            SEGMENTERS.entry(name)
        except ConfigError as e:  # its message lists the valid names; pydantic wants a ValueError
            raise ValueError(str(e)) from None
        return name

    def segmenter_options(self) -> BaseModel | None:
        """The chosen segmenter's options: the field named like it (``fastsam``), else None (defaults)."""
        opts = getattr(self, self.segmenter, None)
        return opts if isinstance(opts, BaseModel) else None
