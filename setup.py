"""Builds the compiled inner loops (msgutil.sim.kernels); everything else is in pyproject.toml."""

from Cython.Build import cythonize
from setuptools import Extension, setup

kernels = Extension(
    "msgutil.sim.kernels",
    ["src/msgutil/sim/kernels.pyx"],
    # no contraction of a * b + c into one fused multiply-add: the loops round as numpy does
    extra_compile_args=["-O3", "-ffp-contract=off"],
)

setup(ext_modules=cythonize([kernels]))
