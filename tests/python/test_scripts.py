"""The scripts docs/results.md runs on run folders: their figures, and one line for bad input."""
import json
import subprocess
import sys

from conftest import SOURCE

SCRIPTS = SOURCE / "scripts"


def script(name, *args):
    return subprocess.run([sys.executable, str(SCRIPTS / name), *map(str, args)], capture_output=True, text=True)


def runs(tmp_path, side, values, **extra):
    """Run folders with a summary.json each, eval_success_rate one of `values`."""
    folders = []
    for i, v in enumerate(values):
        folder = tmp_path / f"{side}{i}"
        folder.mkdir()
        (folder / "summary.json").write_text(json.dumps({"eval_success_rate": v, **extra}))
        folders.append(str(folder))
    return " ".join(folders)


def test_welch_gives_the_t_test_of_two_sets_of_runs(tmp_path):
    # a = {1, 2, 3} (variance 1), b = {4, 6, 8, 10} (variance 20/3): se = sqrt(1/3 + 5/3) = sqrt(2),
    # t = -5 / sqrt(2), Welch-Satterthwaite df = 4 / ((1/3)^2/2 + (5/3)^2/3) = 4.0755; the
    # two-sided p of t = 3.5355 at that df is 0.023377 (the host's welch(), tests/unit/sweep_test.cpp).
    done = script("welch.py", "eval_success_rate", runs(tmp_path, "a", [1, 2, 3]), runs(tmp_path, "b", [4, 6, 8, 10]))
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["2", "7", "t=-3.54", "df=4.08", "p=0.0234"]


def test_welch_says_in_one_line_which_folder_has_no_summary(tmp_path):
    a = runs(tmp_path, "a", [0.5, 0.6])
    done = script("welch.py", "eval_success_rate", a, a + " " + str(tmp_path / "still_running"))
    assert done.returncode == 1
    assert done.stderr == f"welch.py: {tmp_path / 'still_running' / 'summary.json'}: no such file: " \
                          f"is {tmp_path / 'still_running'} a finished run folder?\n"
    done = script("welch.py", "eval_succes", a, a)
    assert done.returncode == 1 and done.stderr.count("\n") == 1
    assert "has no 'eval_succes'; it has: eval_success_rate" in done.stderr
    done = script("welch.py", "eval_success_rate", a, a.split()[0])
    assert done.returncode == 1 and "at least two runs a side" in done.stderr


def test_welch_reads_the_eval_json_of_a_vnhost_eval_as_the_summary_eval_figures(tmp_path):
    # the same a = {1, 2, 3} as above, written as vnhost eval writes them (eval.json's success_rate)
    folders = []
    for i, v in enumerate([1, 2, 3]):
        (tmp_path / f"e{i}").mkdir()
        (tmp_path / f"e{i}" / "eval.json").write_text(json.dumps({"success_rate": v, "collision_rate": 0}))
        folders.append(str(tmp_path / f"e{i}"))
    done = script("welch.py", "eval_success_rate", " ".join(folders), runs(tmp_path, "b", [4, 6, 8, 10]))
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["2", "7", "t=-3.54", "df=4.08", "p=0.0234"]


def finished_run(folder, seed, success, collided, evaluated=None):
    """A run folder as vnhost leaves it: config.yaml with run.seed, summary.json, and
    optionally a vnhost eval of it under folder/heldout."""
    folder.mkdir()
    (folder / "config.yaml").write_text(f"agent:\n  seed: 99\nrun:\n  episodes: 5000\n  seed: {seed}\nenv:\n  seed: 98\n")
    (folder / "summary.json").write_text(json.dumps(
        {"episodes": 5000, "eval_success_rate": success, "eval_collision_rate": collided, "wall_time_s": 1234.56}))
    if evaluated is not None:
        (folder / "heldout").mkdir()
        (folder / "heldout" / "eval.json").write_text(json.dumps(
            {"success_rate": evaluated[0], "collision_rate": evaluated[1]}))
    return folder


def test_vision_summary_gives_a_row_a_run_from_its_own_or_its_held_out_evaluation(tmp_path):
    a = finished_run(tmp_path / "a", 4, 0.47, 0.27, evaluated=(0.52, 0.26))
    b = finished_run(tmp_path / "b", 5, 0.51, 0.24, evaluated=(0.54, 0.22))
    done = script("vision_summary.py", "--header", "td3_x", "city", a, b)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == ["variant,world,seed,episodes,eval_success,eval_collision_rate,wall_time_s",
                                        "td3_x,city,4,5000,0.47,0.27,1234.6", "td3_x,city,5,5000,0.51,0.24,1234.6"]
    done = script("vision_summary.py", "--eval", "heldout", "td3_x", "city", a, b)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == ["td3_x,city,4,5000,0.52,0.26,1234.6", "td3_x,city,5,5000,0.54,0.22,1234.6"]
    c = finished_run(tmp_path / "c", 6, 0.4, 0.3)
    done = script("vision_summary.py", "--eval", "heldout", "td3_x", "city", a, c)
    assert done.returncode == 1 and done.stderr.count("\n") == 1
    assert f"{c / 'heldout' / 'eval.json'} is missing: run vnhost eval" in done.stderr
    assert done.stdout == ""  # nothing of a half-appended to the CSV
    done = script("vision_summary.py", "--header", "td3_x", "city", a, tmp_path / "d")
    assert done.returncode == 1 and "is not a finished run (no summary.json)" in done.stderr and done.stdout == ""
