# ubot.coevolve: the files of `ubot coevolve` with the same options, byte for
# byte; the returned population is best.csv's; resuming a finished run
# changes nothing; bad options are ValueErrors naming them.
import os

import pytest

import ubot

TINY = dict(generations=2, population=3, offspring=3, particles=4, inner_generations=2, min_modules=2,
            max_modules=5, seconds=1, seed=4)


def files(directory):
    return {p: (directory / p).read_bytes() for p in sorted(os.listdir(directory))}


def cli_options(options):
    args = []
    for name, value in options.items():
        args += ["--" + name.replace("_", "-"), value]
    return args


def test_coevolve_writes_the_files_of_ubot_coevolve(tmp_path, cli):
    summary = ubot.coevolve(out=tmp_path / "py", threads=1, **TINY)
    cli("coevolve", *cli_options(TINY), "--threads", 2, "--out", tmp_path / "cli")
    assert files(tmp_path / "py") == files(tmp_path / "cli")
    assert summary["done"] and summary["generations_done"] == 3
    assert summary["gene_names"] == ["p1", "p2", "p3"]
    rows = (tmp_path / "py" / "best.csv").read_text().splitlines()[1:]
    assert len(rows) == len(summary["population"]) == 3
    for row, p in zip(rows, summary["population"]):
        cells = row.split(",")
        assert int(cells[1]) == p["id"]
        assert float(cells[6]) == p["distance"]
        assert [float(x) for x in cells[8:]] == p["genes"]
    distances = [p["distance"] for p in summary["population"]]
    assert distances == sorted(distances, reverse=True)
    before = files(tmp_path / "py")
    again = ubot.coevolve(resume=tmp_path / "py")
    assert files(tmp_path / "py") == before
    assert again["population"] == summary["population"]


def test_bad_options_name_themselves(tmp_path):
    with pytest.raises(ValueError, match="--controller independent: allowed wave, two-joint-wave"):
        ubot.coevolve(out=tmp_path / "bad", controller="independent", **TINY)
    with pytest.raises(ValueError, match="--max-modules 1: allowed 2 .. 64"):
        ubot.coevolve(out=tmp_path / "bad", **dict(TINY, max_modules=1))
