"""Zero-phase Butterworth: passband, stopband, no lag, the trim, the reported -3 dB point; gap windows."""

import numpy as np
import pytest

from swivel.errors import InvalidInputError
from swivel.motion import LowPass, effective_cutoff, lowpass
from swivel.motion.gaps import longest_run, select_frames

RATE = 100.0


def _sine(frequency, frames=2000):
    t = np.arange(frames) / RATE
    return t, np.sin(2 * np.pi * frequency * t)


def _amplitude_ratio(frequency):
    _, signal = _sine(frequency)
    out = lowpass(signal, RATE).data
    middle = slice(300, -300)  # away from the edges
    return np.abs(out[middle]).max() / np.abs(signal[20:-20][middle]).max()


def test_passband_stopband_and_no_lag():
    assert _amplitude_ratio(1.0) > 0.99
    assert 20 * np.log10(_amplitude_ratio(20.0)) < -40
    _, signal = _sine(1.0)
    out = lowpass(signal, RATE).data
    kept = signal[20:-20]
    lag = np.argmax(np.correlate(out[200:-200], kept[200:-200], "full")) - (kept[200:-200].size - 1)
    assert lag == 0


def test_trim_removes_exactly_the_configured_frames():
    _, signal = _sine(1.0, 500)
    assert lowpass(signal, RATE).data.shape[0] == 500 - 40
    assert lowpass(signal, RATE, LowPass(trim=7)).data.shape[0] == 500 - 14
    assert lowpass(signal, RATE).trimmed == 20


def test_effective_cutoff_is_where_the_two_passes_halve_the_power():
    f3 = effective_cutoff(LowPass(), RATE)
    assert 5.5 < f3 < 7.0  # below the 7 Hz design: filtfilt squares the response
    assert _amplitude_ratio(f3) == pytest.approx(2**-0.5, abs=2e-3)  # measured on a sinusoid, independently
    assert lowpass(_sine(1.0)[1], RATE).effective_cutoff == f3


@pytest.mark.parametrize(
    ("spec", "message"),
    [(LowPass(cutoff=60.0), "cutoff must lie"), (LowPass(order=0), "order must be"), (LowPass(trim=400), "too few")],
)
def test_bad_filters_are_refused(spec, message):
    with pytest.raises(InvalidInputError, match=message):
        lowpass(_sine(1.0, 500)[1], RATE, spec)


def test_nan_is_refused_by_the_filter():
    signal = _sine(1.0, 500)[1]
    signal[100] = np.nan
    with pytest.raises(InvalidInputError, match="gap-free"):
        lowpass(signal, RATE)


def test_gap_windows():
    mask = np.array([1, 1, 0, 1, 1, 1, 0, 1], dtype=bool)
    assert longest_run(mask) == slice(3, 6)
    assert longest_run(np.zeros(4, dtype=bool)) == slice(0, 0)
    longest = select_frames(mask, "longest", 3)
    assert longest.frames.tolist() == [3, 4, 5] and longest.contiguous
    masked = select_frames(mask, "mask", 3)
    assert masked.frames.tolist() == [0, 1, 3, 4, 5, 7] and not masked.contiguous
    with pytest.raises(InvalidInputError, match="only 3 frame"):
        select_frames(mask, "longest", 4)
