"""Validation: Lund & Thomsen (1978), two-axial-groove bearing, L/D = 0.5 (data/literature/).

Source: Lund, J. W. & Thomsen, K. K. (1978), A calculation method and data for the dynamic
coefficients of oil-lubricated journal bearings, ASME, New York, pp. 1–28 — isoviscous
finite-length Reynolds solutions with the Swift–Stieber condition (see the YAML beside the CSV).
Tolerances: ε within 0.01, attitude within 0.5°, every stiffness and damping coefficient
within 3 % of the row's largest direct term — the table's printed precision is 2–3 digits.
"""

import pytest

from tpjb.validation import read_table, two_axial_groove_table

ROWS = list(range(len(read_table("lund_thomsen1978_two_axial_groove_LD0.5"))))


@pytest.fixture(scope="module")
def results():
    return two_axial_groove_table(circumferential=32, axial=8)


@pytest.mark.parametrize("row", ROWS)
def test_lund_thomsen_row(results, row):
    r = results[row]
    assert r["converged"]
    e = r["error"]
    assert abs(e["eps"]) < 0.01
    assert abs(e["phi_deg"]) < 0.5
    for k in ("Kxx", "Kxy", "Kyx", "Kyy", "Bxx", "Bxy", "Byx", "Byy"):
        assert abs(e[k]) < 0.03, (k, e[k])
