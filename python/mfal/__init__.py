"""mfal from Python: falsify learning-based controllers by multi-fidelity
Bayesian optimisation.

    import mfal
    summary = mfal.run("campaigns/default.json", out="results/default")

    engine = mfal.Engine.box([0.0], [1.0], costs=[1, 5], options={"budget": {"iterations": 10}})
    while (request := engine.ask()) is not None:
        engine.tell(request, my_robustness(request.x, request.level, request.seed))

Errors: mfal.InputError (a ValueError; bad input, the message names the file
and the JSON pointer) and mfal.RunError (a RuntimeError).
"""

from ._mfal import (  # noqa: F401
    Campaign,
    Engine,
    InputError,
    Model,
    Request,
    RunError,
    System,
    __version__,
    load_campaign,
    plugin_problems,
    plugins,
    run,
    summary_text,
)

__all__ = ["Campaign", "Engine", "InputError", "Model", "Request", "RunError", "System", "load_campaign",
           "plugin_problems", "plugins", "run", "summary_text"]
