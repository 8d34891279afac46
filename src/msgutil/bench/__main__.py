"""``python -m msgutil.bench``: the bench command, or one subprocess worker (``--worker SPEC``)."""

import argparse
import json
import sys

from msgutil.bench.command import add_arguments, command
from msgutil.bench.workers import worker

if len(sys.argv) == 3 and sys.argv[1] == "--worker":
    print(json.dumps(worker(json.loads(sys.argv[2]))), flush=True)
    sys.exit(0)
parser = argparse.ArgumentParser(prog="python -m msgutil.bench", description=sys.modules["msgutil.bench.command"].__doc__)
add_arguments(parser)
sys.exit(command(parser.parse_args()))
