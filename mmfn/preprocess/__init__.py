"""Pure numpy preprocessing (mmfn-spec 3): a saved frame or a driving agent's sensor data -> model inputs.

Entry point :func:`mmfn.preprocess.sample.frame_inputs` with a :class:`~mmfn.preprocess.config.PreprocessConfig`
(:data:`~mmfn.preprocess.config.PAPER`, :data:`~mmfn.preprocess.config.CPU`).  Images stay uint8 and
LiDAR counts uint8: every conversion to float happens inside the models.
"""

from mmfn.preprocess.config import CPU, PAPER, PREPROCESS_VERSION, TF_GRID, LidarGrid, PreprocessConfig
from mmfn.preprocess.sample import INPUT_NAMES, frame_inputs, input_spec

__all__ = ["CPU", "INPUT_NAMES", "PAPER", "PREPROCESS_VERSION", "TF_GRID", "LidarGrid", "PreprocessConfig",
           "frame_inputs", "input_spec"]
