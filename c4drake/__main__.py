"""`python3 -m c4drake ...`: the same as the `c4drake` command."""
import sys

from c4drake.cli import main

sys.exit(main())
