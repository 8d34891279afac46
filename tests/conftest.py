"""Shared pytest fixtures and helpers."""

# --- simulator fixtures (GP / objective / utility / mission tests) --------------------------

import numpy as np
import pytest
from threadpoolctl import threadpool_limits

from msgutil.data.field import synthetic
from msgutil.sim.gp import Hyper, Lattice

# One BLAS thread: the simulator's matrices are small, and several threads per
# process on a shared machine make the mission tests many times slower (as for the
# pipeline's jobs, see compute.blas_threads in config/README.md).
threadpool_limits(1)


def make_field(G: int, k: int, extent=(40.0, 40.0), seed: int = 0, invalid=None):
    """A small synthetic Field (msgutil.data.field.synthetic)."""
    return synthetic(G, k, extent, seed, invalid)


def corner_invalid(G: int) -> np.ndarray:
    """(G, G) mask of invalid cells: a block in one corner and two cells in the opposite one.

    Leaves every valid cell with a valid neighbour (no robot is ever stuck).
    """
    mask = np.zeros((G, G), bool)
    mask[: G // 4, : G // 3] = True
    mask[-1, -2:] = True
    return mask


SIM_HYPER = Hyper(length_scale_m=8.0, signal_var=0.05, mean=0.4, noise_var=0.05**2)


@pytest.fixture
def sim_hyper() -> Hyper:
    return SIM_HYPER


@pytest.fixture
def small_lattice() -> Lattice:
    """A 9 x 12 lattice with uneven spacing in x and y (metres)."""
    return Lattice(np.arange(12) * 1.7 + 0.3, np.arange(9) * 2.1 + 0.5, SIM_HYPER)


def kde_exponents(at: float, values: np.ndarray, bandwidth: float) -> np.ndarray:
    """(n,) the KDE's exponents -0.5 z z, z = (at - values) / bandwidth, by numpy's four
    operations in the order the objective computed them before they were compiled."""
    z = np.subtract(at, values)
    z /= bandwidth
    w = np.multiply(z, -0.5)
    w *= z
    return w
