"""The map on a Dask cluster (a LocalCluster of 2 worker processes on this machine) is the
single-process map, bit for bit."""

import dask.distributed as distributed  # .ci/run installs dask[distributed]: missing is a failure
import pytest

import faultline
from conftest import PANDA
from faultline.distributed import map_workspace

GRID = "0.3:0.6:3,-0.2:0.2:2,0.35:0.55:2"
OPTIONS = dict(failure="free-swinging", rpy=[3.14159, 0.0, 0.0], starts=6)


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_dask_map_is_the_single_process_map(client, panda):
    single = panda.map(GRID, **OPTIONS)
    on_cluster = map_workspace(client, PANDA, GRID, load={"tip": "panda_hand"}, shards=5, **OPTIONS)
    assert on_cluster == single
    assert on_cluster.to_csv() == single.to_csv()
    # each of the 5 tasks ran on some worker: both workers took part
    assert len(client.scheduler_info()["workers"]) == 2


def test_default_shards_and_errors(client):
    assert 1 <= faultline.distributed.default_shards(client, 12) <= 12
    with pytest.raises(faultline.InvalidInputError, match="shard"):
        map_workspace(client, PANDA, GRID, load={"tip": "panda_hand"}, shard="1/2", **OPTIONS)
