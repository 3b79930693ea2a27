"""Each student's own car, and what a lab notebook records of an answer.

The labs are nbgrader assignments (``course/source``): the instructor's
notebooks hold the solutions; ``nbgrader generate_assignment`` writes the
student notebooks without them (``notebooks/labs``). Nothing that knows a
right answer runs in a student's kernel: the hidden test of an exercise only
*submits* the answer (:func:`submit`), and the grader compares it, in its own
process, with the answer key of the course (``course/keys``,
:mod:`vdm.autograde`).

* :func:`student_data` draws a student's car and speed from their id, in
  realistic ranges: answers differ from student to student, and the grader
  draws the same data from the same id.
* :func:`recorded` is what a student sees when they run an answer cell: whether
  an answer is there, never whether it is right (no right/wrong or higher/lower
  signal to search with).
* :func:`submit` is what a hidden test runs in the student's kernel: it writes
  the answer into the cell's output, for the grader to read.
* :func:`verdict` is what an answer key calls, in the grader's process: right
  within a tolerance, or a hint keyed to a real slip (per wheel vs per axle in
  every form, Hz vs rad/s, mm vs m, N vs kN, km/h vs m/s, l_d for l_t), never
  the direction or the answer.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
import os

import numpy as np

from . import presets
from .parameters import Vehicle
from .ride.flat_ride import ride_frequency

__all__ = [
    "ANSWER_MIME",
    "StudentData",
    "student_id",
    "student_data",
    "recorded",
    "submit",
    "submitted_value",
    "verdict",
    "judge",
    "unit_slips",
    "finite_number",
]

ANSWER_MIME = "application/vnd.vdm.answer+json"
"""The output type :func:`submit` writes and the grader reads (``{"question": ..., "answer": ...}``)."""

DEMO_STUDENT = "demo"


def student_id() -> str:
    """The id whose data this notebook uses: ``VDM_STUDENT_ID``, else the JupyterHub user, else ``"demo"``.

    When nbgrader grades a submission, :class:`vdm.autograde.SandboxedExecute` gives the
    notebook's kernel ``VDM_STUDENT_ID``, the submitting student's id from nbgrader's records.
    """
    return os.environ.get("VDM_STUDENT_ID") or os.environ.get("JUPYTERHUB_USER") or DEMO_STUDENT


@dataclasses.dataclass(frozen=True)
class StudentData:
    """One student's version of the paper's car and ride (the rest as :func:`vdm.presets.paper`).

    Attributes
    ----------
    student : str
    mass : float
        Body (sprung) mass m_v [kg].
    dynamic_index : float
        Olley's dynamic index DI = J_v / (m_v l_d l_t) [-]; the pitch inertia follows from it.
    front_cg_distance : float
        l_d, CG to front axle [m]; the wheelbase stays the paper's 2.85 m.
    front_spring, rear_spring : float
        Suspension stiffness per wheel [N/m].
    front_damping, rear_damping : float
        Damping per wheel [N s/m].
    speed_kmh : float
        Vehicle speed [km/h].
    """

    student: str
    mass: float
    dynamic_index: float
    front_cg_distance: float
    front_spring: float
    rear_spring: float
    front_damping: float
    rear_damping: float
    speed_kmh: float

    @property
    def vehicle(self) -> Vehicle:
        """The student's car: the paper's, with this mass, inertia, CG position, springs and dampers."""
        paper = presets.paper()
        wheelbase = paper.wheelbase
        rear_cg = wheelbase - self.front_cg_distance
        front = dataclasses.replace(
            paper.front,
            cg_distance=self.front_cg_distance,
            spring_stiffness=self.front_spring,
            damping=self.front_damping,
        )
        rear = dataclasses.replace(
            paper.rear, cg_distance=rear_cg, spring_stiffness=self.rear_spring, damping=self.rear_damping
        )
        inertia = round(self.dynamic_index * self.mass * self.front_cg_distance * rear_cg, -1)
        return dataclasses.replace(paper, mass=self.mass, pitch_inertia=inertia, front=front, rear=rear)

    def pick(self, name: str, low: float, high: float, step: float) -> float:
        """An exercise's own per-student number: one of ``low, low + step, ..., high``, drawn from the id and ``name``.

        The same student and ``name`` always give the same value, and adding an exercise's number
        changes none of the others (each is drawn from its own seed, not from a shared sequence).
        A lab prints it with the exercise; its answer key draws it again from the same id.

        Parameters
        ----------
        name : str
            What the number is, e.g. ``"lab1 boot load [kg]"`` (part of the seed).
        low, high, step : float
            The grid, in the number's unit; ``high`` is included.
        """
        seed = hashlib.sha256(f"vdm-labs/{self.student}/{name}".encode()).digest()[:8]
        return _pick(np.random.default_rng(int.from_bytes(seed, "big")), low, high, step)

    @property
    def speed(self) -> float:
        """Vehicle speed [m/s]."""
        return self.speed_kmh / 3.6

    def __str__(self) -> str:
        car = self.vehicle
        return (
            f"Your data (student {self.student!r}): m_v = {self.mass:g} kg, J_v = {car.pitch_inertia:g} kg m^2, "
            f"l_d = {car.front.cg_distance:.2f} m, l_t = {car.rear.cg_distance:.2f} m, "
            f"k_sd = {self.front_spring / 1000:g} kN/m and k_st = {self.rear_spring / 1000:g} kN/m per wheel, "
            f"c_sd = {self.front_damping:g} and c_st = {self.rear_damping:g} N s/m per wheel, V = {self.speed_kmh:g} km/h; "
            "everything else as the paper's car (vdm.presets.paper())."
        )


def _pick(rng: np.random.Generator, low: float, high: float, step: float) -> float:
    """A value of the grid low, low + step, ..., high, uniformly."""
    count = int(round((high - low) / step)) + 1
    return round(low + step * int(rng.integers(count)), 10)


#: Largest ratio of the front and rear ride frequencies a student's car may have. Lab 5 scales both axles' springs
#: by one factor into a 1.0-1.6 Hz window, which a car with a ratio above 1.6 can never meet; real cars keep the
#: two within a few tens of per cent (Olley's flat ride asks for the front about 16 % below the rear).
MAX_RIDE_FREQUENCY_RATIO = 1.5


def _ride_frequency_ratio(values: dict) -> float:
    """Larger over smaller ride frequency of the two ends of the car ``values`` (:func:`vdm.ride.flat_ride.ride_frequency`)."""
    car = StudentData(student="-", **values).vehicle
    front, rear = ride_frequency(car, car.front, car.rear), ride_frequency(car, car.rear, car.front)
    return max(front, rear) / min(front, rear)


def student_data(student: str) -> StudentData:
    """The data of student ``student``: the same id always gives the same data.

    Ranges (realistic for a mid-size car, around the paper's values): m_v 1200-1800 kg,
    DI 0.80-1.20, l_d 1.00-1.40 m, springs 12-22 kN/m and dampers 200-400 N s/m per wheel,
    V 36-108 km/h. The two springs are drawn again (from a seed of their own) while the front and
    rear ride frequencies differ by more than :data:`MAX_RIDE_FREQUENCY_RATIO`: about 1 student in 20.
    """
    if not isinstance(student, str) or not student.strip():
        raise ValueError(
            f"student must be a non-empty id (your hub user name or the id your instructor gave), got {student!r}"
        )
    student = student.strip()
    seed = int.from_bytes(hashlib.sha256(f"vdm-labs/{student}".encode()).digest()[:8], "big")
    rng = np.random.default_rng(seed)
    values = dict(
        mass=_pick(rng, 1200, 1800, 10),
        dynamic_index=_pick(rng, 0.80, 1.20, 0.01),
        front_cg_distance=_pick(rng, 1.00, 1.40, 0.01),
        front_spring=_pick(rng, 12e3, 22e3, 500),
        rear_spring=_pick(rng, 12e3, 22e3, 500),
        front_damping=_pick(rng, 200, 400, 10),
        rear_damping=_pick(rng, 200, 400, 10),
        speed_kmh=_pick(rng, 36, 108, 6),
    )
    again = np.random.default_rng(
        int.from_bytes(hashlib.sha256(f"vdm-labs/{student}/springs".encode()).digest()[:8], "big")
    )
    while _ride_frequency_ratio(values) > MAX_RIDE_FREQUENCY_RATIO:
        values["front_spring"], values["rear_spring"] = _pick(again, 12e3, 22e3, 500), _pick(again, 12e3, 22e3, 500)
    return StudentData(student=student, **values)


def recorded(answer, unit: str) -> None:
    """What a student sees after an answer cell: that an answer in ``unit`` is there, not whether it is right."""
    if answer is None:
        print(f"No answer yet: set it to a number in {unit}.")
        return
    try:
        value = float(answer)
    except (TypeError, ValueError):
        print(f"The answer must be a number in {unit}, got {answer!r}.")
        return
    if not math.isfinite(value):
        print(f"The answer must be a finite number in {unit}, got {value!r}.")
        return
    shown = "(dimensionless)" if unit == "-" else unit
    print(f"Answer recorded: {value:.6g} {shown}. It is graded when you submit the notebook.")


def finite_number(answer, unit: str) -> tuple[float | None, str]:
    """``(value, "")`` when ``answer`` is a finite number (in ``unit``), else ``(None, why not)``."""
    if answer is None:
        return None, "no answer was given"
    if isinstance(answer, bool):
        return None, f"the answer must be a number in {unit}, got {answer!r}"
    try:
        value = float(answer)
    except (TypeError, ValueError, OverflowError):
        return None, f"the answer must be a number in {unit}, got {answer!r}"[:300]
    if not math.isfinite(value):
        return None, f"the answer must be a finite number in {unit}"
    return value, ""


def submitted_value(answer):
    """What :func:`submit` writes for ``answer``: a float, a list of floats (a design), or ``None``.

    Raises ``ValueError`` naming what the answer is when it is not a finite number
    (or a short sequence of them).
    """
    if answer is None:
        return None
    if isinstance(answer, (list, tuple)) and 0 < len(answer) <= 8:
        values = [submitted_value(part) for part in answer]
        if any(value is None or isinstance(value, list) for value in values):
            raise ValueError(f"every part of the answer must be a number, got {answer!r}"[:300])
        return values
    value, problem = finite_number(answer, "the unit asked")
    if value is None:
        raise ValueError(problem)
    return value


def submit(question: str, answer) -> None:
    """Hand ``answer`` to the grader: run by the hidden test of ``question`` in the student's kernel.

    The answer is written into the cell's output as :data:`ANSWER_MIME`; the grader's
    :class:`vdm.autograde.GradeAnswers` reads it there after the notebook has run and
    compares it with the course's answer key in its own process. Nothing here knows the
    right answer, so nothing a notebook changes in its kernel can make a wrong answer right.
    """
    from IPython.display import display

    try:
        record = {"question": question, "answer": submitted_value(answer)}
    except ValueError as error:
        record = {"question": question, "answer": None, "problem": str(error)}
    display({ANSWER_MIME: record, "text/plain": f"Answer handed in for {question}."}, raw=True)


def unit_slips(unit: str, per_wheel: bool = True) -> list[tuple[float, str]]:
    """``(factor, hint)`` for the slips of units every answer in ``unit`` can suffer.

    Per wheel or per axle in every form: a stiffness, mass, load or damping doubled or
    halved (x 2, x 1/2), and what that does under a square root, as in a frequency or a
    damping ratio (x sqrt 2, x 1/sqrt 2) — left out with ``per_wheel=False``, for an answer
    the count of wheels cannot change (a node's position: a common factor on both axles'
    rates leaves it where it is); then the unit's own slips: 2 pi (Hz, rad/s),
    1000 (mm/m, N/kN), 3.6 (km/h, m/s).
    """
    wheels = "each axle has two wheels: per wheel or per axle?"
    root = math.sqrt(2.0)
    slips = [(2.0, wheels), (0.5, wheels), (root, wheels), (1 / root, wheels)] if per_wheel else []
    if unit in ("mm", "m"):
        slips += [(1000.0, "millimetres or metres?"), (1e-3, "millimetres or metres?")]
    if unit.split(" ")[0].split("/")[0] == "N":  # N, N/m, N/rad, N s/m
        slips += [(1000.0, "newtons or kilonewtons?"), (1e-3, "newtons or kilonewtons?")]
    if unit in ("Hz", "rad/s"):
        hint = "hertz or radians per second? f = omega / (2 pi)"
        slips += [(2 * math.pi, hint), (1 / (2 * math.pi), hint)]
    if unit in ("km/h", "m/s"):
        hint = "kilometres per hour or metres per second?"
        slips += [(3.6, hint), (1 / 3.6, hint)]
    return slips


def verdict(
    answer, expected: float, unit: str, tolerance: float = 0.02, slips=(), per_wheel: bool = True
) -> tuple[bool, str]:
    """``(right, message)``: is ``answer`` within ``tolerance`` (relative) of ``expected``, and if not, a hint.

    Parameters
    ----------
    answer : number or None
        The student's answer, in ``unit``.
    expected : float
        The right answer for this student's data.
    unit : str
    tolerance : float
        Relative tolerance, > 0.
    slips : sequence of (float, str)
        ``(wrong value, hint)`` for the mistakes this question invites (a wrong lever arm,
        the wheel's weight forgotten); the unit slips of :func:`unit_slips` are added.
        A hint is given when the answer is within ``tolerance`` of a wrong value and
        nearer to it than to the right one (so a slip just outside the tolerance of the
        right answer is not passed as right); a wrong value within ``tolerance`` of the
        right one cannot be told apart and is left out. The message never says higher
        or lower and never contains the right value.
    per_wheel : bool
        Whether the per-wheel/per-axle slips of :func:`unit_slips` apply (default True).
    """
    value, problem = finite_number(answer, unit)
    if value is None:
        return False, problem
    candidates = list(slips) + [(factor * expected, hint) for factor, hint in unit_slips(unit, per_wheel)]
    off_right = abs(value - expected)
    for wrong, hint in candidates:
        if math.isclose(wrong, expected, rel_tol=tolerance):
            continue  # not told apart from the right answer at this tolerance
        if wrong != 0 and math.isclose(value, wrong, rel_tol=tolerance) and abs(value - wrong) < off_right:
            return False, f"not right: {hint}"
    if math.isclose(value, expected, rel_tol=tolerance, abs_tol=1e-12):
        return True, f"right (within {100 * tolerance:g} %)"
    return False, (
        f"not right (not within {100 * tolerance:g} % of the answer for your data, and none of the usual slips); "
        "check the equation you used and that you used your own data"
    )


def judge(answer, expected: float, unit: str, tolerance: float = 0.02, slips=()) -> None:
    """:func:`verdict` as a test: print the message if right, else raise ``AssertionError`` with it."""
    right, message = verdict(answer, expected, unit, tolerance, slips)
    if not right:
        raise AssertionError(message)
    print(message)
