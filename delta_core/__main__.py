import sys

from delta_core.cli import main

sys.exit(main())
