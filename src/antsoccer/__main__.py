import sys

from antsoccer.cli import main

sys.exit(main())
