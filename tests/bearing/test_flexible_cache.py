"""The pad-coordinate cache of :mod:`tpjb.bearing.flexible` is keyed on content, not identity.

Reference: the basis' own fields. A basis read back from its NetCDF dataset has equal content and
must give the very same pad coordinates; a basis whose modal stiffness differs (a different pad)
must not, even when it is a fresh object that could reuse the address of a freed one.
"""

from dataclasses import replace

import numpy as np
import pytest

from tpjb.bearing.flexible import pad_basis_for, pad_modes_from_basis
from tpjb.config import load_bearing
from tpjb.pad.basis import PadBasis

PAPER = "config/bearings/cerda-varela-santos-2012.yaml"


@pytest.fixture(scope="module")
def coarse():
    return load_bearing(PAPER, mesh={"circumferential": 12, "axial": 4, "radial": 2})


def test_equal_content_hits_and_other_content_misses(coarse):
    basis = pad_basis_for(coarse, 1)
    first = pad_modes_from_basis(coarse, basis, 1)
    again = PadBasis.from_dataset(basis.to_dataset())          # a new object, same content
    assert again is not basis and again.fingerprint == basis.fingerprint
    assert pad_modes_from_basis(coarse, again, 1) is first
    for _ in range(3):                                          # fresh objects, other content
        other = replace(basis, modal_mass=basis.modal_mass * 2.0)
        modes = pad_modes_from_basis(coarse, other, 1)
        assert modes is not first
        np.testing.assert_array_equal(modes.mass, 2.0 * first.mass)
        del other, modes
    assert pad_modes_from_basis(coarse, basis, 1) is first
