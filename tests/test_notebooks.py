"""Every committed notebook (the dashboard, the student labs, the instructor's lab sources with their
solutions and hidden tests, and the worked solutions) runs end to end (nbclient), and is committed without
outputs; each worked solution's hand answers pass the lab's answer key for more than one student."""

import os
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted(
    p
    for folder in (ROOT / "notebooks", ROOT / "course" / "source", ROOT / "course" / "worked")
    for p in folder.rglob("*.ipynb")
    if ".ipynb_checkpoints" not in p.parts
)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_runs_without_error(path):
    notebook = nbformat.read(path, as_version=4)
    NotebookClient(
        notebook, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}
    ).execute()
    errors = [o for cell in notebook.cells for o in cell.get("outputs", []) if o.get("output_type") == "error"]
    assert errors == []


WORKED = sorted((ROOT / "course" / "worked").glob("lab*_worked.ipynb"))


@pytest.mark.parametrize("student", ["s002", "a.student@uni.example"])
@pytest.mark.parametrize("path", WORKED, ids=lambda p: p.name)
def test_each_worked_solution_derives_answers_the_key_accepts(path, student):
    """The derivation by hand, the check with vdm and the answer key agree for this student's data (the notebook
    asserts each; its last line says all passed)."""
    notebook = nbformat.read(path, as_version=4)
    os.environ["VDM_STUDENT_ID"] = student
    try:
        NotebookClient(
            notebook, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}
        ).execute()
    finally:
        del os.environ["VDM_STUDENT_ID"]
    printed = "".join(o.get("text", "") for cell in notebook.cells for o in cell.get("outputs", []))
    assert f"student {student!r}" in printed
    assert "every hand answer passes the answer key" in printed


def test_every_lab_has_a_worked_solution():
    labs = sorted(p.name for p in (ROOT / "course" / "source").iterdir() if p.is_dir())
    assert [p.name for p in WORKED] == [f"{lab}_worked.ipynb" for lab in labs]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_is_committed_clean(path):
    notebook = nbformat.read(path, as_version=4)
    assert all(not cell.get("outputs") for cell in notebook.cells if cell.cell_type == "code")
    assert "widgets" not in notebook.metadata


def test_the_dashboard_notebook_exists():
    assert any(p.name == "dashboard.ipynb" for p in NOTEBOOKS)
