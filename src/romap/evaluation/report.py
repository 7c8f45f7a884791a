"""Readable text tables and the JSON document of an evaluation.

Table 1 (as in the paper): one row per test environment with its accuracy averaged over its
hallways, then the pooled accuracy, the mean over environments and seconds per fold; one column per
method (RO-Map feature sets first, then baselines). Table 2: confusion counts pooled over every
test environment (rows true, columns predicted) with precision and recall.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

from romap.evaluation.summary import MethodSummary
from romap.labels import Label

#: JSON layout version of :func:`evaluation_json`.
EVALUATION_FORMAT_VERSION = 1


def _pct(mean: float, std: float | None, with_std: bool) -> str:
    if math.isnan(mean):
        return "n/a"
    text = f"{100 * mean:.1f}%"
    if with_std and std is not None:
        text += f" ±{100 * std:.1f}"
    return text


def format_table1(summaries: Sequence[MethodSummary], *, n_repeats: int = 1) -> str:
    """Table 1: accuracy per environment (hallway average), pooled, mean, seconds per fold."""
    with_std = n_repeats > 1
    envs = summaries[0].environments
    header = ["environment", *[s.name for s in summaries]]
    rows = [[env, *[_pct(s.per_environment[env], s.per_environment_std[env], with_std)
                    for s in summaries]] for env in envs]
    rows.append(["pooled", *[_pct(s.pooled_accuracy, s.pooled_accuracy_std, with_std)
                             for s in summaries]])
    rows.append(["mean of envs", *[_pct(sum(s.per_environment.values()) / len(envs), None, False)
                                   for s in summaries]])
    rows.append(["s / fold", *[f"{s.seconds_per_fold:.2f}" for s in summaries]])
    title = "Table 1: accuracy per test environment (mean over its hallways)"
    if with_std:
        title += f", mean ±std over {n_repeats} seeds"
    return title + "\n" + _grid(header, rows, rule_before=len(envs))


def format_table2(summary: MethodSummary, *, n_repeats: int = 1, seed: int | None = None
                  ) -> str:
    """Table 2: confusion counts of one method with per-class precision and recall.

    With several repeats the counts are those of repeat 0 (``--seed``), and the title says so;
    the mean over repeats is in the JSON output (``confusion_mean_over_seeds``)."""
    names = [label.name.capitalize() for label in Label]
    header = ["truth \\ inferred", *names, "recall"]
    rows = [[names[t], *[str(int(v)) for v in summary.confusion[t]],
             _pct(summary.recall[t], None, False)] for t in range(len(names))]
    rows.append(["precision", *[_pct(v, None, False) for v in summary.precision], ""])
    total = int(summary.confusion.sum())
    correct = int(summary.confusion.trace())
    which = ""
    if n_repeats > 1:
        seed_text = "" if seed is None else f" (--seed {seed})"
        which = f" of repeat 1 of {n_repeats}{seed_text}"
    title = (f"Table 2 [{summary.name}]: confusion counts{which} over all test environments, "
             f"accuracy {correct}/{total} = {_pct(summary.pooled_per_repeat[0], None, False)}")
    return title + "\n" + _grid(header, rows, rule_before=len(names))


def _grid(header: list[str], rows: list[list[str]], rule_before: int | None = None) -> str:
    widths = [max(len(r[c]) for r in [header, *rows]) for c in range(len(header))]

    def line(cells: list[str]) -> str:
        first = cells[0].ljust(widths[0])
        rest = [cell.rjust(w) for cell, w in zip(cells[1:], widths[1:], strict=True)]
        return "  ".join([first, *rest]).rstrip()

    rule = "  ".join("-" * w for w in widths)
    out = [line(header), rule]
    for i, row in enumerate(rows):
        if rule_before is not None and i == rule_before:
            out.append(rule)
        out.append(line(row))
    return "\n".join(out)


def evaluation_json(feature_sets: Sequence[MethodSummary], baselines: Sequence[MethodSummary],
                    settings: Mapping[str, object]) -> dict[str, object]:
    """The ``--json`` document: settings, then per feature set and per baseline summaries."""
    envs = (feature_sets or baselines)[0].environments
    return {
        "format_version": EVALUATION_FORMAT_VERSION,
        "environments": list(envs),
        "settings": dict(settings),
        "feature_sets": {s.name: s.to_json() for s in feature_sets},
        "baselines": {s.name: s.to_json() for s in baselines},
    }
