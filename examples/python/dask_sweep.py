"""A sweep on a Dask cluster: the thesis's torsion-bar study (studies/torsion_bar_a1.toml) on
a local cluster of two worker processes, the same table as `trackride sweep-study`.

    pip install ./crates/trackride-py "dask[distributed]" pandas
    python examples/python/dask_sweep.py [OUT.csv]

For a real cluster, connect the client to its scheduler instead (`Client("tcp://host:8786")`,
dask-jobqueue's `SLURMCluster`, ...): the workers need trackride installed and the study's
vehicle and terrain files readable.
"""

import pathlib
import sys

from distributed import Client, LocalCluster

import trackride
import trackride.dask

root = pathlib.Path(__file__).resolve().parents[2]
study = root / "crates" / "trackride" / "studies" / "torsion_bar_a1.toml"

if __name__ == "__main__":
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        result = trackride.dask.sweep(client, study)
    print(result.to_pandas())
    assert result.csv() == trackride.sweep(study).csv(), "the cluster's table differs from this machine's"
    print(f"{len(result.records)} cases, {len(result.failed)} failed; identical to the single-machine sweep")
    if len(sys.argv) > 1:
        result.to_csv(sys.argv[1])
        print(f"written to {sys.argv[1]}")
