"""analytic + badinput: the speed reference (pulses, nominal speed, sampled angle) and its shaft ratios."""

from fractions import Fraction

import numpy as np
import pytest

from gearfault.core.errors import InputError
from gearfault.gears.examples import thesis_rig_gearset
from gearfault.gears.kinematics import kinematics, speed_ratio
from gearfault.signals.speed import SpeedReference


def test_pulses_give_the_pulse_times_back_at_whole_revolutions():
    p = 0.01 + np.cumsum(np.full(40, 0.1) * (1 + 0.01 * np.sin(np.arange(40))))
    ref = SpeedReference.from_pulses(p, pulses_per_rev=2, shaft="sun")
    t_of_rev, revs = ref.revolutions(duration_s=p[-1] + 0.05)
    np.testing.assert_allclose(t_of_rev(np.arange(40) / 2), p, rtol=0, atol=1e-12)
    assert revs == pytest.approx(39 / 2)
    assert ref.mean_speed_hz() == pytest.approx(39 / 2 / (p[-1] - p[0]))


def test_a_sun_tacho_carried_to_the_carrier_counts_96_23_pulses_per_revolution():
    g = thesis_rig_gearset()
    ratio = speed_ratio(g, "sun", "carrier")
    assert ratio == Fraction(96, 23)
    k = kinematics(g, carrier_speed_hz=6.0)
    assert float(ratio) == pytest.approx(k.sun_speed_hz / k.carrier_speed_hz, rel=1e-12)
    sun = SpeedReference.from_pulses(np.arange(30) / 25.0, pulses_per_rev=1, shaft="sun")
    carrier = sun.on_shaft("carrier", ratio=ratio)
    assert carrier.shaft == "carrier" and carrier.pulses_per_rev == 1.0 * 96 / 23
    assert carrier.mean_speed_hz() == pytest.approx(25.0 * 23 / 96)
    nominal = SpeedReference.from_nominal_speed(25.0, shaft="sun").on_shaft("carrier", ratio=ratio)
    assert nominal.nominal_speed_hz == pytest.approx(25.0 * 23 / 96)


def test_nominal_and_linear_angle_references_agree():
    nominal = SpeedReference.from_nominal_speed(6.0)
    t = np.linspace(0, 2, 201)
    angle = SpeedReference.from_angle(t, 6.0 * t)
    r = np.linspace(0, 11.5, 37)
    (tn, revs_n), (ta, revs_a) = nominal.revolutions(duration_s=2.0), angle.revolutions(duration_s=2.0)
    np.testing.assert_allclose(ta(r), tn(r), rtol=0, atol=1e-12)
    assert revs_a == pytest.approx(revs_n) == pytest.approx(12.0)
    assert angle.mean_speed_hz() == pytest.approx(6.0)
    assert angle.on_shaft("sun", ratio=0.5).mean_speed_hz() == pytest.approx(12.0)


@pytest.mark.badinput
@pytest.mark.parametrize(
    "build, match",
    [
        (lambda: SpeedReference("tacho", "sun"), "kind"),
        (lambda: SpeedReference("pulses", "sun"), "pulse_times_s"),
        (lambda: SpeedReference.from_angle([0, 1, 2], [0, 2, 1]), "strictly increasing"),
        (lambda: SpeedReference.from_nominal_speed(6.0).on_shaft("sun", ratio=-1), "positive"),
        (lambda: SpeedReference.from_nominal_speed(-6.0).revolutions(duration_s=1.0), "nominal_speed_hz"),
    ],
)
def test_bad_speed_references_are_refused_by_name(build, match):
    with pytest.raises(InputError, match=match):
        build()
