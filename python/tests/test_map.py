"""Workspace maps through Python: the same rows as `faultline map` (sharded and merged by
`faultline map-merge`), bit for bit, whatever the shard split or thread count; every
reported configuration checked by forward kinematics and the measure."""

import pickle
import subprocess

import numpy as np
import pytest

import faultline
from conftest import PANDA, close

GRID = "0.3:0.6:3,-0.2:0.2:2,0.35:0.55:2"
RPY = [3.14159, 0.0, 0.0]
OPTIONS = dict(failure="free-swinging", rpy=RPY, starts=6)


@pytest.fixture(scope="module")
def whole(panda):
    return panda.map(GRID, **OPTIONS)


def test_shards_and_threads_give_the_same_map(panda, whole):
    parts = [panda.map(GRID, shard=f"{k}/3", threads=1 + k % 2, **OPTIONS) for k in (3, 1, 2)]
    assert [len(p) for p in parts] == [4, 4, 4]
    assert faultline.merge_maps(parts) == whole
    assert panda.map(GRID, threads=1, **OPTIONS) == whole


def test_the_cli_map_is_the_same_map(cli_binary, tmp_path, whole):
    files = []
    for k in (1, 2):
        out = tmp_path / f"shard{k}.csv"
        subprocess.run(
            [cli_binary, "map", "--robot", PANDA, "--tip", "panda_hand", "--grid", GRID, "--rpy", "3.14159,0,0",
             "--failure", "free-swinging", "--starts", "6", "--shard", f"{k}/2", "--out", out],
            check=True, capture_output=True,
        )
        files.append(out)
    merged = tmp_path / "whole.csv"
    subprocess.run([cli_binary, "map-merge", "--out", merged, *files], check=True, capture_output=True)
    assert faultline.read_map(merged) == whole
    assert faultline.read_map(merged).to_csv() == whole.to_csv()


def test_rows_check_out(panda, whole):
    c = whole.columns
    rot = np.array([[1, 0, 0], [0, -1, 0], [0, 0, -1]], dtype=float)
    assert c["reachable"].any()
    for i in np.flatnonzero(c["reachable"]):
        target = np.array([c["x"][i], c["y"][i], c["z"][i]])
        assert c["best"][i] <= c["worst"][i]
        for key in ("best", "worst"):
            q = c[f"{key}_q"][i]
            assert np.all(q >= panda.lower - 1e-12) and np.all(q <= panda.upper + 1e-12)
            pose = panda.frames(q).tool_pose
            close(pose[:3, 3], target, rel=1e-8)
            assert np.abs(pose[:3, :3] - rot).max() < 1e-5  # rpy (π − 2.7e-6, 0, 0)
            values, _ = panda.measure(q, failure="free-swinging")
            close([values.sum()], [c[key][i]], rel=1e-12)
        # the best is no worse than gradient projection from it can make it
        o = panda.optimize(c["best_q"][i], failure="free-swinging", xyz=target, rpy=RPY)
        assert o.cost >= c["best"][i] * (1 - 1e-9)


def test_unreachable_points(panda):
    m = panda.map("1.5:2.0:2,0:0:1,0.5:0.5:1", **OPTIONS)
    c = m.columns
    assert not c["reachable"].any()
    assert np.isnan(c["best"]).all() and np.isnan(c["best_q"]).all()


def test_pickle_and_files(tmp_path, whole):
    assert pickle.loads(pickle.dumps(whole)) == whole
    whole.write(tmp_path / "m.csv")
    assert faultline.read_map(tmp_path / "m.csv") == whole
    meta = dict(whole.meta)
    assert meta["grid"] == GRID and meta["shard"] == "1/1" and meta["robot"] == "panda"


def test_map_errors(panda, whole):
    with pytest.raises(faultline.MapError, match="grid"):
        panda.map("0:1:2,0:1", **OPTIONS)
    with pytest.raises(faultline.MapError, match="shard"):
        panda.map(GRID, shard="4/3", **OPTIONS)
    half = panda.map(GRID, shard="1/2", **OPTIONS)
    with pytest.raises(faultline.MapError, match="missing"):
        faultline.merge_maps([half])
    with pytest.raises(faultline.MapError, match="overlap"):
        faultline.merge_maps([half, half, whole])
    other = panda.map(GRID, shard="2/2", **dict(OPTIONS, seed=2))
    with pytest.raises(faultline.MapError, match="seed"):
        faultline.merge_maps([half, other])
    with pytest.raises(faultline.InvalidInputError):
        panda.map(GRID, failure="bogus", rpy=RPY)
    with pytest.raises(faultline.MapError, match="unknown map format"):
        whole.write("/tmp/m.xlsx")
