"""Sample grids: a uniform rate plus every waypoint instant."""

import numpy as np
import pytest

from swivel import InvalidInputError
from swivel.trajectories.samples import sample_times


def test_grid_includes_waypoint_instants_and_the_end():
    times = sample_times(1.0, np.array([0.0, 0.333, 0.6, 1.0]), 10.0)
    assert times[0] == 0.0 and times[-1] == 1.0
    for mark in (0.333, 0.6):
        assert mark in times
    assert np.all(np.diff(times) > 0)
    np.testing.assert_allclose(times[(times != 0.333)], np.arange(11) / 10.0)


@pytest.mark.parametrize("rate", [0.0, -5.0, float("nan"), 1e6])
def test_bad_rates_are_rejected(rate):
    with pytest.raises(InvalidInputError, match="sample_rate"):
        sample_times(1.0, np.array([0.0, 1.0]), rate)
