# Controller expressions from Python: the two-joint wave typed as an
# expression gives the built-in's bits, `ubot sim`'s bits and the files of
# `ubot evolve`; a bad expression is a ValueError naming the character.
import os

import numpy as np
import pytest

import ubot
from conftest import gene_text

PHASE = "in [-pi, pi] periodic"
TWO_JOINT = (
    "expr:J00 = p1 + p2*sin(w*t + i*p3); J10 = p1 + p2*sin(w*t + i*p3 + p4); "
    f"p1 in [-pi/2, pi/2]; p2 in [0, pi/2]; p3 {PHASE}; p4 {PHASE}"
)
GENES = np.array([[0.1, 1.0, 0.8, 0.3], [-0.4, 0.6, -2.0, 1.1]])


def test_the_expression_form_gives_the_built_ins_bits():
    built_in = ubot.Oracle("worm-4", controller="two-joint-wave", seconds=2)
    typed = ubot.Oracle("worm-4", controller=TWO_JOINT, seconds=2)
    assert typed.controller.startswith("expr:J00 = p1 + p2*sin(w*t + i*p3); J10 = ")
    assert typed.gene_ranges == built_in.gene_ranges
    a, b = built_in.evaluate(GENES), typed.evaluate(GENES)
    assert np.array_equal(a.cog, b.cog)
    assert np.array_equal(a.distance, b.distance)


def test_the_same_bits_as_ubot_sim(cli):
    o = ubot.Oracle("worm-4", controller=TWO_JOINT, seconds=2)
    r = o.evaluate(GENES)
    for i, row in enumerate(GENES):
        sim = cli("sim", "--robot", "worm-4", "--controller", TWO_JOINT, "--genes", gene_text(row), "--seconds", 2,
                  "--json", json_output=True)
        assert sim["controller"] == o.controller
        assert sim["distance"] == r.distance[i]


def test_evolve_writes_the_files_of_ubot_evolve(tmp_path, cli):
    options = dict(robot="worm-4", controller=TWO_JOINT, algorithm="ob-pso", particles=4, generations=2, runs=1,
                   seed=5, seconds=1)
    ubot.evolve(out=tmp_path / "py", threads=1, **options)
    args = []
    for name, value in options.items():
        args += ["--" + name, value]
    cli("evolve", *args, "--out", tmp_path / "cli")
    names = sorted(os.listdir(tmp_path / "py"))
    assert names == sorted(os.listdir(tmp_path / "cli"))
    for name in names:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_a_bad_expression_names_its_character():
    with pytest.raises(ValueError, match=r"character 11: Unexpected token \"q\""):
        ubot.Oracle("worm-4", controller="expr:p1 + q; p1 in [0, 1]")
    with pytest.raises(ValueError, match="p1 has no range"):
        ubot.Oracle("worm-4", controller="expr:p1*sin(w*t)")
