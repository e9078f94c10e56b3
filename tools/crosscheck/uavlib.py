# An independent re-implementation, written from ../shared/specs/uav.md alone
# (not from planning/*.cpp), of the UAV Scenario 2 world (section 1.6), the
# `paper`-profile local-path cost (section 3), the Table 5b interference UAVs,
# and the termination tests of section 5.4. Plain Python 3, no packages.
# Used by sim.py to replay mhbench's flights step by step (README.md).
import math, os, marshal

M64 = (1 << 64) - 1
GAMMA = 0x9E3779B97F4A7C15


def mix64(z):
    z &= M64
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return z ^ (z >> 31)


class SplitMix64:
    __slots__ = ("s",)

    def __init__(self, seed):
        self.s = seed & M64

    def next(self):
        self.s = (self.s + GAMMA) & M64
        return mix64(self.s)

    def uniform(self):
        return (self.next() >> 11) * (2.0 ** -53)


def plan_seed(base, u, t):
    return mix64(base ^ mix64((0x9E3779B97F4A7C15 * (u + 1)) & M64)
                 ^ mix64((0xD1B54A32D192ED03 * (t + 1)) & M64))


# ---------------------------------------------------------------- terrain
N_GRID = 1000
CLEAR_POINTS = [(50, 950), (560, 130), (950, 850), (350, 150),
                (750, 100), (200, 950), (950, 50), (450, 950)]


def urban(seed=8, n=1000, B=100, m=10, p_empty=0.1, r_clear=30.0, info=None):
    H = [[0.0] * n for _ in range(n)]
    rng = SplitMix64(seed)
    nb = 0
    first = None
    nblk = n // B
    for bi in range(nblk):
        for bj in range(nblk):
            x0 = bi * B + m
            y0 = bj * B + m
            lw = B - 2 * m
            if rng.uniform() < p_empty:
                continue
            K = 2 + math.floor(rng.uniform() * 5)
            for _ in range(K):
                w = 15 + math.floor(rng.uniform() * 31)
                dd = 15 + math.floor(rng.uniform() * 31)
                ox = x0 + math.floor(rng.uniform() * (lw - w + 1))
                oy = y0 + math.floor(rng.uniform() * (lw - dd + 1))
                uc = rng.uniform()
                uh = rng.uniform()
                if uc < 0.6:
                    hgt = 10 + 20 * uh
                elif uc < 0.9:
                    hgt = 30 + 30 * uh
                else:
                    hgt = 60 + 40 * uh
                nb += 1
                if first is None:
                    first = (w, dd, ox, oy, hgt)
                for i in range(ox, ox + w):
                    row = H[i]
                    for j in range(oy, oy + dd):
                        if row[j] < hgt:
                            row[j] = hgt
    for (px, py) in CLEAR_POINTS:
        r = int(r_clear) + 2
        for i in range(max(0, px - r), min(n, px + r + 1)):
            for j in range(max(0, py - r), min(n, py + r + 1)):
                dx = i + 0.5 - px
                dy = j + 0.5 - py
                if math.sqrt(dx * dx + dy * dy) <= r_clear:
                    H[i][j] = 0.0
    if info is not None:
        info["buildings"] = nb
        info["first"] = first
    return H


def dilate(H, wd):
    n = len(H)
    ny = len(H[0])
    # pass along x (i index)
    A = [[0.0] * ny for _ in range(n)]
    for i in range(n):
        lo = max(0, i - wd)
        hi = min(n - 1, i + wd)
        rows = H[lo:hi + 1]
        Ai = A[i]
        for j in range(ny):
            Ai[j] = max(r[j] for r in rows)
    # pass along y
    out = [[0.0] * ny for _ in range(n)]
    for i in range(n):
        Ai = A[i]
        oi = out[i]
        for j in range(ny):
            oi[j] = max(Ai[max(0, j - wd):min(ny, j + wd + 1)])
    return out


def default_cache():
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "mhbench", "crosscheck_urban_seed8.marshal")


def load_world(cache=None):
    """Physical and planning DGM of Scenario 2 (generated once, ~2 s, then cached)."""
    cache = cache or os.environ.get("MHBENCH_CROSSCHECK_CACHE") or default_cache()
    if os.path.exists(cache):
        with open(cache, "rb") as f:
            d = marshal.load(f)
        return d
    info = {}
    H = urban(info=info)
    Hp = dilate(H, 5)
    d = {"phys": [v for r in H for v in r], "plan": [v for r in Hp for v in r],
         "buildings": info["buildings"], "first": info["first"]}
    os.makedirs(os.path.dirname(cache), exist_ok=True)
    with open(cache, "wb") as f:
        marshal.dump(d, f)
    return d


# ---------------------------------------------------------------- evaluator
PI = math.pi
PUN = 5000.0
HSAFE = 20.0
R = 5.0
LSAFE = 3.0
NB = 21
Q = 10
PAL = 0.5
PAW = [0.02] * 5 + [0.002] * 5
LBX, UBX, LBY, UBY, LBH, UBH = 0.0, 1000.0, 0.0, 1000.0, 0.0, 120.0
FR = [(n - 1) / (NB - 1) for n in range(1, NB + 1)]


def clampdec(l, th, ph):
    l = min(max(l, 2.0), 10.0)
    th = min(max(th, 0.0), PI)
    if ph < -PI or ph > PI:
        ph = math.remainder(ph, 2 * PI)  # wrap into [-pi, pi]
    return l, th, ph


def delta(l, th, ph):
    st = math.sin(th)
    return (l * st * math.cos(ph), l * st * math.sin(ph), l * math.cos(th))


def c2c4(Hp, ax, ay, az, dx, dy, dz, n=N_GRID):
    """C2 and C4 on corridor(a, d); returns (c2, c4)."""
    c2 = 0.0
    c4 = 0.0
    ceil = math.ceil
    for f in FR:
        x = ax + f * dx
        y = ay + f * dy
        z = az + f * dz
        i = ceil(x)
        if i < 1:
            i = 1
        elif i > n:
            i = n
        j = ceil(y)
        if j < 1:
            j = 1
        elif j > n:
            j = n
        dh = z - Hp[(i - 1) * n + (j - 1)]
        if dh > HSAFE:
            pass
        elif dh > 0.0:
            c2 += (HSAFE - dh) * PUN
        else:
            c2 += 100.0 * (HSAFE + abs(dh)) * PUN
        # C4 with margin R
        if x < LBX + R or x > UBX - R or y < LBY + R or y > UBY - R or z < LBH + R or z > UBH - R:
            t = 0.0
            if x < LBX + R:
                t += PUN * (LBX + R - x)
            if x > UBX - R:
                t += PUN * (x - UBX + R)
            if y < LBY + R:
                t += PUN * (LBY + R - y)
            if y > UBY - R:
                t += PUN * (y - UBY + R)
            if z < LBH + R:
                t += PUN * (LBH + R - z)
            if z > UBH - R:
                t += PUN * (z - UBH + R)
            c4 += t
    return c2, c4


def d2l(ox, oy, oz, a, b):
    vx = b[0] - a[0]; vy = b[1] - a[1]; vz = b[2] - a[2]
    vv = vx * vx + vy * vy + vz * vz
    wx = ox - a[0]; wy = oy - a[1]; wz = oz - a[2]
    if vv == 0.0:
        return math.sqrt(wx * wx + wy * wy + wz * wz)
    t = (wx * vx + wy * vy + wz * vz) / vv
    if 0.0 <= t <= 1.0:
        px = ox - (a[0] + t * vx); py = oy - (a[1] + t * vy); pz = oz - (a[2] + t * vz)
        return math.sqrt(px * px + py * py + pz * pz)
    ex = ox - b[0]; ey = oy - b[1]; ez = oz - b[2]
    return min(math.sqrt(wx * wx + wy * wy + wz * wz), math.sqrt(ex * ex + ey * ey + ez * ez))


def cost(Hp, P, S, E, dref, temps, x, probe_mode="direct"):
    """Returns (C1..C6, total). temps: list of (a, b, Rk)."""
    l, th, ph = clampdec(*x)
    dx, dy, dz = delta(l, th, ph)
    px, py, pz = P
    qx = px + dx; qy = py + dy; qz = pz + dz
    # C1
    ex = qx - E[0]; ey = qy - E[1]; ez = qz - E[2]
    dist = math.sqrt(ex * ex + ey * ey + ez * ez)
    rho = dist / dref
    k = 1.0 + math.sqrt(rho)
    c1 = math.sqrt(dx * dx + dy * dy + dz * dz) + math.sqrt(k * k * ex * ex + k * k * ey * ey + ez * ez)
    # C2, C4 main corridor
    c2, c4 = c2c4(Hp, px, py, pz, dx, dy, dz)
    c3 = 0.0
    # C5
    c5 = 0.0
    if temps:
        near = []
        for (a, b, rk) in temps:
            thr = LSAFE + R + rk
            near.append((a, b, thr))
        for f in FR:
            ox = px + f * dx; oy = py + f * dy; oz = pz + f * dz
            for (a, b, thr) in near:
                if not (d2l(ox, oy, oz, a, b) >= thr):
                    c5 += PUN * PUN
    # C6
    c6 = 0.0
    for q in range(1, Q + 1):
        s = PAL * (q / Q)
        if probe_mode == "diff":
            bx = qx + s * dx; by = qy + s * dy; bz = qz + s * dz
            ddx = bx - qx; ddy = by - qy; ddz = bz - qz
        else:
            ddx = s * dx; ddy = s * dy; ddz = s * dz
        p2, p4 = c2c4(Hp, qx, qy, qz, ddx, ddy, ddz)
        pac = p2 + 0.0 + p4
        c6 += PAW[q - 1] * pac
    total = c1 + c2 + c3 + c4 + c5 + c6
    return (c1, c2, c3, c4, c5, c6, total), (dx, dy, dz)


# ---------------------------------------------------------------- interference
IUAV = [((150, 150, 40), 15), ((250, 200, 50), -15), ((350, 250, 60), 15), ((750, 300, 60), -15),
        ((650, 350, 50), 15), ((550, 400, 40), -15), ((500, 450, 40), 15), ((850, 500, 50), -15),
        ((450, 550, 60), 15), ((600, 600, 60), -15), ((700, 650, 50), 15), ((800, 700, 40), -15),
        ((400, 750, 40), 15), ((300, 800, 50), -15), ((200, 850, 60), 15)]


def interference_segments(T):
    """list over t of 15 segments (a, b) for steps 0..T-1."""
    pos = [tuple(float(c) for c in p) for p, _ in IUAV]
    vel = [(float(v), 0.0, 0.0) for _, v in IUAV]
    lo = [(150.0, p[1], p[2]) for p in pos]
    hi = [(850.0, p[1], p[2]) for p in pos]
    out = []
    for t in range(T):
        segs = []
        for k in range(15):
            Qp = pos[k]; v = vel[k]
            c = tuple(Qp[a] + v[a] for a in range(3))
            if any(c[a] > hi[k][a] + 1e-9 or c[a] < lo[k][a] - 1e-9 for a in range(3)):
                v = tuple(-vv for vv in v)
                vel[k] = v
                c = tuple(Qp[a] + v[a] for a in range(3))
            d = tuple(c[a] - Qp[a] for a in range(3))
            b = tuple(Qp[a] + d[a] for a in range(3))
            segs.append((Qp, b))
            pos[k] = b
        out.append(segs)
    return out


# ---------------------------------------------------------------- termination
def terrain_collision(Hph, P, P2, n=N_GRID, tol=1e-9):
    l = math.sqrt(sum((P2[a] - P[a]) ** 2 for a in range(3)))
    ns = math.ceil(l / 0.25) + 1
    rr = math.ceil(R) + 1
    for s in range(ns):
        f = s / (ns - 1) if ns > 1 else 0.0
        cx = P[0] + f * (P2[0] - P[0]); cy = P[1] + f * (P2[1] - P[1]); cz = P[2] + f * (P2[2] - P[2])
        ci = math.ceil(cx); cj = math.ceil(cy)
        for i in range(ci - rr, ci + rr + 1):
            if i < 1 or i > n:
                continue
            ddx = max(i - 1 - cx, 0.0, cx - i)
            for j in range(cj - rr, cj + rr + 1):
                if j < 1 or j > n:
                    continue
                ddy = max(j - 1 - cy, 0.0, cy - j)
                h = Hph[(i - 1) * n + (j - 1)]
                ddz = max(cz - h, 0.0)
                if math.sqrt(ddx * ddx + ddy * ddy + ddz * ddz) < R - tol:
                    return (i, j)
    return None


def uav_collision(P, P2, Qa, Qb, Rv, tol=1e-9):
    w = [P[a] - Qa[a] for a in range(3)]
    dl = [(P2[a] - P[a]) - (Qb[a] - Qa[a]) for a in range(3)]
    dd = sum(v * v for v in dl)
    if dd == 0.0:
        tau = 0.0
    else:
        tau = min(max(-sum(w[a] * dl[a] for a in range(3)) / dd, 0.0), 1.0)
    v = [w[a] + tau * dl[a] for a in range(3)]
    return math.sqrt(sum(c * c for c in v)) < R + Rv - tol


MISSIONS = {1: ((50.0, 950.0, 40.0), (560.0, 130.0, 40.0)),
            2: ((950.0, 850.0, 40.0), (350.0, 150.0, 40.0)),
            3: ((750.0, 100.0, 40.0), (200.0, 950.0, 40.0)),
            4: ((950.0, 50.0, 40.0), (450.0, 950.0, 40.0))}
