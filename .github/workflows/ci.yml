# Hosted CI: the same check as the project's own CI, so that forks get it too.
# .ci/run installs the package into .venv as the README says, reruns the default
# replication, compares it with the committed results, lints the workflow,
# builds the Snakemake report and runs the tests. No system packages are
# needed: the rule graph figure is drawn with matplotlib, not Graphviz, and the
# report test uses the runner's Google Chrome.
name: CI

on:
  push:
  pull_request:
  workflow_dispatch:

jobs:
  ci:
    runs-on: ubuntu-latest
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: .ci/run
        run: bash .ci/run
