"""The command line and the import-layering rule of DESIGN.md."""

import json
import subprocess
import sys

import pytest

import vdm


def run(*args):
    return subprocess.run([sys.executable, "-m", "vdm", *args], capture_output=True, text=True, timeout=120)


def test_report_prints_table_ii_numbers():
    result = run("report")
    assert result.returncode == 0, result.stderr
    for number in ["0.91", "1.14", "9.14", "4.33", "5.40", "4.50", "289", "201", "32", "23"]:
        assert number in result.stdout


def test_report_json_and_presets():
    result = run("report", "--preset", "paper-as-printed", "--json")
    table = json.loads(result.stdout)
    assert table["natural_frequency_hz"][2] == pytest.approx(10.2, abs=0.05)


def test_report_reads_a_saved_vehicle(tmp_path):
    path = tmp_path / "car.json"
    path.write_text(vdm.presets.suv().to_json())
    table = json.loads(run("report", "--vehicle", str(path), "--json").stdout)
    expected = vdm.modal_analysis(vdm.presets.suv()).natural_frequency_hz
    assert table["natural_frequency_hz"] == pytest.approx(list(expected))


@pytest.mark.parametrize(
    "content, message",
    [
        ('{"mass": 1500}', "missing"),
        ("not json", "not valid JSON"),
        ("[]", "JSON object"),
        (None, "No such file"),
    ],
)
def test_bad_vehicle_file_gives_one_line_and_exit_2(tmp_path, content, message):
    path = tmp_path / "bad.json"
    if content is not None:
        path.write_text(content)
    result = run("report", "--vehicle", str(path))
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert message in result.stderr


def test_import_vdm_does_not_import_plotly_or_ipywidgets():
    code = "import sys, vdm; print([m for m in ('plotly', 'ipywidgets') if m in sys.modules])"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "[]"
