"""The RO-Map model: hallway instances, Wall objects, clique templates, features and energy.

Importing this package registers the built-in templates (see :data:`FEATURE_SETS`).
"""

from romap.model import (  # noqa: F401  (register templates)
    templates_empty,
    templates_length,
    templates_local,
    templates_recess,
    templates_rows,
    templates_wall,
)
from romap.model.instance import HallwayInstance, build_instance, build_instances
from romap.model.model import FEATURE_SETS, RomapModel, hallway_views, training_views
from romap.model.template import Template, register_template, registered_templates
from romap.model.view import LabelView
from romap.model.walls import WallStats, line_from_stats

__all__ = [
    "FEATURE_SETS",
    "HallwayInstance",
    "LabelView",
    "RomapModel",
    "Template",
    "WallStats",
    "build_instance",
    "build_instances",
    "hallway_views",
    "line_from_stats",
    "register_template",
    "registered_templates",
    "training_views",
]
