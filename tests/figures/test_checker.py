"""The figure checker (gearfault.figures.style.figure_problems) and what `save` does with its findings.

Each rule is shown to fail on a figure that breaks it and to pass once the figure is fixed, so that the workflow
test (tests/workflow/test_figures_ci.py), which asserts every CI figure has no problems, can fail.
"""

from __future__ import annotations

import logging

import numpy as np
import pytest

from gearfault.figures import style
from gearfault.figures.style import (
    axis_label,
    exempt,
    figure_problems,
    minmax_envelope,
    new_figure,
    save,
    to_db,
    unit_text,
)


@pytest.fixture(autouse=True)
def _not_strict(monkeypatch):
    monkeypatch.delenv(style.STRICT_ENV, raising=False)


def _line(ax, label=None, **kw):  # type: ignore[no-untyped-def]
    ax.plot([0, 1, 2], [0, 1, 0], label=label, **kw)


def _close(fig):  # type: ignore[no-untyped-def]
    import matplotlib.pyplot as plt

    plt.close(fig)


def test_a_labelled_figure_with_units_passes():
    fig, ax = new_figure()
    _line(ax)
    ax.set(xlabel="Time [s]", ylabel="Acceleration [m/s²]")
    assert figure_problems(fig) == []
    _close(fig)


def test_missing_labels_are_found():
    fig, ax = new_figure()
    _line(ax)
    problems = figure_problems(fig)
    assert any("no x label" in p for p in problems), problems
    assert any("no y label" in p for p in problems), problems
    _close(fig)


def test_a_label_without_a_unit_is_found_and_dimensionless_passes():
    fig, ax = new_figure()
    _line(ax)
    ax.set(xlabel="frequency (Hz)", ylabel="BIC [-]")
    problems = figure_problems(fig)
    assert len(problems) == 1 and "x label 'frequency (Hz)' states no unit" in problems[0], problems
    _close(fig)


def test_an_empty_axes_needs_no_labels():
    fig, axes = new_figure(1, 2)
    _line(axes[0])
    axes[0].set(xlabel="Time [s]", ylabel="Force [N]")
    axes[1].set_axis_off()
    assert figure_problems(fig) == []
    _close(fig)


@pytest.mark.parametrize("kind", ["imshow", "pcolormesh", "contourf", "scatter"])
def test_a_colour_map_without_a_colour_bar_is_found(kind):
    fig, ax = new_figure()
    z = np.arange(16.0).reshape(4, 4)
    if kind == "scatter":
        m = ax.scatter([0, 1, 2], [0, 1, 2], c=[0.0, 1.0, 2.0])
    else:
        m = getattr(ax, kind)(z)
    ax.set(xlabel="Time [s]", ylabel="Frequency [Hz]")
    problems = figure_problems(fig)
    assert len(problems) == 1 and "without a colour bar" in problems[0], problems
    fig.colorbar(m, ax=ax, label="Magnitude")
    problems = figure_problems(fig)
    assert len(problems) == 1 and "colour bar" in problems[0] and "no unit" in problems[0], problems
    m.colorbar.set_label("Magnitude [m/s²]")
    assert figure_problems(fig) == []
    _close(fig)


def test_a_shared_colour_bar_covers_panels_with_the_same_norm():
    import matplotlib.colors

    fig, axes = new_figure(1, 2)
    norm = matplotlib.colors.Normalize(0, 15)
    z = np.arange(16.0).reshape(4, 4)
    ms = [ax.pcolormesh(z, norm=norm) for ax in axes]
    for ax in axes:
        ax.set(xlabel="Time [s]", ylabel="Frequency [Hz]")
    fig.colorbar(ms[0], ax=list(axes), label="Level [dB]")
    assert figure_problems(fig) == []
    _close(fig)


def test_several_labelled_lines_need_a_legend():
    fig, ax = new_figure()
    _line(ax, "healthy")
    _line(ax, "cracked")
    ax.set(xlabel="Time [ms]", ylabel="Acceleration [m/s²]")
    problems = figure_problems(fig)
    assert len(problems) == 1 and "no legend" in problems[0] and "cracked" in problems[0], problems
    ax.legend()
    assert figure_problems(fig) == []
    _close(fig)


def test_a_figure_legend_counts_and_unlabelled_lines_need_none():
    fig, axes = new_figure(1, 2)
    _line(axes[0], "a")
    _line(axes[0], "b")
    _line(axes[1])
    _line(axes[1])
    for ax in axes:
        ax.set(xlabel="Time [ms]", ylabel="Acceleration [m/s²]")
    assert len(figure_problems(fig)) == 1
    fig.legend(*axes[0].get_legend_handles_labels())
    assert figure_problems(fig) == []
    _close(fig)


def test_shared_axes_and_figure_labels_label_inner_panels():
    fig, axes = new_figure(2, 2, sharex=True, sharey="row")
    for ax in axes.ravel():
        _line(ax)
    axes[1, 0].set_xlabel("Time [s]")
    axes[1, 1].set_xlabel("Time [s]")
    axes[0, 0].set_ylabel("Force [N]")
    axes[1, 0].set_ylabel("Force [N]")
    assert figure_problems(fig) == []
    _close(fig)
    fig, axes = new_figure(1, 2)
    for ax in axes:
        _line(ax)
    fig.supxlabel("Time [s]")
    fig.supylabel("Force [N]")
    assert figure_problems(fig) == []
    _close(fig)


def test_a_3d_axes_needs_a_z_label():
    import matplotlib.pyplot as plt

    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    ax.plot([0, 1], [0, 1], [0, 1])
    ax.set(xlabel="n_a [-]", ylabel="p_a [-]")
    assert any("no z label" in p for p in figure_problems(fig))
    ax.set_zlabel("BIC [-]")
    assert figure_problems(fig) == []
    _close(fig)


def test_exempt_opts_one_axes_out_of_named_checks():
    fig, axes = new_figure(1, 2)
    _line(axes[0])
    _line(axes[1])
    exempt(axes[0], "labels", reason="a schematic drawing")
    problems = figure_problems(fig)
    assert problems and all(p.startswith("axes 1") for p in problems), problems
    exempt(axes[1], reason="a text panel")
    assert figure_problems(fig) == []
    _close(fig)
    fig, ax = new_figure()
    ax.imshow(np.eye(3))
    exempt(ax, "labels", reason="a picture")
    assert any("colour bar" in p for p in figure_problems(fig)), "exempting labels must not exempt the colour bar"
    _close(fig)


def test_exempt_refuses_unknown_checks_and_empty_reasons():
    fig, ax = new_figure()
    with pytest.raises(ValueError, match="unknown checks"):
        exempt(ax, "colour", reason="typo")
    with pytest.raises(ValueError):
        exempt(ax, reason=" ")
    _close(fig)


def test_save_warns_naming_the_file_and_each_problem(tmp_path, caplog):
    fig, ax = new_figure()
    ax.pcolormesh(np.eye(3))
    out = tmp_path / "bad.png"
    with caplog.at_level(logging.WARNING, logger="gearfault.figures.style"):
        save(fig, out, dpi=30)
    assert out.exists()
    messages = [r.getMessage() for r in caplog.records]
    assert len(messages) == 3, messages  # no x label, no y label, no colour bar
    assert all(str(out) in m for m in messages)


def test_save_raises_in_strict_mode_and_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv(style.STRICT_ENV, "1")
    fig, ax = new_figure()
    _line(ax)
    out = tmp_path / "bad.png"
    with pytest.raises(ValueError, match=r"bad\.png.*no x label"):
        save(fig, out, dpi=30)
    assert not out.exists()
    fig, ax = new_figure()
    _line(ax)
    ax.set(xlabel="Time [s]", ylabel="Force [N]")
    assert save(fig, out, dpi=30).exists()


@pytest.mark.parametrize(
    ("units", "power", "text"),
    [("m s-2", 1, "m/s²"), ("rad s-2", 1, "rad/s²"), ("N m-1", 1, "N/m"), ("1", 1, "-"), ("m s-2", 2, "m²/s⁴")],
)
def test_unit_text(units, power, text):
    assert unit_text(units, power=power) == text


def test_axis_label_and_db():
    assert axis_label("Acceleration", "m s-2") == "Acceleration [m/s²]"
    np.testing.assert_allclose(to_db(np.array([1.0, 10.0, 0.1, 0.0]), floor_db=-200), [0, 20, -20, -200])


def test_minmax_envelope_keeps_the_extremes():
    t = np.linspace(0, 1.5, 30_000)
    x = np.sin(2 * np.pi * 131 * t) * (1 + 0.5 * np.sin(2 * np.pi * 2 * t))
    x[12_345] = 7.0
    tc, lo, hi = minmax_envelope(t, x, 2000)
    assert tc.size == lo.size == hi.size == 2000
    assert hi.max() == 7.0 and lo.min() == x.min()
    assert np.all(np.diff(tc) > 0) and np.all(lo <= hi)
    short = minmax_envelope(t[:100], x[:100], 2000)
    np.testing.assert_array_equal(short[1], x[:100])
