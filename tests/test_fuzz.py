"""property: fuzzed input either works or raises one of gearfault's own errors, never anything else.

Three entry points that take data from outside: the recording readers (every format of
:data:`gearfault.io.readers.FORMATS`: random bytes, truncated and corrupted valid files, random
shapes, dtypes, NaN/Inf and extreme values; and, each with its exact answer, what the readers verify:
every WAV PCM width scaled exactly, CSV/TSV as spreadsheets and loggers write it (byte-order marks,
quoted headers, semicolons, rounded or slipped times), a row or column picked from a matrix, a file cut
anywhere refused, and per-channel rates), the angle-domain averages (synchronous average, order
tracking, planet separation: random record lengths and tacho pulse trains with NaN, duplicates,
decreasing, huge and tiny times, too few revolutions), and FS-TAR estimation (``fit_fstar`` and
the BIC order grid: random orders and basis sizes on short, constant, NaN and random signals).

The property is the contract of ``gearfault <stage>``: a :class:`GearfaultError` is a one-line
message for the user, any other exception is a bug (exit 3). Example counts keep the file under a
minute on two cores.
"""

from __future__ import annotations

import itertools
import warnings
from pathlib import Path

import h5py
import numpy as np
import pytest
import scipy.io
import scipy.io.wavfile
from hypothesis import HealthCheck, assume, example, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from gearfault.core.errors import GearfaultError
from gearfault.io.readers import FORMATS, iter_chunks, read_recording, write_recording
from gearfault.signals import order_track, planet_separation, pulse_times_from_tacho, synchronous_average
from gearfault.signals.recording import Recording
from gearfault.signals.speed import SpeedReference
from gearfault.tsmodels import Basis, fit_fstar, select_fstar_order

pytestmark = pytest.mark.property

FS = 2048.0
_counter = itertools.count()
#: (extension, write_recording options, signal channel, tacho channel) of every format the readers support
VALID = [
    (".csv", {}, "accel", "tacho"),
    (".tsv", {}, "accel", "tacho"),
    (".txt", {}, "accel", "tacho"),
    (".npy", {}, "0", "1"),
    (".npz", {}, "accel", "tacho"),
    (".mat", {"mat_version": "5"}, "accel", "tacho"),
    (".mat", {"mat_version": "7.3"}, "accel", "tacho"),
    (".wav", {}, "0", "1"),
    (".h5", {}, "accel", "tacho"),
    (".hdf5", {}, "accel", "tacho"),
    (".nc", {}, "accel", "tacho"),
    (".tdms", {}, "data/accel", "data/tacho"),
]
IDS = [f"{ext[1:]}{'-v' + kw['mat_version'] if kw else ''}" for ext, kw, _c, _t in VALID]
FUZZ = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def test_every_supported_format_is_fuzzed():
    assert {ext for ext, *_ in VALID} == set(FORMATS)


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("fuzz")


class _Valid(dict):
    def __repr__(self) -> str:  # hypothesis prints the arguments of a failing example
        return f"<valid files of {', '.join(self)}>"


@pytest.fixture(scope="module")
def valid_bytes(folder) -> dict[str, bytes]:
    """The bytes of one small valid recording per format (signal and tacho)."""
    rng = np.random.default_rng(0)
    n = 512
    rec = Recording(rng.standard_normal(n), FS, "accel", tacho=(np.arange(n) % 64 < 4).astype(float))
    out = _Valid()
    for (ext, kw, _c, _t), key in zip(VALID, IDS, strict=True):
        out[key] = write_recording(rec, folder / f"valid-{key}{ext}", **kw).read_bytes()
    return out


def _fresh(folder: Path, ext: str) -> Path:
    return folder / f"case{next(_counter)}{ext}"


def _read(path: Path, channel: str, tacho: str | None = None, fs_hz: float | None = None) -> None:
    """Read the channel whole and in chunks; only gearfault's errors may escape."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # clipping and numpy's overflow warnings are allowed
        try:
            read_recording(path, channel=channel, tacho_channel=tacho, fs_hz=fs_hz, chunk_samples=100)
        except GearfaultError:
            pass
        try:
            for _chunk in iter_chunks(path, channel=channel, chunk_samples=100):
                pass
        except GearfaultError:
            pass


@pytest.mark.parametrize(("ext", "kw", "channel", "tacho"), VALID, ids=IDS)
@FUZZ
@given(data=st.binary(min_size=0, max_size=600))
def test_random_bytes(folder, ext, kw, channel, tacho, data):
    path = _fresh(folder, ext)
    path.write_bytes(data)
    _read(path, channel, tacho, fs_hz=FS)


@pytest.mark.parametrize(
    ("key", "ext", "channel", "tacho"), [(k, v[0], v[2], v[3]) for k, v in zip(IDS, VALID, strict=True)], ids=IDS
)
@FUZZ
@given(cut=st.floats(0.0, 1.0, exclude_max=True), flips=st.lists(st.tuples(st.floats(0, 1), st.integers(0, 255))))
def test_truncated_or_corrupted_valid_file(folder, valid_bytes, key, ext, channel, tacho, cut, flips):
    raw = bytearray(valid_bytes[key])
    for where, byte in flips[:8]:
        raw[min(int(where * len(raw)), len(raw) - 1)] = byte
    path = _fresh(folder, ext)
    path.write_bytes(bytes(raw[: max(int(cut * len(raw)), 0)] if cut > 0 else raw))
    _read(path, channel, tacho, fs_hz=None if ext not in (".npy",) else FS)


_ELEMENTS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, width=64),
    st.sampled_from([0.0, 1e-308, -1e308, 1e308, 3.5e38, np.nan, np.inf]),
)
_SHAPES = hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=6)
_DTYPES = st.sampled_from(["<f8", "<f4", "<i2", "<i8", "|u1", "|b1", "<c16", "<U3"])


@st.composite
def _arrays(draw):
    dtype = np.dtype(draw(_DTYPES))
    shape = draw(_SHAPES)
    if dtype.kind == "f" and dtype.itemsize == 8:
        elements = _ELEMENTS
    elif dtype.kind == "f":
        # values a float32 holds exactly (hypothesis refuses to round 16777217.0 or a subnormal silently)
        elements = st.one_of(
            st.floats(width=32, allow_nan=True, allow_infinity=True, allow_subnormal=False),
            st.sampled_from([0.0, float(np.float32(-3.0e38)), float(np.float32(3.0e38)), float("nan"), float("inf")]),
        )
    elif dtype.kind == "c":
        elements = st.complex_numbers(allow_nan=True, allow_infinity=True)
    elif dtype.kind == "U":
        elements = st.text("ab1.", max_size=3)
    else:
        elements = None
    return draw(hnp.arrays(dtype, shape, elements=elements))


_FS_VALUES = st.one_of(
    st.none(),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -1.0, 1e-300, 1e300]),
    st.just("abc"),
    st.just([1.0, 2.0]),
)


def _write_any(path: Path, fmt: str, arr: np.ndarray, fs) -> bool:
    """Write ``arr`` as channel 'accel' (or '0') in ``fmt`` with the file's own writer; False if it refuses."""
    try:
        if fmt == "npy":
            np.save(path, arr)
        elif fmt == "npz":
            extra = {} if fs is None else {"fs_hz": np.asarray(fs)}
            with open(path, "wb") as fh:
                np.savez(fh, accel=arr, **extra)
        elif fmt == "mat":
            scipy.io.savemat(path, {"accel": arr, **({} if fs is None else {"fs_hz": np.asarray(fs)})})
        elif fmt == "hdf5":
            with h5py.File(path, "w") as f:
                f["accel"] = arr.astype("S3") if arr.dtype.kind == "U" else arr
                if fs is not None:
                    f.attrs["fs_hz"] = np.asarray(fs) if not isinstance(fs, str) else fs
        elif fmt == "netcdf":
            import netCDF4

            with netCDF4.Dataset(path, "w") as ds:
                dims = []
                for i, n in enumerate(arr.shape):
                    ds.createDimension(f"d{i}", n)
                    dims.append(f"d{i}")
                kind = str if arr.dtype.kind == "U" else arr.dtype
                v = ds.createVariable("accel", kind, dims)
                if arr.size:
                    v[...] = arr.astype(object) if arr.dtype.kind == "U" else arr
                if fs is not None:
                    ds.setncattr("fs_hz", fs)
        elif fmt == "wav":
            scipy.io.wavfile.write(path, 1000, arr)
        elif fmt == "tdms":
            from nptdms import ChannelObject, TdmsWriter

            props = {} if fs is None or isinstance(fs, str | list) else {"wf_increment": fs}
            with TdmsWriter(str(path)) as w:
                w.write_segment([ChannelObject("data", "accel", arr.ravel(), properties=props)])
        else:  # csv / tsv
            delim = "\t" if fmt == "tsv" else ","
            flat = np.ravel(arr)
            lines = ["time" + delim + "accel"] + [f"{i / 1000.0!r}{delim}{v}" for i, v in enumerate(flat.tolist())]
            path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    except Exception:
        return False
    return True


_CONTAINERS = ["csv", "tsv", "npy", "npz", "mat", "wav", "hdf5", "netcdf", "tdms"]
_EXT = {"csv": ".csv", "tsv": ".tsv", "npy": ".npy", "npz": ".npz", "mat": ".mat", "wav": ".wav"}
_EXT |= {"hdf5": ".h5", "netcdf": ".nc", "tdms": ".tdms"}


@pytest.mark.parametrize("fmt", _CONTAINERS)
@FUZZ
@given(arr=_arrays(), fs=_FS_VALUES, manifest_fs=st.one_of(st.none(), st.floats(), st.just(FS)))
def test_random_shapes_dtypes_and_values(folder, fmt, arr, fs, manifest_fs):
    assert set(_CONTAINERS) == set(FORMATS.values())
    path = _fresh(folder, _EXT[fmt])
    assume(_write_any(path, fmt, arr, fs))
    channel = {"npy": "0", "wav": "0", "tdms": "data/accel"}.get(fmt, "accel")
    _read(path, channel, None, fs_hz=manifest_fs)


# ------------------------------------------------------------------------------------------ angle domain
_TIMES = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(-1.0, 5.0),
    st.sampled_from([0.0, 1e-300, 1e300, -1e300, 5e-324]),
)


@st.composite
def _pulses(draw):
    """Pulse trains: regular (a real speed), with a few values spoiled, or anything at all."""
    kind = draw(st.sampled_from(["regular", "spoiled", "random", "empty", "one"]))
    if kind == "empty":
        return np.array([])
    if kind == "one":
        return np.array([draw(_TIMES)])
    if kind == "random":
        return np.array(draw(st.lists(_TIMES, max_size=30)))
    period = draw(st.floats(1e-3, 2.0))
    n = draw(st.integers(2, 60))
    p = draw(st.floats(0.0, 0.5)) + period * np.arange(n)
    if kind == "spoiled":
        for _ in range(draw(st.integers(1, 3))):
            i = draw(st.integers(0, n - 1))
            how = draw(st.sampled_from(["nan", "dup", "swap", "huge", "tiny", "neg"]))
            if how == "nan":
                p[i] = np.nan
            elif how == "dup" and i > 0:
                p[i] = p[i - 1]
            elif how == "swap" and i > 0:
                p[i - 1], p[i] = p[i], p[i - 1]
            elif how == "huge":
                p[i] = 1e300
            elif how == "tiny":
                p[i] = 1e-300
            else:
                p[i] = -p[i] - 1.0
    return p


_SIGNAL_LEN = st.integers(0, 6000)


@given(
    n=_SIGNAL_LEN,
    pulses=_pulses(),
    ppr=st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([1, 2, 1e-9, 1e9])),
    spr=st.one_of(st.integers(-2, 600), st.floats()),
    revs_per_average=st.one_of(st.integers(-1, 30), st.just(2.5)),
    interpolation=st.sampled_from(["linear", "cubic", "bandlimited", "spline"]),
    jump=st.one_of(st.floats(allow_nan=True), st.just(0.2)),
    nominal=st.one_of(st.none(), st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([1.0, 1e9, 1e-9])),
    use_nominal=st.booleans(),
)
@settings(max_examples=120, deadline=None)
def test_synchronous_average_and_order_tracking(
    n, pulses, ppr, spr, revs_per_average, interpolation, jump, nominal, use_nominal
):
    x = np.sin(np.arange(n) * 0.3)
    kw = dict(fs_hz=FS, samples_per_rev=spr, interpolation=interpolation, max_speed_jump=jump)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            speed = (
                SpeedReference.from_nominal_speed(nominal)
                if use_nominal
                else SpeedReference.from_pulses(pulses, pulses_per_rev=ppr)
            )
        except GearfaultError:
            return
        try:
            synchronous_average(x, revs_per_average=revs_per_average, speed=speed, **kw)
        except GearfaultError:
            pass
        try:
            order_track(x, speed=speed, **kw)
        except GearfaultError:
            pass


@given(
    n=_SIGNAL_LEN,
    pulses=_pulses(),
    ppr=st.one_of(st.floats(0.01, 100.0), st.floats(allow_nan=True)),
    angles=st.lists(st.one_of(st.floats(-10, 10), st.sampled_from([np.nan, np.inf])), max_size=5),
    width=st.one_of(st.none(), st.floats(allow_nan=True)),
    spt=st.integers(0, 40),
    sensor=st.floats(allow_nan=True),
)
@settings(max_examples=60, deadline=None)
def test_planet_separation(n, pulses, ppr, angles, width, spt, sensor):
    x = np.cos(np.arange(n) * 0.1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            planet_separation(
                x,
                fs_hz=FS,
                n_teeth_sun=23,
                n_teeth_planet=24,
                n_teeth_ring=73,
                planet_angles_rad=angles,
                speed=SpeedReference.from_pulses(pulses, pulses_per_rev=ppr, shaft="carrier"),
                sensor_angle_rad=sensor,
                window_width_rev=width,
                samples_per_tooth=spt,
            )
        except GearfaultError:
            pass


@given(
    tacho=hnp.arrays(np.float64, st.integers(0, 400), elements=_ELEMENTS),
    fs=st.floats(allow_nan=True, allow_infinity=True),
    threshold=st.one_of(st.none(), st.floats(allow_nan=True, allow_infinity=True)),
)
@settings(max_examples=80, deadline=None)
@example(tacho=np.array([0.0, 2.2250738585072014e-309] * 2), fs=2.225073858507203e-309, threshold=None)  # 1/fs = inf
def test_pulse_detection(tacho, fs, threshold):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            p = pulse_times_from_tacho(tacho, fs_hz=fs, threshold=threshold)
        except GearfaultError:
            return
    assert p.size >= 2 and np.all(np.isfinite(p))


# ------------------------------------------------------------------------------------------------ FS-TAR
@st.composite
def _series(draw):
    kind = draw(st.sampled_from(["noise", "constant", "nan", "short", "tiny", "huge", "steps"]))
    n = draw(st.integers(0, 12) if kind == "short" else st.integers(8, 600))
    rng = np.random.default_rng(draw(st.integers(0, 2**16)))
    x = rng.standard_normal(n)
    if kind == "constant":
        x = np.full(n, draw(st.floats(-1e3, 1e3)))
    elif kind == "nan" and n:
        x[draw(st.integers(0, n - 1))] = draw(st.sampled_from([np.nan, np.inf, -np.inf]))
    elif kind == "tiny":
        x *= 1e-200
    elif kind == "huge":
        x *= 1e150
    elif kind == "steps":
        x = np.repeat(rng.standard_normal(max(n // 50, 1)), 50)[:n]
    return x


_ORDER = st.one_of(st.integers(-2, 60), st.just(2.5), st.just(True))
_SIZE = st.one_of(st.none(), st.integers(-1, 30))


@given(
    x=_series(),
    na=_ORDER,
    pa=_SIZE,
    ps=_SIZE,
    family=st.sampled_from(["thesis", "fourier", "legendre", "chebyshev", "wavelet"]),
    t0=st.one_of(st.none(), st.integers(-5, 700)),
    variance=st.sampled_from(["irls", "ols", "ml"]),
    wls=st.integers(-1, 2),
    solver=st.sampled_from(["qr", "normal", "svd"]),
)
@settings(max_examples=150, deadline=None)
def test_fit_fstar(x, na, pa, ps, family, t0, variance, wls, solver):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            m = fit_fstar(x, na=na, pa=pa, ps=ps, basis=family, t0=t0, variance=variance, wls_stages=wls, solver=solver)
        except GearfaultError:
            return
    assert np.all(np.isfinite(m.theta)) and np.all(m.sigma2 > 0)


@given(
    x=_series(),
    indices=st.lists(st.integers(-1, 5000), min_size=0, max_size=6),
    na=st.integers(1, 8),
)
@settings(max_examples=60, deadline=None)
def test_fit_fstar_with_an_explicit_basis(x, indices, na):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            fit_fstar(x, na=na, basis=Basis("fourier", tuple(indices)), var_basis=Basis("legendre", (0,)))
        except GearfaultError:
            pass


_RANGE = st.one_of(
    st.builds(range, st.integers(-3, 30), st.integers(-3, 30)),
    st.lists(st.one_of(st.integers(-3, 40), st.just(1.5)), max_size=5),
)


@given(
    x=_series(),
    na_range=_RANGE,
    pa_range=_RANGE,
    ps=st.integers(-1, 3),
    basis=st.sampled_from(["thesis", "fourier", "legendre", "chebyshev", "bogus"]),
    method=st.sampled_from(["gram", "qr", "lstsq", "magic"]),
)
@settings(max_examples=100, deadline=None)
def test_order_grid(x, na_range, pa_range, ps, basis, method):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            g = select_fstar_order(x, na_range=na_range, pa_range=pa_range, ps=ps, basis=basis, method=method)
        except GearfaultError:
            return
    assert g.best_na in g.na_values and g.best_pa in g.pa_values and np.isfinite(g.model.bic)


# ------------------------------------------------------------------------------------------ what readers verify
# Beyond "only gearfault's errors escape": the classes of input the readers verify, each with its exact answer.


def _pcm_wav(path: Path, codes: np.ndarray, bits: int, rate: int = 8000) -> None:
    """A mono PCM WAV of integer sample codes (8-bit unsigned, 16/24/32-bit signed), written byte by byte."""
    import struct

    if bits == 8:
        data = codes.astype("u1").tobytes()
    elif bits == 24:
        data = b"".join(int(c).to_bytes(3, "little", signed=True) for c in codes)
    else:
        data = codes.astype(f"<i{bits // 8}").tobytes()
    width = bits // 8
    fmt = struct.pack("<HHIIHH", 1, 1, rate, rate * width, width, bits)
    body = b"WAVE" + b"fmt " + struct.pack("<I", len(fmt)) + fmt + b"data" + struct.pack("<I", len(data)) + data
    path.write_bytes(b"RIFF" + struct.pack("<I", len(body) + (len(data) & 1)) + body + b"\0" * (len(data) & 1))


@FUZZ
@given(bits=st.sampled_from([8, 16, 24, 32]), data=st.data())
def test_wav_pcm_of_every_width_is_scaled_exactly(folder, bits, data):
    lo, hi = (0, 255) if bits == 8 else (-(2 ** (bits - 1)), 2 ** (bits - 1) - 1)
    codes = np.array(data.draw(st.lists(st.integers(lo, hi), min_size=2, max_size=40)), dtype=np.int64)
    path = _fresh(folder, ".wav")
    _pcm_wav(path, codes, bits)
    zero, full = (128, 128) if bits == 8 else (0, 2 ** (bits - 1))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # a short random record may look clipped
        back = read_recording(path, channel="0")
    np.testing.assert_array_equal(back.signal, (codes - zero) / full)
    assert back.fs_hz == 8000.0


@FUZZ
@given(
    bom=st.booleans(),
    quoted=st.booleans(),
    sep=st.sampled_from([",", ";", "\t"]),
    decimals=st.integers(6, 12),
    n=st.integers(100, 300),
    slip=st.one_of(st.none(), st.tuples(st.floats(0.0, 1.0), st.sampled_from([-0.3, 0.3, 0.45]))),
    seed=st.integers(0, 2**16),
)
def test_csv_as_spreadsheets_and_loggers_write_it(folder, bom, quoted, sep, decimals, n, slip, seed):
    """A uniform time column, written to any number of decimals, gives the rate to 1e-3 and the samples exactly;
    one slip of a third of a step or more off the grid is refused, naming its row."""
    fs = 51200.0
    rng = np.random.default_rng(seed)
    t = np.arange(n) / fs + rng.uniform(-0.02, 0.02, n) / fs
    if slip is not None:
        t[1 + int(slip[0] * (n - 2)) :] += slip[1] / fs
    x = rng.standard_normal(n)
    names = ['"time"', '"accel"'] if quoted else ["time", "accel"]
    lines = [sep.join(names)] + [f"{ti:.{decimals}f}{sep}{xi!r}" for ti, xi in zip(t.tolist(), x.tolist(), strict=True)]
    path = _fresh(folder, ".tsv" if sep == "\t" else ".csv")
    path.write_bytes(("\ufeff" if bom else "").encode() + ("\n".join(lines) + "\n").encode())
    if slip is None:
        back = read_recording(path, channel="accel")
        np.testing.assert_array_equal(back.signal, x)
        assert back.fs_hz == pytest.approx(fs, rel=1e-3)
    else:
        with pytest.raises(GearfaultError, match=r"data row \d+"):
            read_recording(path, channel="accel")


@FUZZ
@given(
    fmt=st.sampled_from(["npz", "mat", "hdf5", "netcdf"]),
    shape=st.tuples(st.integers(1, 5), st.integers(1, 40)),
    axis=st.sampled_from([0, 1]),
    index=st.integers(0, 6),
    seed=st.integers(0, 2**16),
)
def test_a_matrix_channel_is_the_row_or_column_picked_or_a_clear_error(folder, fmt, shape, axis, index, seed):
    m = np.random.default_rng(seed).standard_normal(shape)
    path = _fresh(folder, _EXT[fmt])
    assert _write_any(path, fmt, m, FS)
    squeezed = fmt == "mat" and 1 in shape  # loadmat squeezes a 1 x n matrix to a vector
    ok = index < shape[axis] and shape[1 - axis] >= 2 and not squeezed
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if ok:
            back = read_recording(path, channel="accel", channel_axis=axis, channel_index=index)
            np.testing.assert_array_equal(back.signal, m[index] if axis == 0 else m[:, index])
        else:
            with pytest.raises(GearfaultError, match=str(path)):
                read_recording(path, channel="accel", channel_axis=axis, channel_index=index)


@pytest.mark.parametrize(
    ("key", "ext", "channel"),
    [(k, v[0], v[2]) for k, v in zip(IDS, VALID, strict=True)],
    ids=IDS,
)
@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(cut=st.floats(0.0, 1.0, exclude_min=True, exclude_max=True))
def test_a_file_cut_anywhere_is_refused(folder, valid_bytes, key, ext, channel, cut):
    """Completeness: a file shorter than it declares is an error, never a shorter record. CSV/TSV declare no
    length: a cut just after a line end leaves a valid, shorter file, so those cuts are skipped."""
    raw = valid_bytes[key]
    at = min(max(int(cut * len(raw)), 1), len(raw) - 1)
    assume(ext not in (".csv", ".tsv", ".txt") or raw[at - 1 : at] != b"\n")
    path = _fresh(folder, ext)
    path.write_bytes(raw[:at])
    with warnings.catch_warnings(), pytest.raises(GearfaultError, match=str(path)):
        warnings.simplefilter("ignore")
        read_recording(path, channel=channel, fs_hz=FS if ext == ".npy" else None)


@FUZZ
@given(
    fmt=st.sampled_from(["tdms", "hdf5"]),
    rates=st.tuples(st.floats(100.0, 1e5), st.one_of(st.none(), st.floats(100.0, 1e5))),
)
def test_each_channel_has_its_own_rate(folder, fmt, rates):
    """TDMS and HDF5 store a rate per channel: the signal's is the one used, and a tacho at another rate is
    refused."""
    fs_signal, fs_tacho = rates
    fs_tacho = fs_signal if fs_tacho is None else fs_tacho
    x, pulses = np.random.default_rng(0).standard_normal(300), (np.arange(300) % 30 < 3).astype(float)
    path = _fresh(folder, _EXT[fmt])
    if fmt == "tdms":
        from nptdms import ChannelObject, TdmsWriter

        with TdmsWriter(str(path)) as w:
            w.write_segment(
                [
                    ChannelObject("data", "accel", x, properties={"wf_increment": 1.0 / fs_signal}),
                    ChannelObject("data", "tacho", pulses, properties={"wf_increment": 1.0 / fs_tacho}),
                ]
            )
        channel, tacho = "data/accel", "data/tacho"
    else:
        with h5py.File(path, "w") as f:
            f["accel"], f["tacho"] = x, pulses
            f["accel"].attrs["fs_hz"], f["tacho"].attrs["fs_hz"] = fs_signal, fs_tacho
            f.attrs["fs_hz"] = 1.0  # the file's rate yields to each channel's own
        channel, tacho = "accel", "tacho"
    assert read_recording(path, channel=channel).fs_hz == pytest.approx(fs_signal, rel=1e-12)
    if abs(fs_tacho / fs_signal - 1) > 1e-6:
        with pytest.raises(GearfaultError, match="the tacho must share the signal's rate"):
            read_recording(path, channel=channel, tacho_channel=tacho)
    else:
        assert read_recording(path, channel=channel, tacho_channel=tacho).tacho.size == 300
