"""Table II as text and as a grouped bar chart."""

from __future__ import annotations

from pathlib import Path

from sortbot.eval.runner import rates, repeats, turns_per_correct
from sortbot.eval.user import Result

PAPER = {
    "cbr-bdi": {"1": 0.8707, "2": 0.0115, "3": 0.0112, "4": 0.0085},
    "rule-based": {"1": 0.50, "2": 0.0, "3": 0.0, "4": 0.0},
    "proposed": {"1": 0.8711, "2": 0.8633, "3": 0.8648, "4": 0.8693},
}
LABELS = {
    1: "Dataset 1 (complete, matching)",
    2: "Dataset 2 (complete, mismatching)",
    3: "Dataset 3 (incomplete, matching)",
    4: "Dataset 4 (incomplete, mismatching)",
}


def format_table(results: dict[str, list[Result]]) -> str:
    mechanisms = list(results)
    head = f"{'':38}" + "".join(f"{m:>27}" for m in mechanisms)
    lines = [
        "Table II: correct rate (n) | mean robot turns per correct episode"
        " | sentences repeated verbatim beyond two",
        head,
    ]
    for ds in (1, 2, 3, 4):
        cells = []
        for m in mechanisms:
            group = [r for r in results[m] if r.episode.dataset == ds]
            if not group:
                cells.append(f"{'-':>27}")
                continue
            rate = sum(r.correct for r in group) / len(group)
            turns = turns_per_correct(results[m])[str(ds)]
            t = f"{turns:.1f}" if turns is not None else "-"
            rep = repeats(results[m])[str(ds)]
            cells.append(f"{rate * 100:6.1f}% ({len(group):3d}) | {t:>4} | {rep:>2}")
        lines.append(f"{LABELS[ds]:38}" + "".join(f"{c:>27}" for c in cells))
    paper = [f"{'paper, for reference':38}"]
    lines.append("")
    lines.append(
        paper[0]
        + "".join(
            f"{' / '.join(f'{PAPER[m][str(d)] * 100:.0f}' for d in (1, 2, 3, 4)):>27}"
            if m in PAPER
            else f"{'':>27}"
            for m in mechanisms
        )
    )
    return "\n".join(lines)


def plot_table(results: dict[str, list[Result]], path: Path, title: str = "") -> None:
    """Grouped bar chart: datasets on x, one bar per mechanism, the paper's values as ticks."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    mechanisms = list(results)
    width = 0.8 / max(len(mechanisms), 1)
    fig, ax = plt.subplots(figsize=(8, 4.5), dpi=120)
    for k, m in enumerate(mechanisms):
        r = rates(results[m])
        xs = [ds - 0.4 + width * (k + 0.5) for ds in (1, 2, 3, 4)]
        ys = [r.get(str(ds), 0.0) * 100 for ds in (1, 2, 3, 4)]
        ax.bar(xs, ys, width * 0.95, label=m)
        for x, y in zip(xs, ys, strict=True):
            ax.text(x, y + 1, f"{y:.0f}", ha="center", fontsize=7)
        if m in PAPER:
            ax.scatter(
                xs,
                [PAPER[m][str(ds)] * 100 for ds in (1, 2, 3, 4)],
                marker="_",
                s=400,
                color="black",
                linewidths=2.5,
                zorder=3,
            )
    ax.set_xticks(
        [1, 2, 3, 4],
        [
            "1: complete\nmatching",
            "2: complete\nmismatching",
            "3: incomplete\nmatching",
            "4: incomplete\nmismatching",
        ],
    )
    ax.set_ylabel("correct rate (%)")
    ax.set_ylim(0, 110)
    ax.set_title(title or "Table II (bars: ours; dashes: the paper)")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    tmp = path.with_name(f".{path.name}.tmp.png")
    fig.savefig(tmp)
    plt.close(fig)
    tmp.replace(path)
