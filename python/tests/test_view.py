"""Run files and their replay pages from Python: the experiments' `view=`, `oxotica.view`."""

import json
import os

import oxotica
import pytest


def embedded_run(page):
    """The run file a replay page carries."""
    text = page.read_text()
    start = text.index('id="oxotica-run">') + len('id="oxotica-run">')
    return json.loads(text[start : text.index("</script>", start)])


def test_the_spraying_experiment_writes_its_run_file_and_page(root, tmp_path):
    metrics = oxotica.experiments.spray(root / "tests/data/spray_short.yaml", view=tmp_path / "spray" / "run.json")
    run = json.loads((tmp_path / "spray" / "run.json").read_text())
    assert run["format"] == "oxotica-run" and run["version"] == 1
    assert [r["name"] for r in run["runs"]] == [m["mode"] for m in metrics]
    assert all(len(r["cycles"]) == 80 for r in run["runs"])
    page = embedded_run(tmp_path / "spray" / "run.html")
    assert page["runs"][2]["metrics"]["coverage"] == metrics[2]["coverage"]
    with pytest.raises(oxotica.ExperimentError, match="give the run file a .json name"):
        oxotica.experiments.spray(root / "tests/data/spray_short.yaml", view=tmp_path / "run.html")


def test_a_python_driven_loop_writes_its_run_and_view_makes_pages(root, tmp_path):
    stroke = lambda t, phi: None if t == 30 else [0.2 + 0.01 * t, 0.4]
    path = tmp_path / "loop.json"
    run = oxotica.experiments.spray_loop(root / "tests/data/spray_short.yaml", "direct", stroke, view=path)
    recorded = json.loads(path.read_text())["runs"][0]["cycles"]
    assert len(recorded) == len(run["cycles"]) == 30
    assert recorded[-1]["x"] == pytest.approx(run["cycles"][-1]["x"], abs=1e-6)
    page = oxotica.view(path, tmp_path / "pages" / "again.html")
    assert embedded_run(tmp_path / "pages" / "again.html")["runs"][0]["cycles"] == recorded
    assert page.endswith("again.html")
    assert oxotica.view(path).endswith("loop.html")
    with pytest.raises(ValueError, match="is the run file itself"):
        oxotica.view(path, path)
    os.link(path, tmp_path / "hard.json")
    with pytest.raises(ValueError, match="is the run file itself"):
        oxotica.view(path, tmp_path / "hard.json")
    assert json.loads(path.read_text())["runs"][0]["cycles"] == recorded


def test_view_names_what_is_wrong_with_a_run_file(root, tmp_path):
    with pytest.raises(oxotica.ExperimentError, match=r"run_bad_state_length.json.*runs\[0\].cycles\[0\].x"):
        oxotica.view(root / "tests/bad_inputs/run_bad_state_length.json", tmp_path / "x.html")
    with pytest.raises(oxotica.ExperimentError, match="cannot read run file"):
        oxotica.view(tmp_path / "missing.json", tmp_path / "x.html")
