"""Sweeps on a Dask LocalCluster of two worker processes: the single-machine result, every bit,
and each case exactly once when a worker is killed mid-run."""

import os
import signal
import subprocess

import pytest

import trackride
import trackride.dask
from conftest import DATA

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=40) as cluster, distributed.Client(cluster) as client:
        yield cluster, client


def test_a_200_case_sweep_on_two_workers_is_the_cli_file(cluster, cli, tmp_path):
    _, client = cluster
    study = tmp_path / "study.toml"
    study.write_text((DATA / "sweep_200.toml").read_text())
    subprocess.run([cli, "sweep-study", str(study), "--out", str(tmp_path / "cli.csv")], check=True,
                   capture_output=True, timeout=600)
    result = trackride.dask.sweep(client, str(study), partitions=23)
    assert len(result.records) == 200 and [r[0] for r in result.records] == list(range(200))
    assert result.failed  # the refused hull masses are recorded, not lost
    assert result.csv() == (tmp_path / "cli.csv").read_text()
    local = trackride.sweep(str(study))
    assert result.records == local.records  # every value, every bit


def test_a_vehicle_sweep_on_the_cluster_is_the_cli_sweep_file(cluster, cli, a1, tmp_path):
    """`trackride.dask.sweep(client, sweep)` of 200 cases against `trackride sweep --out`."""
    from test_cli_equal import SWEEP_FLAGS, flag_sweep
    _, client = cluster
    out = tmp_path / "cli.csv"
    subprocess.run([cli, "sweep", *SWEEP_FLAGS, "--out", str(out)], check=True, capture_output=True, timeout=600)
    s = flag_sweep(a1)
    result = trackride.dask.sweep(client, s, partitions=17)
    assert len(result.records) == 200 and result.csv() == out.read_text()


def test_a_killed_worker_loses_and_duplicates_no_case(cluster):
    _, client = cluster
    pids = client.run(os.getpid)  # worker address -> process id
    before = set(pids)
    killed = []

    def kill_one(done, total):
        """After the first partition, SIGKILL one worker process: its partitions in flight are lost."""
        if done == 1 and not killed:
            victim = sorted(pids)[0]
            killed.append(victim)
            os.kill(pids[victim], signal.SIGKILL)

    study = DATA / "sweep_slow.toml"
    result = trackride.dask.sweep(client, str(study), partitions=40, on_partition=kill_one)
    assert killed
    indices = [r[0] for r in result.records]
    assert indices == list(range(200)) and len(set(indices)) == 200
    client.wait_for_workers(2, timeout=60)
    assert set(client.scheduler_info()["workers"]) != before  # the nanny started a new worker
    local = trackride.sweep(str(study))
    assert result.csv() == local.csv()
