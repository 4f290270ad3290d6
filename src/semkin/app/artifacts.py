"""Pictures a person would rather look at than read: joint trajectories and the overview video."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from numpy.typing import NDArray


def plot_trajectory(path: Path, times: NDArray[np.float64], q: NDArray[np.float64], qd: NDArray[np.float64],
                    joint_names: Sequence[str], velocity_limits: Sequence[float],
                    segments: Sequence[tuple[float, float, str]] = ()) -> None:
    """Joint positions and speeds over time, with the speed limit and labelled segments."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_q, ax_v) = plt.subplots(2, 1, figsize=(11, 6.5), sharex=True, constrained_layout=True)
    for j, name in enumerate(joint_names):
        ax_q.plot(times, q[:, j], label=name, lw=1.4)
        ax_v.plot(times, qd[:, j], lw=1.2)
    vmax = max(velocity_limits) if len(velocity_limits) else None
    if vmax:
        for s in (-1, 1):
            ax_v.axhline(s * vmax, color="red", ls="--", lw=0.8)
        ax_v.text(times[0] if len(times) else 0, vmax * 0.92, "speed limit", color="red", fontsize=8, va="top")
    shade = ("#f2f2f2", "#ffffff")
    for k, (t0, t1, label) in enumerate(segments):
        for ax in (ax_q, ax_v):
            ax.axvspan(t0, t1, color=shade[k % 2], zorder=0)
        ax_q.text((t0 + t1) / 2, 1.01, label, transform=ax_q.get_xaxis_transform(), ha="center", va="bottom",
                  fontsize=7, rotation=30)
    ax_q.set_ylabel("position (rad)")
    ax_v.set_ylabel("speed (rad/s)")
    ax_v.set_xlabel("time (s)")
    ax_q.legend(loc="upper right", fontsize=7, ncol=3)
    ax_q.grid(alpha=0.3)
    ax_v.grid(alpha=0.3)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_video(path: Path, frames: Sequence[NDArray[np.uint8]], fps: float = 10.0) -> Path:
    """An animated GIF of ``frames`` (RGB uint8); returns the path written."""
    from PIL import Image

    if not frames:
        raise ValueError("no frames to write")
    path = path.with_suffix(".gif")
    path.parent.mkdir(parents=True, exist_ok=True)
    imgs = [Image.fromarray(f).convert("P", palette=Image.Palette.ADAPTIVE, colors=128) for f in frames]
    imgs[0].save(path, save_all=True, append_images=imgs[1:], duration=int(1000 / fps), loop=0, optimize=True)
    return path
