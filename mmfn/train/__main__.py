"""``python -m mmfn.train`` (and ``torchrun ... -m mmfn.train``): the ``mmfn-train`` command."""

from mmfn.train.cli import main

main()
