"""studies/extensor/calibrate fits Case I only: scrambling the paper's Cases II and III changes
the reported errors of those cases, never the fitted placements or any tension."""
import csv
import json
import os
import subprocess
import sys

ROOT = os.environ.get("SINEW_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))
BUILD = os.environ.get("SINEW_BUILD_DIR", os.path.join(ROOT, "build", "ci"))
SCRIPT = os.path.join(ROOT, "studies", "extensor", "calibrate")
TABLE = os.path.join(ROOT, "studies", "extensor", "paper_table.csv")


def calibrate(tmp_path, reference, name):
    out = tmp_path / name
    subprocess.run([sys.executable, SCRIPT, "--build", BUILD, "--evaluations", "150", "--seed",
                    "3", "--starts", "2", "--reference", str(reference), "--output", str(out)],
                   check=True, capture_output=True, text=True)
    return json.loads(out.read_text())


def scrambled(tmp_path):
    lines = open(TABLE).read().splitlines()
    header = [line for line in lines if line.startswith("#")]
    rows = list(csv.DictReader(line for line in lines if not line.startswith("#")))
    for i, row in enumerate(rows):
        if row["case"] != "I":
            row["model1_N"], row["model2_N"] = str(40.0 - i), str(3.0 + i)
    path = tmp_path / "scrambled.csv"
    with open(path, "w", newline="") as f:
        f.write("\n".join(header) + "\n")
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    return path


def test_cases_two_and_three_do_not_enter_the_fit(tmp_path):
    real = calibrate(tmp_path, TABLE, "real.json")
    other = calibrate(tmp_path, scrambled(tmp_path), "other.json")
    assert real["fitted_cases"] == ["I"]
    assert real["calibrated"] == other["calibrated"]
    assert real["objective_N"] == other["objective_N"]
    for case in ("I", "II", "III"):
        assert (real["results_calibrated"][case]["tensions_N"] ==
                other["results_calibrated"][case]["tensions_N"])
    assert (real["results_calibrated"]["I"]["mae_model1_N"] ==
            other["results_calibrated"]["I"]["mae_model1_N"])
    # ... and the scrambled cases' errors do change: the comparison reads the table given.
    assert (real["results_calibrated"]["II"]["mae_model1_N"] !=
            other["results_calibrated"]["II"]["mae_model1_N"])


def test_the_fit_lowers_case_one_error_and_stays_in_bounds(tmp_path):
    real = calibrate(tmp_path, TABLE, "real.json")
    before = real["results_uncalibrated"]["I"]
    after = real["results_calibrated"]["I"]
    assert after["mae_model1_N"] + after["mae_model2_N"] < before["mae_model1_N"] + before[
        "mae_model2_N"]
    for name, (lo, hi, _unit) in real["bounds"].items():
        assert lo <= real["calibrated"][name] <= hi
