"""Scene facts: the compact table of marks that routers and VLM prompts read."""

from __future__ import annotations

from typing import Any

from semkin.perception.types import Mark, PerceivedScene


def mark_facts(m: Mark) -> dict[str, Any]:
    """One row: id, shape, colour and its confidence (0..1), size (cm), position (m, world), and
    board/hole facts."""
    row: dict[str, Any] = {
        "id": m.id,
        "shape": m.shape,
        "color": m.color,
        "color_confidence": round(float(m.color_confidence), 2),
        "size_cm": [round(v * 100, 1) for v in m.extents_m],
        "position_m": [round(float(v), 3) for v in m.world_T_mark.t],
    }
    if m.shape == "hole":
        row["board"] = m.board
        row["index"] = list(m.index) if m.index is not None else None
        row["filled"] = m.filled
    if m.layout is not None:
        row["layout"] = dict(m.layout)
    if m.partial:
        row["partial"] = True  # seen only cut by the image border: frame and size of the part seen
    return row


def scene_facts(scene: PerceivedScene) -> list[dict[str, Any]]:
    return [mark_facts(m) for m in scene.marks]


def facts_markdown(scene: PerceivedScene) -> str:
    """A markdown table, one mark per row (holes list board, index and filled)."""
    lines = [
        "| id | shape | colour | size (cm) | position (m) | board | index | filled | colour confidence |",
        "|---:|---|---|---|---|---:|---|---|---:|",
    ]
    for r in scene_facts(scene):
        size = " x ".join(f"{v:g}" for v in r["size_cm"])
        pos = ", ".join(f"{v:.3f}" for v in r["position_m"])
        extra = r.get("layout")
        shape = r["shape"] + (f" ({_layout(extra)})" if extra else "")
        lines.append(
            f"| {r['id']} | {shape} | {r['color']} | {size} | {pos} | {r.get('board', '') or ''} | "
            f"{r.get('index', '') or ''} | {'' if 'filled' not in r else ('yes' if r['filled'] else 'no')} | {r['color_confidence']:.2f} |"
        )
    return "\n".join(lines) + "\n"


def _layout(layout: dict[str, Any]) -> str:
    if layout.get("type") == "grid":
        return f"grid {layout.get('rows')}x{layout.get('cols')}"
    return f"circle of {layout.get('holes')}"
