"""Zero-phase Butterworth low-pass (forward-backward), its effective -3 dB frequency, and edge trimming.

Defaults are those of Bellaera (2021, Politecnico di Torino MSc thesis on hinged ankle-foot orthoses): order
4, 7 Hz, 20 frames trimmed at each end. Filtering forward and backward squares the magnitude response, so the
-3 dB point of the pair lies below the design cut-off (about 6.1 Hz for 7 Hz at 100 Hz); it is reported.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray


@dataclass(frozen=True)
class LowPass:
    """A zero-phase Butterworth low-pass: design ``cutoff`` [Hz] and ``order``, ``trim`` frames cut per end."""

    cutoff: float = 7.0
    order: int = 4
    trim: int = 20


@dataclass(frozen=True)
class Filtered:
    data: FloatArray
    effective_cutoff: float  # [Hz] where the forward-backward magnitude is 1/sqrt(2)
    trimmed: int  # frames removed at each end


def _design(spec: LowPass, rate: float) -> tuple[FloatArray, FloatArray]:
    from scipy.signal import butter

    nyquist = 0.5 * rate
    if not 0 < spec.cutoff < nyquist:
        raise InvalidInputError(f"filter cutoff must lie in (0, {nyquist:g}) Hz (half the rate), got {spec.cutoff}")
    if not 1 <= spec.order <= 10:
        raise InvalidInputError(f"filter order must be 1..10, got {spec.order}")
    b, a = butter(spec.order, spec.cutoff / nyquist)
    return np.asarray(b, dtype=float), np.asarray(a, dtype=float)


@lru_cache(maxsize=64)
def effective_cutoff(spec: LowPass, rate: float) -> float:
    """The -3 dB frequency [Hz] of the filter applied forward and backward (magnitude squared = 1/sqrt(2))."""
    from scipy.optimize import brentq
    from scipy.signal import freqz

    b, a = _design(spec, rate)

    def excess(frequency: float) -> float:
        _, response = freqz(b, a, worN=[frequency], fs=rate)
        return float(np.abs(response[0]) ** 2 - 2**-0.5)

    return float(brentq(excess, 1e-9 * rate, spec.cutoff, xtol=1e-12))


def lowpass(data: FloatArray, rate: float, spec: LowPass | None = None) -> Filtered:
    """Filter ``data`` along axis 0 (frames) with zero phase, then drop ``spec.trim`` frames at each end.

    Args:
        data: samples, frames first (e.g. (frames, markers, 3) [m]); no NaN (choose a gap-free window first).
        rate: sampling rate [Hz].
        spec: the filter (default order 4, 7 Hz, trim 20).

    Raises:
        InvalidInputError: NaN in the data, a cutoff outside (0, rate/2), or too few frames for the pad and trim.
    """
    from scipy.signal import filtfilt

    spec = spec or LowPass()
    b, a = _design(spec, rate)
    if not np.isfinite(data).all():
        raise InvalidInputError("the filter needs gap-free data: NaN in the frames to filter")
    pad = 3 * max(len(a), len(b))
    if spec.trim < 0 or data.shape[0] <= max(pad, 2 * spec.trim):
        raise InvalidInputError(
            f"{data.shape[0]} frames are too few to filter (pad {pad}) and trim {spec.trim} frames at each end"
        )
    smooth = filtfilt(b, a, data, axis=0)
    kept = smooth[spec.trim : smooth.shape[0] - spec.trim]
    return Filtered(np.ascontiguousarray(kept), effective_cutoff(spec, rate), spec.trim)
