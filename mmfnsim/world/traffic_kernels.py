"""Compiled inner loops of the traffic manager (see :mod:`mmfnsim.jit`): the same arithmetic, in the same
order, as the numpy formulation they replaced."""

from __future__ import annotations

import numpy as np

from mmfnsim.jit import kernel, maximum, minimum
from mmfnsim.world.lanes import sample_lanes
from mmfnsim.world.overlaps import box_overlap_sat
from mmfnsim.world.snapshot import LightState

INF = 1e9
RED, YELLOW, GREEN = int(LightState.RED), int(LightState.YELLOW), int(LightState.GREEN)
VEHICLE, WALKER, PROP, NPC = 0, 1, 2, -1     # kinds of lane occupants (as in traffic.py)


@kernel
def probe_pairs(x, y, z, c, sn, curv, lat, half_w, half_len, radius, ox, oy, oz, oyaw, oex, oey, ovx, ovy,
                walker, probe_range, still_speed, tan_lc, level_gap, margin, step):
    """Every (NPC, non-NPC road user) pair closer than ``probe_range``, in row-major order, as row blocks
    (NPC, road user), (hit, sweep), (gap, reach):

    * ``hit``: a moving road user or a walker on the NPC's predicted path (a parabola along its heading and
      curvature, converging to the lane centre by ``tan_lc`` while it changes lanes), ahead of it;
    * ``gap``: the distance from the NPC's front to the road user's near side along the NPC's heading;
    * ``sweep``: a stationary one (not a walker) on its level not behind it, for the swept-path test,
      with ``reach``: how far along the path that test must look (distance, both radii, ``margin`` and ``step``).
    """
    n, m = len(x), len(ox)
    r2 = probe_range * probe_range
    count = 0
    for i in range(n):
        for j in range(m):
            rx, ry = ox[j] - x[i], oy[j] - y[i]
            if rx * rx + ry * ry < r2:
                count += 1
    pairs, flags, dist = np.empty((2, count), np.int64), np.zeros((2, count), np.bool_), np.empty((2, count))
    pi, pj, hit, sweep, gap, reach = pairs[0], pairs[1], flags[0], flags[1], dist[0], dist[1]
    k = 0
    for i in range(n):
        for j in range(m):
            rx, ry = ox[j] - x[i], oy[j] - y[i]
            if not rx * rx + ry * ry < r2:
                continue
            cp, sp = c[i], sn[i]
            dx = rx * cp + ry * sp
            dy = ry * cp - rx * sp
            dyaw = oyaw[j] - np.arctan2(sp, cp)
            cd, sd = abs(np.cos(dyaw)), abs(np.sin(dyaw))
            lat_ext = oex[j] * sd + oey[j] * cd
            lon_ext = oex[j] * cd + oey[j] * sd
            level = abs(oz[j] - z[i]) < level_gap
            still = abs(ovx[j]) + abs(ovy[j]) < still_speed and not walker[j]
            pred = 0.5 * curv[i] * dx * dx
            if lat[i] != 0.0:
                pred = pred - np.sign(lat[i]) * minimum(abs(lat[i]), maximum(dx, 0.0) * tan_lc)
            pi[k], pj[k] = i, j
            hit[k] = not still and dx > 0 and level and abs(dy - pred) < half_w[i] + lat_ext + 0.4
            gap[k] = dx - half_len[i] - lon_ext
            sweep[k] = still and level and dx > -half_len[i] - lon_ext
            reach[k] = np.sqrt(rx * rx + ry * ry) + radius[i] + np.hypot(oex[j], oey[j]) + margin + step
            k += 1
    return pairs, flags, dist


@kernel
def nearest_hits(pi, pj, hit, gap, ovx, ovy, kind, c, sn, g_row, v_row, kind_out):
    """For each NPC, the hit pair with the smallest gap (the first such pair on ties): its gap into
    ``g_row``, the road user's speed along the NPC's heading into ``v_row`` and its kind into ``kind_out``."""
    best = np.full(len(g_row), -1, np.int64)
    for k in range(len(pi)):
        if hit[k] and (best[pi[k]] < 0 or gap[k] < gap[best[pi[k]]]):
            best[pi[k]] = k
    for i in range(len(g_row)):
        k = best[i]
        if k >= 0:
            j = pj[k]
            g_row[i] = gap[k]
            v_row[i] = ovx[j] * c[i] + ovy[j] * sn[i]
            kind_out[i] = kind[j]


@kernel
def lane_leaders(occ_lane, occ_s, occ_rear, occ_v, occ_kind, lane, front, to_end, n1, n2, length, offset, jl,
                 f_rear, f_v, f_idx, f_sib, sib_idx, sib_overlap, sib_lanes, sib_starts, G, V, kinds, still_speed,
                 box_range):
    """Rows 0-3 of the constraint table ``G`` (gaps) and ``V`` (leader speeds) of the NPCs (the first
    ``len(lane)`` occupants): the same-lane leader, the first occupants of the next two plan lanes and of
    sibling junction lanes.  ``f_rear`` / ``f_v`` / ``f_idx`` / ``f_sib`` (one slot per lane plus a
    sentinel) are filled with each lane's first occupant.  With ``kinds``, also the kind behind rows 0-2
    (``bk``, NPC where none), and stationary non-walker occupants closer than ``box_range`` are dropped
    from rows 0-2 (they count by their box in the probe).  Returns (has_lead, bk)."""
    n, k_all = len(lane), len(occ_lane)
    G[:] = INF
    V[:] = 0.0
    key = np.empty(k_all)
    for q in range(k_all):
        key[q] = offset[occ_lane[q]] + occ_s[q]
    order = np.argsort(key, kind="mergesort")
    sl = occ_lane[order]
    rank = np.empty(k_all, np.int64)
    for q in range(k_all):
        rank[order[q]] = q
    has_lead = np.zeros(n, np.bool_)
    bk = np.full((6, n), NPC, np.int64)
    for i in range(n):
        nxt = rank[i] + 1
        lead = order[min(nxt, k_all - 1)]
        has_lead[i] = nxt < k_all and sl[min(nxt, k_all - 1)] == lane[i]
        if has_lead[i]:
            G[0, i] = occ_rear[lead] - front[i]
            if kinds:
                bk[0, i] = occ_kind[lead]
        V[0, i] = occ_v[lead]
    f_rear[:] = INF
    if kinds:
        f_idx[:] = 0
    for q in range(k_all):
        if q == 0 or sl[q] != sl[q - 1]:
            f_rear[sl[q]] = occ_rear[order[q]]
            f_v[sl[q]] = occ_v[order[q]]
            if kinds:
                f_idx[sl[q]] = order[q]
    for i in range(n):
        r1 = f_rear[n1[i]]
        if not has_lead[i]:
            G[1, i] = to_end[i] + r1
            if r1 >= INF:
                G[2, i] = to_end[i] + length[n1[i]] + f_rear[n2[i]]
        V[1, i] = f_v[n1[i]]
        V[2, i] = f_v[n2[i]]
    if len(sib_idx):
        for t in range(len(sib_lanes)):
            end = sib_starts[t + 1] if t + 1 < len(sib_starts) else len(sib_idx)
            acc = INF
            for u in range(sib_starts[t], end):
                val = f_rear[sib_idx[u]]
                val = INF if val >= sib_overlap[u] else val
                acc = val if u == sib_starts[t] else minimum(acc, val)
            f_sib[sib_lanes[t]] = acc
        for i in range(n):
            if jl[lane[i]] >= 0:
                own = f_sib[lane[i]]
                G[3, i] = own - front[i] if own > front[i] else INF
            else:
                G[3, i] = to_end[i] + f_sib[n1[i]]
    if kinds:
        for i in range(n):
            if f_rear[n1[i]] < INF:
                bk[1, i] = occ_kind[f_idx[n1[i]]]
            if f_rear[n2[i]] < INF:
                bk[2, i] = occ_kind[f_idx[n2[i]]]
            for r in range(3):
                kd = bk[r, i]
                if kd >= VEHICLE and kd != WALKER and abs(V[r, i]) < still_speed and G[r, i] < box_range:
                    G[r, i] = INF
    return has_lead, bk


@kernel
def idm_step(G, V, bk, kinds, v, lane, n1, on_j, to_end, cap, speed_mult, side, bound_t, dt, still_speed,
             lc_range, lc_standoff, b_max, b_comf, s0, headway, idm_k, a_max):
    """IDM toward min(limit, curvature caps) behind the closest constraint of ``G`` / ``V``, the step
    clipped so that no NPC passes it.  With ``kinds``, an NPC held by a stationary vehicle or prop within
    ``lc_range`` (``static``) keeps ``lc_standoff`` of extra room where a neighbour lane may take it past.
    Returns rows (new speed, step, time held by a static one), static, the kind behind the constraint."""
    n = len(v)
    out = np.zeros((3, n))                 # rows: new speed, step, time held
    v_new, ds, held = out[0], out[1], out[2]
    static = np.zeros(n, np.bool_)
    kind = np.full(n, NPC, np.int64)
    for i in range(n):
        best = 0
        for r in range(1, 6):
            if G[r, i] < G[best, i]:
                best = r
        gap, lead_v, vi = G[best, i], V[best, i], v[i]
        if kinds:
            kind[i] = bk[best, i]
            static[i] = (kind[i] == VEHICLE or kind[i] == PROP) and abs(lead_v) < still_speed and not on_j[i] \
                and gap < lc_range
            if static[i] and side[lane[i]]:
                gap = gap - minimum(lc_standoff, maximum(gap - vi * vi / (2.0 * b_max) - 0.5, 0.0))
            held[i] = bound_t[i] + dt if static[i] else 0.0
        cap1 = cap[n1[i]]
        v0 = minimum(cap[lane[i]] * speed_mult[i], np.sqrt(cap1 * cap1 + 2.0 * b_comf * maximum(to_end[i], 0.0)))
        v0 = maximum(v0, 0.5)
        s_star = s0 + maximum(0.0, vi * (headway + (vi - lead_v) * idm_k))
        ratio = s_star / maximum(gap, 0.05)
        vr = vi / v0
        vr2 = vr * vr
        acc = a_max * (1.0 - vr2 * vr2 - ratio * ratio)
        vn = maximum(vi + maximum(acc, -b_max) * dt, 0.0)
        step = vn * dt
        limit = maximum(gap - 0.2, 0.0)
        if step > limit:
            step = limit
            vn = step / dt
        v_new[i], ds[i] = vn, step
    return out, static, kind


@kernel
def lane_poses(yaw, v):
    """Headings wrapped to [-pi, pi) (in place of ``yaw``); returns rows cos, sin, vx, vy of the
    velocities ``v`` along them."""
    n = len(v)
    out = np.empty((4, n))
    for i in range(n):
        h = np.mod(yaw[i] + np.pi, 2 * np.pi) - np.pi
        yaw[i] = h
        c, sn = np.cos(h), np.sin(h)
        out[0, i], out[1, i], out[2, i], out[3, i] = c, sn, v[i] * c, v[i] * sn
    return out


@kernel
def motion_rates(vx, vy, yaw, old_vx, old_vy, old_yaw, dt):
    """Rows ax, ay, yaw rate over one tick of ``dt``."""
    n = len(vx)
    out = np.empty((3, n))
    for i in range(n):
        out[0, i] = (vx[i] - old_vx[i]) / dt
        out[1, i] = (vy[i] - old_vy[i]) / dt
        out[2, i] = (np.mod(yaw[i] - old_yaw[i] + np.pi, 2 * np.pi) - np.pi) / dt
    return out


@kernel
def swept_hits(rows, ox, oy, oyaw, oex, oey, reach, x, y, s, lat, lane, plan, radius, half_len, half_w, length,
               key, seg, offset, start, last, path_margin, step, tan_lc, short_range, short_lanes):
    """For each NPC of ``rows`` and its box (one per row): the distance ahead along its lane plan of the first of
    its box poses, every ``step`` m, that overlaps the box widened by ``path_margin`` (INF when none within
    ``reach``).  Poses start where the straight-line distance less both radii allows a touch; all rows take
    as many poses as the farthest needs, through ``short_lanes`` plan lanes when the last pose lies within
    ``short_range``, else through the whole plan.  The lane-change offset converges as the NPC will drive."""
    n = len(rows)
    rsum, first = np.empty(n), np.empty(n)
    top = -np.inf
    for q in range(n):
        r = rows[q]
        rsum[q] = radius[r] + path_margin + np.hypot(oex[q], oey[q])
        dist = np.hypot(ox[q] - x[r], oy[q] - y[r])
        first[q] = step * np.floor(maximum(dist - rsum[q] - abs(lat[r]), 0.0) / step)
        top = max(top, reach[q] - first[q])
    k = max(int(np.ceil(top / step)), 1)
    far = -np.inf
    for q in range(n):
        far = max(far, first[q] + step * k)
    deep = short_lanes if far <= short_range else plan.shape[1]
    out = np.full(n, INF)
    ends = np.empty(deep)
    lanes = np.empty(deep, np.int64)
    one_lane = np.empty(1, np.int64)
    one_s = np.empty(1)
    for q in range(n):
        r = rows[q]
        lanes[0] = lane[r]
        for c in range(1, deep):
            lanes[c] = plan[r, c - 1]
        acc = 0.0
        for c in range(deep):
            acc = length[lanes[c]] if c == 0 else acc + length[lanes[c]]
            ends[c] = acc - s[r]
        for j in range(1, k + 1):
            d = first[q] + step * j
            if d > reach[q]:
                break
            idx = 0
            for c in range(deep):
                if d > ends[c]:
                    idx += 1
            idx = min(idx, deep - 1)
            lane_at = lanes[idx]
            if not (lane_at >= 0 and d <= ends[deep - 1]):
                continue
            one_lane[0], one_s[0] = lane_at, d - (-s[r] if idx == 0 else ends[idx - 1])
            pose = sample_lanes(one_lane, one_s, key, seg, length, offset, start, last)
            bx, by, byaw = pose[0, 0], pose[1, 0], pose[3, 0]
            if lat[r] != 0.0:
                off = np.sign(lat[r]) * maximum(abs(lat[r]) - d * tan_lc, 0.0)
                bx, by = bx - np.sin(byaw) * off, by + np.cos(byaw) * off
            if (bx - ox[q]) ** 2 + (by - oy[q]) ** 2 > rsum[q] ** 2:
                continue
            if box_overlap_sat(bx, by, byaw, half_len[r], half_w[r] + path_margin, ox[q], oy[q], oyaw[q], oex[q],
                               oey[q]):
                out[q] = d
                break
    return out


@kernel
def junction_holds(rows, full, dead_ends, n1, on_j, front, to_end, v, lane, jl, res, still_t, has_lead, sign_done,
                   stopped_for, wait_since, stop_abs, light_hold, light_of_lane, stop_of_lane, sign_of_lane, states_ext,
                   frame, dt, horizon, brake_k, stale_reservation, stop_sign_wait, headway, request_margin):
    """The light and stop-sign part of the junction rules (``TrafficManager._junction_rules``), in place on
    ``stop_abs`` / ``light_hold`` / ``res`` / ``stopped_for`` / ``sign_done`` / ``wait_since``.

    ``full``: every NPC (stop points reset first), else only ``rows``.  Returns the NPCs heading into a
    junction within ``horizon`` (``k``) and, per such NPC, the rows: the reservation of its next lane,
    whether a light or a stop sign holds it, whether it is before its stop line, has a light and may
    request its path now; then its distances to its stop line and lane end and its front."""
    n = len(v)
    if full:
        stop_abs[:] = INF
        light_hold[:] = False
        if dead_ends:
            for i in range(n):
                if n1[i] < 0:
                    stop_abs[i] = maximum(front[i] + to_end[i], front[i])
        cand = np.arange(n)
    else:
        for i in rows:
            stop_abs[i] = maximum(front[i] + to_end[i], front[i]) if n1[i] < 0 else INF
            light_hold[i] = False
        cand = rows
    count = 0
    for i in cand:
        if jl[n1[i]] >= 0 and not on_j[i] and to_end[i] < horizon + v[i] * v[i] * brake_k:
            count += 1
    k = np.empty(count, np.int64)
    q = 0
    for i in cand:
        if jl[n1[i]] >= 0 and not on_j[i] and to_end[i] < horizon + v[i] * v[i] * brake_k:
            k[q] = i
            q += 1
    flags, dist = np.zeros((7, count), np.bool_), np.empty((3, count))
    res0, must_hold, sign_hold, before_line, has_light, may, comfortable = \
        flags[0], flags[1], flags[2], flags[3], flags[4], flags[5], flags[6]
    to_stop, te, fr = dist[0], dist[1], dist[2]
    any_sign = False
    for q in range(count):
        i = k[q]
        ln, vi = lane[i], v[i]
        fr[q], te[q] = front[i], to_end[i]
        light = light_of_lane[ln]
        has_light[q] = light >= 0
        to_stop[q] = stop_of_lane[ln] - fr[q]
        state = states_ext[light]                  # light -1 -> the GREEN sentinel
        comfortable[q] = to_stop[q] > vi * vi * brake_k + 0.5
        before_line[q] = to_stop[q] > -0.05
        # a red light (or a yellow one it can still stop for) cancels a reservation before the line ...
        must_hold[q] = before_line[q] and (state == RED or (state == YELLOW and comfortable[q]))
        light_hold[i] = must_hold[q]
        res0[q] = res[i, 0]
        # ... and so does standing before the entrance for a while (whatever holds the NPC, others go)
        if (must_hold[q] or still_t[i] >= stale_reservation) and res0[q]:
            res[i, :] = False
            res0[q] = False
        sign_hold[q] = sign_of_lane[ln] and not sign_done[i]
        any_sign |= sign_hold[q]
    for q in range(count):
        i = k[q]
        if any_sign:
            at_line = sign_hold[q] and to_stop[q] < 3.0 and v[i] < 0.1
            stopped_for[i] = stopped_for[i] + dt if at_line else 0.0
            if at_line and stopped_for[i] >= stop_sign_wait:
                sign_done[i] = True
                sign_hold[q] = False
        vi = v[i]
        wants = not res0[q] and not has_lead[i] and te[q] < vi * (vi * brake_k + 2.0 * headway) + request_margin
        if wants and wait_since[i] < 0:
            wait_since[i] = frame
        may[q] = wants and not must_hold[q] and not sign_hold[q] and (states_ext[light_of_lane[lane[i]]] == GREEN
                                                                      or not comfortable[q])
    return k, flags[:6], dist


@kernel
def junction_stops(k, res0, must_hold, sign_hold, before_line, has_light, to_stop, te, fr, stop_abs):
    """Where each NPC of ``k`` must stop: its stop line (or lane end) unless its path is reserved and
    nothing holds it (INF)."""
    for q in range(len(k)):
        if not res0[q] or must_hold[q] or sign_hold[q]:
            line = to_stop[q] if before_line[q] and (has_light[q] or sign_hold[q]) else te[q]
            stop_abs[k[q]] = fr[q] + maximum(line, 0.0)
        else:
            stop_abs[k[q]] = INF


@kernel
def plan_paths(rows, plan, jl):
    """The junction lanes ahead of ``rows`` along their plans: (R, PLAN) junction-lane indices (0 pad), the
    mask of those entries (the plan up to its first non-junction lane) and that exit lane (-1 when none)."""
    r_n, p_n = len(rows), plan.shape[1]
    path = np.zeros((r_n, p_n), np.int64)
    keep = np.zeros((r_n, p_n), np.bool_)
    exit_lane = np.full(r_n, -1, np.int64)
    for q in range(r_n):
        r = rows[q]
        for c in range(p_n):
            j = jl[plan[r, c]]
            if j < 0:
                exit_lane[q] = plan[r, c]
                break
            path[q, c], keep[q, c] = j, True
    return path, keep, exit_lane


@kernel
def yield_to_earlier(cand, path, keep, prio, conflict):
    """Among candidate requests (rows ``cand`` of ``path`` / ``keep``), those whose path conflicts with no
    candidate of lower ``prio`` (earlier, then closer)."""
    m = len(cand)
    out = np.ones(m, np.bool_)
    for a in range(m):
        for b in range(m):
            if not prio[b] < prio[a]:
                continue
            hit = False
            for i in range(path.shape[1]):
                if not keep[cand[a], i]:
                    continue
                for j in range(path.shape[1]):
                    if keep[cand[b], j] and conflict[path[cand[a], i], path[cand[b], j]]:
                        hit = True
                        break
                if hit:
                    break
            if hit:
                out[a] = False
                break
    return out


@kernel
def path_conflicts(path, keep, res, plan, lane, s, half_len, jl, moving_jl, conflict, zone_end):
    """Requests (rows of ``path`` / ``keep``) whose junction path conflicts with a reserved junction lane, with
    the junction lane of a moving non-NPC road user (``moving_jl``), or with an NPC on a junction lane whose
    conflict zone is not yet behind its rear."""
    nj = conflict.shape[0]
    occupied = np.zeros(nj + 1, np.bool_)             # the last slot takes non-junction lanes (jl -1)
    for r in range(res.shape[0]):
        for c in range(res.shape[1]):
            if res[r, c]:
                occupied[jl[plan[r, c]]] = True
    for j in moving_jl:
        occupied[j] = True
    occ = np.flatnonzero(occupied[:nj])
    on_rows = np.flatnonzero(jl[lane] >= 0)
    blocked = np.zeros(path.shape[0], np.bool_)
    for q in range(path.shape[0]):
        for i in range(path.shape[1]):
            if not keep[q, i]:
                continue
            p = path[q, i]
            for j in occ:
                if conflict[p, j]:
                    blocked[q] = True
                    break
            if not blocked[q]:
                for r in on_rows:
                    if zone_end[jl[lane[r]], p] > s[r] - half_len[r]:
                        blocked[q] = True
                        break
            if blocked[q]:
                break
    return blocked


@kernel
def lane_occupants(lane, s, half_len, v, shadow, lc_from, lc_ds, o_lane, o_s, o_d, width, lz, lyaw, oz, oex, oey,
                   ovx, ovy, okind, level_gap):
    """Everything that occupies a lane, as rows (lane, kind) and (s, rear s, speed along the lane): the NPCs, the other
    road users projected onto a lane they stand on (within half its width plus their own, on its level),
    then the old lane of NPCs half-way through a lane change (``shadow``).  Also returns the rows (road
    user, lane) of the road users on a lane."""
    n = len(lane)
    on = [j for j in range(len(o_lane))
          if o_d[j] < 0.5 * width[o_lane[j]] + oey[j] and abs(lz[j] - oz[j]) < level_gap]
    total = n + len(on) + len(shadow)
    ints, floats = np.full((2, total), NPC, np.int64), np.empty((3, total))
    occ_lane, occ_kind, occ_s, occ_rear, occ_v = ints[0], ints[1], floats[0], floats[1], floats[2]
    for i in range(n):
        occ_lane[i], occ_s[i], occ_rear[i], occ_v[i] = lane[i], s[i], s[i] - half_len[i], v[i]
    road_users = np.empty((2, len(on)), np.int64)            # rows: road user, its lane
    for q in range(len(on)):
        road_users[0, q], road_users[1, q] = on[q], o_lane[on[q]]
    for q in range(len(on)):
        j, t = on[q], n + q
        occ_lane[t], occ_s[t], occ_rear[t] = o_lane[j], o_s[j], o_s[j] - oex[j]
        occ_v[t] = ovx[j] * np.cos(lyaw[j]) + ovy[j] * np.sin(lyaw[j])
        occ_kind[t] = okind[j]
    for q in range(len(shadow)):
        r, t = shadow[q], n + len(on) + q
        sh = s[r] + lc_ds[r]
        occ_lane[t], occ_s[t], occ_rear[t], occ_v[t] = lc_from[r], sh, sh - half_len[r], v[r]
    return ints, floats, road_users
