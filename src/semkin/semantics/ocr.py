"""Reading a command shown on a screen (or a sign) in the camera image, with the ``ocr`` extra.

rapidocr-onnxruntime ships its detection and recognition models in the wheel, so nothing is
downloaded. Its detector resizes so that the longest side is at most ``det_limit_side_len``
(``det_limit_type="max"``), about ten times faster on small camera images than the default.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import SemkinError

log = logging.getLogger(__name__)
INSTALL_HINT = "reading a command from the image needs the 'ocr' extra: pip install 'semkin[ocr]' (rapidocr-onnxruntime)"


@dataclass(frozen=True)
class TextLine:
    text: str
    score: float
    box_xyxy: tuple[int, int, int, int]


class ScreenReader:
    """Reads text from an RGB image. The OCR engine is created on first use."""

    def __init__(self, min_score: float = 0.5, det_limit_side_len: int = 960, engine: Any = None) -> None:
        self.min_score = min_score
        self.det_limit_side_len = det_limit_side_len
        self._engine = engine

    @property
    def engine(self) -> Any:
        if self._engine is None:
            try:
                from rapidocr_onnxruntime import RapidOCR  # type: ignore[import-not-found]
            except ImportError as e:
                raise SemkinError(f"{INSTALL_HINT} ({e})") from None
            self._engine = RapidOCR(det_limit_type="max", det_limit_side_len=self.det_limit_side_len)
        return self._engine

    def lines(self, image_rgb: NDArray[np.uint8]) -> list[TextLine]:
        """Text lines above ``min_score``, in reading order (top to bottom, then left to right)."""
        if image_rgb.ndim != 3 or image_rgb.shape[2] != 3:
            raise SemkinError(f"expected an RGB image (H, W, 3), got shape {image_rgb.shape}")
        result, _ = self.engine(cv2.cvtColor(image_rgb, cv2.COLOR_RGB2BGR))
        out = []
        for box, text, score in result or []:
            pts = np.asarray(box, float).reshape(-1, 2)
            if float(score) < self.min_score or not str(text).strip():
                continue
            x0, y0 = pts.min(axis=0)
            x1, y1 = pts.max(axis=0)
            out.append(TextLine(str(text).strip(), float(score), (int(x0), int(y0), int(x1), int(y1))))
        return reading_order(out)

    def read(self, image_rgb: NDArray[np.uint8]) -> str:
        """The text in the image as one command string ('' when there is none)."""
        text = " ".join(line.text for line in self.lines(image_rgb))
        log.info("OCR read %r", text)
        return text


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
    """Read a command shown in ``image_rgb`` (needs the ``ocr`` extra)."""
    return ScreenReader(min_score=min_score).read(image_rgb)
