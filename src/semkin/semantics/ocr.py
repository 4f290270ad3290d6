"""Reading a command shown on a screen in the camera image, with the ``ocr`` extra (rapidocr 3.x).

**Which text is the command.** Only the text on the *designated display* is read: the largest
bright, rectangular panel framed by a dark bezel (a screen lit from inside, as a tablet or a monitor
looks from above). :func:`find_display` finds it in the RGB image from geometry and contrast alone:
a bright region (grey level >= ``DisplayConfig.bright_min``) that fills its rotated bounding
rectangle, whose aspect ratio is a screen's, and whose surrounding ring (``bezel_frac`` of its short
side) is dark (mean <= ``bezel_max``). A sign or a label printed on an object lies on the table or on
the object, with no dark bezel around it, so it is never designated; text elsewhere in the image is
never read, because OCR runs on the display's rectified crop only.

rapidocr 3.x ships its detection, orientation and recognition models (ONNX) in its wheel and runs
them with onnxruntime; semkin checks the files are there before the engine starts, so nothing is
downloaded. rapidocr depends on opencv-python-headless (as semkin does), so the extra lives in the
main environment.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import SemkinError

log = logging.getLogger(__name__)
INSTALL_HINT = ("reading a command from the image needs the 'ocr' extra: pip install 'semkin[ocr]' "
                "(rapidocr 3.x with onnxruntime)")


@dataclass(frozen=True)
class TextLine:
    text: str
    score: float
    box_xyxy: tuple[int, int, int, int]


@dataclass(frozen=True)
class DisplayConfig:
    """How the designated display is found (grey levels 0..255, sizes in pixels or fractions)."""

    bright_min: int = 170
    bezel_max: float = 70.0
    bezel_frac: float = 0.06
    min_area_px: int = 2000
    min_fill: float = 0.85
    aspect_range: tuple[float, float] = (1.1, 3.5)


@dataclass(frozen=True)
class Display:
    """The designated display: its corners in the image (x, y pixels: top-left, top-right,
    bottom-right, bottom-left of the upright panel) and its area."""

    corners_px: NDArray[np.float64]
    area_px: float
    bezel_mean: float

    @property
    def box_xyxy(self) -> tuple[int, int, int, int]:
        x0, y0 = self.corners_px.min(axis=0)
        x1, y1 = self.corners_px.max(axis=0)
        return int(x0), int(y0), int(x1), int(y1)


def find_display(image_rgb: NDArray[np.uint8], config: DisplayConfig | None = None) -> Display | None:
    """The largest bright screen-like rectangle framed by a dark bezel, or None when there is none."""
    c = config or DisplayConfig()
    _check_rgb(image_rgb)
    gray = cv2.cvtColor(image_rgb, cv2.COLOR_RGB2GRAY)
    # Close the dark letters inside the panel so the panel is one region.
    k = max(3, int(round(0.02 * min(gray.shape))) | 1)
    bright = cv2.morphologyEx((gray >= c.bright_min).astype(np.uint8), cv2.MORPH_CLOSE,
                              cv2.getStructuringElement(cv2.MORPH_RECT, (k, k)))
    contours, _ = cv2.findContours(bright, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    best: Display | None = None
    for cnt in contours:
        area = float(cv2.contourArea(cnt))
        if area < c.min_area_px:
            continue
        (cx, cy), (w, h), angle = cv2.minAreaRect(cnt)
        if w * h <= 0 or area / (w * h) < c.min_fill:
            continue
        long_side, short_side = max(w, h), min(w, h)
        if not c.aspect_range[0] <= long_side / short_side <= c.aspect_range[1]:
            continue
        corners = cv2.boxPoints(((cx, cy), (w, h), angle))
        ring = int(max(3, round(c.bezel_frac * short_side)))
        inner = np.zeros_like(gray)
        cv2.fillPoly(inner, [corners.astype(np.int32)], 1)
        outer = cv2.dilate(inner, cv2.getStructuringElement(cv2.MORPH_RECT, (2 * ring + 1, 2 * ring + 1)))
        band = (outer > 0) & (inner == 0)
        # A panel cut by the image border may be part of something larger: not a whole display. (Its
        # bezel may be cut: the ring is measured where it is in view.)
        if not band.any() or _touches_border(corners, gray.shape, 2):
            continue
        bezel = float(gray[band].mean())
        if bezel > c.bezel_max:
            continue
        if best is None or area > best.area_px:
            best = Display(_upright(corners), area, bezel)
    return best


def _touches_border(corners: NDArray[Any], shape: tuple[int, ...], margin_px: int) -> bool:
    h, w = shape[:2]
    return bool((corners.min(axis=0) < margin_px).any() or corners[:, 0].max() > w - 1 - margin_px
                or corners[:, 1].max() > h - 1 - margin_px)


def _upright(corners: NDArray[Any]) -> NDArray[np.float64]:
    """Order a rectangle's corners top-left, top-right, bottom-right, bottom-left with the long side
    horizontal (text runs along it; a panel upside down is turned by the OCR's orientation model)."""
    pts = np.asarray(corners, float)
    centre = pts.mean(axis=0)
    order = np.argsort(np.arctan2(pts[:, 1] - centre[1], pts[:, 0] - centre[0]))  # clockwise in image coordinates
    pts = pts[order]
    # Start at the corner whose next edge is a long one pointing right-ish.
    for s in range(4):
        p = np.roll(pts, -s, axis=0)
        top = p[1] - p[0]
        if np.linalg.norm(top) >= np.linalg.norm(p[2] - p[1]) - 1e-6 and top[0] >= 0:
            return p
    return pts


def rectified(image_rgb: NDArray[np.uint8], display: Display, height_px: int = 160) -> NDArray[np.uint8]:
    """The display's panel warped to an upright rectangle ``height_px`` high."""
    tl, tr, br, bl = display.corners_px
    w_src, h_src = float(np.linalg.norm(tr - tl)), float(np.linalg.norm(bl - tl))
    width = int(round(height_px * w_src / max(h_src, 1.0)))
    dst = np.array([[0, 0], [width - 1, 0], [width - 1, height_px - 1], [0, height_px - 1]], np.float32)
    m = cv2.getPerspectiveTransform(display.corners_px.astype(np.float32), dst)
    out = cv2.warpPerspective(image_rgb, m, (width, height_px), flags=cv2.INTER_CUBIC, borderMode=cv2.BORDER_REPLICATE)
    return np.asarray(out, np.uint8)


def _model_files() -> list[Path]:
    """The ONNX models in rapidocr's wheel (its ``models`` folder); an error when there are none."""
    import rapidocr

    folder = Path(rapidocr.__file__).parent / "models"
    files = sorted(folder.glob("*.onnx"))
    kinds = {k for f in files for k in ("det", "rec", "cls") if f"_{k}" in f.name}
    if kinds != {"det", "rec", "cls"}:
        raise SemkinError(f"rapidocr's models are not in its package ({folder} has {[f.name for f in files]}; "
                          "detection, recognition and orientation are needed); semkin downloads nothing: "
                          "reinstall the 'ocr' extra")
    return files


class ScreenReader:
    """Reads text from an RGB image. The OCR engine is created on first use."""

    def __init__(self, min_score: float = 0.5, det_limit_side_len: int = 960, engine: Any = None,
                 display: DisplayConfig | None = None) -> None:
        self.min_score = min_score
        self.det_limit_side_len = det_limit_side_len
        self.display_config = display or DisplayConfig()
        self._engine = engine

    @property
    def engine(self) -> Any:
        if self._engine is None:
            try:
                from rapidocr import RapidOCR
            except ImportError as e:
                raise SemkinError(f"{INSTALL_HINT} ({e})") from None
            _model_files()
            self._engine = RapidOCR(params={"Global.log_level": "error", "Global.text_score": self.min_score,
                                            "Det.limit_type": "max", "Det.limit_side_len": self.det_limit_side_len})
        return self._engine

    def lines(self, image_rgb: NDArray[np.uint8]) -> list[TextLine]:
        """Text lines above ``min_score`` anywhere in the image, in reading order (top to bottom, then
        left to right)."""
        _check_rgb(image_rgb)
        result = self.engine(cv2.cvtColor(image_rgb, cv2.COLOR_RGB2BGR))
        boxes = getattr(result, "boxes", None)
        if boxes is None:
            return []
        out = []
        for box, text, score in zip(boxes, result.txts, result.scores, strict=True):
            pts = np.asarray(box, float).reshape(-1, 2)
            if float(score) < self.min_score or not str(text).strip():
                continue
            x0, y0 = pts.min(axis=0)
            x1, y1 = pts.max(axis=0)
            out.append(TextLine(str(text).strip(), float(score), (int(x0), int(y0), int(x1), int(y1))))
        return reading_order(out)

    def read(self, image_rgb: NDArray[np.uint8]) -> str:
        """All the text in the image as one string ('' when there is none)."""
        text = " ".join(line.text for line in self.lines(image_rgb))
        log.info("OCR read %r", text)
        return text

    def read_display(self, image_rgb: NDArray[np.uint8]) -> tuple[str, Display]:
        """The text on the designated display (:func:`find_display`) and the display; only its crop is
        read. :class:`SemkinError` when no display is in view or it shows no text."""
        display = find_display(image_rgb, self.display_config)
        if display is None:
            raise SemkinError("no display in view: no bright rectangular panel framed by a dark bezel "
                              "(text on signs or labels is never read as a command)")
        text = self.read(rectified(image_rgb, display))
        if not text:
            raise SemkinError(f"the display at pixels {display.box_xyxy} shows no text the OCR can read")
        log.info("display at %s reads %r", display.box_xyxy, text)
        return text, display


def reading_order(lines: Sequence[TextLine]) -> list[TextLine]:
    """Group boxes into rows (vertical overlap of more than half a line), rows top to bottom, left to right."""
    rows: list[list[TextLine]] = []
    for ln in sorted(lines, key=lambda ln: (ln.box_xyxy[1] + ln.box_xyxy[3]) / 2):
        cy = (ln.box_xyxy[1] + ln.box_xyxy[3]) / 2
        if rows:
            last = rows[-1]
            top = min(x.box_xyxy[1] for x in last)
            bottom = max(x.box_xyxy[3] for x in last)
            if top <= cy <= bottom:
                last.append(ln)
                continue
        rows.append([ln])
    return [ln for row in rows for ln in sorted(row, key=lambda ln: ln.box_xyxy[0])]


def read_command(image_rgb: NDArray[np.uint8], min_score: float = 0.5) -> str:
    """The command on the designated display in ``image_rgb`` (needs the ``ocr`` extra)."""
    return ScreenReader(min_score=min_score).read_display(image_rgb)[0]


def _check_rgb(image_rgb: NDArray[Any]) -> None:
    if image_rgb.ndim != 3 or image_rgb.shape[2] != 3 or image_rgb.dtype != np.uint8:
        raise SemkinError(f"expected an RGB image (H, W, 3) of uint8, got shape {image_rgb.shape} {image_rgb.dtype}")
