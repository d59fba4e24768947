"""``mmfn-collect``: write an MMFN training dataset with an expert (docs/dataset.md, mmfn-spec 6).

Console script: ``mmfn-collect = "mmfn.cli_collect:collect_main"``; also ``python -m mmfn.cli_collect``.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import click

from mmfn.cli import backend_options, interrupted, make_backend
from mmfnsim.errors import MmfnError


def _default_scenarios(routes: str) -> str | None:
    """The shipped scenario files: a ``scenarios/`` folder in one of the routes' parent folders, or here."""
    p = Path(routes).resolve()
    base = p if p.is_dir() else p.parent
    for candidate in [a / "scenarios" for a in [base, *base.parents][:4]] + [Path("scenarios")]:
        if candidate.is_dir() and any(candidate.glob("*.json")):
            return str(candidate)
    return None


@click.command(context_settings={"help_option_names": ["-h", "--help"]})
@click.option("--expert", type=click.Choice(["mmfn", "auto", "forecast"]), default="mmfn", show_default=True,
              help="The expert that drives and labels (mmfn-spec 1.4 / 1.2; forecast: docs/experts.md).")
@click.option("--routes", default=None, type=click.Path(), help="A route XML file or a folder of them.")
@click.option("--scenarios", default=None,
              help="Scenario JSON file or folder, or 'none' (default: the shipped scenarios/ folder).")
@click.option("--maps", "maps_dir", default=None, type=click.Path(file_okay=False),
              help="A folder of .xodr files for the routes' town names.")
@click.option("--out", default=None, type=click.Path(file_okay=False), help="Dataset folder.")
@click.option("--workers", default=1, show_default=True, type=click.IntRange(1),
              help="Processes (local) or Ray tasks in flight (ray).")
@click.option("--resume", is_flag=True, help="Continue a killed collection: skip finished routes, redo a half one.")
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--weather-change/--no-weather-change", default=True, show_default=True,
              help="Draw the weather from the 14 presets at every saved frame, or keep the route's.")
@click.option("--traffic/--no-traffic", default=True, show_default=True, help="Background traffic.")
@click.option("--route-id", "route_ids", multiple=True, help="Only these route ids (repeatable).")
@click.option("--max-ticks", default=None, type=click.IntRange(1), help="Stop every route after this many ticks.")
@click.option("--stats", "stats_dir", default=None, type=click.Path(file_okay=False),
              help="Print the statistics of an existing dataset and exit.")
@click.option("--json", "as_json", is_flag=True, help="With --stats: print JSON.")
@click.option("--quiet", is_flag=True, help="No progress bars.")
@backend_options
def collect_main(expert, routes, scenarios, maps_dir, out, workers, resume, seed, weather_change, traffic, route_ids,
                 max_ticks, stats_dir, as_json, quiet, backend, ray_address, gpus_per_worker) -> None:
    """Drive routes with an expert and the MMFN sensor rig; save a frame every 10 ticks (2 Hz)."""
    try:
        if stats_dir is not None:
            from mmfn.data.stats import dataset_stats, format_stats

            s = dataset_stats(stats_dir)
            click.echo(json.dumps(s, indent=1) if as_json else format_stats(s))
            return
        if routes is None or out is None:
            raise click.UsageError("--routes and --out are required (or --stats DIR)")
        from mmfn.data.collector import CollectSettings
        from mmfn.data.driver import CollectConfig, collect
        from mmfnsim.backend import interrupt_on_sigterm

        chosen = make_backend(backend, ray_address, gpus_per_worker)

        if scenarios is None:
            scenarios = _default_scenarios(routes)
        elif scenarios.lower() == "none":
            scenarios = None
        settings = CollectSettings(expert=expert, seed=seed, weather_change=weather_change, traffic=traffic,
                                   max_ticks=max_ticks, scenarios=scenarios)
        cfg = CollectConfig(routes=routes, out=out, settings=settings, maps_dir=maps_dir, workers=workers,
                            resume=resume, route_ids=tuple(route_ids), backend=chosen)
        with interrupt_on_sigterm():
            index = collect(cfg, echo=click.echo, show_progress=not quiet)
        click.echo(f"{out}: {index['finished_routes']} routes, {index['frames']} frames"
                   + ("" if index["complete"] else " (incomplete)"))
    except MmfnError as err:
        click.echo(f"error: {err}", err=True)
        sys.exit(2)
    except KeyboardInterrupt:
        interrupted(f"--out {out}")


if __name__ == "__main__":
    collect_main()
