"""mmfn.models: nn.Modules only (backbones, GPT fusion, VectorNet, GAT, heads, the six models, presets); no I/O.

Every model takes ``forward(batch: dict[str, Tensor]) -> dict[str, Tensor]`` with the compact dtypes of
mmfn.preprocess (uint8 camera / LiDAR / raster map) and converts them itself.
"""

from mmfn.models.errors import ModelError
from mmfn.models.registry import MODEL_NAMES, PRESET_NAMES, build_model, model_config, model_info, preprocess_config
from mmfn.models.resnet import load_backbone_weights, load_pretrained

__all__ = ["MODEL_NAMES", "PRESET_NAMES", "ModelError", "build_model", "load_backbone_weights", "load_pretrained",
           "model_config", "model_info", "preprocess_config"]
