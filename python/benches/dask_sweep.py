"""Benchmark (not a test): a 40-point prototype study run serially and on a Dask
LocalCluster of 2 worker processes (docs/scale-out.md, "Dask": what it measured).

    python python/benches/dask_sweep.py [--duration S] [--repeat N]

Serial is the same study through ``rackdrill.sweep`` with ``client=None`` on one thread
(RAYON_NUM_THREADS=1, set before the package loads), so the ratio is Dask's two processes
against one core. Prints the wall times, their ratio and whether the rows agree.
"""

import argparse
import os
import time
from pathlib import Path

os.environ.setdefault("RAYON_NUM_THREADS", "1")

import rackdrill  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
SCENARIO = REPO / "assets" / "scenarios" / "tripping_out.toml"
# 40 points: 5 engaged-motor counts (whole numbers) x 8 hoisting speeds.
GRID = {"rig.engaged_motors": (4, 8, 5), "operation.hoisting_speed": (0.2, 0.6, 8)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=20.0, help="simulated s per point")
    ap.add_argument("--fidelity", default="full")
    ap.add_argument("--repeat", type=int, default=1)
    a = ap.parse_args()
    options = dict(model="prototype", fidelity=a.fidelity, duration=a.duration)

    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        client.wait_for_workers(2)
        for _ in range(a.repeat):
            t0 = time.perf_counter()
            serial = rackdrill.sweep(SCENARIO, GRID, **options)
            t_serial = time.perf_counter() - t0
            t0 = time.perf_counter()
            on_dask = rackdrill.sweep(SCENARIO, GRID, client, **options)
            t_dask = time.perf_counter() - t0
            same = serial["rows"] == on_dask["rows"]
            print(f"points {len(serial['rows'])}, failed "
                  f"{sum(r['error'] is not None for r in serial['rows'])}; serial {t_serial:.1f} s, "
                  f"dask 2 workers {t_dask:.1f} s, ratio {t_dask / t_serial:.3f}, "
                  f"rows equal: {same}")


if __name__ == "__main__":
    main()
