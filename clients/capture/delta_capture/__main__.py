import sys

from delta_capture.cli import main

sys.exit(main())
