"""One YAML loader for every source semkin reads (scene files, templates, router answers).

``yaml.safe_load`` builds no arbitrary objects, but it still expands aliases: a 600-byte document
whose every nesting level repeats the one above ten times becomes gigabytes ("billion laughs").
:func:`load_yaml` refuses aliases outright (no semkin file needs them), refuses documents over a
size in bytes before parsing, and refuses nesting deeper than a bound while composing, so the
work done is linear in the input. Every failure is a :class:`YAMLLoadError` (a SemkinError)
naming the source, never a yaml or Python exception.

:func:`short_repr` formats a value for an error message with its size bounded *before* it is
formatted, so a 5 MB string or a number of 10,000 digits never gets a full repr.
"""

from __future__ import annotations

import reprlib
from typing import Any

import yaml
from yaml.composer import Composer
from yaml.events import AliasEvent, CollectionStartEvent

from semkin.core.errors import SemkinError

#: Defaults: the largest scene file or template (bytes) and the deepest nesting accepted.
MAX_BYTES = 1_000_000
MAX_DEPTH = 32


class YAMLLoadError(SemkinError):
    """A YAML document is too large, too deep, uses aliases, is not UTF-8 or is not valid YAML."""


class _BoundedLoader(yaml.SafeLoader):
    """SafeLoader that rejects aliases and nesting deeper than ``max_depth`` while composing."""

    max_depth = MAX_DEPTH

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(AliasEvent):
            ev = self.peek_event()
            raise yaml.composer.ComposerError(None, None, f"aliases (*{short_repr(ev.anchor, 30)}) are not allowed",
                                              ev.start_mark)
        opens = self.check_event(CollectionStartEvent)
        if opens:
            self._depth += 1
            if self._depth > self.max_depth:
                raise yaml.composer.ComposerError(None, None, f"nesting deeper than {self.max_depth} levels",
                                                  self.peek_event().start_mark)
        try:
            return Composer.compose_node(self, parent, index)
        finally:
            if opens:
                self._depth -= 1


def load_yaml(source: str | bytes, *, where: str = "<yaml>", max_bytes: int = MAX_BYTES,
              max_depth: int = MAX_DEPTH) -> Any:
    """Parse one YAML (or JSON) document safely. ``bytes`` must be UTF-8. Raises YAMLLoadError."""
    size = len(source) if isinstance(source, bytes) else len(source.encode("utf-8", "surrogatepass"))
    if size > max_bytes:
        raise YAMLLoadError(f"{where}: {size} bytes is more than the limit of {max_bytes} bytes")
    if isinstance(source, bytes):
        try:
            text = source.decode("utf-8")
        except UnicodeDecodeError as e:
            raise YAMLLoadError(f"{where}: not UTF-8 text (byte {e.start}: {source[e.start:e.start + 1]!r}); "
                                "save the file as UTF-8") from None
    else:
        text = source
    loader_cls = type("_Loader", (_BoundedLoader,), {"max_depth": max_depth})
    loader = loader_cls(text)
    try:
        return loader.get_single_data()
    except yaml.YAMLError as e:
        raise YAMLLoadError(f"{where}: not valid YAML: {_first_lines(str(e))}") from None
    except (ValueError, OverflowError, RecursionError, TypeError) as e:  # e.g. an int over Python's digit limit
        raise YAMLLoadError(f"{where}: unreadable value: {short_repr(str(e), 200)}") from None
    finally:
        loader.dispose()


def _first_lines(msg: str, n: int = 4, width: int = 300) -> str:
    lines = [ln[:width] for ln in msg.splitlines()[:n]]
    return " ".join(ln.strip() for ln in lines if ln.strip())


class _ShortRepr(reprlib.Repr):
    def __init__(self, n: int) -> None:
        super().__init__()
        self.maxlevel = 3
        self.maxstring = max(8, n)
        self.maxother = max(8, n)
        self.maxlong = max(8, n)
        self.maxlist = self.maxtuple = self.maxdict = self.maxset = 6

    def repr_int(self, x: int, level: int) -> str:
        # repr() of an int over sys.int_info.str_digits_check_threshold digits raises ValueError.
        if x.bit_length() > 200:
            return f"<an integer of about {int(x.bit_length() * 0.30103)} digits>"
        return super().repr_int(x, level)

    def repr_str(self, x: str, level: int) -> str:
        if len(x) > self.maxstring:
            return repr(x[: self.maxstring]) + f"... ({len(x)} chars)"
        return repr(x)


def short_repr(value: Any, n: int = 60) -> str:
    """``repr(value)`` of at most about ``n`` characters, bounded before formatting."""
    try:
        r = _ShortRepr(n).repr(value)
    except Exception:  # noqa: BLE001 - an odd object's __repr__ must not mask the real error
        r = f"<{type(value).__name__}>"
    return r if len(r) <= n + 24 else r[: n] + "..."
