# ubot.evolve and ubot.read_experiment: the files of `ubot evolve` with the
# same options, byte for byte; resuming; and Ctrl-C stopping with everything saved.
import os
import signal
import threading
import time

import numpy as np
import pytest

import ubot

TINY = dict(robot="worm-4", controller="wave", algorithm="bsb-pso", particles=4, generations=2, runs=2, seed=3,
            seconds=1)


def cli_options(options):
    args = []
    for name, value in options.items():
        args += ["--" + name.replace("_", "-"), value]
    return args


def files(directory):
    return {p: (directory / p).read_bytes() for p in sorted(os.listdir(directory))}


@pytest.fixture(scope="module")
def tiny(tmp_path_factory, cli):
    base = tmp_path_factory.mktemp("tiny")
    summary = ubot.evolve(out=base / "py", threads=1, **TINY)
    cli("evolve", *cli_options(TINY), "--out", base / "cli")
    return base, summary


def test_evolve_writes_the_files_of_ubot_evolve(tiny):
    base, _ = tiny
    py, cli = files(base / "py"), files(base / "cli")
    assert list(py) == list(cli)
    assert any(name.endswith("-results.csv") for name in py)
    for name in py:
        assert py[name] == cli[name], name


def test_pooled_runs_write_the_same_files(tiny, tmp_path):
    base, _ = tiny
    ubot.evolve(out=tmp_path / "pooled", threads=2, concurrent_runs=2, pool_runs=2, **TINY)
    assert files(tmp_path / "pooled") == files(base / "py")


def test_float_evolution_writes_the_files_of_ubot_evolve_in_float(tmp_path, cli):
    options = dict(TINY, precision="float")
    ubot.evolve(out=tmp_path / "py", threads=2, **options)
    cli("evolve", *cli_options(options), "--out", tmp_path / "cli")
    assert files(tmp_path / "py") == files(tmp_path / "cli")
    assert '"precision": "float"' in (tmp_path / "py" / "experiment.json").read_text()


def test_evolve_returns_what_read_experiment_reads(tiny):
    base, summary = tiny
    again = ubot.read_experiment(base / "cli")
    assert summary["algorithm"] == "bsb-pso" and summary["generations"] == 2
    assert summary["record"]["robot"]["name"] == "worm-4"
    assert len(summary["runs"]) == 2
    for run, other in zip(summary["runs"], again["runs"]):
        assert run["complete"]
        assert run["best_so_far"].shape == (2,)
        k = len(run["top_objectives"])
        assert 1 <= k <= 20  # top=20
        assert run["top_genes"].shape == (k, 3)
        assert run["top_behaviours"].shape == (k, summary["behaviour_dim"])
        assert run["top_descriptors"].shape == (k, len(summary["descriptor_names"]))
        assert np.all(np.diff(run["top_objectives"]) <= 0)  # best first
        assert run["best_so_far"][-1] == run["top_objectives"][0]
        for key in ["best_so_far", "top_genes", "top_objectives"]:
            assert np.array_equal(run[key], other[key])
    assert ubot.read_experiment(base / "py", top=1)["runs"][0]["top_genes"].shape == (1, 3)


def test_resume_checks_the_options_given_again(tiny):
    base, summary = tiny
    again = ubot.evolve(resume=base / "py")
    assert np.array_equal(again["runs"][1]["top_genes"], summary["runs"][1]["top_genes"])
    with pytest.raises(ValueError, match=r"--particles 5 conflicts with the experiment"):
        ubot.evolve(resume=base / "py", particles=5)


def test_bad_options_are_value_errors(tmp_path):
    with pytest.raises(ValueError, match=r"--particles 0: allowed"):
        ubot.evolve(out=tmp_path / "x", particles=0, **{k: v for k, v in TINY.items() if k != "particles"})
    with pytest.raises(ValueError, match=r"--algorithm: unknown 'pso'"):
        ubot.evolve(out=tmp_path / "y", algorithm="pso")
    with pytest.raises(ValueError, match="experiment.json"):
        ubot.read_experiment(tmp_path / "nothing")


def test_ctrl_c_stops_with_everything_saved_and_resumes_to_the_same_files(tmp_path):
    options = dict(robot="worm-2", algorithm="ob-pso", particles=4, generations=60, runs=1, seed=5, seconds=1,
                   threads=1)
    table = tmp_path / "stopped" / "run-000-generations.csv"

    def interrupt_after_a_generation():
        while not (table.exists() and table.read_text().count("\n") >= 2):
            time.sleep(0.005)
        os.kill(os.getpid(), signal.SIGINT)

    killer = threading.Thread(target=interrupt_after_a_generation)
    killer.start()
    with pytest.raises(KeyboardInterrupt):
        ubot.evolve(out=tmp_path / "stopped", **options)
    killer.join()
    saved = ubot.read_experiment(tmp_path / "stopped")["runs"][0]
    assert not saved["complete"] and 1 <= len(saved["best_so_far"]) < 60

    ubot.evolve(resume=tmp_path / "stopped")
    ubot.evolve(out=tmp_path / "whole", **options)
    assert files(tmp_path / "stopped") == files(tmp_path / "whole")


MAP_ELITES = dict(robot="worm-4", controller="wave", algorithm="map-elites", behaviour=3, grid="4x4",
                  grid_bounds="-0.2:0.2,-0.2:0.2", particles=4, generations=3, runs=1, seed=3, seconds=1)


def test_map_elites_writes_the_files_of_ubot_evolve_and_its_grid_figures(tmp_path, cli):
    summary = ubot.evolve(out=tmp_path / "py", threads=1, **MAP_ELITES)
    cli("evolve", *cli_options(MAP_ELITES), "--out", tmp_path / "cli")
    assert files(tmp_path / "py") == files(tmp_path / "cli")
    run = summary["runs"][0]
    assert run["coverage"].shape == (3,) and run["qd_score"].shape == (3,)
    assert np.all(np.diff(run["coverage"]) >= 0) and np.all(np.diff(run["qd_score"]) >= 0)
    assert 0 < run["coverage"][-1] <= 1
    assert summary["record"]["search"]["map_elites"]["grid"] == [4, 4]
    with pytest.raises(ValueError, match="--grid-bounds is required"):
        ubot.evolve(out=tmp_path / "bad", **dict(MAP_ELITES, grid_bounds=None))
