"""The validation stage's dispatch and tolerances (tpjb.validation.compare): every compared dataset
exists in data/literature/, a dataset without a comparison is plotted only, and the rows judge ε
and the attitude on absolute errors and the coefficients on errors relative to the row's largest
direct term, with each source's tolerance."""

from __future__ import annotations

from pathlib import Path

from tpjb.validation.compare import COMPARISONS, NOT_COMPARED, compare_dataset, two_axial_groove_rows

DATA = Path(__file__).parents[2] / "data" / "literature"


def test_every_compared_dataset_is_in_the_literature_directory():
    for name in COMPARISONS:
        assert (DATA / f"{name}.csv").is_file(), name


def test_a_dataset_without_comparison_is_not_compared():
    rows, status = compare_dataset(DATA / "fillon1992_tpjb_peak_pad_temperature.csv")
    assert rows == [] and status == NOT_COMPARED


def _result(eps_err: float, kxx_err: float) -> dict:
    ref = {"eps": 0.5, "phi_deg": 40.0, "Kxx": 2.0}
    err = {"eps": eps_err, "phi_deg": 0.1, "Kxx": kxx_err}
    mine = {"eps": 0.5 + eps_err, "phi_deg": 40.1, "Kxx": 2.0 + 2.0 * kxx_err}
    return {"S": 0.2, "reference": ref, "tpjb": mine, "error": err, "converged": True}


def test_rows_use_each_sources_tolerances():
    lund = COMPARISONS["lund_thomsen1978_two_axial_groove_LD0.5"]
    someya = COMPARISONS["someya1989_p14_two_axial_groove_LD0.5"]
    rows = {r["quantity"]: r for r in two_axial_groove_rows([_result(0.009, 0.05)], lund)}
    assert rows["eps"]["passes"] and rows["eps"]["tolerance"] == 0.01
    assert rows["phi_deg"]["passes"] and rows["phi_deg"]["tolerance"] == 0.5
    assert not rows["Kxx"]["passes"] and rows["Kxx"]["tolerance"] == 0.03        # 5 % > 3 %
    assert abs(rows["Kxx"]["abs_error"] - 0.1) < 1e-12
    rows = {r["quantity"]: r for r in two_axial_groove_rows([_result(0.011, 0.05)], someya)}
    assert not rows["eps"]["passes"] and rows["Kxx"]["passes"]                   # 5 % < 6 %
