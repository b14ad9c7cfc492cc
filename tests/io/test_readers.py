"""crosscheck + badinput: every reader round-trips a recording written in its format; bad files give clear errors."""

import struct
import warnings

import numpy as np
import pytest
import scipy.io.wavfile

from gearfault.core.errors import InputError
from gearfault.io.readers import ClippingWarning, iter_chunks, read_recording, write_recording
from gearfault.signals.recording import Recording

FS = 51200.0
CASES = [
    (".csv", "accel", None, "5"),
    (".tsv", "accel", None, "5"),
    (".npy", "0", FS, "5"),
    (".npz", "accel", None, "5"),
    (".mat", "accel", None, "5"),
    (".mat", "accel", None, "7.3"),
    (".wav", "0", None, "5"),
    (".h5", "accel", None, "5"),
    (".nc", "accel", None, "5"),
    (".tdms", "data/accel", None, "5"),
]


@pytest.fixture
def rec():
    rng = np.random.default_rng(7)
    n = 4096
    tacho = (np.arange(n) % 512 < 20).astype(float)
    return Recording(0.5 * rng.standard_normal(n), FS, "accel", tacho=tacho, source="synthetic")


@pytest.mark.parametrize(("ext", "channel", "fs", "mat"), CASES)
def test_round_trip(tmp_path, rec, ext, channel, fs, mat):
    path = write_recording(rec, tmp_path / f"rec{ext}", mat_version=mat)
    tacho = "1" if ext in (".npy", ".wav") else ("data/tacho" if ext == ".tdms" else "tacho")
    back = read_recording(path, channel=channel, fs_hz=fs, tacho_channel=tacho)
    tol = 1e-6 if ext == ".wav" else 0.0  # WAV stores float32
    np.testing.assert_allclose(back.signal, rec.signal, rtol=0, atol=tol)
    np.testing.assert_allclose(back.tacho, rec.tacho, atol=tol)
    assert back.fs_hz == pytest.approx(FS, rel=1e-9)


def test_sensitivity_converts_to_si(tmp_path, rec):
    path = write_recording(rec, tmp_path / "r.npz")
    back = read_recording(path, channel="accel", sensitivity=0.1)
    np.testing.assert_allclose(back.signal, rec.signal / 0.1)


@pytest.mark.badinput
def test_unknown_format(tmp_path):
    p = tmp_path / "x.xyz"
    p.write_text("1,2,3")
    with pytest.raises(InputError, match=r"x\.xyz: unknown recording format '\.xyz'; supported extensions"):
        read_recording(p, channel="a", fs_hz=1.0)


def _netcdf3(rec, path):
    import netCDF4

    with netCDF4.Dataset(path, "w", format="NETCDF3_64BIT_OFFSET") as ds:
        ds.createDimension("time", rec.signal.size)
        ds.createVariable("accel", "f8", ("time",))[:] = rec.signal
        ds.fs_hz = FS
    return path


#: (format, how to write it, channel, what the refusal says): every format states its length somewhere, and a
#: file shorter than that is refused, never read up to the cut
TRUNCATION = [
    (".csv", {}, "accel", "truncated|no line end"),
    (".tsv", {}, "accel", "truncated|no line end"),
    (".npy", {}, "0", r"the NPY header declares an array of shape \(2, 4096\) \(float64, 65536 bytes\)"),
    (".npz", {}, "accel", r"cannot read as npz .*is the file complete"),
    (".mat", {"mat_version": "5"}, "accel", r"MAT data elements 1-\d need \d+ bytes after the header"),
    (".mat", {"mat_version": "7.3"}, "accel", r"the HDF5 superblock declares \d+ bytes but the file holds"),
    (".wav", {}, "0", r"the WAV header declares 32768 bytes of samples but the file holds"),
    (".h5", {}, "accel", r"the HDF5 superblock declares \d+ bytes but the file holds"),
    (".nc", {}, "accel", r"the HDF5 superblock declares \d+ bytes but the file holds"),
    ("netcdf3", {}, "accel", r"the netCDF-3 file holds \d+ bytes, fewer than its header declares"),
    (".tdms", {}, "data/accel", r"the TDMS file's last segment declares more data than the file holds"),
]


@pytest.mark.badinput
@pytest.mark.parametrize("cut", [0.25, 0.6, 0.95, 0.9995])
@pytest.mark.parametrize(("ext", "kw", "channel", "says"), TRUNCATION, ids=[f"{t[0]}{t[1]}" for t in TRUNCATION])
def test_truncated_file_is_refused_in_every_format(tmp_path, rec, ext, kw, channel, says, cut):
    rec = Recording(rec.signal, FS, "accel", tacho=rec.tacho if ext != "netcdf3" else None)
    if ext == "netcdf3":
        path = _netcdf3(rec, tmp_path / "full.nc")
    else:
        path = write_recording(rec, tmp_path / f"full{ext}", **kw)
    data = path.read_bytes()
    cut_path = path.with_name("cut" + path.suffix)
    cut_path.write_bytes(data[: int(len(data) * cut)])
    with pytest.raises(InputError, match=rf"cut\{path.suffix}: .*({says})") as err:
        read_recording(cut_path, channel=channel, fs_hz=FS if ext == ".npy" else None)
    assert "\n" not in str(err.value)
    assert "copy it again" in str(err.value) or "complete" in str(err.value)
    # the whole file reads, to the last sample
    whole = read_recording(path, channel=channel, fs_hz=FS if ext == ".npy" else None)
    assert whole.signal.size == rec.signal.size


@pytest.mark.badinput
def test_missing_channel_lists_the_channels(tmp_path, rec):
    path = write_recording(rec, tmp_path / "r.npz")
    with pytest.raises(InputError, match=r"channel 'vib' not found; the file has 'accel', 'tacho'"):
        read_recording(path, channel="vib")


@pytest.mark.badinput
def test_fs_missing_or_inconsistent(tmp_path, rec):
    p1 = write_recording(rec, tmp_path / "r.npy")
    with pytest.raises(InputError, match="stores no sampling rate; give fs_hz"):
        read_recording(p1, channel="0")
    p2 = write_recording(rec, tmp_path / "r.wav")
    with pytest.raises(InputError, match=r"fs_hz = 48000 Hz in the manifest, but the file says 51200 Hz"):
        read_recording(p2, channel="0", fs_hz=48000.0)
    with pytest.raises(InputError, match=r"fs_hz = -1.0: must be > 0 Hz"):
        read_recording(p1, channel="0", fs_hz=-1.0)


@pytest.mark.badinput
def test_nan_in_signal(tmp_path):
    x = np.ones(100)
    x[37] = np.nan
    np.save(tmp_path / "n.npy", x)
    with pytest.raises(InputError, match=r"n\.npy: channel '0' has 1 NaN/Inf samples \(first at sample 37\)"):
        read_recording(tmp_path / "n.npy", channel="0", fs_hz=1000.0)


@pytest.mark.badinput
def test_clipped_signal_warns(tmp_path):
    x = np.clip(np.sin(np.linspace(0, 60, 6000)) * 2, -1, 1)
    np.save(tmp_path / "c.npy", x)
    with pytest.warns(ClippingWarning, match="looks clipped"):
        read_recording(tmp_path / "c.npy", channel="0", fs_hz=1000.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        np.save(tmp_path / "ok.npy", np.sin(np.linspace(0, 60, 6000)))
        read_recording(tmp_path / "ok.npy", channel="0", fs_hz=1000.0)


@pytest.mark.parametrize(("ext", "channel", "fs", "mat"), CASES)
def test_chunked_reads_equal_the_whole_channel(tmp_path, rec, ext, channel, fs, mat):
    from gearfault.io.readers import iter_chunks

    path = write_recording(rec, tmp_path / f"rec{ext}", mat_version=mat)
    chunks = list(iter_chunks(path, channel=channel, chunk_samples=1000))
    assert [c.size for c in chunks] == [1000] * 4 + [96]
    whole = read_recording(path, channel=channel, fs_hz=fs, chunk_samples=333)
    np.testing.assert_array_equal(np.concatenate(chunks), whole.signal)


@pytest.mark.parametrize("ext", [".npy", ".h5", ".tdms", ".nc", ".wav"])
def test_reading_one_channel_of_a_large_file_holds_one_channel_in_memory(tmp_path, ext):
    """Reading one 2-million-sample channel (beside 1-3 others) peaks at about one channel (float64).

    Reading whole files (the first implementation) peaked at 2.1 channels and more.
    """
    import tracemalloc

    n = 2_000_000
    rng = np.random.default_rng(0)
    rec = Recording(rng.standard_normal(n).astype(np.float32).astype(float), FS, "a", tacho=np.zeros(n))
    path = write_recording(rec, tmp_path / f"big{ext}")
    if ext == ".h5":  # two more channels beside the signal and the tacho
        import h5py

        with h5py.File(path, "a") as f:
            f["b"] = rng.standard_normal(n)
            f["c"] = rng.standard_normal(n)
    channel = {".npy": "0", ".wav": "0", ".tdms": "data/a"}.get(ext, "a")
    one_channel = n * 8
    tracemalloc.start()
    try:
        back = read_recording(path, channel=channel, fs_hz=FS if ext == ".npy" else None, chunk_samples=1 << 16)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert back.signal.size == n
    # the result is one channel; allow one chunk and small buffers
    assert peak < 1.5 * one_channel, (ext, peak / one_channel)


def _pcm_wav(path, samples: np.ndarray, bits: int, rate: int = 8000) -> None:
    """A mono PCM WAV written byte by byte from the RIFF layout (independent of scipy's writer): samples are the
    integers to store, little-endian, ``bits`` wide (8-bit unsigned, wider signed, as the format has it)."""
    width = bits // 8
    if bits == 8:
        data = samples.astype(np.uint8).tobytes()
    else:
        data = b"".join(int(v).to_bytes(width, "little", signed=True) for v in samples)
    fmt = struct.pack("<HHIIHH", 1, 1, rate, rate * width, width, bits)
    body = b"WAVE" + b"fmt " + struct.pack("<I", len(fmt)) + fmt + b"data" + struct.pack("<I", len(data)) + data
    path.write_bytes(b"RIFF" + struct.pack("<I", len(body)) + body)


@pytest.mark.parametrize(
    ("bits", "stored", "expected"),
    [
        # 8-bit PCM is unsigned with its zero at 128
        (8, [0, 64, 128, 192, 255], [-1.0, -0.5, 0.0, 0.5, 127 / 128]),
        (16, [-32768, -16384, 0, 16384, 32767], [-1.0, -0.5, 0.0, 0.5, 32767 / 32768]),
        (24, [-(2**23), -(2**22), 0, 2**22, 2**23 - 1], [-1.0, -0.5, 0.0, 0.5, (2**23 - 1) / 2**23]),
        (32, [-(2**31), -(2**30), 0, 2**30, 2**31 - 1], [-1.0, -0.5, 0.0, 0.5, (2**31 - 1) / 2**31]),
    ],
)
def test_every_pcm_width_is_scaled_exactly_to_full_scale(tmp_path, bits, stored, expected):
    """Integer PCM becomes x / 2^(bits-1) (8-bit: (x - 128) / 128), exactly, and the sensitivity divides it:
    the zero sample reads 0 and half scale reads 0.5 / sensitivity, with no offset or 1/32767 error."""
    p = tmp_path / f"pcm{bits}.wav"
    _pcm_wav(p, np.array(stored * 40), bits)
    with pytest.warns(ClippingWarning, match="clipped"):  # a fifth of the samples sit at full scale
        rec = read_recording(p, channel="0", sensitivity=0.5)
    assert rec.signal[:5].tolist() == [v / 0.5 for v in expected]
    assert rec.fs_hz == 8000.0


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_float_wav_samples_are_read_as_they_are(tmp_path, dtype):
    x = np.array([-1.5, -0.25, 0.0, 0.125, 3.0] * 40, dtype=dtype)
    p = tmp_path / "f.wav"
    scipy.io.wavfile.write(p, 8000, x)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ClippingWarning)  # the test values repeat their extremes
        assert read_recording(p, channel="0").signal[:5].tolist() == x[:5].astype(float).tolist()


def _two_rate_tdms(path, fast: np.ndarray, slow: np.ndarray, fs_fast: float, fs_slow: float) -> None:
    from nptdms import ChannelObject, TdmsWriter

    with TdmsWriter(path) as w:
        w.write_segment(
            [
                ChannelObject("data", "fast", fast, properties={"wf_increment": 1.0 / fs_fast}),
                ChannelObject("data", "slow", slow, properties={"wf_increment": 1.0 / fs_slow}),
            ]
        )


def test_each_channel_has_its_own_rate_in_tdms_and_hdf5(tmp_path):
    """Channels of one file at different rates: the chosen channel's rate is used (TDMS took the last channel's
    wf_increment for every channel); a tacho at another rate than the signal is refused, naming both rates."""
    import h5py

    rng = np.random.default_rng(4)
    fast, slow = rng.normal(size=9600), rng.normal(size=1200)
    _two_rate_tdms(tmp_path / "two.tdms", fast, slow, 48000.0, 6000.0)
    with h5py.File(tmp_path / "two.h5", "w") as f:
        f.create_dataset("fast", data=fast).attrs["fs_hz"] = 48000.0
        f.create_dataset("slow", data=slow).attrs["fs_hz"] = 6000.0
        f.attrs["fs_hz"] = 6000.0  # the file's rate applies only to channels without their own
    for p, (a, b) in ((tmp_path / "two.tdms", ("data/fast", "data/slow")), (tmp_path / "two.h5", ("fast", "slow"))):
        assert read_recording(p, channel=a).fs_hz == 48000.0
        assert read_recording(p, channel=b).fs_hz == 6000.0
        np.testing.assert_array_equal(read_recording(p, channel=b).signal, slow)
        with pytest.raises(InputError, match=r"sampled at 48000 Hz and the tacho channel .* at 6000 Hz"):
            read_recording(p, channel=a, tacho_channel=b)


@pytest.mark.parametrize(
    ("name", "text"),
    [
        ("bom", "\ufefftime,accel\n"),  # Excel's UTF-8 export starts with a byte-order mark
        ("quoted", '"time","accel"\n'),
        ("semicolons", "time;accel\n"),
    ],
)
def test_csv_header_variants_read_the_same_samples(tmp_path, name, text):
    """A byte-order mark, quoted names and semicolon columns give the same channel and rate as a plain file."""
    x = np.random.default_rng(3).normal(size=2000)
    t = np.arange(x.size) / 1000.0
    sep = ";" if name == "semicolons" else ","
    p = tmp_path / f"{name}.csv"
    p.write_text(
        text + "".join(f"{float(a)!r}{sep}{float(b)!r}\n" for a, b in zip(t, x, strict=True)), encoding="utf-8"
    )
    rec = read_recording(p, channel="accel")
    assert rec.fs_hz == pytest.approx(1000.0, rel=1e-12)
    np.testing.assert_array_equal(rec.signal, x)


def test_csv_rate_is_unbiased_by_rounded_times(tmp_path):
    """Times written to 1 us at 51.2 kHz step 19 or 20 us; the median step would say 50 kHz, the fit says 51.2."""
    n, fs = 20000, 51200.0
    t = np.arange(n) / fs
    p = tmp_path / "rounded.csv"
    np.savetxt(p, np.c_[t, np.sin(t)], fmt=["%.6f", "%.6g"], delimiter=",", header="time,accel", comments="")
    assert read_recording(p, channel="accel").fs_hz == pytest.approx(fs, rel=1e-6)


@pytest.mark.badinput
def test_csv_time_jitter_is_refused_at_the_first_bad_row(tmp_path):
    n, fs = 20000, 51200.0
    t = np.arange(n) / fs
    t[7000:] += 0.2 / fs  # a slip of a fifth of a step: not a gap, but off the grid from there on
    p = tmp_path / "jitter.csv"
    np.savetxt(p, np.c_[t, np.sin(t)], fmt="%.12g", delimiter=",", header="time,accel", comments="")
    with pytest.raises(InputError, match=r"jitter\.csv: column 'time' is off the uniform time grid at data row \d+"):
        read_recording(p, channel="accel")
    # within the rounding of the written digits and 5 % of a step, the column is uniform
    t = np.arange(n) / fs + np.random.default_rng(0).uniform(-0.03, 0.03, n) / fs
    np.savetxt(p, np.c_[t, np.sin(t)], fmt="%.12g", delimiter=",", header="time,accel", comments="")
    assert read_recording(p, channel="accel").fs_hz == pytest.approx(fs, rel=1e-5)


def _with_indirection(path, other, raw):
    """Add to an HDF5-based file an external link, a dataset in external raw storage, a virtual dataset and a
    soft link, each 100 samples."""
    import h5py

    with h5py.File(path, "a") as f:
        f["by_external_link"] = h5py.ExternalLink(str(other), "/x")
        f.create_dataset("in_raw_file", shape=(100,), dtype="f8", external=[(str(raw), 0, 800)])
        layout = h5py.VirtualLayout(shape=(100,), dtype="f8")
        layout[:] = h5py.VirtualSource(str(other), "x", shape=(100,))
        f.create_virtual_dataset("virtual", layout)
        f["soft"] = h5py.SoftLink("/accel")


@pytest.mark.badinput
@pytest.mark.parametrize(("ext", "mat"), [(".h5", "5"), (".nc", "5"), (".mat", "7.3")])
def test_samples_in_another_file_are_refused(tmp_path, rec, ext, mat):
    import h5py

    other, raw = tmp_path / "elsewhere.h5", tmp_path / "elsewhere.bin"
    with h5py.File(other, "w") as f:
        f["x"] = np.arange(100.0)
    np.arange(100.0).tofile(raw)
    path = write_recording(rec, tmp_path / f"r{ext}", mat_version=mat)
    _with_indirection(path, other, raw)
    for channel, says in [
        ("by_external_link", rf"an external link to {other}:/x"),
        ("in_raw_file", rf"a dataset whose samples are stored in the raw file {raw}"),
        ("virtual", rf"a virtual dataset of samples in {other}"),
    ]:
        with pytest.raises(InputError, match=rf"r\{ext}: channel '{channel}' is {says}; .*copy the samples into"):
            read_recording(path, channel=channel, fs_hz=FS)
        with pytest.raises(InputError, match="reads only samples stored in the file itself"):
            list(iter_chunks(path, channel=channel))
    # a soft link stays inside the file, and is followed
    np.testing.assert_array_equal(read_recording(path, channel="soft", fs_hz=FS).signal, rec.signal)


def _matrix_file(tmp_path, ext, m):
    """``m`` (samples x channels) stored as the variable ``data``: as it is (NPZ, MAT v5 and v7.3, NPY), or
    transposed (HDF5, netCDF: channels x samples)."""
    import h5py
    import netCDF4
    import scipy.io

    p = tmp_path / f"matrix{ext}"
    if ext == ".npz":
        np.savez(p, data=m, fs_hz=FS)
    elif ext == ".mat":
        scipy.io.savemat(p, {"data": m, "fs_hz": FS})
    elif ext == ".mat73":
        p = tmp_path / "matrix.mat"
        write_recording(Recording(m[:, 0], FS, "unused"), p, mat_version="7.3")
        with h5py.File(p, "a") as f:
            f["data"] = m
    elif ext == ".h5":
        with h5py.File(p, "w") as f:
            f["data"] = m.T
            f.attrs["fs_hz"] = FS
    elif ext == ".nc":
        with netCDF4.Dataset(p, "w") as ds:
            ds.createDimension("channel", m.shape[1])
            ds.createDimension("time", m.shape[0])
            ds.createVariable("data", "f8", ("channel", "time"))[:] = m.T
            ds.fs_hz = FS
    else:
        np.save(p, m)
    return p


@pytest.mark.parametrize(("ext", "axis"), [(".npz", 1), (".mat", 1), (".mat73", 1), (".h5", 0), (".nc", 0)])
def test_a_row_or_column_of_a_matrix_is_read_when_the_manifest_picks_it(tmp_path, ext, axis):
    n = 3000
    m = np.c_[np.random.default_rng(1).standard_normal(n), np.sin(np.arange(n)), (np.arange(n) % 300 < 9) * 1.0]
    p = _matrix_file(tmp_path, ext, m)
    back = read_recording(p, channel="data", channel_axis=axis, channel_index=1, tacho_channel="data", tacho_index=2)
    np.testing.assert_array_equal(back.signal, m[:, 1])
    np.testing.assert_array_equal(back.tacho, m[:, 2])
    chunks = list(iter_chunks(p, channel="data", channel_axis=axis, channel_index=0, chunk_samples=700))
    assert [c.size for c in chunks] == [700] * 4 + [200]
    np.testing.assert_array_equal(np.concatenate(chunks), m[:, 0])
    with pytest.raises(InputError, match=r"channel 'data' has shape \((3000, 3|3, 3000)\): .*give channel_axis"):
        read_recording(p, channel="data")
    other = "columns" if axis == 1 else "rows"
    with pytest.raises(InputError, match=rf"channel_index = 3, but channel 'data' .* has 3 {other} .* 0 to 2"):
        read_recording(p, channel="data", channel_axis=axis, channel_index=3)


def test_npy_channels_are_its_columns_with_channel_axis_1(tmp_path):
    m = np.random.default_rng(2).standard_normal((100, 2))
    p = _matrix_file(tmp_path, ".npy", m)
    back = read_recording(p, channel="1", fs_hz=FS, channel_axis=1, tacho_channel="0")
    np.testing.assert_array_equal(back.signal, m[:, 1])
    np.testing.assert_array_equal(back.tacho, m[:, 0])
    # by default the rows are the channels: row 1 has two samples
    np.testing.assert_array_equal(read_recording(p, channel="1", fs_hz=FS).signal, m[1])
    with pytest.raises(InputError, match="NPY file's channels are named by their index"):
        read_recording(p, channel="1", fs_hz=FS, channel_axis=1, channel_index=1)


@pytest.mark.badinput
def test_picking_a_row_of_a_one_dimensional_channel_is_refused(tmp_path, rec):
    p = write_recording(rec, tmp_path / "r.npz")
    with pytest.raises(InputError, match=r"channel 'accel' has shape \(4096,\); .*remove them from the manifest"):
        read_recording(p, channel="accel", channel_axis=0, channel_index=0)
    p = write_recording(rec, tmp_path / "r.wav")
    with pytest.raises(InputError, match="WAV channels are 1-D; remove channel_axis"):
        read_recording(p, channel="0", channel_axis=0, channel_index=0)
