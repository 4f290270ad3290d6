"""Reading a command shown on a screen: rapidocr 3.x (the ocr extra, in the test install), the
designated display, and text elsewhere (a sign) that is never taken as the command."""

from __future__ import annotations

import socket
import sys

import cv2
import numpy as np
import pytest

from semkin.core.errors import SemkinError
from semkin.semantics.ocr import ScreenReader, TextLine, _model_files, find_display, reading_order

TABLE = (86, 96, 107)  # the table's colour (semkin.core.palette.TABLE_RGB)


def _text(img, lines, org, scale=1.2):
    x, y = org
    for ln in lines:
        cv2.putText(img, ln, (x, y), cv2.FONT_HERSHEY_SIMPLEX, scale, (0, 0, 0), 2, cv2.LINE_AA)
        y += int(60 * scale)


def _screen_and_sign() -> np.ndarray:
    """A display (dark bezel, white panel) with a command, and a larger white sign with other text."""
    img = np.empty((480, 640, 3), np.uint8)
    img[:] = TABLE
    cv2.rectangle(img, (30, 40), (330, 200), (8, 8, 9), -1)       # bezel
    cv2.rectangle(img, (45, 55), (315, 185), (250, 250, 250), -1)  # panel
    _text(img, ["press the", "red button"], (60, 105), 1.0)
    cv2.rectangle(img, (300, 250), (630, 460), (245, 245, 245), -1)  # a sign on the table: no bezel
    _text(img, ["go home"], (330, 370), 1.6)
    return img


@pytest.fixture(scope="module")
def reader() -> ScreenReader:
    return ScreenReader()


def test_missing_extra_says_what_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "rapidocr", None)  # import fails as if not installed
    with pytest.raises(SemkinError, match=r"pip install 'semkin\[ocr\]'"):
        ScreenReader().read(_screen_and_sign())


def test_reading_order_rows_then_columns():
    lines = [TextLine("home", 0.9, (300, 100, 380, 130)), TextLine("then go", 0.9, (100, 102, 280, 128)),
             TextLine("press the button", 0.9, (100, 40, 400, 70))]
    assert [ln.text for ln in reading_order(lines)] == ["press the button", "then go", "home"]


def test_models_ship_in_the_wheel_and_nothing_downloads(monkeypatch):
    assert {f.suffix for f in _model_files()} == {".onnx"}

    def no_network(*a, **k):
        raise OSError("the network is blocked in this test")

    monkeypatch.setattr(socket.socket, "connect", no_network)
    monkeypatch.setattr(socket, "create_connection", no_network)
    img = np.full((200, 520, 3), 250, np.uint8)
    _text(img, ["then go home"], (40, 120))
    assert ScreenReader().read(img).lower() == "then go home"  # a fresh engine: models load from the package


def test_only_the_display_is_read_never_the_sign(reader):
    img = _screen_and_sign()
    everything = reader.read(img).lower()
    assert "go home" in everything and "press the" in everything  # both are legible ...
    text, display = reader.read_display(img)
    assert text.lower() == "press the red button"  # ... but only the display is the command
    x0, y0, x1, y1 = display.box_xyxy
    assert abs(x0 - 45) <= 3 and abs(y0 - 55) <= 3 and abs(x1 - 315) <= 3 and abs(y1 - 185) <= 3


def test_a_sign_alone_is_no_display(reader):
    img = _screen_and_sign()
    img[30:210, 20:340] = TABLE  # remove the screen
    assert find_display(img) is None
    with pytest.raises(SemkinError, match="no display in view"):
        reader.read_display(img)


def test_the_largest_display_is_designated():
    img = _screen_and_sign()
    cv2.rectangle(img, (380, 40), (520, 130), (8, 8, 9), -1)  # a second, smaller display
    cv2.rectangle(img, (390, 50), (510, 120), (250, 250, 250), -1)
    d = find_display(img)
    assert d is not None and d.box_xyxy[0] < 100


def test_a_blank_display_is_an_error(reader):
    img = _screen_and_sign()
    img[55:186, 45:316] = 250
    with pytest.raises(SemkinError, match="shows no text"):
        reader.read_display(img)


def test_bad_image_is_refused():
    with pytest.raises(SemkinError, match=r"expected an RGB image"):
        find_display(np.zeros((10, 10), np.uint8))


def test_a_display_cut_by_the_image_border_is_refused():
    """Its text may be cut too ("press the red button" of "... then go home"): never read part of a command."""
    img = np.roll(_screen_and_sign(), -70, axis=0)  # the screen's top leaves the image
    img[-70:] = TABLE
    assert find_display(img) is None
