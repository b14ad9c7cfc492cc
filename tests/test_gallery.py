"""The figure gallery registry: every figure rule has an entry, the report captions are current, and
figure paths map to the right entry."""

import re

import pytest

from gearfault.figures.gallery import ENTRIES, caption_rst, entry_for, gallery_markdown, report_rules


def test_every_figure_rule_has_a_gallery_entry_and_a_current_caption(repo):
    text = (repo / "workflow/rules/figures.smk").read_text()
    rules = set(re.findall(r'^rule (\w+):\n(?:.*\n)*?\s+"results/figures/', text, flags=re.M))
    rules.discard("figure_gallery")
    assert rules == set(report_rules())
    for rule in report_rules():
        rst = repo / "workflow/report" / f"{rule}.rst"
        assert rst.read_text() == caption_rst(rule), f"{rst} is stale: run `gearfault report-captions`"
        assert f'caption="../report/{rule}.rst"' in text


@pytest.mark.parametrize(
    ("path", "rule", "wildcards"),
    [
        ("ch3/spur_comparison.png", "figure_spur_comparison", {}),
        ("ch3/spur_pitted.png", "figure_spur_case", {"case": "pitted"}),
        ("ch3/planetary_mesh_stiffness_sun_crack.png", "figure_planetary_stiffness", {"case": "sun_crack"}),
        (
            "ch3/planetary_nonlinear_planet_crack.png",
            "figure_planetary_case",
            {"model": "nonlinear", "case": "planet_crack"},
        ),
        ("ch7/fstar_order_grid_mild_pitting.png", "figure_fstar", {"condition": "mild_pitting"}),
        ("ch7/fstar_psd_healthy.svg", "figure_fstar", {"condition": "healthy"}),
    ],
)
def test_paths_map_to_their_entry(path, rule, wildcards):
    e, w = entry_for(path)
    assert e.rule == rule and w == wildcards


def test_gallery_groups_by_chapter_and_quotes_the_config():
    lines = gallery_markdown(
        ["ch7/fstar_psd_healthy.png", "ch3/modes_N3.png"], config={"fstar": {"psd_frequencies": 1024}}
    )
    text = "\n".join(lines)
    assert text.index("Chapter 3") < text.index("Chapter 6")
    assert "Figs 6.3–6.4" in text and "`fstar.psd_frequencies` = 1024" in text
    with pytest.raises(KeyError, match="add it to"):
        entry_for("ch9/unknown.png")
    assert len({e.pattern for e in ENTRIES}) == len(ENTRIES)


def test_the_gallery_says_whose_data_chapters_4_to_7_show():
    from gearfault.figures.gallery import data_sentence, gallery_markdown

    figs = ["ch3/modes_N3.png", "ch7/distance_mild_pitting.png"]
    synthetic = {"measured": {"source": "synthetic", "rig": "dynamic", "recordings": {}}}
    md = "\n".join(gallery_markdown(figs, config=synthetic))
    assert md.count("Data: the dynamic synthetic rig, not measurements") == 1  # chapter 7 only, not chapter 3
    own = {"measured": {"source": "recordings", "rig": "dynamic", "recordings": {"base": {"path": "d/b.wav"}}}}
    assert data_sentence(own) == "Data: your recordings: `base` from `d/b.wav`."
    assert "synthetic rig" not in "\n".join(gallery_markdown(figs, config=own))
