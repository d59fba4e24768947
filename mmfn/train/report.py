"""Training log: ``log.csv`` (one row per epoch) and ``curves.png`` (loss against epoch)."""

from __future__ import annotations

import csv
import io
from pathlib import Path

from mmfn.data.formats import write_atomic

__all__ = ["LOG_FIELDS", "read_log", "write_curves", "write_log"]

LOG_FIELDS = ("epoch", "train_loss", "val_loss", "samples_per_s", "lr", "seconds", "skipped_frames")


def write_log(path: str | Path, rows: list[dict]) -> None:
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=LOG_FIELDS, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: row.get(k, "") for k in LOG_FIELDS})
    write_atomic(path, buf.getvalue().encode())


def read_log(path: str | Path) -> list[dict]:
    path = Path(path)
    if not path.is_file():
        return []
    with open(path, newline="") as fh:
        return [{k: (float(v) if k != "epoch" else int(v)) if v != "" else None for k, v in row.items()}
                for row in csv.DictReader(fh)]


def write_curves(path: str | Path, rows: list[dict], title: str) -> None:
    """Train and validation L1 against epoch (matplotlib, Agg backend)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 3.6), dpi=110)
    epochs = [r["epoch"] for r in rows]
    ax.plot(epochs, [r["train_loss"] for r in rows], "o-", label="train", ms=3)
    val = [(r["epoch"], r["val_loss"]) for r in rows if r.get("val_loss") is not None]
    if val:
        ax.plot(*zip(*val), "s-", label="validation", ms=3)
    ax.set_xlabel("epoch")
    ax.set_ylabel("loss (L1)")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    write_atomic(path, buf.getvalue())
