"""Workspace maps on a Dask cluster: one task per shard, gathered into one `faultline.Map`.

The map of a grid is split into N contiguous shards (`shard="k/N"`); each task loads the
robot on its worker (once per worker process) and computes its shard with
`Robot.map`; the shards come back pickled as their exact CSV text and
`faultline.merge_maps` joins them. Every grid point's random IK starts are seeded from
the map's seed and the point's index alone, so the result is bit for bit the map that
one process (`Robot.map`) or `faultline map` + `faultline map-merge` computes.

    from dask.distributed import Client
    from faultline.distributed import map_workspace

    client = Client("tcp://scheduler:8786")            # or Client(LocalCluster(...))
    m = map_workspace(client, "panda.urdf", "0.2:0.7:25,-0.4:0.4:20,0.2:0.8:20",
                      load={"tip": "panda_hand"}, rpy=[3.14159, 0, 0],
                      failure="free-swinging")
    m.write("panda-map.csv")

The robot file (and its meshes) must be readable at the same path on every worker (a
shared file system, or the same container image). From a shell:

    python -m faultline.distributed --scheduler tcp://scheduler:8786 --robot panda.urdf \\
        --tip panda_hand --grid 0.2:0.7:25,-0.4:0.4:20,0.2:0.8:20 --rpy 3.14159,0,0 \\
        --failure free-swinging --out panda-map.csv
"""

from __future__ import annotations

import argparse
import functools
import os
from typing import Any, Dict, Mapping, Optional

import faultline

__all__ = ["map_workspace", "map_shard", "default_shards"]


@functools.lru_cache(maxsize=8)
def _robot(path: str, load: tuple) -> faultline.Robot:
    """The robot of `path`, loaded once per worker process (moments are cached on it)."""
    return faultline.Robot.load(path, **dict(load))


def map_shard(
    path: str, load: Mapping[str, Any], grid: str, shard: str, options: Mapping[str, Any]
) -> faultline.Map:
    """One task: shard `shard` ("k/N") of the map of `grid` for the robot file `path`
    (loaded with `load`: tip, base, package_paths), with `Robot.map`'s keyword `options`.

    >>> from faultline.distributed import map_shard
    >>> map_shard("fixtures/robots/planar3.toml", {}, "1:2:2,0:1:2,0:0:1", "2/2",
    ...           {"failure": "free-swinging", "task": "position"})
    Map(robot='planar3', grid='1.0:2.0:2,0.0:1.0:2,0.0:0.0:1', shard=2/2, points=2, reachable=2)
    """
    load_key = tuple(sorted((k, tuple(v) if isinstance(v, list) else v) for k, v in load.items()))
    return _robot(os.fspath(path), load_key).map(grid, shard=shard, **options)


def default_shards(client, points: int) -> int:
    """Four shards per worker thread (so that a slow shard does not idle the others), at
    most one per grid point."""
    threads = sum(w.get("nthreads", 1) for w in client.scheduler_info()["workers"].values())
    return max(1, min(points, 4 * max(threads, 1)))


def map_workspace(
    client,
    path,
    grid: str,
    *,
    load: Optional[Mapping[str, Any]] = None,
    shards: Optional[int] = None,
    threads_per_task: Optional[int] = 1,
    **options: Any,
) -> faultline.Map:
    """The workspace map of `grid` for the robot file `path` on the Dask cluster of
    `client` (a `dask.distributed.Client`): `shards` tasks (default: `default_shards`),
    each computing its shard with `threads_per_task` rayon threads (1 suits one Dask
    worker thread per core; None lets each task use every core of its machine), gathered
    and merged. `options` are `Robot.map`'s keyword arguments (failure, rpy or rotation,
    phi, weighting, link, joint, task, starts, ik_restarts, seed, mesh_policy)."""
    load = dict(load or {})
    if "package_paths" in load:
        load["package_paths"] = [os.fspath(p) for p in load["package_paths"]]
    points = faultline.grid_size(grid)
    count = shards if shards is not None else default_shards(client, points)
    if count < 1:
        raise faultline.InvalidInputError(f"shards = {count}: at least one")
    for key in ("shard", "threads"):
        if key in options:
            raise faultline.InvalidInputError(f"{key}: set by map_workspace, not an option")
    task_options: Dict[str, Any] = dict(options, threads=threads_per_task)
    futures = [
        client.submit(map_shard, os.fspath(path), load, grid, f"{k}/{count}", task_options, pure=False)
        for k in range(1, count + 1)
    ]
    return faultline.merge_maps(client.gather(futures))


def _numbers(text: str):
    return [float(x) for x in text.split(",")]


def main(argv=None) -> None:
    """`python -m faultline.distributed`: a map on a running Dask scheduler (or a local
    cluster of `--workers` processes) written to `--out`."""
    p = argparse.ArgumentParser(prog="python -m faultline.distributed", description=main.__doc__)
    p.add_argument("--scheduler", help="the scheduler's address (default: a LocalCluster)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="LocalCluster worker processes")
    p.add_argument("--robot", required=True)
    p.add_argument("--tip")
    p.add_argument("--base")
    p.add_argument("--grid", required=True, help="X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ (m, base frame)")
    p.add_argument("--rpy", type=_numbers, help="tool orientation roll,pitch,yaw (rad)")
    p.add_argument("--failure", required=True)
    p.add_argument("--phi", default="euclidean")
    p.add_argument("--weighting", default="geometry")
    p.add_argument("--task", default="pose")
    p.add_argument("--starts", type=int, default=16)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--shards", type=int)
    p.add_argument("--out", required=True, help="map file (.csv)")
    a = p.parse_args(argv)
    from dask.distributed import Client, LocalCluster

    cluster = None
    if a.scheduler:
        client = Client(a.scheduler)
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1)
        client = Client(cluster)
    try:
        load = {k: v for k, v in (("tip", a.tip), ("base", a.base)) if v}
        m = map_workspace(
            client, a.robot, a.grid, load=load, shards=a.shards, failure=a.failure, rpy=a.rpy, phi=a.phi,
            weighting=a.weighting, task=a.task, starts=a.starts, seed=a.seed,
        )
        m.write(a.out)
        print(m)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


if __name__ == "__main__":
    main()
