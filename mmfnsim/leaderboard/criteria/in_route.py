"""InRouteTest: route deviation, which ends the route (spec 4.2)."""

from __future__ import annotations

import numpy as np

from mmfnsim.jit import kernel
from mmfnsim.leaderboard.criteria.base import Criterion, Status, TickState, carla_location_text, route_arrays
from mmfnsim.leaderboard.dense_route import DenseRoute
from mmfnsim.leaderboard.statistics import Infraction


class InRouteTest(Criterion):
    """Closest dense point (2D) among ``cur .. cur + 5`` (ties: the later index).

    Deviation when that distance is >= 30 m, or when the route distance advanced while farther than
    15 m from the route exceeds 30 % of the route; then one ``route_dev`` event and FAILURE (sticky).
    """

    MAX_ROUTE_PERCENTAGE = 30.0
    WINDOW_SIZE = 5

    def __init__(self, route: DenseRoute, offroad_max: float = 30.0, name: str = "InRouteTest"):
        super().__init__(name=name)
        arrays = route_arrays(route)
        self._xy = arrays.positions[:, :2]
        self._accum = arrays.accum
        self._total = arrays.total
        self._n = len(arrays)
        self.offroad_max = float(offroad_max)
        self.offroad_min = self.offroad_max / 2
        self.current_index = 0
        self.out_route_distance = 0.0
        self.in_safe_route = True
        self.failed = False

    def update(self, tick: TickState) -> Status:
        if self.failed:
            return self._result(Status.FAILURE)
        loc = np.asarray(tick.ego_location, dtype=float)
        cur = self.current_index
        closest, shortest = _nearest_in_window(self._xy, cur, min(cur + self.WINDOW_SIZE + 1, self._n),
                                               float(loc[0]), float(loc[1]))
        off_route = True
        if shortest < self.offroad_max:
            off_route = False
            self.in_safe_route = shortest < self.offroad_min
        if closest != cur:
            if not self.in_safe_route:
                self.out_route_distance += float(self._accum[closest] - self._accum[cur])
                if self._total > 0 and 100 * self.out_route_distance / self._total > self.MAX_ROUTE_PERCENTAGE:
                    off_route = True
            self.current_index = closest
        if not off_route:
            return self._result(Status.RUNNING)
        self.failed = True
        self.events.append(Infraction("route_dev", f"Agent deviated from the route at {carla_location_text(loc)}"))
        return self._result(Status.FAILURE)


@kernel
def _nearest_in_window(xy, lo, hi, x, y):
    """The route point of [lo, hi) nearest (x, y) (ties go to the later index) and its distance."""
    best, best_d = lo, np.inf
    for i in range(lo, hi):
        dx, dy = xy[i, 0] - x, xy[i, 1] - y
        d = np.sqrt(dx * dx + dy * dy)
        if d <= best_d:
            best, best_d = i, d
    return best, best_d
