"""Every erratum the code cites is documented in docs/ERRATA.md."""

from gearfault.core.errata import ERRATA, errata_attr


def test_registry_ids_documented(repo):
    text = (repo / "docs/ERRATA.md").read_text()
    missing = [i for i in ERRATA if f'id="{i.lower()}"' not in text]
    assert not missing, missing


def test_errata_attr_lines():
    text = errata_attr("E-MP-2", "E-K-1")
    assert text.splitlines()[0].startswith("E-MP-2: ")
    assert "docs/ERRATA.md#e-k-1" in text
