"""ltl2cbf.sweep on Dask (dask.distributed, Debian's python3-distributed): a
local cluster of two worker processes on 127.0.0.1 only, and the result the
same, run for run, as `ltl2cbf sweep` gives for the same seeds."""
import json
import os
import subprocess
import tempfile

import pytest

import ltl2cbf
from conftest import spec

distributed = pytest.importorskip("distributed", reason="dask.distributed (python3-distributed) is not installed")

FAULTS = dict(noise=0.01, heading_noise=0.0175, delay=0.033, disturbance=0.02)
CLI_FAULTS = ["--noise", "0.01", "--heading-noise", "0.0175", "--delay", "0.033", "--disturbance", "0.02"]


@pytest.fixture(scope="module")
def client():
    """Two worker processes and their scheduler, listening on loopback only, no dashboards."""
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                       dashboard_address=None)
    c = distributed.Client(cluster)
    try:
        yield c
    finally:
        c.close()
        cluster.close()


def cli_sweep(*args):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "sweep.json")
        subprocess.run([os.environ["LTL2CBF_TOOL"], "sweep", spec("paper_unicycles.ltl"), "--json", out, *args],
                       check=True, capture_output=True, timeout=300)
        with open(out) as f:
            return json.load(f)


def test_the_cluster_listens_on_loopback_only(client):
    info = client.scheduler_info()
    assert info["address"].startswith("tcp://127.0.0.1:")
    assert len(info["workers"]) == 2 and all(w.startswith("tcp://127.0.0.1:") for w in info["workers"])


def test_a_sweep_on_two_workers_is_the_clis_for_the_same_seeds(client):
    plan = ltl2cbf.compile(spec("paper_unicycles.ltl"))
    for robust in (False, True):
        flags = ["--robust"] if robust else []
        r = ltl2cbf.sweep(plan, runs=12, seed=7, client=client, chunk=5, robust=robust, **FAULTS)
        expected = cli_sweep("--runs", "12", "--seed", "7", "--jobs", "2", *CLI_FAULTS, *flags)
        assert r.to_dict() == expected
        assert [run["seed"] for run in r.runs] == list(range(7, 19))
        assert json.loads(r.to_json()) == expected
    # The rows robust to the declared bounds keep every run clean; those for
    # exact poses do not (the sweep sees the difference).
    assert r.safe["k"] == 12 and "12 runs: 12 kept every safety literal and body gap" in r.summary()
    ideal = ltl2cbf.sweep(plan, runs=4, client=client, **FAULTS)
    assert ideal.safe["k"] < 4 and ideal.completed["n"] == 4


def test_bad_sweeps_raise_with_the_range(client):
    plan = ltl2cbf.compile(spec("paper_unicycles.ltl"))
    with pytest.raises(ValueError, match="at least one run"):
        ltl2cbf.sweep(plan, runs=0, client=client)
    with pytest.raises(ValueError, match=r"delay must be in \[0, 10\] s, not -1"):
        ltl2cbf.sweep(plan, runs=2, client=client, delay=-1)
    loaded = ltl2cbf.load(plan.to_json())
    with pytest.raises(ValueError, match="robust=True declares the injected bounds in the mission"):
        ltl2cbf.sweep(loaded, runs=2, client=client, robust=True, **FAULTS)
