"""Built-in arm models and model specifications."""

from swivel.models.human_arm import human_arm, seed_arm
from swivel.models.kuka import kuka_iiwa
from swivel.models.registry import BUILTIN_MODEL_IDS, HUMAN_MODEL_IDS, builtin_model, inline_model, load_model

__all__ = [
    "BUILTIN_MODEL_IDS",
    "HUMAN_MODEL_IDS",
    "builtin_model",
    "human_arm",
    "inline_model",
    "kuka_iiwa",
    "load_model",
    "seed_arm",
]
