import sys

from delta_cli import main

sys.exit(main())
