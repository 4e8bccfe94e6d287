"""``python3 -m easel ARGS`` runs the easel command line's commands (render, bench, info, convert, docs,
farm status|collect) with the same option parser and code as the ``easel`` executable."""
import sys

from . import main

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
