import sys

from rotlab_hub.deploy import main

sys.exit(main())
