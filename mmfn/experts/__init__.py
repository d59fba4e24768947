"""Privileged experts that drive the routes and label the training data (mmfn-spec 1).

``expert-auto``: the LBC/TransFuser autopilot (1.2); ``expert-mmfn``: the MMFN "multi-road rules"
expert (1.4); ``expert-forecast``: a forecast-propose-simulate-score expert, not the paper's (an
upper bound for learned drivers).  See docs/experts.md.
"""

BUILTIN_AGENTS = {
    "expert-auto": "mmfn.experts.auto_pilot:AutoPilot",
    "expert-mmfn": "mmfn.experts.mmfn_pilot:MMFNPilot",
    "expert-forecast": "mmfn.experts.forecast_pilot:ForecastPilot",
}
