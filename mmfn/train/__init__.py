"""MMFN training: datasets over mmfn-collect folders, the preprocessed cache, the loop, checkpoints, mmfn-train."""
