"""Picture of an evaluation: per-environment accuracy bars and one confusion matrix per method."""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from romap.evaluation.output import write_result_bytes
from romap.evaluation.summary import MethodSummary
from romap.picture_names import picture_format, picture_metadata

if TYPE_CHECKING:
    from matplotlib.axes import Axes


def plot_evaluation(summaries: Sequence[MethodSummary], path: str | Path,
                    title: str = "romap leave-one-environment-out evaluation") -> None:
    """Write a PNG/SVG (by suffix) with accuracy bars and confusion matrices, atomically."""
    import matplotlib  # noqa: PLC0415 - plotting is optional and slow to import

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    suffix = picture_format(path)
    n = len(summaries)
    fig = plt.figure(figsize=(max(9.0, 2.6 * n), 8.0), layout="constrained")
    grid = fig.add_gridspec(2, n, height_ratios=[1.25, 1.0])
    _bars(fig.add_subplot(grid[0, :]), summaries)
    for k, summary in enumerate(summaries):
        _confusion(fig.add_subplot(grid[1, k]), summary, show_ylabel=k == 0)
    fig.suptitle(title)
    buffer = io.BytesIO()
    fig.savefig(buffer, format=suffix, dpi=110, metadata=picture_metadata(suffix))
    plt.close(fig)
    write_result_bytes(path, buffer.getvalue())


#: Pooled accuracy of the full model in Limketkai, Liao and Fox (2005), drawn as a reference line.
PAPER_ACCURACY = 88.4


def _bars(ax: Axes, summaries: Sequence[MethodSummary]) -> None:
    envs = [*summaries[0].environments, "pooled"]
    x = np.arange(len(envs))
    width = 0.8 / len(summaries)
    for k, s in enumerate(summaries):
        values = [s.per_environment[e] for e in envs[:-1]] + [s.pooled_accuracy]
        errors = [s.per_environment_std[e] for e in envs[:-1]] + [s.pooled_accuracy_std]
        offset = (k - (len(summaries) - 1) / 2) * width
        spread = 100 * np.asarray(errors) if np.any(np.asarray(errors) > 0) else None
        ax.bar(x + offset, 100 * np.asarray(values), width, yerr=spread, label=s.name,
               capsize=2)
    ax.set_xticks(x, envs)
    ax.set_ylim(0, 100)
    ax.set_ylabel("accuracy (%)")
    ax.axhline(PAPER_ACCURACY, color="grey", lw=0.8, ls="--",
               label=f"paper's pooled accuracy ({PAPER_ACCURACY:.1f}%, 5 environments)")
    ax.legend(loc="lower right", fontsize="small", ncols=min(len(summaries), 3))
    ax.set_title("accuracy per test environment (mean over hallways) and pooled")


def _confusion(ax: Axes, summary: MethodSummary, *, show_ylabel: bool) -> None:
    counts = summary.confusion
    rows = counts.sum(axis=1, keepdims=True)
    share = np.divide(counts, rows, out=np.zeros(counts.shape), where=rows > 0)
    ax.imshow(share, vmin=0, vmax=1, cmap="Blues")
    for t in range(3):
        for p in range(3):
            ax.text(p, t, str(int(counts[t, p])), ha="center", va="center",
                    color="white" if share[t, p] > 0.6 else "black")
    ax.set_xticks(range(3), list("WDO"))
    ax.set_yticks(range(3), list("WDO"))
    ax.set_xlabel("inferred")
    if show_ylabel:
        ax.set_ylabel("truth")
    which = " (first seed)" if len(summary.pooled_per_repeat) > 1 else ""
    ax.set_title(f"{summary.name}\n{100 * summary.pooled_per_repeat[0]:.1f}%{which}",
                 fontsize="medium")
