"""``python -m moorsim``: the command-line interface."""

from .cli import main

main()
