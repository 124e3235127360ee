# Oracle.evaluate: the arrays' shapes, the same bits as `ubot sim`, and bad
# genes as ValueError naming the gene and its range.
import subprocess

import numpy as np
import pytest

import ubot
from conftest import gene_text

WAVE = np.array([[-0.3, 1.2, 0.9], [0.5, 0.8, -1.0], [0.0, 1.5, 2.5]])


@pytest.fixture(scope="module")
def worm8():
    return ubot.Oracle("worm-8", controller="wave", seconds=3)


def test_attributes(worm8):
    assert worm8.gene_count == 3
    names = [name for name, _, _ in worm8.gene_ranges]
    assert names == ["p1", "p2", "p3"]
    assert worm8.gene_ranges[1] == ("p2", 0.0, np.pi / 2)
    assert (worm8.robot, worm8.controller, worm8.seconds, worm8.samples) == ("worm-8", "wave", 3.0, 3)


def test_every_array_has_its_shape(worm8):
    r = worm8.evaluate(WAVE)
    n, s = len(WAVE), worm8.samples
    assert len(r) == n
    assert r.cog.shape == (n, s, 2) and r.cog.dtype == np.float64
    assert [b.shape for b in r.behaviours] == [(n, 2 * s), (n, 2 * s), (n, 2), (n, 1)]
    assert r.distance.shape == (n,)
    assert r.failed.shape == (n,) and r.failed.dtype == np.bool_
    assert r.failed_time.shape == (n,) and r.mean_contacts.shape == (n,)
    # Behaviour 3 is the last COG sample, behaviour 4 the distance.
    assert np.array_equal(r.behaviours[2], r.cog[:, -1, :])
    assert np.array_equal(r.behaviours[3][:, 0], r.distance)


def test_one_row_is_a_batch_of_one_with_the_same_bits(worm8):
    batch = worm8.evaluate(WAVE)
    for i, row in enumerate(WAVE):
        alone = worm8.evaluate(row)  # a 1-D array, and a list below
        assert alone.cog.shape == (1, worm8.samples, 2)
        assert np.array_equal(alone.cog[0], batch.cog[i])
        assert np.array_equal(worm8.evaluate(list(row)).distance, batch.distance[i : i + 1])


@pytest.mark.parametrize(
    "robot,controller,seconds,precision",
    [("worm-8", "wave", 3, "double"), ("four-legged", None, 2, "double"), ("worm-8", "wave", 3, "float")],
)
def test_the_same_bits_as_ubot_sim(cli, robot, controller, seconds, precision):
    o = ubot.Oracle(robot, controller=controller, seconds=seconds, precision=precision)
    assert o.precision == precision
    rng = np.random.default_rng(7)
    lo = np.array([g[1] for g in o.gene_ranges])
    hi = np.array([g[2] for g in o.gene_ranges])
    genes = lo + (hi - lo) * rng.random((2, o.gene_count))
    r = o.evaluate(genes)
    for i, row in enumerate(genes):
        args = ["sim", "--robot", robot, "--genes", gene_text(row), "--seconds", seconds, "--precision", precision, "--json"]
        if controller:
            args += ["--controller", controller]
        sim = cli(*args, json_output=True)
        assert sim["controller"] == o.controller and sim["precision"] == precision
        assert sim["failed"] == bool(r.failed[i])
        cog = np.array([[c["x"], c["y"]] for c in sim["cog"]])
        assert np.array_equal(cog, r.cog[i])  # every bit
        assert sim["distance"] == r.distance[i]
        assert sim["mean_contacts"] == r.mean_contacts[i]
        for k in range(4):
            assert np.array_equal(np.array(sim["behaviours"][str(k + 1)]), r.behaviours[k][i])


def test_a_gene_out_of_range_names_the_gene_and_its_range(worm8):
    with pytest.raises(ValueError, match=r"gene 3 \(p3\) = 4 is outside its range \[-3\.14159, 3\.14159\]"):
        worm8.evaluate([[-0.3, 1.2, 0.9], [0.0, 1.0, 4.0]])
    with pytest.raises(ubot.InputError, match=r"gene 1 \(p1\) = nan"):
        worm8.evaluate([np.nan, 1.0, 1.0])


@pytest.mark.parametrize("shape", [(2, 4), (4,), (0, 3), (1, 1, 3), ()])
def test_a_wrong_shape_names_the_shape_expected(worm8, shape):
    with pytest.raises(ValueError, match=r"genes: expected shape \(n, 3\), n >= 1, or \(3,\) for p1, p2, p3; got"):
        worm8.evaluate(np.zeros(shape))


def test_bad_choices_and_threads_are_value_errors(worm8):
    with pytest.raises(ValueError, match="unknown robot 'worm-0'"):
        ubot.Oracle("worm-0")
    with pytest.raises(ValueError, match="unknown controller 'crawl'"):
        ubot.Oracle("worm-8", controller="crawl")
    with pytest.raises(ValueError, match="seconds -1: allowed 0 < seconds <= 3600"):
        ubot.Oracle("worm-8", seconds=-1)
    with pytest.raises(ValueError, match="precision half: allowed double, float"):
        ubot.Oracle("worm-8", precision="half")
    with pytest.raises(ValueError, match="threads 0: allowed >= 1"):
        worm8.evaluate(WAVE[0], threads=0)


@pytest.mark.parametrize("engine", ["mujoco", "bullet"])
def test_a_reference_engine_gives_ubot_sims_bits(cli, engine):
    assert ubot.engines()[0] == "ubot" and engine in ubot.engines()
    genes = np.array([[-0.3, 1.2, 0.9], [0.4, 0.8, -2.0]])
    try:
        o = ubot.Oracle("worm-4", controller="wave", seconds=2, engine=engine)
    except ubot.InputError as e:  # a build without this peer: the command line has none either
        assert "not built into this ubot" in str(e)
        with pytest.raises(subprocess.CalledProcessError):
            cli("sim", "--robot", "worm-4", "--genes", gene_text(genes[0]), "--engine", engine)
        return
    assert o.engine == engine
    r = o.evaluate(genes, threads=2)
    ours = ubot.Oracle("worm-4", controller="wave", seconds=2).evaluate(genes)
    for i, row in enumerate(genes):
        args = ["sim", "--robot", "worm-4", "--controller", "wave", "--seconds", 2, "--genes", gene_text(row)]
        sim = cli(*args, "--engine", engine, "--json", json_output=True)
        assert np.array_equal(np.array([[c["x"], c["y"]] for c in sim["cog"]]), r.cog[i])
        assert sim["distance"] == r.distance[i] and sim["mean_contacts"] == r.mean_contacts[i]
        assert r.distance[i] != ours.distance[i]
    with pytest.raises(ValueError, match="a reference engine runs in double"):
        ubot.Oracle("worm-4", precision="float", engine=engine)
