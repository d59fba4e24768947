"""Console entry point ``mmfn-eval`` (``mmfn-collect`` is in cli_collect, ``mmfn-train`` in mmfn.train.cli)."""

from __future__ import annotations

import sys
from pathlib import Path

import click

from mmfnsim.errors import MmfnError
from mmfnsim.leaderboard.evaluator import default_scenarios


def _fail(err: Exception) -> None:
    click.echo(f"error: {err}", err=True)
    sys.exit(2)


def builtin_agents() -> dict[str, str]:
    """Every ``--agent`` name: the evaluator's, the experts and the learned agents."""
    from mmfnsim.leaderboard.agents import BUILTIN_AGENTS

    agents = dict(BUILTIN_AGENTS)
    from mmfn.agents import BUILTIN_AGENTS as LEARNED
    from mmfn.experts import BUILTIN_AGENTS as EXPERTS

    agents.update(EXPERTS)
    agents.update(LEARNED)
    return agents


DEFAULT_AGENT = "expert-mmfn"


def agent_track(agent: str, builtins: dict[str, str]) -> str:
    """The track an agent class declares (``TRACK``, as the learned agents do), else SENSORS."""
    from mmfnsim.leaderboard.agent import load_agent_class

    track = getattr(load_agent_class(agent, builtins), "TRACK", "SENSORS")
    return str(getattr(track, "value", track))


def backend_options(command):
    """``--backend``, ``--ray-address`` and ``--gpus-per-worker`` (mmfn-eval and mmfn-collect)."""
    for option in reversed((
        click.option("--backend", type=click.Choice(["local", "ray"]), default="local", show_default=True,
                     help="local: this machine (--workers processes); ray: one Ray task per route."),
        click.option("--ray-address", default=None,
                     help="With --backend ray: 'auto' or HOST:PORT of a running cluster (default: start one here)."),
        click.option("--gpus-per-worker", default=0.0, show_default=True, type=click.FloatRange(0.0),
                     help="With --backend ray: the GPU fraction every task reserves (learned agents)."))):
        command = option(command)
    return command


def make_backend(backend: str, ray_address: str | None, gpus_per_worker: float):
    """The :class:`mmfnsim.backend.Backend` of the options, checked (Ray installed) before anything runs."""
    from mmfnsim.backend import Backend

    chosen = Backend(backend, ray_address, gpus_per_worker)
    chosen.check()
    return chosen


def interrupted(what: str) -> None:
    """Ctrl-C or SIGTERM: one line, exit 130."""
    click.echo(f"\ninterrupted: finished routes are kept; continue with --resume ({what})", err=True)
    sys.exit(130)


@click.command(context_settings={"help_option_names": ["-h", "--help"]})
@click.option("--routes", required=True, type=click.Path(dir_okay=False), help="Leaderboard route XML.")
@click.option("--agent", default=DEFAULT_AGENT, show_default=True,
              help="A built-in agent name or a path to a Python file with get_entry_point().")
@click.option("--agent-config", default="", help="Passed to the agent's setup().")
@click.option("--scenarios", "scenarios", default=None,
              help="Scenario JSON file or folder, or 'none' (default: the shipped scenarios/ folder).")
@click.option("--scenario-choice", type=click.Choice(["highest", "random"]), default="highest", show_default=True,
              help="Scenario at each trigger: LB1's highest number, or TransFuser's uniform choice.")
@click.option("--maps", "maps_dir", default=None, type=click.Path(file_okay=False),
              help="A folder of .xodr files for the routes' town names (e.g. CARLA's OpenDrive folder).")
@click.option("--track", type=click.Choice(["SENSORS", "MAP"]), default=None,
              help="The evaluation's track (default: the agent class's TRACK, else SENSORS).")
@click.option("--checkpoint", default=None, help="Results JSON (default: results/<routes>_<agent>.json).")
@click.option("--record", "record_dir", default=None, help="Write one rerun .rrd per route into this folder.")
@click.option("--repetitions", default=1, show_default=True, type=click.IntRange(1))
@click.option("--seed", default=0, show_default=True, type=int)
@click.option("--workers", default=1, show_default=True, type=click.IntRange(1),
              help="Processes (local) or Ray tasks in flight (ray).")
@click.option("--resume", is_flag=True, help="Continue a killed run without rerunning finished routes.")
@click.option("--traffic/--no-traffic", default=True, show_default=True, help="Background traffic.")
@click.option("--per-km", default="total", show_default=True,
              type=click.Choice(["total", "lb1", "lb1-760d37c", "lb1-2023"]), help="Infractions-per-km variant.")
@click.option("--route-id", "route_ids", multiple=True, help="Only these route ids (repeatable).")
@click.option("--control-loss-noise", is_flag=True, help="Apply Scenario1's steering/throttle noise (off in LB1).")
@click.option("--quiet", is_flag=True, help="No progress bars.")
@backend_options
def eval_main(routes, agent, agent_config, scenarios, scenario_choice, maps_dir, track, checkpoint, record_dir,
              repetitions, seed, workers, resume, traffic, per_km, route_ids, control_loss_noise, quiet,
              backend, ray_address, gpus_per_worker) -> None:
    """Evaluate an agent on leaderboard routes exactly as CARLA leaderboard 1.0 scores it."""
    from mmfnsim.backend import interrupt_on_sigterm
    from mmfnsim.leaderboard.agent import Track
    from mmfnsim.leaderboard.cli import print_report
    from mmfnsim.leaderboard.evaluator import EvalConfig, evaluate
    from mmfnsim.leaderboard.route_runner import RunOptions

    try:
        chosen = make_backend(backend, ray_address, gpus_per_worker)
        if scenarios is None:
            scenarios = default_scenarios(routes)
        elif scenarios.lower() == "none":
            scenarios = None
        if checkpoint is None:
            checkpoint = str(Path("results") / f"{Path(routes).stem}_{Path(agent).stem}.json")
        builtins = builtin_agents()
        track = track or agent_track(agent, builtins)
        options = RunOptions(track=Track(track), traffic=traffic, scenario_choice=scenario_choice, seed=seed,
                             agent_config=agent_config, control_loss_noise=control_loss_noise,
                             record_dir=record_dir)
        cfg = EvalConfig(routes=routes, agent=agent, checkpoint=checkpoint, builtins=builtins,
                         scenarios=scenarios, maps_dir=maps_dir, repetitions=repetitions, workers=workers,
                         resume=resume, per_km=per_km, route_ids=tuple(route_ids), options=options,
                         backend=chosen)
        with interrupt_on_sigterm():
            evaluate(cfg, show_progress=not quiet)
        print_report([Path(checkpoint)], per_km)
        click.echo(f"results: {checkpoint} (and {Path(checkpoint).with_suffix('.csv')})")
    except MmfnError as err:
        _fail(err)
    except KeyboardInterrupt:
        interrupted(f"--checkpoint {checkpoint}")


if __name__ == "__main__":
    eval_main()
