"""Learned drivers: the PID agent (mmfn-spec 5) and one leaderboard agent per trained model.

``mmfn-eval --agent mmfn-vectornet --agent-config CKPT_DIR`` (see :mod:`mmfn.agents.model_agent`).
"""

BUILTIN_AGENTS = {
    "mmfn-image": "mmfn.agents.model_agent:MMFNImageAgent",
    "mmfn-vectornet": "mmfn.agents.model_agent:MMFNVectorNetAgent",
    "mmfn-radar": "mmfn.agents.model_agent:MMFNRadarAgent",
    "transfuser": "mmfn.agents.model_agent:TransFuserAgent",
    "aim": "mmfn.agents.model_agent:AIMAgent",
    "cilrs": "mmfn.agents.model_agent:CILRSAgent",
}
