"""RoutePlanner(min_distance, max_distance) of the experts and agents (mmfn-spec 1.1.3).

Frame-agnostic: nodes are 2D positions in whatever frame the caller uses (G for the AUTO expert,
W for the MMFN expert) and the ego position must be given in the same frame.
"""

from __future__ import annotations

import numpy as np

WINDOW = 128        # nodes looked at first (widened until one lies beyond max_distance)


class RoutePlanner:
    """Pops the route up to the farthest node within ``min_distance`` (looking ``max_distance`` ahead).

    ``run_step(pos)`` returns ``(position, command)`` of the node after the current one (route[1]).
    """

    def __init__(self, min_distance: float, max_distance: float):
        self.min_distance = float(min_distance)
        self.max_distance = float(max_distance)
        self.positions = np.zeros((0, 2))
        self.seg = np.zeros(0)
        self.z = np.zeros(0)
        self.commands: list = []
        self.first = 0                       # index of route[0] (popped nodes are before it)

    def set_route(self, positions, commands, z=None) -> None:
        """The nodes (K, 2) and their RoadOptions; ``z`` (K,) heights, kept for map queries."""
        self.positions = np.asarray(positions, dtype=float)[:, :2].copy()
        self.z = np.zeros(len(self.positions)) if z is None else np.asarray(z, dtype=float).reshape(-1).copy()
        self.commands = list(commands)
        self.seg = np.linalg.norm(np.diff(self.positions, axis=0), axis=1)   # seg[i] = |route[i+1] - route[i]|
        self.first = 0
        if len(self.positions) != len(self.commands) or len(self.positions) == 0:
            raise ValueError("a route needs as many commands as positions, and at least one node")

    def __len__(self) -> int:
        return len(self.positions) - self.first

    def node(self, k: int):
        """``route[k]`` as ``(position (2,), command)``."""
        i = self.first + k
        return self.positions[i], self.commands[i]

    def node_z(self, k: int) -> float:
        """Height of ``route[k]``."""
        return float(self.z[self.first + k])

    def run_step(self, pos):
        if len(self) == 1:
            return self.node(0)
        window = WINDOW
        while True:     # the nodes up to the first one beyond max_distance (the same sums as the whole route)
            p = self.positions[self.first:self.first + window]
            seg = self.seg[self.first:self.first + len(p) - 1]
            cum_before = np.empty(len(seg))                         # cum when node i is visited
            cum_before[0] = 0.0
            np.cumsum(seg[:-1], out=cum_before[1:])
            visited = cum_before <= self.max_distance               # the loop breaks once cum > max
            if not visited.all() or len(p) == len(self):
                break
            window *= 4
        n = int(np.argmin(visited)) if not visited.all() else len(visited)
        d = np.linalg.norm(p[1:1 + n] - np.asarray(pos, float)[:2], axis=1)
        ok = d <= self.min_distance
        to_pop = 0
        if ok.any():
            # the farthest node within min_distance; ties keep the first (strict '>')
            cand = np.where(ok, d, -np.inf)
            to_pop = int(np.argmax(cand)) + 1
        self.first += min(to_pop, max(len(self) - 2, 0))            # never leave fewer than 2 nodes
        return self.node(1)
