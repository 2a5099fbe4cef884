"""Sweeps on a Dask cluster: the cases of a study partitioned over the workers of any
``dask.distributed`` scheduler (local, SSH, Kubernetes, Slurm through dask-jobqueue).

Cases are independent and deterministic, so the result is the single-machine one, every bit:
``trackride.dask.sweep(client, "study.toml").csv()`` equals the file of ``trackride
sweep-study study.toml --out FILE``. A case that fails is recorded with its error, as by the
CLI. A worker lost mid-run loses nothing: the scheduler runs its tasks again elsewhere, each
task's result is taken once, and the table is refused unless every case is in it exactly once.

The workers load the study's vehicle and terrain files themselves: on a cluster they must be
readable there (a shared file system), or use presets and built-in terrains.
"""

from __future__ import annotations

from os import PathLike
from typing import Any, Callable, List, Optional, Tuple, Union

from . import _sweep_of
from ._native import Sweep, Vehicle
from ._results import SweepResult

__all__ = ["sweep"]


def _run(sweep: Sweep, indices: List[int]):
    """A task: the records of the cases ``indices`` (run on the worker's cores)."""
    return sweep.run(indices)


def _partitions(indices: List[int], count: int) -> List[List[int]]:
    size = max(1, -(-len(indices) // max(1, count)))
    return [indices[k:k + size] for k in range(0, len(indices), size)]


def sweep(
    client: Any,
    spec: Union[str, PathLike, Sweep, Vehicle],
    *,
    shard: Optional[Tuple[int, int]] = None,
    partitions: Optional[int] = None,
    retries: int = 3,
    on_partition: Optional[Callable[[int, int], None]] = None,
    **options: Any,
) -> SweepResult:
    """Runs the sweep of ``spec`` (a study file, a :class:`trackride.Sweep`, or a vehicle with
    the options of ``trackride sweep`` as :func:`trackride.define_sweep` takes them), or its shard
    ``(i, N)``, on the cluster of the ``dask.distributed`` ``client``, in ``partitions`` tasks
    (default: four per worker thread). Results stream back as tasks finish; ``on_partition(done,
    total)`` is called after each. A task whose worker fails is run again up to ``retries``
    times. Returns the same table as :func:`trackride.sweep`."""
    from distributed import as_completed

    s = _sweep_of(spec, options)
    mine = s.shard_cases(shard)
    threads = sum(w.get("nthreads", 1) for w in client.scheduler_info().get("workers", {}).values()) or 1
    parts = _partitions(mine, partitions or 4 * threads)
    shared = client.scatter(s, broadcast=True)
    futures = [client.submit(_run, shared, part, retries=retries, pure=False) for part in parts]
    records = []
    for done, (_, part_records) in enumerate(as_completed(futures, with_results=True), start=1):
        records.extend(part_records)
        if on_partition is not None:
            on_partition(done, len(parts))
    return SweepResult.of(s, records, shard)
