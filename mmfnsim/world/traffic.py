"""NPC traffic like CARLA's Traffic Manager in autopilot, updated vectorised over all NPCs.

Each NPC is a point on a lane (lane, arc length ``s`` of its box centre, speed) with a plan of the
next ``PLAN`` lanes drawn at random from the successors with the World's Generator (so a random
branch at every junction).  One tick (:meth:`TrafficManager.step`):

1. *Leaders*: every NPC and every other road user projected onto a lane is an occupant; sorting
   occupants by a global arc-length key gives each NPC its same-lane leader, the first occupant of
   each lane gives leaders across lane boundaries (two lanes ahead) and on *sibling* junction
   lanes.  Non-NPC road users (the ego, scenario vehicles, walkers, props) are also tested
   geometrically against each NPC's path ahead.
2. *Junctions*: an NPC that is first in its lane and about to enter a junction requests its whole
   path through it (every junction lane up to the exit lane).  A request is granted when its light
   is green (or yellow and too close to stop), any stop sign was served, no vehicle is on or has
   reserved a lane conflicting with the path, no conflicting request has priority (first come,
   first served) and the exit lane has room for it ("keep out of junctions you cannot leave").
   Ungranted requests stop at the stop line / junction entrance; no NPC enters a junction lane it
   has not reserved.
3. *IDM* car following toward min(speed limit x 0.7, curvature cap); the step is clipped so that
   no NPC moves past its leader's rear or a stop line it must respect.
4. Lane transitions at lane ends, positions from the lane samples (plus the sideways offset
   ``lat`` of an NPC changing lanes, which decays as it drives).

Deadlock resolution (the situations CARLA's TM gets out of, see docs/world.md):

* stationary road users that are not NPCs (controlled vehicles, props) are judged by their box:
  every NPC's swept path (its box along its lane plan) is tested against them, so a parked car
  beside the path, or one that projects onto a lane the NPC does not really sweep, blocks nothing;
* a junction request that has waited ``deadlock_wait`` seconds ignores the lane conflicts of
  stationary non-NPC road users whose box is clear of its swept path; an NPC inside a junction
  blocks a conflicting path only while the conflict zone is not yet behind its rear; an NPC that
  stands ``stale_reservation`` seconds before its junction entrance gives its reservation back;
* an NPC behind a stationary obstacle (a prop, or a controlled vehicle still for ``lc_wait`` s)
  changes to a free same-direction neighbour lane (CARLA TM's lane change around an obstacle): it
  moves to the new lane at once with a sideways offset and still occupies the old one until it is
  close to the new centre;
* last resort (CARLA TM's removal of vehicles idle too long): an NPC that has not made
  ``progress`` metres for ``stuck_after`` seconds (``blocked_after`` behind a stationary non-NPC
  it cannot pass; waiting at a red light does not count) is respawned on a free lane far from
  every controlled vehicle, one at most every ``respawn_interval`` seconds (``blocked_interval``
  for those behind a stationary non-NPC).

Defaults: speed 70 % of the limit (CARLA TM ``global_percentage_speed_difference`` = 30 %), IDM
a = 2.0 m/s^2, b = 3.0 m/s^2, T = 1.0 s, s0 = 2.0 m (chosen, not CARLA's).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mmfnsim.world.snapshot import LightState
from mmfnsim.world.traffic_kernels import (
    INF,
    NPC,
    PROP,
    VEHICLE,
    WALKER,
    idm_step,
    junction_holds,
    junction_stops,
    lane_leaders,
    lane_occupants,
    lane_poses,
    motion_rates,
    nearest_hits,
    path_conflicts,
    plan_paths,
    probe_pairs,
    swept_hits,
    yield_to_earlier,
)

JUNCTION_HORIZON = 40.0   # m: NPCs farther from a junction entrance skip the junction rules
PLAN = 16            # lanes of look-ahead plan per NPC (Town05's longest junction chain is 13 lanes)
LEVEL_GAP = 2.5      # m: road users further apart in height are on different levels (bridges)
SWEEP_STEP = 0.5     # m between the box positions of a swept-path test ahead of an NPC
SWEEP_LANES = 8      # plan lanes a short swept path may run through
CLOCK_TICKS = 10     # ticks between updates of the standing and idle clocks
CONFLICT_BEHIND = 1.5  # m a conflict zone must lie behind an NPC's rear before the NPC stops blocking it


@dataclass(frozen=True)
class TrafficConfig:
    speed_factor: float = 0.7      # CARLA TM default: 30 % below the speed limit
    a_max: float = 2.0
    b_comf: float = 3.0
    b_max: float = 8.0             # emergency braking
    headway: float = 1.0
    s0: float = 2.0
    delta: float = 4.0
    lookahead: float = 60.0
    request_margin: float = 8.0    # request a junction this far beyond comfortable stopping + 2 s headway
    exit_gap: float = 2.5
    stop_sign_wait: float = 1.0    # seconds at rest at a stop line before requesting
    probe_range: float = 20.0      # geometric check of non-NPC road users ahead
    replan_after: int = 100        # ticks waiting for a full exit lane before trying another branch
    # deadlock resolution
    still_speed: float = 0.1       # m/s: slower road users count as stationary
    path_margin: float = 0.3       # m of lateral clearance in swept-path tests
    deadlock_wait: float = 3.0     # s a request waits before stationary non-NPCs count by their box only
    stale_reservation: float = 3.0  # s a reserved NPC may stand before its junction before giving it back
    lc_range: float = 25.0         # m: a stationary obstacle this close ahead may be passed
    lc_wait: float = 3.0           # s behind a stationary controlled vehicle before passing it (props: 0)
    lc_standoff: float = 4.0       # m of extra gap kept to a stationary obstacle that may be passed
    lc_angle: float = 0.35         # rad: heading of the sideways move of a lane change
    lc_creep: float = 0.4          # m/s of sideways move on top, so that a slow NPC completes it
    lc_front_gap: float = 4.0      # m of gap to the new leader (plus 1 s at the NPC's speed)
    lc_rear_gap: float = 5.0       # m of gap to the new follower (plus 1.5 s at its speed)
    progress: float = 25.0         # m an NPC must move for its idle clock to restart (> a truck and its gap)
    stuck_after: float = 90.0      # s idle before a respawn (CARLA TM BLOCKED_TIME_THRESHOLD)
    blocked_after: float = 60.0    # s idle behind a stationary non-NPC it cannot pass
    respawn_interval: float = 10.0  # s between respawns (CARLA TM DELTA_TIME_BETWEEN_DESTRUCTIONS)
    blocked_interval: float = 2.0   # s between respawns of NPCs behind a stationary non-NPC
    respawn_clearance: float = 60.0  # m from every controlled vehicle to a respawn point


class TrafficManager:
    """State of every NPC vehicle (struct of arrays, rows in spawn order)."""

    def __init__(self, network, rng: np.random.Generator, config: TrafficConfig | None = None,
                 light_of_lane: np.ndarray | None = None, stop_of_lane: np.ndarray | None = None,
                 sign_of_lane: np.ndarray | None = None):
        self.net = network
        self.rng = rng
        self.cfg = config or TrafficConfig()
        n_l = len(network)
        self.light_of_lane = np.full(n_l, -1, np.int64) if light_of_lane is None else light_of_lane
        self.stop_of_lane = network.length.copy() if stop_of_lane is None else stop_of_lane
        self.sign_of_lane = np.zeros(n_l, bool) if sign_of_lane is None else sign_of_lane
        # routing graph without doomed lanes
        ok = ~network.doomed[network.succ_idx] if len(network.succ_idx) else np.zeros(0, bool)
        lists = [network.succ_idx[network.succ_ptr[i]:network.succ_ptr[i + 1]][ok[network.succ_ptr[i]:
                                                                                    network.succ_ptr[i + 1]]]
                 for i in range(n_l)]
        self._ok_ptr = np.r_[0, np.cumsum([len(x) for x in lists])].astype(np.int64)
        self._ok_idx = np.concatenate(lists).astype(np.int64) if lists and self._ok_ptr[-1] else \
            np.zeros(1, np.int64)
        self._ok_n = np.diff(self._ok_ptr)
        # per-lane arrays with a sentinel last row, so that lane -1 (no lane) indexes the sentinel
        self._len = np.r_[network.length, INF]
        self._off = np.r_[network.offset, 0.0]
        self._jl = np.r_[network.jl, -1]
        self._cap = np.r_[np.minimum(network.speed * self.cfg.speed_factor, network.curve_speed), INF]
        self._side = np.r_[network.has_side, False]
        self._f_rear_buf = np.full(n_l + 1, INF)
        self._f_v_buf = np.zeros(n_l + 1)
        self._f_idx_buf = np.zeros(n_l + 1, np.int64)
        self._f_sib_buf = np.full(n_l + 1, INF)
        sib_n = np.diff(network.sib_ptr)
        self._sib_lanes = np.flatnonzero(sib_n > 0)
        self._sib_starts = network.sib_ptr[:-1][self._sib_lanes]
        self._n_sib = len(network.sib_idx)
        self._any_light = bool((self.light_of_lane >= 0).any())
        self._idm_k = 1.0 / (2.0 * np.sqrt(self.cfg.a_max * self.cfg.b_comf))
        self._brake_k = 1.0 / (2.0 * self.cfg.b_comf)
        self._tan_lc = float(np.tan(self.cfg.lc_angle))
        # conflict-zone ends (plus the margin) of conflicting junction-lane pairs, -INF for no conflict
        self._zone_end = np.where(network.conflict, network.conflict_end + CONFLICT_BEHIND, -INF)
        self._dead_ends = bool((self._ok_n == 0).any())
        self._no_lanes = np.zeros(0, np.int64)
        self._no_floats = np.zeros(0)
        self._G = np.zeros((6, 0))
        self._V = np.zeros((6, 0))
        self._respawn_pts = None
        self._sweep_memo: dict = {}
        self._last_respawn = -INF
        self._lat_active = self._any_bound = self._any_want = False     # any lane change / static bound / want
        self._empty()
        self.red_light_crossings: list[tuple[int, int, int]] = []     # (frame, npc id, light row)
        self.respawns: list[tuple[int, int, tuple, tuple]] = []        # (frame, npc id, (x, y) from, to)
        self.lane_changes: list[tuple[int, int, int, int]] = []       # (frame, npc id, lane from, lane to)
        self.frame = 0
        self.time = 0.0

    _FIELDS = ("ids", "lane", "s", "v", "plan", "res", "half_len", "half_w", "extent", "x", "y", "z", "yaw",
               "vx", "vy", "ax", "ay", "yaw_rate", "prev_x", "prev_y", "prev_yaw", "wait_since",
               "stopped_for", "sign_done", "in_physics", "speed_mult", "curv", "radius", "stop_abs", "fresh",
               "lat", "lc_from", "lc_ds", "still_t", "idle_t", "anchor_x", "anchor_y", "light_hold", "bound_static",
               "bound_t", "bound_kind", "_lc_want", "_cos", "_sin")

    def _empty(self) -> None:
        f = np.zeros(0)
        i = np.zeros(0, np.int64)
        self.ids, self.lane, self.wait_since, self.lc_from, self.bound_kind = i, i, i, i, i
        self.plan = np.zeros((0, PLAN), np.int64)       # upcoming lanes, -1 after a dead end
        self.res = np.zeros((0, PLAN), bool)            # plan entries this NPC has reserved
        self.s = self.v = self.half_len = self.half_w = self.x = self.y = self.z = self.yaw = f
        self.vx = self.vy = self.ax = self.ay = self.yaw_rate = self.prev_x = self.prev_y = self.prev_yaw = f
        self.stopped_for = self.speed_mult = self.curv = self.radius = self.stop_abs = f
        self.lat = self.lc_ds = self.still_t = self.idle_t = self.anchor_x = self.anchor_y = self.bound_t = f
        self.sign_done = self.in_physics = self.fresh = self.light_hold = self.bound_static = np.zeros(0, bool)
        self._lc_want = np.zeros(0, bool)               # NPCs that look for a neighbour lane
        self.extent = np.zeros((0, 3))
        self.type_ids: list[str] = []
        self._cos = self._sin = f                        # heading of the lane under each NPC

    def __len__(self) -> int:
        return len(self.ids)

    @property
    def next1(self) -> np.ndarray:
        return self.plan[:, 0]

    @property
    def next2(self) -> np.ndarray:
        return self.plan[:, 1]

    def _fill_plan(self, lane: int) -> np.ndarray:
        plan = np.full(PLAN, -1, np.int64)
        cur = int(lane)
        for k in range(PLAN):
            cur = plan[k] = self._choose_one(cur)
        return plan

    def _grow(self, n: int) -> np.ndarray:
        self._G = np.zeros((6, n))
        self._V = np.zeros((6, n))
        return self._G

    # -- membership -----------------------------------------------------------------------------
    def _choose(self, lanes: np.ndarray) -> np.ndarray:
        """A random non-doomed successor of each lane (-1 at dead ends), from the World Generator."""
        lanes = np.asarray(lanes, np.int64)
        out = np.full(len(lanes), -1, np.int64)
        valid = lanes >= 0
        if not valid.any():
            return out
        lv = lanes[valid]
        n = self._ok_n[lv]
        u = self.rng.random(len(lv))
        k = np.minimum((u * n).astype(np.int64), np.maximum(n - 1, 0))
        pick = self._ok_idx[np.minimum(self._ok_ptr[lv] + k, len(self._ok_idx) - 1)]
        out[valid] = np.where(n > 0, pick, -1)
        return out

    def _choose_one(self, lane: int) -> int:
        """:meth:`_choose` of one lane (the same draw from the Generator)."""
        if lane < 0:
            return -1
        n = int(self._ok_n[lane])
        u = self.rng.random()
        if n <= 0:
            return -1
        return int(self._ok_idx[min(int(self._ok_ptr[lane]) + min(int(u * n), n - 1), len(self._ok_idx) - 1)])

    def add(self, actor_id: int, bp, lane: int, s: float, speed: float = 0.0) -> None:
        """Add an NPC at arc length ``s`` of network lane ``lane``."""
        plan = self._fill_plan(lane)
        x, y, z, yaw, curv = self.net.sample(np.array([lane]), np.array([s]))
        vals = dict(ids=actor_id, lane=lane, s=s, v=speed, half_len=bp.extent[0],
                    half_w=bp.extent[1], x=x[0], y=y[0], z=z[0], yaw=yaw[0], vx=speed * np.cos(yaw[0]),
                    vy=speed * np.sin(yaw[0]), ax=0.0, ay=0.0, yaw_rate=0.0, prev_x=x[0], prev_y=y[0],
                    prev_yaw=yaw[0], wait_since=-1, stopped_for=0.0, sign_done=False,
                    in_physics=False, speed_mult=1.0, curv=curv[0], stop_abs=INF, fresh=True,
                    lat=0.0, lc_from=-1, lc_ds=0.0, still_t=0.0, idle_t=0.0, anchor_x=x[0], anchor_y=y[0],
                    light_hold=False, bound_static=False, bound_t=0.0, bound_kind=NPC, _lc_want=False,
                    _cos=np.cos(yaw[0]), _sin=np.sin(yaw[0]))
        for name, val in vals.items():
            setattr(self, name, np.append(getattr(self, name), val))
        self.extent = np.vstack([self.extent, bp.extent])
        self.radius = np.append(self.radius, float(np.hypot(bp.extent[0], bp.extent[1])))
        self.plan = np.vstack([self.plan, plan])
        self.res = np.vstack([self.res, np.zeros(PLAN, bool)])
        self.type_ids.append(bp.type_id)

    def add_at(self, actor_id: int, bp, x: float, y: float, yaw: float, speed: float = 0.0) -> None:
        """Add an NPC at the lane point nearest (x, y) whose direction agrees with ``yaw``."""
        lane, s = self.net.project_heading(np.array([x]), np.array([y]), np.array([yaw]))
        self.add(actor_id, bp, int(lane[0]), float(s[0]), speed)

    def remove(self, actor_id: int) -> None:
        keep = self.ids != actor_id
        row = int(np.flatnonzero(~keep)[0])
        for name in self._FIELDS:
            setattr(self, name, getattr(self, name)[keep])
        del self.type_ids[row]

    def row(self, actor_id: int) -> int:
        hits = np.flatnonzero(self.ids == actor_id)
        if not hits.size:
            raise KeyError(actor_id)
        return int(hits[0])

    def pose(self, actor_id: int) -> tuple[float, float, float, float, float]:
        r = self.row(actor_id)
        return float(self.x[r]), float(self.y[r]), float(self.z[r]), float(self.yaw[r]), float(self.v[r])

    def teleport(self, actor_id: int, x: float, y: float, yaw: float) -> None:
        r = self.row(actor_id)
        lane, s = self.net.project_heading(np.array([x]), np.array([y]), np.array([yaw]))
        self._place(np.array([r]), lane, s, keep_speed=True)

    def _place(self, rows: np.ndarray, lane: np.ndarray, s: np.ndarray, keep_speed: bool) -> None:
        """Put ``rows`` on the lane centre at (lane, s) with fresh plans and no junction, lane-change
        or idle state."""
        self.lane[rows], self.s[rows] = lane, s
        for r in rows:
            self.plan[r] = self._fill_plan(int(self.lane[r]))
        self.res[rows] = False
        self.fresh[rows] = True
        self.wait_since[rows] = -1
        self.sign_done[rows] = False
        self.stopped_for[rows] = 0.0
        self.stop_abs[rows] = INF
        self.lat[rows], self.lc_from[rows], self.lc_ds[rows] = 0.0, -1, 0.0
        self.still_t[rows] = self.idle_t[rows] = self.bound_t[rows] = 0.0
        self.bound_static[rows] = self._lc_want[rows] = False
        if not keep_speed:
            self.v[rows] = 0.0
            self.vx[rows] = self.vy[rows] = self.ax[rows] = self.ay[rows] = self.yaw_rate[rows] = 0.0
        px, py, pz, pyaw, curv = self.net.sample(self.lane[rows], self.s[rows])
        pyaw = np.mod(pyaw + np.pi, 2 * np.pi) - np.pi
        self.x[rows], self.y[rows], self.z[rows], self.yaw[rows], self.curv[rows] = px, py, pz, pyaw, curv
        self.prev_x[rows], self.prev_y[rows], self.prev_yaw[rows] = px, py, pyaw
        self.anchor_x[rows], self.anchor_y[rows] = px, py
        self._cos[rows], self._sin[rows] = np.cos(pyaw), np.sin(pyaw)

    # -- one tick -------------------------------------------------------------------------------
    def step(self, dt: float, world) -> None:
        n = len(self.ids)
        self.frame += 1
        self.time += dt
        if n == 0:
            return
        cfg, net = self.cfg, self.net
        obs = world._obstacles()
        m = 0 if obs is None else len(obs[0])
        if m and self._any_want and self.frame % 5 == 0:
            self._change_lanes(self._lc_want.nonzero()[0], obs, world.frame)
        lane, s, v = self.lane, self.s, self.v
        front = s + self.half_len
        to_end = self._len[lane] - front
        plan = self.plan
        n1, n2 = plan[:, 0], plan[:, 1]
        G = self._G[:, :n] if self._G.shape[1] >= n else self._grow(n)
        V = self._V[:, :n]

        # -- occupants of lanes: NPCs, other road users projected onto lanes, and the old lane of
        # NPCs half-way through a lane change
        shadow = (self.lc_from >= 0).nonzero()[0] if self._lat_active else self._no_lanes
        if m:
            ox, oy, oz, oyaw, oex, oey, ovx, ovy = obs
            okind = self._obstacle_kinds(world, m)
            o_lane, o_s, o_d = net.project(ox, oy)
            _, _, lz, lyaw, _ = net.sample(o_lane, o_s)
        else:
            okind = o_lane = self._no_lanes
            o_s = o_d = lz = lyaw = oz = oex = oey = ovx = ovy = self._no_floats
        (occ_lane, occ_kind), (occ_s, occ_rear, occ_v), (o_idx, o_lane) = lane_occupants(
            lane, s, self.half_len, v, shadow, self.lc_from, self.lc_ds, o_lane, o_s, o_d, net.width, lz, lyaw, oz,
            oex, oey, ovx, ovy, okind, LEVEL_GAP)
        # leaders on the same lane, the next two plan lanes and sibling junction lanes (rows 0-3); with
        # other road users, stationary vehicles and props close ahead count by their box (row 4 below),
        # not by the lane they project onto
        has_lead, bound_kind = lane_leaders(
            occ_lane, occ_s, occ_rear, occ_v, occ_kind, lane, front,
            to_end, n1, n2, self._len, self._off, self._jl, self._f_rear_buf, self._f_v_buf, self._f_idx_buf,
            self._f_sib_buf, net.sib_idx, net.sib_overlap, self._sib_lanes, self._sib_starts, G, V, bool(m),
            cfg.still_speed, cfg.probe_range - 8.0)
        on_j = self._jl[lane] >= 0
        if m:
            bound_kind[4] = self._probe(G, V, obs, okind)

        # -- junction requests, lights, stop signs (row 5: distance to where the NPC must stop).
        # Evaluated for every NPC on even ticks and when a light changed, otherwise only for NPCs
        # that changed lane since; in between the stop point stays where it was.
        full = self.frame % 2 == 0 or world._lights_changed
        rows = None if full else self.fresh.nonzero()[0]
        if full or rows.size:
            jobs = (obs, o_lane, o_idx) if m else None
            self._junction_rules(dt, world, front, to_end, has_lead, n1, on_j, jobs, rows)
            self.fresh[:] = False
        G[5] = self.stop_abs - front

        # -- IDM toward min(limit, curvature caps) behind the closest constraint
        (v_new, ds, held), static, kind = idm_step(
            G, V, bound_kind, bool(m), v, lane, n1, on_j, to_end, self._cap, self.speed_mult, self._side,
            self.bound_t, dt, cfg.still_speed, cfg.lc_range, cfg.lc_standoff, cfg.b_max, cfg.b_comf, cfg.s0,
            cfg.headway, self._idm_k, cfg.a_max)
        if m:
            self.bound_static, self.bound_kind, self.bound_t = static, kind, held
            self._any_bound = True
        elif self._any_bound:
            self.bound_static = np.zeros(n, bool)
            self.bound_t = np.zeros(n)
            self._any_bound = False
        if self._any_light:
            self._check_red_crossing(front, front + ds, lane, world)
        s_new = s + ds
        lat_any = self._lat_active

        # -- lane transitions (a short lane can be passed within one tick)
        self.prev_x, self.prev_y, self.prev_yaw = self.x, self.y, self.yaw
        over = s_new > self._len[lane]
        if np.count_nonzero(over):
            lane_new = lane.copy()
            while np.count_nonzero(over):
                nxt = self.plan[:, 0]
                # never enter a junction lane without a reservation (hard guarantee) or half-way
                # through a lane change, stop at dead ends
                into_j = (self._jl[nxt] >= 0) & (self._jl[lane_new] < 0)
                barred = over & ((into_j & ~self.res[:, 0]) | (nxt < 0))
                if lat_any:
                    barred |= over & into_j & (np.abs(self.lat) > 0.5)
                if np.count_nonzero(barred):
                    end = np.where(lane_new == lane, np.maximum(self._len[lane_new] - self.half_len, s),
                                   self._len[lane_new])
                    s_new = np.where(barred, np.minimum(s_new, end), s_new)
                    v_new = np.where(barred, np.where(lane_new == lane, np.minimum(v_new, (s_new - s) / dt), 0.0),
                                     v_new)
                idx = (over & ~barred).nonzero()[0]
                if idx.size == 0:
                    break
                s_new[idx] -= self._len[lane_new[idx]]
                lane_new[idx] = self.plan[idx, 0]
                self.plan[idx, :-1] = self.plan[idx, 1:]
                self.plan[idx, -1] = self._choose(self.plan[idx, -2])
                self.res[idx, :-1] = self.res[idx, 1:]
                self.res[idx, -1] = False
                self.sign_done[idx] = False
                self.stopped_for[idx] = 0.0
                self.fresh[idx] = True
                if lat_any:
                    self.lc_from[idx] = -1             # the old lane of a lane change stays behind
                over = s_new > self._len[lane_new]
            lane = lane_new
        self.lane, self.s, self.v = lane, s_new, v_new
        x, y, z, yaw, curv = net.sample(lane, s_new)
        c, sn, vx, vy = lane_poses(yaw, v_new)           # wraps yaw in place; rows of one block
        self._cos, self._sin = c, sn
        if lat_any:
            x, y, yaw, vx, vy = self._lateral(dt, v_new * dt, x, y, yaw, vx, vy, c, sn)
        self.ax, self.ay, self.yaw_rate = motion_rates(vx, vy, yaw, self.vx, self.vy, self.yaw, dt)
        self.x, self.y, self.z, self.yaw, self.vx, self.vy, self.curv = x, y, z, yaw, vx, vy, curv

        if self.frame % CLOCK_TICKS == 0:
            self._clocks(CLOCK_TICKS * dt)
        if m:
            wait = np.where(self.bound_kind == PROP, 0.0, cfg.lc_wait)
            self._lc_want = self.bound_static & (self.bound_t >= wait) & self._side[lane] & \
                (self.lc_from < 0) & (self.lat == 0.0) & (self._jl[lane] < 0)
            self._any_want = bool(np.count_nonzero(self._lc_want))
        elif self._any_want:
            self._lc_want = np.zeros(n, bool)
            self._any_want = False
        if self.frame % (2 * CLOCK_TICKS) == 0:
            self._respawn_stuck(world, obs)

    def _clocks(self, elapsed: float) -> None:
        """Standing and idle clocks, sampled every ``CLOCK_TICKS`` ticks.  The idle clock (CARLA TM's
        idle time) starts when an NPC stops and runs until the NPC is ``progress`` m away from where it
        stopped; waiting at a red light restarts it (unless a stationary non-NPC holds the NPC anyway)."""
        cfg = self.cfg
        still = self.v < cfg.still_speed
        self.still_t = np.where(still, self.still_t + elapsed, 0.0)
        counting = (self.idle_t > 0.0) | still
        self.anchor_x = np.where(counting, self.anchor_x, self.x)
        self.anchor_y = np.where(counting, self.anchor_y, self.y)
        dx, dy = self.x - self.anchor_x, self.y - self.anchor_y
        moved = dx * dx + dy * dy >= cfg.progress * cfg.progress
        reset = counting & (moved | (self.light_hold & ~self.bound_static))
        self.idle_t = np.where(counting & ~reset, self.idle_t + elapsed, 0.0)
        if np.count_nonzero(reset):
            self.anchor_x = np.where(reset, self.x, self.anchor_x)
            self.anchor_y = np.where(reset, self.y, self.anchor_y)

    # -- road users that are not NPCs ------------------------------------------------------------
    @staticmethod
    def _obstacle_kinds(world, m: int) -> np.ndarray:
        """VEHICLE / WALKER / PROP of each row of ``world._obstacles()`` (controlled vehicles, walkers,
        then solid props)."""
        nf, nw = len(world.fleet), len(world.walkers)
        kind = np.full(m, PROP, np.int64)
        kind[:nf] = VEHICLE
        kind[nf:nf + nw] = WALKER
        return kind

    def _probe(self, G, V, obs, okind) -> np.ndarray:
        """Row 4: the first non-NPC road user in each NPC's path within ``probe_range``; returns the
        kind of that road user per NPC (NPC where none).

        Moving road users and walkers are tested against a parabola along the NPC's heading and
        curvature (conservative); stationary vehicles and props against the NPC's swept path (its box
        along its lane plan, with ``path_margin``), so that they block only what they really touch.
        """
        cfg = self.cfg
        n = len(self.ids)
        kind_out = np.full(n, NPC)
        ox, oy, oz, oyaw, oex, oey, ovx, ovy = obs
        c, sn = self._cos, self._sin
        (pi, pj), (hit, sweep), (gp, reach) = probe_pairs(
            self.x, self.y, self.z, c, sn, self.curv, self.lat, self.half_w, self.half_len, self.radius, ox, oy,
            oz, oyaw, oex, oey, ovx, ovy, okind == WALKER, cfg.probe_range, cfg.still_speed, self._tan_lc,
            LEVEL_GAP, cfg.path_margin, SWEEP_STEP)
        if np.count_nonzero(sweep):
            q = sweep.nonzero()[0]
            d_hit = self._sweep_cached("probe", pi[q], pj[q], ox, oy, oyaw, oex, oey,
                                       np.minimum(reach[q], cfg.probe_range), reach[q] > cfg.probe_range)
            gp[q] = d_hit - SWEEP_STEP
            hit[q] = d_hit < INF
        nearest_hits(pi, pj, hit, gp, ovx, ovy, okind, c, sn, G[4], V[4], kind_out)
        return kind_out

    def _sweep_cached(self, slot, rows, cols, ox, oy, oyaw, oex, oey, reach, capped) -> np.ndarray:
        """:meth:`_sweep` of NPC ``rows`` against obstacles ``cols``, reusing the result of the same caller
        (``slot``) from an earlier tick while the NPC keeps its lane, plan and offset and the obstacle
        its pose: a hit stays where it was along the path (its distance shrinks by what the NPC
        drove), no hit stays no hit unless the sweep was cut short (``capped``)."""
        key = np.column_stack([self.ids[rows].astype(float), cols.astype(float), self.lane[rows].astype(float),
                               self.plan[rows, :4].astype(float), self.lat[rows], np.round(ox[cols], 2),
                               np.round(oy[cols], 2), np.round(oyaw[cols], 3)])
        keys = np.ascontiguousarray(key).view(np.dtype((np.void, key.dtype.itemsize * key.shape[1]))).ravel().tolist()
        s_now = self.s[rows].tolist()
        capped = np.broadcast_to(np.asarray(capped, bool), rows.shape).tolist()
        prev = self._sweep_memo.get(slot, {})
        memo: dict[bytes, tuple[float, float, bool]] = {}      # key -> (s, distance, capped) when swept
        out = np.empty(len(rows))
        todo = []
        for q, kq in enumerate(keys):
            hit = prev.get(kq)
            if hit is not None:
                ps, pd, pc = hit
                if pd < INF and pd - (s_now[q] - ps) >= SWEEP_STEP:
                    out[q] = pd - (s_now[q] - ps)
                    memo[kq] = hit
                    continue
                if pd >= INF and not pc:
                    out[q] = INF
                    memo[kq] = hit
                    continue
            todo.append(q)
        if todo:
            t = np.array(todo)
            c = cols[t]
            found = self._sweep(rows[t], ox[c], oy[c], oyaw[c], oex[c], oey[c], reach[t])
            for q, d in zip(todo, found.tolist()):
                out[q] = d
                memo[keys[q]] = (s_now[q], d, capped[q])
        self._sweep_memo[slot] = memo
        return out

    def _sweep(self, rows, ox, oy, oyaw, oex, oey, reach) -> np.ndarray:
        """Distance ahead (along the plan) of the first pose of each NPC in ``rows`` whose box, widened
        by ``path_margin``, overlaps the given box (one box per row); INF when none within ``reach``
        (a scalar or one per row).  See :func:`~mmfnsim.world.traffic_kernels.swept_hits`."""
        net = self.net
        reach = np.ascontiguousarray(np.broadcast_to(np.asarray(reach, float), rows.shape))
        return swept_hits(rows, ox, oy, oyaw, oex, oey, reach, self.x, self.y, self.s, self.lat, self.lane,
                          self.plan, self.radius, self.half_len, self.half_w, self._len, net.key, net._seg,
                          net.offset, net.start, net._last_seg, self.cfg.path_margin, SWEEP_STEP, self._tan_lc,
                          2.0 * self.cfg.probe_range, SWEEP_LANES)

    # -- lane changes ---------------------------------------------------------------------------
    def _lateral(self, dt, ds, x, y, yaw, vx, vy, c, sn):
        """Move lane-changing NPCs toward their lane centre: ``lc_angle`` of the forward step plus a
        creep; poses, headings and velocities with the sideways part."""
        lat = self.lat
        mag = np.abs(lat)
        step = np.minimum(mag, ds * self._tan_lc + self.cfg.lc_creep * dt)
        new = np.sign(lat) * (mag - step)
        new[np.abs(new) < 0.02] = 0.0
        done = (self.lc_from >= 0) & (np.abs(new) < 0.5)
        if np.count_nonzero(done):
            self.lc_from = np.where(done, -1, self.lc_from)
        self._lat_active = bool(np.count_nonzero(new) or np.count_nonzero(self.lc_from >= 0))
        rate = (new - lat) / dt
        head = np.arctan2(new - lat, np.maximum(ds, np.abs(new - lat) / self._tan_lc))
        self.lat = new
        x, y = x - sn * new, y + c * new
        yaw = np.mod(yaw + head + np.pi, 2 * np.pi) - np.pi
        return x, y, yaw, vx - rate * sn, vy + rate * c

    def _change_lanes(self, rows: np.ndarray, obs, frame: int) -> None:
        """Move NPCs stuck behind a stationary obstacle to a free neighbour lane (CARLA TM's lane change
        around an obstacle: the neighbour lane must be free near the NPC); sideways motion follows
        over the next ticks (:meth:`_lateral`)."""
        cfg, net = self.cfg, self.net
        k = len(rows)
        lanes = np.r_[self.lane[rows], self.lane[rows]]
        side = np.r_[-np.ones(k), np.ones(k)]             # right first, as CARLA's TM
        lane2, s2, sep = net.side_lanes(lanes, np.r_[self.s[rows], self.s[rows]], side)
        rr = np.r_[rows, rows]
        ok = lane2 >= 0
        if not np.count_nonzero(ok):
            return
        rr, lane2, s2, sep = rr[ok], lane2[ok], s2[ok], sep[ok]
        hl, v = self.half_len[rr], self.v[rr]
        # room to finish before the new lane ends
        ok = self._len[lane2] - s2 - hl >= np.abs(sep) / self._tan_lc + 5.0
        # occupants of the new lanes: NPCs (and their old lanes during lane changes), other road users
        ox, oy = obs[0], obs[1]
        o_lane, o_s, o_d = net.project(ox, oy)
        near = o_d < 0.5 * net.width[o_lane] + obs[5]
        sh = self.lc_from >= 0
        c_lane = np.concatenate([self.lane, self.lc_from[sh], o_lane[near]])
        c_s = np.concatenate([self.s, self.s[sh] + self.lc_ds[sh], o_s[near]])
        c_half = np.concatenate([self.half_len, self.half_len[sh], obs[4][near]])
        c_v = np.concatenate([self.v, self.v[sh], np.hypot(obs[6], obs[7])[near]])
        same = c_lane[None, :] == lane2[:, None]
        ahead = same & (c_s[None, :] >= s2[:, None])
        behind = same & ~ahead
        gap_f = np.where(ahead, (c_s - c_half)[None, :] - (s2 + hl)[:, None], INF).min(axis=1)
        need_r = cfg.lc_rear_gap + 1.5 * c_v[None, :]
        room_r = np.where(behind, (s2 - hl)[:, None] - (c_s + c_half)[None, :] - need_r, INF).min(axis=1)
        ok &= (gap_f >= cfg.lc_front_gap + v) & (room_r >= 0.0)
        # a follower on a lane leading into the new lane
        for q in (ok & (s2 - hl < cfg.lc_rear_gap + 1.5 * 15.0)).nonzero()[0]:
            for p in net.predecessors(int(lane2[q])):
                on = c_lane == p
                if np.any(on & ((s2[q] - hl[q]) + (self._len[p] - c_s - c_half) < cfg.lc_rear_gap + 1.5 * c_v)):
                    ok[q] = False
        done, taken = set(), []
        for q in ok.nonzero()[0]:                     # one change per NPC, the first side that fits
            r = int(rr[q])
            if r in done or any(ln == lane2[q] and abs(sq - s2[q]) < hq + hl[q] + cfg.lc_rear_gap + cfg.lc_front_gap
                                for ln, sq, hq in taken):
                continue                              # another NPC moves there in this very tick
            done.add(r)
            taken.append((lane2[q], s2[q], hl[q]))
            old = int(self.lane[r])
            self.lane_changes.append((frame, int(self.ids[r]), old, int(lane2[q])))
            self.lc_from[r], self.lc_ds[r] = old, float(self.s[r] - s2[q])
            self.lane[r], self.s[r] = lane2[q], s2[q]
            self.lat[r] = -float(sep[q])
            self._lat_active = True
            self.plan[r] = self._fill_plan(int(lane2[q]))
            self.res[r] = False
            self.fresh[r] = True
            self.wait_since[r] = -1
            self.bound_t[r] = 0.0
            self._lc_want[r] = False

    # -- last resort ----------------------------------------------------------------------------
    def _respawn_stuck(self, world, obs) -> None:
        """CARLA TM's removal of a vehicle idle too long, as a respawn: the NPC idle longest, once idle
        ``stuck_after`` s (``blocked_after`` s behind a stationary non-NPC), goes to a free lane point at
        least ``respawn_clearance`` m from every controlled vehicle; one every ``respawn_interval`` s
        (``blocked_interval`` s for the NPCs queued behind a stationary non-NPC, which take their
        turn at the obstacle one after the other)."""
        cfg = self.cfg
        since = self.time - self._last_respawn
        if since < cfg.blocked_interval:
            return
        due = (self.idle_t >= cfg.blocked_after) & self.bound_static
        if since >= cfg.respawn_interval:
            due |= self.idle_t >= cfg.stuck_after
        if not np.count_nonzero(due):
            return
        r = int(np.argmax(np.where(due, self.idle_t, -1.0)))
        if self._respawn_pts is None:
            net = self.net
            lanes = np.flatnonzero((net.junction < 0) & ~net.doomed & (net.length >= 30.0))
            per = [np.arange(10.0, net.length[ln] - 15.0, 20.0) for ln in lanes]
            pl = np.repeat(lanes, [len(p) for p in per]).astype(np.int64)
            ps = np.concatenate(per) if per else np.zeros(0)
            px, py, pz, _, _ = net.sample(pl, ps)
            self._respawn_pts = (pl, ps, px, py, pz)
        pl, ps, px, py, pz = self._respawn_pts
        fl = world.fleet
        ok = np.ones(len(pl), bool)
        if len(fl):
            d2 = (px[:, None] - fl.s.x[None, :]) ** 2 + (py[:, None] - fl.s.y[None, :]) ** 2
            ok &= (d2 >= cfg.respawn_clearance ** 2).all(axis=1)
        others = [np.column_stack([self.x, self.y])]
        if obs is not None:
            others.append(np.column_stack([obs[0], obs[1]]))
        oxy = np.concatenate(others)
        d2 = (px[:, None] - oxy[None, :, 0]) ** 2 + (py[:, None] - oxy[None, :, 1]) ** 2
        ok &= (d2 >= 100.0).all(axis=1)
        cand = ok.nonzero()[0]
        if not cand.size:
            return
        q = int(cand[self.rng.integers(len(cand))])
        self._last_respawn = self.time
        self.respawns.append((world.frame + 1, int(self.ids[r]), (float(self.x[r]), float(self.y[r])),
                              (float(px[q]), float(py[q]))))
        if self.bound_static[r]:
            # moving up into the gap is no progress for the idle NPCs queued behind it
            queue = (self.lane == self.lane[r]) & (self.s < self.s[r]) & (self.idle_t > 0.0)
            self.anchor_x[queue], self.anchor_y[queue] = self.x[queue], self.y[queue]
        self._place(np.array([r]), pl[q:q + 1], ps[q:q + 1], keep_speed=False)

    def _path(self, rows: np.ndarray):
        """Junction lanes ahead of ``rows``: (R, PLAN) junction-lane indices (0 pad), mask, exit lane."""
        return plan_paths(rows, self.plan, self._jl)

    def _junction_rules(self, dt, world, front, to_end, has_lead, n1, on_j, jobs, rows=None) -> None:
        """Set ``stop_abs``: the front position (lane arc length) each NPC must stop at, INF for none.

        Only NPCs heading into a junction within ``JUNCTION_HORIZON`` are looked at; ``rows``
        restricts the update to some NPCs (None: all).  ``jobs``: (obstacles, their lanes, their rows)
        of the non-NPC road users on lanes, or None.
        """
        cfg = self.cfg
        k, (res0, must_hold, sign_hold, before_line, has_light, may), (to_stop, te, fr) = junction_holds(
            self._no_lanes if rows is None else rows, rows is None, self._dead_ends, n1, on_j, front, to_end, self.v,
            self.lane, self._jl, self.res, self.still_t, has_lead, self.sign_done, self.stopped_for, self.wait_since,
            self.stop_abs, self.light_hold, self.light_of_lane, self.stop_of_lane, self.sign_of_lane,
            world.lights.states_ext, self.frame, dt, JUNCTION_HORIZON, self._brake_k, cfg.stale_reservation,
            cfg.stop_sign_wait, cfg.headway, cfg.request_margin)
        if not k.size:
            return
        # requests are weighed every other tick; only those their light and sign allow
        if self.frame % 2 == 0:
            req = k[may]
            if req.size:
                ok, exit_blocked = self._grant(req, jobs, dt)
                granted = req[ok]
                # a long wait for a full exit lane (gridlock around a block): try another branch
                stale = req[exit_blocked & (self.frame - self.wait_since[req] >= cfg.replan_after)]
                if stale.size:
                    self._replan(stale)
                    self.wait_since[stale] = self.frame
                if granted.size:
                    self.res[granted] = self._path(granted)[1]
                    self.wait_since[granted] = -1
                    self.still_t[granted] = 0.0
                    res0 = self.res[k, 0]
        junction_stops(k, res0, must_hold, sign_hold, before_line, has_light, to_stop, te, fr, self.stop_abs)

    def _grant(self, req, jobs, dt):
        """Which junction requests (lights and signs already allow them) may go now, and which wait
        only for room at their exit."""
        net, cfg = self.net, self.cfg
        lane = self.lane
        path, keep, exit_lane = self._path(req)
        width = max(int(keep.sum(axis=1).max()), 1)          # plan entries that can be on a path
        path, keep = path[:, :width], keep[:, :width]
        # exit room: free length at the start of the exit lane minus what is already headed there
        busy_rows = ((self._jl[lane] >= 0) | self.res[:, 0]).nonzero()[0]
        need = 2.0 * self.half_len + cfg.exit_gap
        demand = np.zeros(len(net) + 1)
        if busy_rows.size:
            dest = self._path(busy_rows)[2]
            dest = np.where(dest >= 0, dest, len(net))
            demand = np.bincount(dest, weights=need[busy_rows], minlength=len(net) + 1)
        free = np.where(self._jl[exit_lane] >= 0, INF, np.minimum(self._f_rear_buf[exit_lane],
                                                                   self._len[exit_lane] + 50.0))
        ok = (exit_lane >= 0) & (free - demand[exit_lane] >= need[req])
        exit_blocked = ~ok
        if np.count_nonzero(ok):
            ok &= ~self._path_blocked(req, path, keep, jobs, dt)
        # among requests that could go, conflicting paths yield to the earliest (then closest) one
        cand = ok.nonzero()[0]
        if cand.size > 1:
            prio = self.wait_since[req[cand]] * 100000 + np.argsort(np.argsort(self.s[req[cand]] - self._len[
                self.lane[req[cand]]]))
            ok[cand] = yield_to_earlier(cand, path, keep, prio, net.conflict)
        return ok, exit_blocked

    def _path_blocked(self, req, path, keep, jobs, dt) -> np.ndarray:
        """Requests whose junction path conflicts with a reservation, an NPC on a junction lane whose
        conflict zone is not yet behind its rear, a moving non-NPC on a junction lane, or a stationary
        one: by lane for the first ``deadlock_wait`` seconds of a request, then only by its box on the
        swept path."""
        net, cfg = self.net, self.cfg
        st = moving_jl = self._no_lanes
        if jobs is not None:
            obs, o_lane, o_idx = jobs
            ojl = self._jl[o_lane]
            spd = np.abs(obs[6][o_idx]) + np.abs(obs[7][o_idx])
            moving = (ojl >= 0) & (spd >= cfg.still_speed)
            moving_jl = ojl[moving]
            st = ((ojl >= 0) & ~moving).nonzero()[0]
        blocked = path_conflicts(path, keep, self.res, self.plan, self.lane, self.s, self.half_len, self._jl, moving_jl,
                                 net.conflict, self._zone_end)
        if st.size:
            # stationary ones on a lane of the path are judged by their box at once, those on a
            # conflicting lane once the request has waited
            sj = ojl[st]
            keep3 = keep[:, :, None]
            lane_hit = (net.conflict[path[:, :, None], sj[None, None, :]] & keep3).any(axis=1)
            own = ((path[:, :, None] == sj[None, None, :]) & keep3).any(axis=1)
            waited = (self.frame - self.wait_since[req]) * dt >= cfg.deadlock_wait
            blocked |= (lane_hit & ~own & ~waited[:, None]).any(axis=1)
            qi, qo = ((own | (lane_hit & waited[:, None])) & ~blocked[:, None]).nonzero()
            if qi.size:
                ox, oy, _, oyaw, oex, oey, _, _ = obs
                j = o_idx[st[qo]]
                rows = req[qi]
                reach = (self._len[self.lane[rows]] - self.s[rows]) + \
                    (self._len[self.plan[rows, :keep.shape[1]]] * keep[qi]).sum(axis=1) + self.half_len[rows] + 3.0
                d = self._sweep_cached("junction", rows, j, ox, oy, oyaw, oex, oey, reach, False)
                blocked[qi[d < INF]] = True
        return blocked

    def _replan(self, rows: np.ndarray) -> None:
        """Draw new plans for ``rows`` from their current lanes (drops their reservations)."""
        cur = self.lane[rows]
        for k in range(PLAN):
            cur = self._choose(cur)
            self.plan[rows, k] = cur
        self.res[rows] = False

    def _check_red_crossing(self, front_old, front_new, lane, world) -> None:
        light = self.light_of_lane[lane]
        if not np.count_nonzero(light >= 0) or not len(world.lights.states):
            return
        stop_s = self.stop_of_lane[lane]
        cross = (light >= 0) & (front_old < stop_s) & (front_new >= stop_s)
        if np.count_nonzero(cross):
            red = world.lights.states[light[cross]] == int(LightState.RED)
            for k in cross.nonzero()[0][red]:
                self.red_light_crossings.append((world.frame + 1, int(self.ids[k]), int(light[k])))
