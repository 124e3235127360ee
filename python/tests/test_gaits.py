# Oracle.trajectory and Oracle.classify: the poses' shape and columns, and
# the same patterns as `ubot classify`.
import numpy as np
import pytest

import ubot
from conftest import gene_text

GENES = np.array([[-0.3, 1.2, 0.9], [0.0, 0.0, 0.0]])


@pytest.fixture(scope="module")
def worm4():
    return ubot.Oracle("worm-4", controller="wave", seconds=2)


def test_trajectory_has_every_box_at_50_hz(worm4):
    t = worm4.trajectory(GENES[0])
    samples, boxes = 2 * 50 + 1, len(t.box_names)
    assert t.t.shape == (samples,) and t.cog.shape == (samples, 3)
    assert t.poses.shape == (samples, boxes, 7) and t.half_extents.shape == (boxes, 3)
    assert np.allclose(np.diff(t.t), 0.02) and t.t[0] == 0
    assert np.allclose(np.linalg.norm(t.poses[:, :, 3:], axis=2), 1)  # unit quaternions
    assert np.all(t.poses[:, :, 2] > t.ground_height - 0.01)  # above the ground
    # At t = 1 s the COG has moved as evaluate() sampled it.
    cog = worm4.evaluate(GENES[0]).cog[0, 0]
    assert np.allclose(t.cog[50, :2] - t.cog[0, :2], cog, atol=1e-12)


def test_trajectory_takes_one_row(worm4):
    with pytest.raises(ValueError, match="trajectory: one row of genes, got 2"):
        worm4.trajectory(GENES)
    with pytest.raises(ValueError, match=r"gene 2 \(p2\) = -1"):
        worm4.trajectory([0.0, -1.0, 0.0])


def test_classify_answers_as_ubot_classify(cli, worm4):
    names = worm4.classify(GENES, threads=1)
    assert len(names) == 2 and set(names) <= set(ubot.patterns())
    assert names[1] == "none"  # the zero gait does not move
    for row, name in zip(GENES, names):
        c = cli("classify", "--robot", "worm-4", "--controller", "wave", "--seconds", 2, "--genes", gene_text(row),
                "--json", json_output=True)
        assert c["pattern"] == name
