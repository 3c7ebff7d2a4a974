"""``sweep``: every (level, seed) pair played by a bot, on every core or a Dask cluster."""

from __future__ import annotations

import argparse
import sys

from game.commands import integer


def add_parser(sub) -> None:
    p = sub.add_parser(
        "sweep",
        help="play levels over a range of seeds with a bot; results, a table and a plot",
        description="Run every (LEVEL, seed) pair with the bot NAME until the level is won "
        "or lost or --ticks steps have run, on a pool of local processes or a Dask cluster. "
        "Writes one JSON line per run (level, seed, bot, tick_limit, outcome, ticks, score, "
        "state_hash, wall_s; an error line if the game or bot raised) to --out, else to "
        "stdout, and prints a table per level. The lines are the same, apart from wall_s, "
        "with any number of workers or with Dask. An existing --out file is resumed: the "
        "runs it holds are not run again. Exit 1 if a run failed.",
    )
    p.add_argument("levels", nargs="+", metavar="LEVEL",
                   help="level files (TOML) or level names (space/level1)")
    p.add_argument("--seeds", required=True, metavar="A:B",
                   help="the seeds A, A+1, ..., B-1 (0:32 is 32 runs a level)")
    p.add_argument("--bot", required=True, metavar="NAME",
                   help="the bot that plays: idle, random, or the game's own (pilot)")
    p.add_argument("--ticks", type=integer, default=None, metavar="N",
                   help="steps a run may take at most (default: 3600, a minute)")
    p.add_argument("--workers", type=integer, default=None, metavar="K",
                   help="local processes (default: every core)")
    p.add_argument("--out", default=None, metavar="FILE",
                   help="results file (JSON lines), appended to and resumed from")
    p.add_argument("--plot", default=None, metavar="PNG",
                   help="draw outcome shares and time to the outcome per level (matplotlib)")
    p.add_argument("--dask", default=None, metavar="ADDRESS",
                   help="run on the Dask scheduler at ADDRESS (tcp://host:8786) instead")
    p.set_defaults(run=run)


def parse_seeds(text: str) -> range:
    """``"A:B"`` -> range(A, B); a bad one raises UserError naming --seeds."""
    from game.core.errors import UserError

    try:
        a, b = (int(part) for part in text.split(":"))
    except ValueError:
        raise UserError(f"--seeds: expected A:B such as 0:32, got {text!r}") from None
    if not 0 <= a < b < 2**63:
        raise UserError(f"--seeds: expected 0 <= A < B, got {text!r}")
    if b - a > 10_000_000:
        raise UserError(f"--seeds: at most 10,000,000 seeds, got {b - a}")
    return range(a, b)


def progress(total: int, done: int):
    """A tqdm bar on a terminal (stderr), or None (no terminal, or tqdm not installed)."""
    if not sys.stderr.isatty():
        return None
    try:
        from tqdm import tqdm
    except ImportError:
        return None
    return tqdm(total=total, initial=done, unit="run", file=sys.stderr, dynamic_ncols=True)


def run(args: argparse.Namespace) -> int:
    from game.core.errors import UserError
    from game.sim import MAX_TICKS
    from game.sweep import (
        DEFAULT_TICKS,
        default_workers,
        format_table,
        level_table,
        make_tasks,
        resume,
        row_line,
        run_local,
    )

    ticks = DEFAULT_TICKS if args.ticks is None else args.ticks
    if not 1 <= ticks <= MAX_TICKS:
        raise UserError(f"--ticks: expected 1 to {MAX_TICKS}, got {ticks}")
    workers = default_workers() if args.workers is None else args.workers
    if not 1 <= workers <= 1024:
        raise UserError(f"--workers: expected 1 to 1024, got {workers}")
    if args.dask is not None and args.workers is not None:
        raise UserError("--workers and --dask: the cluster has its own workers; give one")
    seeds = parse_seeds(args.seeds)
    tasks = make_tasks(args.levels, seeds, args.bot, ticks)
    rows, todo = (resume(args.out, tasks) if args.out else ([], tasks))
    if args.out and rows:
        print(f"{args.out}: {len(rows)} of {len(tasks)} runs done already; running the "
              f"other {len(todo)}", file=sys.stderr)
    if args.dask is not None:
        from game.sweep.dask import run_dask

        results = run_dask(todo, args.dask) if todo else iter(())
    else:
        results = run_local(todo, workers)
    sink = open(args.out, "a", encoding="utf-8") if args.out else sys.stdout  # noqa: SIM115
    bar = progress(len(tasks), len(rows))
    try:
        for row in results:
            sink.write(row_line(row) + "\n")
            sink.flush()  # a line at a time: an interrupted sweep resumes from the file
            rows.append(row)
            if bar is not None:
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
        if sink is not sys.stdout:
            sink.close()
    order = {t.key: i for i, t in enumerate(tasks)}
    rows.sort(key=lambda r: order[(r["level"], r["seed"], r["bot"], r["tick_limit"])])
    table = level_table(rows)
    out = sys.stdout if args.out else sys.stderr  # stdout carries the lines without --out
    print("\n".join(format_table(table)), file=out)
    failed = sum(e["error"] for e in table)
    if failed:
        print(f"{failed} run(s) failed: their lines carry the error", file=out)
    if args.plot:
        from game.sweep.plot import plot

        print(plot(rows, args.plot), file=out)
    return 1 if failed else 0
