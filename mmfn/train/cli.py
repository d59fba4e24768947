"""``mmfn-train``: train one of the six networks on mmfn-collect datasets (also ``python -m mmfn.train``).

Multi-GPU / multi-node: ``torchrun --nproc-per-node N [--nnodes M ...] -m mmfn.train ...``.
"""

from __future__ import annotations

import json
import sys

import click

from mmfnsim.errors import MmfnError

__all__ = ["main", "train_main"]

#: options that take several values: ``--data A B`` is read as ``--data A --data B``
MULTI = ("--data", "--val", "--val-towns")


def expand_multi(args: list[str]) -> list[str]:
    """Repeat a multi-value option before each of its values, up to the next option."""
    out, current = [], None
    for arg in args:
        if arg.startswith("-"):
            current = arg if arg in MULTI else None
            out.append(arg)
        elif current is not None and out[-1] != current:
            out += [current, arg]
        else:
            out.append(arg)
    return out


def main() -> None:
    """The console entry point: ``train_main`` on the expanded command line."""
    train_main(args=expand_multi(sys.argv[1:]), prog_name="mmfn-train")


def _fail(err: Exception) -> None:
    click.echo(f"error: {err}", err=True)
    sys.exit(2)


def _list_models(as_json: bool) -> None:
    from mmfn.models import MODEL_NAMES, PRESET_NAMES, model_info

    table = {m: {p: model_info(m, p) for p in PRESET_NAMES} for m in MODEL_NAMES}
    if as_json:
        click.echo(json.dumps({m: {p: {"params": i["params"], "inputs": i["inputs"], "sensors": i["sensors"]}
                                   for p, i in presets.items()} for m, presets in table.items()}, indent=1))
        return
    click.echo(f"{'model':<15} {'preset':<6} {'params':>12}  {'inputs':<58} sensors")
    for m, presets in table.items():
        for p, info in presets.items():
            click.echo(f"{m:<15} {p:<6} {info['params']:>12,}  {' '.join(info['inputs']):<58} "
                       f"{' '.join(info['sensors'])}")


@click.command(context_settings={"help_option_names": ["-h", "--help"]})
@click.option("--model", "model_name", default=None,
              help="mmfn-image, mmfn-vectornet, mmfn-radar, transfuser, aim or cilrs.")
@click.option("--data", multiple=True, help="mmfn-collect dataset folder(s): --data A B or --data A --data B.")
@click.option("--val", multiple=True, help="Validation dataset folder(s) (instead of a split of --data).")
@click.option("--val-towns", multiple=True, help="Validate on the routes of these towns.")
@click.option("--val-fraction", type=click.FloatRange(0.0, 0.9), default=None,
              help="Validate on this share of the routes (default 0.1 unless --val / --val-towns).")
@click.option("--preset", default="cpu", show_default=True, help="cpu or paper.")
@click.option("--epochs", default=10, show_default=True, type=click.IntRange(1))
@click.option("--batch", default=32, show_default=True, type=click.IntRange(1))
@click.option("--lr", default=1e-4, show_default=True, type=float)
@click.option("--weight-decay", default=0.01, show_default=True, type=float)
@click.option("--seed", default=42, show_default=True, type=int)
@click.option("--device", default="auto", show_default=True, help="auto, cpu, cuda or cuda:N.")
@click.option("--amp", is_flag=True, help="Mixed precision (float16 on CUDA, bfloat16 on CPU).")
@click.option("--workers", default=1, show_default=True, type=click.IntRange(0), help="Loader threads.")
@click.option("--threads", default=None, type=click.IntRange(1), help="torch CPU threads (default: torch's).")
@click.option("--val-every", default=1, show_default=True, type=click.IntRange(1))
@click.option("--pretrained-backbones", default=None, type=click.Path(file_okay=False),
              help="A folder with torchvision's resnet18/resnet34 ImageNet weight files.")
@click.option("--lidar-grid", default="mmfn", show_default=True, type=click.Choice(["mmfn", "tf"]),
              help="LiDAR BEV grid: MMFN's (24 m ahead, 8 behind, +-16 m) or TransFuser's (32 m ahead, -32..33 m).")
@click.option("--dropout", default=None, type=click.FloatRange(0.0, 0.9),
              help="Every dropout probability of the model (default: the preset's, 0.1).")
@click.option("--out", default=None, help="Checkpoint folder.")
@click.option("--resume", is_flag=True, help="Continue a killed run in --out.")
@click.option("--max-batches", default=None, type=click.IntRange(1), help="Batches per epoch (smoke runs).")
@click.option("--list-models", is_flag=True, help="Print every model with its presets and exit.")
@click.option("--export-onnx", "export_dir", default=None, type=click.Path(file_okay=False),
              help="Write CKPT_DIR/model.onnx from a checkpoint (checked against PyTorch) and exit.")
@click.option("--json", "as_json", is_flag=True, help="With --list-models: JSON.")
@click.option("--quiet", is_flag=True, help="No progress bar.")
def train_main(model_name, data, val, val_towns, val_fraction, preset, epochs, batch, lr, weight_decay, seed, device,
               amp, workers, threads, val_every, pretrained_backbones, lidar_grid, dropout, out, resume, max_batches,
               list_models, export_dir, as_json, quiet) -> None:
    """Train an MMFN network or a baseline (mmfn-spec 4.7) and write a checkpoint folder."""
    from mmfn.train.loop import TrainConfig, train

    try:
        if list_models:
            _list_models(as_json)
            return
        if export_dir:
            from mmfn.train.export import export_onnx

            report = export_onnx(export_dir)
            click.echo(f"wrote {report['path']} ({report['model']}/{report['preset']}; "
                       f"max |ONNX - PyTorch| = {report['max_abs_diff']:.1e})")
            return
        missing = [name for name, v in (("--model", model_name), ("--data", data), ("--out", out)) if not v]
        if missing:
            raise MmfnError(f"missing {', '.join(missing)}", hint="mmfn-train --help; --list-models for the models")
        from mmfn.models import model_config

        model_config(model_name, preset)
        cfg = TrainConfig(model=model_name, data=tuple(data), out=out, preset=preset, val=tuple(val),
                          val_towns=tuple(val_towns), val_fraction=val_fraction, epochs=epochs, batch=batch, lr=lr,
                          weight_decay=weight_decay, seed=seed, device=device, amp=amp, workers=workers,
                          val_every=val_every, resume=resume, threads=threads,
                          pretrained_backbones=pretrained_backbones, lidar_grid=lidar_grid, max_batches=max_batches,
                          overrides={} if dropout is None else {"dropout": dropout})
        summary = train(cfg, echo=click.echo, show_progress=not quiet)
        if summary is not None and summary.get("best_epoch") is not None:
            click.echo(f"best: epoch {summary['best_epoch']}, loss {summary['best_loss']:.4f}; "
                       f"checkpoint {summary['checkpoint']}")
    except MmfnError as err:
        _fail(err)
    except KeyboardInterrupt:
        click.echo("interrupted: the last finished epoch is kept; continue with --resume", err=True)
        sys.exit(130)
