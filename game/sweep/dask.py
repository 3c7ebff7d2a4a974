"""A sweep's runs on a Dask distributed cluster (the optional extra ``dask``).

Each task goes to the scheduler as it is (:class:`game.sweep.Task`: the level file's
absolute path, the seed, the bot, the limit) and a worker runs
:func:`game.sweep.run_task`, as a local worker would: every worker needs retro3d and
the games the levels name installed, and must see the level files at the same paths
(shipped levels always do; a level of your own on a shared folder). The rows come
back in task order, so the results file is the one a local sweep writes.
"""

from __future__ import annotations

from collections.abc import Iterator

from game.core.errors import UserError

HINT = "python -m pip install 'retro3d[dask]'"


def client_for(address: str):
    """A distributed Client connected to the scheduler at ``address``; UserError if not."""
    try:
        from distributed import Client
    except ImportError:
        raise UserError(f"--dask: needs Dask's distributed scheduler ({HINT})") from None
    try:
        return Client(address, timeout="10s")
    except (OSError, TimeoutError, ValueError) as exc:
        raise UserError(f"--dask: cannot reach a Dask scheduler at {address!r} ({exc})") from None


def run_dask(tasks: list, address: str) -> Iterator[dict]:
    """The rows of ``tasks``, run on the cluster at ``address``, in task order."""
    from game.sweep import run_task

    client = client_for(address)
    try:
        futures = client.map(run_task, tasks, pure=False)  # pure=False: each is its own run
        for future in futures:
            yield future.result()
    finally:
        client.close()
