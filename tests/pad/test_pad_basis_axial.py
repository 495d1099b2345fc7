"""The modal basis on an axially coarser pad mesh (``build_pad_basis(pad_film_mesh=...)``;
docs/pads.md "Axially coarser pad mesh"), and the basis' NumPy file.

References: the tilt column is the analytic rotation, whose film-face radial field −R_piv sin φ_X
depends on the circumferential position only, so its interpolation along the axial lines is exact
(round-off); the bending mode converges to the basis on the film mesh itself as the pad's axial mesh
is refined (observed: each doubling of the axial elements shrinks the difference of the modal
stiffness, the modal mass and the film-face shape, and the last step is small); a basis written to
``.npz`` and read back equals the one written field by field.
"""

import numpy as np
import pytest
from pad_cases import GEOM, film

from tpjb.pad import PadBasis, build_pad_basis

N_C, N_A, N_R = 12, 8, 2


@pytest.fixture(scope="module")
def bases():
    model = film(N_C, N_A)
    ref = build_pad_basis(**GEOM, film_mesh=model, n_radial=N_R, n_modes=2)
    coarse = {a: build_pad_basis(**GEOM, film_mesh=model, n_radial=N_R, n_modes=2,
                                 pad_film_mesh=film(N_C, a)) for a in (1, 2, 4)}
    return model, ref, coarse


def _differences(b, ref):
    k = abs(b.modal_stiffness[1] / ref.modal_stiffness[1] - 1.0)
    m = abs(b.modal_mass[1] / ref.modal_mass[1] - 1.0)
    phi = float(np.abs(b.phi_r[1] - ref.phi_r[1]).max() / np.abs(ref.phi_r[1]).max())
    return np.array([k, m, phi])


def test_coarse_axial_basis_is_on_the_film_mesh_with_the_exact_tilt(bases):
    model, ref, coarse = bases
    for a, b in coarse.items():
        assert b.matches(model) and b.phi_r.shape == ref.phi_r.shape
        assert b.pad_axial_lines == len(film(N_C, a).z_lines) and ref.pad_axial_lines == 0
        np.testing.assert_allclose(b.phi_r[0], ref.phi_r[0], rtol=0, atol=1e-12 * np.abs(ref.phi_r[0]).max())
        assert b.modal_mass[0] == pytest.approx(ref.modal_mass[0], rel=1e-10)     # I_pivot: exact mass


def test_coarse_axial_basis_converges_to_the_film_mesh_basis(bases):
    _, ref, coarse = bases
    d = {a: _differences(b, ref) for a, b in coarse.items()}
    assert np.all(d[2] < d[1]) and np.all(d[4] < d[2])          # monotone under axial refinement
    assert np.all(d[4] < 2e-3)                                  # half the axial elements: small


def test_basis_npz_round_trip(tmp_path, bases):
    _, _, coarse = bases
    b = coarse[2]
    b.to_npz(tmp_path / "basis.npz")
    back = PadBasis.from_npz(tmp_path / "basis.npz")
    assert back.equals(b) and back.mode_names == b.mode_names and back.pad_axial_lines == b.pad_axial_lines
    assert back.fingerprint == b.fingerprint


def test_pad_film_mesh_must_share_the_circumferential_lines():
    with pytest.raises(ValueError, match="pad_film_mesh"):
        build_pad_basis(**GEOM, film_mesh=film(N_C, N_A), n_radial=1, n_modes=2,
                        pad_film_mesh=film(N_C + 2, 2))
