"""uvms.campaign: the same campaign gives the same folder, byte for byte, from `uvms sweep`, from
uvms.campaign.run on threads and on a Dask cluster of two worker processes, and from a folder
one route began and another finished; Ctrl-C keeps every finished row; bad input is refused."""

import filecmp
import json
import os
import pathlib
import pickle
import subprocess
import sys

import pytest

import uvms
from conftest import run_cli

# 3 attitude noises × 4 seeds of case 1, 2 s each: 12 short runs; the 0.02 rad noise fails the
# attitude band on every seed, so that the rates are neither all 0 nor all 1
CAMPAIGN = """name: small
scenario: case1
overrides: {duration: 2}
seeds: [1, 4]
factors:
  sensors.attitude_noise: [0.0005, 0.005, 0.02]
"""


@pytest.fixture
def campaign_file(tmp_path: pathlib.Path) -> pathlib.Path:
    path = tmp_path / "small.yaml"
    path.write_text(CAMPAIGN)
    return path


def same_folder(a: pathlib.Path, b: pathlib.Path) -> None:
    for name in ("runs.csv", "campaign.json", "plan.json"):
        assert filecmp.cmp(a / name, b / name, shallow=False), name


def test_threads_give_what_uvms_sweep_gives(cli, campaign_file, tmp_path):
    done = run_cli(cli, "sweep", str(campaign_file), "--out", str(tmp_path / "cli"), "--quiet")
    assert done.returncode == 0, done.stderr
    result = uvms.campaign.run(campaign_file, out=tmp_path / "py", jobs=2)
    assert (result.total, result.done_now, result.complete) == (12, 12, True)
    same_folder(tmp_path / "cli", tmp_path / "py")
    stats = result.statistics
    attitude = stats["bands"]["base_attitude"]
    assert 0 < attitude["passed"] < attitude["runs"] == 12
    lo, hi = uvms.campaign._uvms.wilson_interval(attitude["passed"], 12)
    assert attitude["wilson95"] == [lo, hi]
    frame = result.dataframe()
    assert list(frame["index"]) == list(range(12))
    assert frame["pass_base_attitude"].sum() == attitude["passed"]


def test_a_run_is_a_function_of_its_index(campaign_file):
    c = uvms.campaign.load(campaign_file)
    assert c.runs == 12 and c.factors[0]["levels"] == ["0.0005", "0.005", "0.02"]
    a = uvms.campaign._uvms.run_campaign_index(c, 7)
    b = pickle.loads(pickle.dumps(uvms.campaign._uvms.run_campaign_index(c, 7)))
    assert (a.index, a.row, a.columns, a.passed) == (b.index, b.row, b.columns, b.passed)
    sample = c.sample(7)
    assert a.row.startswith(f"7,{sample['values'][0]},{sample['seed']},")
    assert "--set 'sensors.attitude_noise=0.005' --set 'seed=4'" in c.reproduce_command(7)


@pytest.fixture(scope="module")
def dask_client():
    """A LocalCluster of two worker processes, started and stopped here."""
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            yield client


def test_dask_gives_the_rows_of_the_local_run(dask_client, campaign_file, tmp_path):
    local = uvms.campaign.run(campaign_file, out=tmp_path / "local", jobs=1)
    seen = []
    remote = uvms.campaign.run(campaign_file, out=tmp_path / "dask", client=dask_client, chunk=5,
                               progress=lambda *p: seen.append(p))
    assert (remote.done_now, remote.complete) == (12, True)
    assert [p[0] for p in seen] == sorted(p[0] for p in seen) and seen[-1][0] == 12
    assert len(seen) == 3  # chunks of 5, 5 and 2
    same_folder(tmp_path / "local", tmp_path / "dask")
    assert local.statistics == remote.statistics


def test_a_folder_begun_on_threads_is_finished_on_dask(dask_client, campaign_file, tmp_path):
    uvms.campaign.run(campaign_file, out=tmp_path / "whole", jobs=2)

    def stop_after_five(done, total, passed, seconds, done_now):
        if done_now == 5:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        uvms.campaign.run(campaign_file, out=tmp_path / "parts", jobs=1, progress=stop_after_five)
    partial = json.loads((tmp_path / "parts" / "campaign.json").read_text())
    assert (partial["runs_done"], partial["complete"]) == (5, False)
    rest = uvms.campaign.run(campaign_file, out=tmp_path / "parts", client=dask_client,
                             keep_logs="worst:2")
    assert (rest.done_before, rest.done_now, rest.complete) == (5, 7, True)
    same_folder(tmp_path / "whole", tmp_path / "parts")
    worst = [w["index"] for w in rest.statistics["worst"][:2]]
    kept = sorted(p.name for p in (tmp_path / "parts" / "logs").iterdir())
    assert kept == sorted(f"run_{i}" for i in worst)


def test_ctrl_c_on_dask_keeps_the_finished_chunks(dask_client, campaign_file, tmp_path):
    def stop_after_first_chunk(done, total, passed, seconds, done_now):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        uvms.campaign.run(campaign_file, out=tmp_path / "parts", client=dask_client, chunk=4,
                          progress=stop_after_first_chunk)
    partial = json.loads((tmp_path / "parts" / "campaign.json").read_text())
    assert (partial["runs_done"], partial["complete"]) == (4, False)
    rest = uvms.campaign.run(campaign_file, out=tmp_path / "parts", jobs=2)
    assert (rest.done_before, rest.done_now) == (4, 8)
    uvms.campaign.run(campaign_file, out=tmp_path / "whole", jobs=2)
    same_folder(tmp_path / "whole", tmp_path / "parts")


def test_uvms_sweep_dask_hands_the_campaign_to_the_scheduler(cli, dask_client, campaign_file,
                                                              tmp_path):
    env = dict(os.environ, UVMS_PYTHON=sys.executable)
    done = subprocess.run([str(cli), "sweep", str(campaign_file), "--dask",
                           dask_client.scheduler.address, "--chunk", "4", "--out",
                           str(tmp_path / "cli"), "--quiet"], capture_output=True, text=True,
                          env=env, check=False)
    assert done.returncode == 0, done.stderr
    assert "12 of 12 runs" in done.stdout
    uvms.campaign.run(campaign_file, out=tmp_path / "local", jobs=2)
    same_folder(tmp_path / "local", tmp_path / "cli")
    # without the package's Python: a clear error, not a traceback
    env["UVMS_PYTHON"] = "/nonexistent/python"
    env["PATH"] = "/nonexistent"
    missing = subprocess.run([str(cli), "sweep", str(campaign_file), "--dask", "tcp://x:1"],
                             capture_output=True, text=True, env=env, check=False)
    assert missing.returncode == 1
    assert "needs a Python with the package uvms and Dask's distributed" in missing.stderr


def test_dask_keeps_every_log_when_asked(dask_client, campaign_file, tmp_path):
    uvms.campaign.run(campaign_file, out=tmp_path / "dask", client=dask_client, keep_logs="all")
    c = uvms.campaign.load(campaign_file)
    for i in range(12):
        run = tmp_path / "dask" / "logs" / f"run_{i}"
        summary = json.loads((run / "summary.json").read_text())
        assert summary["settings"]["seed"] == 1 + i % 4
    # a kept log is the one `uvms run` with the run's overrides writes
    again = uvms.run(uvms.load_scenario("case1", c.sample(9)["overrides"]))
    log, _ = again.save(str(tmp_path / "again"))
    assert filecmp.cmp(log, tmp_path / "dask" / "logs" / "run_9" / "log.csv", shallow=False)


def test_python_m_uvms_campaign_exit_codes(campaign_file, tmp_path):
    def main(*args):
        return subprocess.run([sys.executable, "-m", "uvms.campaign", *args], capture_output=True,
                              text=True, check=False)

    done = main(str(campaign_file), "--out", str(tmp_path / "m"), "--quiet", "--jobs", "2")
    assert done.returncode == 0, done.stderr
    assert "12 of 12 runs" in done.stdout
    bad = tmp_path / "bad.yaml"
    bad.write_text(CAMPAIGN.replace("sensors.attitude_noise", "sensors.attitude_nosie"))
    refused = main(str(bad), "--quiet")
    assert refused.returncode == 2
    assert "bad.yaml:6" in refused.stderr and "attitude_nosie" in refused.stderr
    assert main(str(campaign_file), "--keep-logs", "worst:0").returncode == 2


def test_bad_arguments_are_refused(campaign_file, tmp_path):
    with pytest.raises(ValueError, match="keep_logs"):
        uvms.campaign.run(campaign_file, out=tmp_path / "x", keep_logs="worst")
    with pytest.raises(ValueError, match="jobs"):
        uvms.campaign.run(campaign_file, out=tmp_path / "x", jobs=-1)
    with pytest.raises(ValueError, match="chunk"):
        uvms.campaign.run(campaign_file, out=tmp_path / "x", chunk=4)
    other = tmp_path / "other.yaml"
    other.write_text(CAMPAIGN.replace("seeds: [1, 4]", "seeds: [1, 5]"))
    uvms.campaign.run(campaign_file, out=tmp_path / "folder", jobs=2)
    with pytest.raises(uvms.InputError, match="holds the runs of another campaign"):
        uvms.campaign.run(other, out=tmp_path / "folder")
