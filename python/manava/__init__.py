"""manava: socially intelligent robot reasoning from Python.

Load a scene, move its entities and agents, ask what each agent might see and reach and with
which effort (Mightability Analysis), turn a scene or a stream into facts and beliefs (situation
assessment), ask for affordances, plan a manipulation task, plan a socially-aware path on a map,
run the robot guide.
Units are SI (m, rad); arrays are numpy float64. See docs/python.md and examples/python/.
"""

from ._manava import (  # noqa: F401
    InputError,
    Scene,
    __version__,
    data_dir,
    default_scene_path,
    load_scene,
    set_data_dir,
)

try:  # layers left out of the build (MANAVA_SKIP_LAYERS) are absent here too
    from ._manava import LeastEffort, PerspectiveEngine  # noqa: F401
except ImportError:  # pragma: no cover
    pass
try:
    from ._manava import SituationAssessor, assess, situation_params  # noqa: F401
except ImportError:  # pragma: no cover
    pass
try:
    from ._manava import agent_affordances, task_affordance, task_names  # noqa: F401
except ImportError:  # pragma: no cover
    pass
try:
    from ._manava import plan_task  # noqa: F401
except ImportError:  # pragma: no cover
    pass
try:
    from ._manava import PathPlan, SocialPlanner  # noqa: F401
except ImportError:  # pragma: no cover
    pass
try:
    from ._manava import guide_behaviours, run_guide  # noqa: F401
except ImportError:  # pragma: no cover
    pass
