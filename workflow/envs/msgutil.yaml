# The software every rule uses: the msgutil package with its pinned
# dependencies (pyproject.toml). Only used with `--software-deployment-method conda`;
# the README's set-up installs the same into a virtual environment.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -e ../..
