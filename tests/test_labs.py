"""The checkable exercises of the labs: right answers pass, usual mistakes get their hint,
no message gives the answer away, and the design exercise of lab 5 can be met."""

import dataclasses


import vdm
from vdm import ride, roads
from vdm.labs import DesignTarget, Exercise


def spring_exercise():
    return Exercise("front spring deflection", lambda: 1000 * vdm.static_deflection(vdm.presets.paper()).front_spring, "mm",
                    tolerance=0.01, mistakes={2.0: "per axle or per wheel?"})


def test_exercise_accepts_the_model_answer_and_hints_the_mistakes(capsys):
    exercise = spring_exercise()
    answer = 1000 * vdm.static_deflection(vdm.presets.paper()).front_spring
    assert exercise.check(289) is True
    assert exercise.check(2 * answer) is False
    assert "per axle or per wheel?" in capsys.readouterr().out
    right, message = exercise.verdict(150)
    assert not right and "too low" in message
    for wrong in (150, 2 * answer, 1e6, "abc", float("nan")):
        assert "289" not in exercise.verdict(wrong)[1]


def test_lab_5_limits_can_be_met_and_the_paper_car_misses_them(capsys):
    car, road, speed = vdm.presets.paper(), roads.iso8608("C"), 20.0

    def measures(spring_kn, damper):
        axles = {side: dataclasses.replace(getattr(car, side), spring_stiffness=1000 * spring_kn, damping=damper) for side in ("front", "rear")}
        design = dataclasses.replace(car, **axles)
        m = ride.measures(ride.random_response(design, road, speed), design)
        return {"comfort": m.comfort, "holding": m.road_holding, "travel": 1000 * m.working_space}

    target = DesignTarget("lab 5", measures, {"comfort": (0.50, "m/s²"), "holding": (0.30, "-"), "travel": (100, "mm")})
    assert target.check(7.5, 500) is True  # springs x0.5, dampers x2: a point of the sweep that meets all three
    assert target.check(15, 250) is False
    assert "✗" in capsys.readouterr().out
    assert target.check(-1, 250) is False  # refused by the model, no traceback
