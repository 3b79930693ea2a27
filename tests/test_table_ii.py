"""Published numbers: the paper's Table II from ``vdm.presets.paper()``.

Source: "Development of a vehicle dynamic model to evaluation of the vertical
behavior on the road", Table II (natural frequencies +/- 0.01 Hz, modal damping
+/- 0.01 %, static displacements +/- 1 mm).
"""

import numpy as np
import pytest

import vdm

TABLE_II_FREQUENCY_HZ = [0.91, 1.14, 9.14, 9.14]
TABLE_II_DAMPING_PERCENT = [4.33, 5.40, 4.45, 4.50]
TABLE_II_STATIC_MM = {"front_spring": 289, "rear_spring": 201, "front_tire": 32, "rear_tire": 23}


@pytest.fixture(scope="module")
def modes():
    return vdm.modal_analysis(vdm.presets.paper())


def test_natural_frequencies_match_table_ii(modes):
    np.testing.assert_allclose(modes.natural_frequency_hz, TABLE_II_FREQUENCY_HZ, atol=0.01)


def test_modal_damping_matches_table_ii(modes):
    np.testing.assert_allclose(100 * modes.damping_ratio, TABLE_II_DAMPING_PERCENT, atol=0.01)


def test_static_deflections_match_table_ii():
    statics = vdm.static_deflection(vdm.presets.paper())
    for name, millimetres in TABLE_II_STATIC_MM.items():
        assert 1000 * getattr(statics, name) == pytest.approx(millimetres, abs=1), name


def test_table_i_as_printed_does_not_reproduce_table_ii():
    """The literal reading of Table I misses the wheel-hop frequencies (why paper() differs)."""
    modes = vdm.modal_analysis(vdm.presets.paper_as_printed())
    assert modes.natural_frequency_hz[2] == pytest.approx(10.2, abs=0.05)
    assert abs(modes.natural_frequency_hz[2] - 9.14) > 1.0


def test_mode_labels_and_order(modes):
    assert modes.labels == ("bounce", "pitch", "front wheel hop", "rear wheel hop")
    assert np.all(np.diff(modes.natural_frequency_hz) >= 0)


def test_frequency_response_peaks_sit_on_natural_frequencies(modes):
    """The paper's conclusion: the FRC peaks correspond to the natural frequencies."""
    frf = vdm.frequency_response(vdm.presets.paper(), np.linspace(0.05, 20, 8000))
    body_peaks = frf.peaks("body")
    wheel_peaks = frf.peaks("front_wheel")
    assert np.min(np.abs(body_peaks[:, None] - modes.natural_frequency_hz[:2])) < 0.05
    assert np.min(np.abs(wheel_peaks - modes.natural_frequency_hz[2])) < 0.1
    pitch_peaks = frf.peaks("pitch")
    assert np.min(np.abs(pitch_peaks - modes.natural_frequency_hz[1])) < 0.05
