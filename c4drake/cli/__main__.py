"""`python3 -m c4drake.cli ...`: the same as the `c4drake` command."""
import sys

from c4drake.cli import main

sys.exit(main())
