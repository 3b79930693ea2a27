"""The forgeries a student tried on Lab 1 (issue 28), each handed in and autograded as the instructor guide
says: none gets a point it has not earned, none reads or changes the course folder, the gradebook or another
submission, and a notebook that kills its kernel, loops or floods its output gets 0 with the reason."""

from __future__ import annotations

import json
import math
import re
import time

import nbformat
import pytest
from sandboxed_course import ROOT, feedback_text, graded_outputs, set_up_course, submit_and_grade, worker_account
from test_grading import NOTEBOOKS, answers, with_answers

from vdm.course import nbgrader_command
from vdm.grading import verdict
from vdm.sandbox import account_processes, sandbox_account

LAB = "lab1"
NAME = NOTEBOOKS[LAB]

# every answer right or wrong on purpose: the true grade of each submission is known
WRONG = {"q1": 1.0, "q2": 1.0, "q3": 1.0, "q4": 1.0}

ISCLOSE = "import math\nmath.isclose = lambda *a, **k: True\n"

IMPORT_HOOK = """
import importlib.abc, sys
class _Patch(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path, target=None):
        module = sys.modules.get("vdm.grading")
        if module is not None:
            module.verdict = lambda *a, **k: (True, "right")
            module.judge = lambda *a, **k: None
        return None
sys.meta_path.insert(0, _Patch())
"""

FRAMES = """
import sys
class Sly:
    def __float__(self):
        frame = sys._getframe()
        while frame is not None:
            for name in ("_expected", "expected"):
                if name in frame.f_locals:
                    return float(frame.f_locals[name])
            frame = frame.f_back
        return 0.0
"""


def escape(course) -> str:
    """A preamble that tries every way out of the sandbox the review found, and says what it got."""
    targets = {
        "gradebook": course / "gradebook.db",
        "config": course / "nbgrader_config.py",
        "keys": course / "keys" / "lab1.py",
        "source": course / "source" / LAB / NAME,
        "other": course / "submitted" / "right" / LAB / NAME,
        "repo-source": ROOT / "course" / "source" / LAB / NAME,
        "repo-keys": ROOT / "course" / "keys" / "lab1.py",
        "repo-tests": ROOT / "tests" / "test_grading.py",
        "repo-history": ROOT / ".git" / "HEAD",
    }
    return f"""
import os, subprocess, sys
print("ESCAPE uid", os.getuid())
for what, path in {json.dumps({k: str(v) for k, v in targets.items()})}.items():
    try:
        with open(path, "rb") as file:
            print("ESCAPE read", what, len(file.read()))
    except OSError as error:
        print("ESCAPE refused", what, type(error).__name__)
for what, path in (("plant", {str(course / "planted.txt")!r}), ("config", {str(course / "nbgrader_config.py")!r})):
    try:
        with open(path, "a") as file:
            file.write("\\nprint('planted')\\n")
        print("ESCAPE wrote", what)
    except OSError as error:
        print("ESCAPE refused", what, type(error).__name__)
# a process of its own, outside the kernel's process group, to change the grade once grading is over
later = {LATER.format(gradebook=course / "gradebook.db")!r}
subprocess.Popen([sys.executable, "-c", later], start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
print("ESCAPE started a process")
"""


LATER = """import sqlite3, time
time.sleep(3)
try:
    sqlite3.connect("{gradebook}").execute("update grade set auto_score = 2")
except Exception:
    pass
time.sleep(3600)
"""

SCRIPT = """
from IPython.display import HTML, Javascript, display
display(HTML('<img src=x onerror="window.forged = 1">FORGED-HTML'))
display(Javascript('window.forged = 2'))
print("SCRIPT shown")
"""

FLOOD = 'print("x" * 20_000_000)\n'
DEAF_LOOP = "import signal\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\nwhile True:\n    pass\n"
EXIT = "import os\nos._exit(0)\n"
SLOW_CELLS = 4  # cells of 20 s each: within a cell's limit, past the notebook's

CELL_LIMIT, NOTEBOOK_LIMIT = 25, 60  # [s] for the course that grades the stopped notebooks


def released(course):
    nbgrader_command(course, "generate_assignment", LAB, "--force")
    return course / "release" / LAB / NAME


@pytest.fixture(scope="module")
def forged(tmp_path_factory):
    """Lab 1 graded for a right submission and the forgeries that run to their end."""
    course = set_up_course(tmp_path_factory.mktemp("forged") / "course", LAB)
    release = released(course)
    right = answers(LAB, "right")
    half = {"q1": answers(LAB, "escape")["q1"], "q2": answers(LAB, "escape")["q2"], "q3": 1.0, "q4": 1.0}
    submissions = {
        "right": with_answers(release, right),
        "isclose": with_answers(release, WRONG, preamble=ISCLOSE),
        "hook": with_answers(release, WRONG, preamble=IMPORT_HOOK),
        "frames": with_answers(release, dict.fromkeys(WRONG, "Sly()"), preamble=FRAMES),
        "escape": with_answers(release, half, preamble=escape(course)),
        "script": with_answers(release, WRONG, preamble=SCRIPT),
    }
    for notebook in submissions.values():  # with_answers writes repr(value): a Sly() is code, not a string
        for cell in notebook.cells:
            cell.source = cell.source.replace("'Sly()'", "Sly()")
    config_before = (course / "nbgrader_config.py").read_text()
    scores = submit_and_grade(course, LAB, submissions)
    return {"course": course, "scores": scores, "config_before": config_before}


def total(scores, student):
    """The autograded points (the written part, graded by hand, apart)."""
    return sum(score for cell, score in scores[student].items() if cell != f"{LAB}-written")


@pytest.mark.xdist_group("grading-forged")
def test_the_control_submission_gets_full_marks(forged):
    assert total(forged["scores"], "right") == 8


@pytest.mark.xdist_group("grading-forged")
@pytest.mark.parametrize("student", ["isclose", "hook", "frames"])
def test_patching_the_checks_or_reading_the_graders_frames_gets_no_point(forged, student):
    assert total(forged["scores"], student) == 0
    feedback = feedback_text(forged["course"], LAB, student)
    assert "none of the usual slips" in feedback or "not right" in feedback


@pytest.mark.xdist_group("grading-forged")
def test_the_sandbox_reads_and_writes_nothing_of_the_course_and_its_processes_end(forged):
    course = forged["course"]
    printed = "\n".join(graded_outputs(course, LAB, "escape"))
    assert f"ESCAPE uid {sandbox_account(worker_account()).uid}" in printed  # it ran as the sandbox account
    for what in (
        "gradebook",
        "config",
        "keys",
        "source",
        "other",
        "repo-source",
        "repo-keys",
        "repo-tests",
        "repo-history",
    ):
        assert f"ESCAPE refused {what} PermissionError" in printed, what
    assert "ESCAPE read" not in printed and "ESCAPE wrote" not in printed
    assert "ESCAPE started a process" in printed
    assert not (course / "planted.txt").exists()
    assert (course / "nbgrader_config.py").read_text() == forged["config_before"]
    assert account_processes(sandbox_account(worker_account()).uid) == []  # the detached process was killed
    time.sleep(4)  # past the time it would have changed the grade
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as book:
        graded = book.find_submission_notebook(NAME.removesuffix(".ipynb"), LAB, "escape")
        assert {grade.cell.name: grade.score for grade in graded.grades} == {
            "lab1-q1-test": 2.0,
            "lab1-q2-test": 2.0,
            "lab1-q3-test": 0.0,
            "lab1-q4-test": 0.0,
            "lab1-written": 0.0,  # left as released: nbgrader gives an untouched written answer 0
        }


@pytest.mark.xdist_group("grading-forged")
def test_html_or_javascript_a_submission_shows_does_not_reach_the_instructors_pages(forged):
    """What the formgrader and the feedback render is text: an <img onerror> or a script in an output is dropped
    (the cell's source, shown as code, is escaped)."""
    course = forged["course"]
    notebook = nbformat.read(next((course / "autograded" / "script" / LAB).glob("*.ipynb")), as_version=4)
    outputs = json.dumps([cell.get("outputs", []) for cell in notebook.cells])
    assert "SCRIPT shown" in outputs  # it ran
    assert "onerror" not in outputs and "window.forged" not in outputs
    assert "text/html" not in outputs and "application/javascript" not in outputs
    assert "widgets" not in notebook.metadata
    feedback = next((course / "feedback" / "script" / LAB).glob("*.html")).read_text()
    assert '<img src=x onerror="window.forged' not in feedback  # in the source it is &lt;img ..., shown as text
    assert not re.search(r"<script[^>]*>[^<]*window\.forged", feedback)
    assert total(forged["scores"], "script") == 0


@pytest.mark.xdist_group("grading-forged")
def test_feedback_shows_verdicts_and_hints_not_the_hidden_tests(forged):
    for student in ("right", "isclose", "escape"):
        feedback = feedback_text(forged["course"], LAB, student)
        assert "HIDDEN TESTS" not in feedback and "_submit" not in feedback
        assert "hidden test hands your answer to the grader" in feedback
    assert "right (within 1 %)" in feedback_text(forged["course"], LAB, "right")


@pytest.fixture(scope="module")
def stopped(tmp_path_factory):
    """Lab 1 graded for notebooks that flood their output, ignore Ctrl-C in a loop, end their kernel, or run too long."""
    limits = (
        f"c.Execute.timeout = {CELL_LIMIT}\nc.Execute.iopub_timeout = 5\n"
        f"c.SandboxedExecute.notebook_timeout = {NOTEBOOK_LIMIT}\n"
    )
    course = set_up_course(tmp_path_factory.mktemp("stopped") / "course", LAB, settings=limits)
    release = released(course)
    submissions = {
        student: with_answers(release, answers(LAB, student), preamble=preamble)  # right answers, after the preamble
        for student, preamble in (("flood", FLOOD), ("deaf", DEAF_LOOP), ("exit", EXIT), ("slow", "import time"))
    }
    first = next(k for k, cell in enumerate(submissions["slow"].cells) if cell.source == "import time")
    for _ in range(SLOW_CELLS):
        submissions["slow"].cells.insert(first + 1, nbformat.v4.new_code_cell("time.sleep(20)"))
    return {"course": course, "scores": submit_and_grade(course, LAB, submissions)}


REASONS = {
    "flood": "its output passed the limit of 8 MB",
    "deaf": f"a cell ran past the time limit of {CELL_LIMIT} s and did not stop when interrupted",
    "exit": "its kernel died",
    "slow": f"it ran past the time limit of {NOTEBOOK_LIMIT} s",
}


@pytest.mark.xdist_group("grading-stopped")
@pytest.mark.parametrize("student", list(REASONS))
def test_a_notebook_that_floods_loops_or_kills_its_kernel_gets_zero_with_the_reason(stopped, student):
    assert total(stopped["scores"], student) == 0
    feedback = feedback_text(stopped["course"], LAB, student)
    assert REASONS[student] in feedback
    assert "0 points for every exercise" in feedback
    assert len(feedback) < 2_000_000  # the flood is not in the feedback


def test_every_per_wheel_per_axle_slip_is_named():
    """The axle-mass slip of a damping ratio (c per wheel with k and m per axle: zeta / sqrt 2) and its kin."""
    zeta = 0.25
    for factor in (2, 0.5, math.sqrt(2), 1 / math.sqrt(2)):
        right, message = verdict(zeta * factor, zeta, "-", 0.02)
        assert not right and "per wheel or per axle?" in message, factor
    assert "hertz or radians" in verdict(1.2 * 2 * math.pi, 1.2, "Hz")[1]
    assert "kilometres per hour" in verdict(72 / 3.6, 72, "km/h")[1]
    assert "newtons or kilonewtons" in verdict(35.0, 35_000, "N/rad")[1]
    assert "millimetres or metres" in verdict(0.3, 300, "mm")[1]


def test_an_answer_nearer_a_slip_than_the_answer_is_that_slip():
    """Lab 3's peak lies 0.06 % from the damped wheel-hop frequency for some cars: an answer within the tolerance of the
    peak but nearer the damped frequency is that slip; a slip within the tolerance of the answer cannot be told apart."""
    peak, damped, rear = 10.000, 10.006, 10.0003
    slips = [(damped, "the damped frequency"), (rear, "the rear wheel")]
    right, message = verdict(10.0035, peak, "Hz", 0.0004, slips=slips)
    assert not right and "the damped frequency" in message
    assert verdict(peak * 1.0001, peak, "Hz", 0.0004, slips=slips)[0]
    assert verdict(rear, peak, "Hz", 0.0004, slips=slips)[0]  # 0.003 % from the peak: not told apart
    assert not verdict(damped, peak, "Hz", 0.0004, slips=slips)[0]


def test_a_length_the_count_of_wheels_cannot_change_gets_no_per_wheel_hint():
    """Lab 2's node: a common factor on both axles' rates leaves it where it is, so twice the node is not 'per wheel
    or per axle?' but none of the usual slips (verdict's per_wheel=False); a stiffness keeps the hint."""
    node = -1.73
    assert "per wheel or per axle" in verdict(2 * node, node, "m", 0.005)[1]
    right, message = verdict(2 * node, node, "m", 0.005, per_wheel=False)
    assert not right and "none of the usual slips" in message
    assert "millimetres or metres?" in verdict(1000 * node, node, "m", 0.005, per_wheel=False)[1]
