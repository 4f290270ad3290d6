"""Reading a command shown on a screen: the ocr extra (rapidocr-onnxruntime) is optional."""

from __future__ import annotations

import sys

import cv2
import numpy as np
import pytest

from semkin.core.errors import SemkinError
from semkin.semantics.ocr import ScreenReader, TextLine, reading_order


def _screen() -> np.ndarray:
    img = np.full((480, 640, 3), 40, np.uint8)
    cv2.rectangle(img, (60, 150), (580, 330), (250, 250, 250), -1)
    cv2.putText(img, "press the red button", (80, 210), cv2.FONT_HERSHEY_SIMPLEX, 1.2, (0, 0, 0), 2, cv2.LINE_AA)
    cv2.putText(img, "then go home", (80, 290), cv2.FONT_HERSHEY_SIMPLEX, 1.2, (0, 0, 0), 2, cv2.LINE_AA)
    return img


def test_missing_extra_says_what_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "rapidocr_onnxruntime", None)  # import fails as if not installed
    with pytest.raises(SemkinError, match=r"pip install 'semkin\[ocr\]'"):
        ScreenReader().read(_screen())


def test_reading_order_rows_then_columns():
    lines = [TextLine("home", 0.9, (300, 100, 380, 130)), TextLine("then go", 0.9, (100, 102, 280, 128)),
             TextLine("press the button", 0.9, (100, 40, 400, 70))]
    assert [ln.text for ln in reading_order(lines)] == ["press the button", "then go", "home"]


def test_reads_a_command_from_the_image():
    pytest.importorskip("rapidocr_onnxruntime", reason="the ocr extra is not installed")
    assert ScreenReader().read(_screen()).lower() == "press the red button then go home"
