"""The visual grounding prompts, shipped as text files users can edit.

A prompt file holds the system text, a line ``=== user ===``, then the user text. ``$name``
placeholders (``string.Template``): ``$library``, ``$facts``, ``$command``, and for the points
prompt ``$width``, ``$height``, ``$units``. ``$$`` is a literal dollar.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from string import Template as StrTemplate

from semkin.core.errors import ConfigError, choices
from semkin.library import Primitive
from semkin.library.positions import FORMS as POSITION_FORMS

PROMPT_DIR = Path(__file__).parent
SEPARATOR = "=== user ==="


@dataclass(frozen=True)
class Prompt:
    system: str
    user: str
    source: str

    def render(self, **values: object) -> tuple[str, str]:
        """(system, user) with the placeholders filled; an unknown placeholder is an error naming it."""
        out = []
        for part, text in (("system", self.system), ("user", self.user)):
            try:
                out.append(StrTemplate(text).substitute({k: str(v) for k, v in values.items()}))
            except KeyError as e:
                raise ConfigError(f"{self.source} ({part}): unknown placeholder ${e.args[0]}; "
                                  f"placeholders: {choices('$' + k for k in sorted(values))}") from None
            except ValueError as e:
                raise ConfigError(f"{self.source} ({part}): {e} (write $$ for a literal $)") from None
        return out[0], out[1]


def load_prompt(name_or_path: str | Path = "grounding") -> Prompt:
    """A shipped prompt by name (``grounding``, ``grounding_points``) or a prompt file by path."""
    p = Path(name_or_path)
    if not p.suffix:
        p = PROMPT_DIR / f"{name_or_path}.txt"
    if not p.is_file():
        shipped = sorted(f.stem for f in PROMPT_DIR.glob("*.txt"))
        raise ConfigError(f"no prompt file {str(p)!r}; shipped prompts: {choices(shipped)}")
    text = p.read_text()
    if SEPARATOR not in text:
        raise ConfigError(f"{p}: a prompt file has the system text, a line {SEPARATOR!r}, then the user text")
    system, user = text.split(SEPARATOR, 1)
    return Prompt(system=system.strip() + "\n", user=user.strip() + "\n", source=str(p))


def library_text(library: Mapping[str, Primitive]) -> str:
    """The primitive library as prompt lines: name, slots (type, allowed shapes / values / range), description."""
    lines = []
    for t in library.values():
        slots = []
        for s in t.slots.values():
            if s.type == "mark":
                what = f"mark of a {' | '.join(s.shapes)}"
            elif s.type == "enum":
                what = " | ".join(s.values)
            elif s.type == "position":
                what = "position string: " + POSITION_FORMS
            else:
                what = f"number in [{s.min:g}, {s.max:g}] {s.unit}".rstrip() if s.min is not None and s.max is not None \
                    else f"number {s.unit}".rstrip()
            slots.append(f"{s.name}: {what}" + (f" ({s.doc})" if s.doc else ""))
        sig = "; ".join(slots) if slots else "no slots"
        lines.append(f"- {t.primitive} [{sig}]: {' '.join(t.description.split())}")
    return "\n".join(lines)
