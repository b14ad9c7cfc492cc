"""badinput: the validation helpers refuse bad values with messages that name them."""

import math

import pytest

from gearfault.core.errors import InputError
from gearfault.core.validation import (
    require_bool,
    require_choice,
    require_in_open_interval,
    require_int,
    require_positive,
    require_real,
)

pytestmark = pytest.mark.badinput


@pytest.mark.parametrize("value", [0, -3, 2.5, "7", True, None])
def test_require_int_refuses(value):
    with pytest.raises(InputError, match=r"n_teeth_sun = .*must be an integer"):
        require_int(value, "n_teeth_sun", minimum=3)


def test_require_int_accepts_integral_float():
    assert require_int(7.0, "z", minimum=3) == 7


@pytest.mark.parametrize("value", ["1.0", math.nan, math.inf, None, False])
def test_require_real_refuses(value):
    with pytest.raises(InputError, match="mass"):
        require_real(value, "mass")


@pytest.mark.parametrize("value", [0.0, -1e-9])
def test_require_positive(value):
    with pytest.raises(InputError, match=r"k = .*must be > 0"):
        require_positive(value, "k")


def test_open_interval_names_range_and_unit():
    with pytest.raises(InputError, match=r"alpha = 45 deg: must lie in the open interval \(0, 45\) deg"):
        require_in_open_interval(45.0, "alpha", 0.0, 45.0, unit="deg")


def test_choice_lists_options():
    with pytest.raises(InputError, match="'ring', 'sun'"):
        require_choice("planet", ("ring", "sun"), "fixed_member")


def test_bool_refuses_int():
    with pytest.raises(InputError, match="true or false"):
        require_bool(1, "flag")
