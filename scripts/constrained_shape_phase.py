"""Research prototype (issue 18, not part of the filter): a final shape phase on a smoothed mesh.

    /usr/bin/python3 scripts/constrained_shape_phase.py IN.vtp OUT.vtp TAU SWEEPS sum|each [growth]

IN.vtp is a quadsmooth output (it carries the `size` point array). In each of SWEEPS
Gauss-Seidel sweeps, every interior vertex of a quad with Oddy distortion above TAU tries
moves of 10, 5, 2 and 1 % of its mean edge length in 16 directions and takes the one that
lowers the worst distortion of its quads most, but only if the sum of its edges' side size
errors does not rise (`sum`; `each`: no edge's error rises) and, with `growth`, the sum of
the |growth errors| at it and its side neighbours does not rise either. Writes OUT.vtp and
prints its quality as `quadsmooth --max-sweeps 0` measures it (QUADSMOOTH: the tool to use,
default build/bin/quadsmooth). The measurements are in docs/results.md, "Shape against size".
"""
import json, math, os, subprocess, sys
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter
inp, out, tau, sweeps, mode = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
r = vtkXMLPolyDataReader(); r.SetFileName(inp); r.Update(); pd = r.GetOutput()
n = pd.GetNumberOfPoints()
P = [list(pd.GetPoint(i)[:2]) for i in range(n)]
size = [pd.GetPointData().GetArray('size').GetValue(i) for i in range(n)]
quads = []
for c in range(pd.GetNumberOfCells()):
    cell = pd.GetCell(c)
    if cell.GetNumberOfPoints() == 4:
        quads.append([cell.GetPointIds().GetId(k) for k in range(4)])
vq = [[] for _ in range(n)]; nb = [set() for _ in range(n)]; uses = {}
for qi, q in enumerate(quads):
    for i in range(4):
        a, b = q[i], q[(i+1) % 4]
        vq[a].append(qi); nb[a].add(b); nb[b].add(a)
        e = (min(a, b), max(a, b)); uses[e] = uses.get(e, 0) + 1
bnd = set()
for (a, b), u in uses.items():
    if u == 1: bnd |= {a, b}
def oddy(q):
    worst = 0.0
    for i in range(4):
        p = P[q[i]]; nx = P[q[(i+1) % 4]]; pv = P[q[(i+3) % 4]]
        ax, ay = nx[0]-p[0], nx[1]-p[1]; bx, by = pv[0]-p[0], pv[1]-p[1]
        c = ax*by - ay*bx
        if c <= 0: return 1e6
        Q = (ax*ax+ay*ay+bx*bx+by*by)/(2*c)
        worst = max(worst, min(1e6, 2*(Q*Q-1)))
    return worst
def err(a, b):
    L = 0.5*(size[a]+size[b]); l = math.hypot(P[a][0]-P[b][0], P[a][1]-P[b][1])
    return abs(l-L)/L
def pairs_at(u):
    if u in bnd or len(nb[u]) != 4 or len(vq[u]) != 4: return []
    around = sorted(nb[u]); res = []
    for i in range(4):
        for k in range(i+1, 4):
            a, c = around[i], around[k]
            if not any(a in quads[q] and c in quads[q] for q in vq[u]): res.append((a, c))
    return res if len(res) == 2 else []
PAIRS = [pairs_at(u) for u in range(n)]
def slope(x, y): return (y-x)/(0.5*(x+y))
def growth(u):
    t = 0.0
    for a, c in PAIRS[u]:
        l1 = math.hypot(P[u][0]-P[a][0], P[u][1]-P[a][1]); l2 = math.hypot(P[c][0]-P[u][0], P[c][1]-P[u][1])
        L1 = 0.5*(size[a]+size[u]); L2 = 0.5*(size[u]+size[c])
        t += abs(math.atan(slope(l1, l2)) - math.atan(slope(L1, L2)))
    return t
GROWTH = 'growth' in sys.argv[6:] if len(sys.argv) > 6 else False
moved = 0
for s in range(sweeps):
    D = [oddy(q) for q in quads]
    for v in range(n):
        if v in bnd or not vq[v] or max(D[q] for q in vq[v]) <= tau: continue
        h = sum(math.hypot(P[v][0]-P[w][0], P[v][1]-P[w][1]) for w in nb[v]) / len(nb[v])
        e0 = [err(v, w) for w in nb[v]]
        g0 = sum(growth(u) for u in [v] + list(nb[v])) if GROWTH else 0.0
        f0 = max(oddy(quads[q]) for q in vq[v])
        x0 = list(P[v]); best = (f0, x0)
        for step in (0.1, 0.05, 0.02, 0.01):
            for k in range(16):
                ang = 2*math.pi*k/16
                P[v] = [x0[0]+step*h*math.cos(ang), x0[1]+step*h*math.sin(ang)]
                f = max(oddy(quads[q]) for q in vq[v])
                if f >= best[0]: continue
                e1 = [err(v, w) for w in nb[v]]
                if mode == 'sum' and sum(e1) > sum(e0): continue
                if mode == 'each' and any(b1 > max(b0, 0.0) + 1e-15 for b0, b1 in zip(e0, e1)): continue
                if GROWTH and sum(growth(u) for u in [v] + list(nb[v])) > g0: continue
                best = (f, list(P[v]))
            if best[1] is not x0: break
        P[v] = best[1]
        if best[1] is not x0: moved += 1
        for q in vq[v]: D[q] = oddy(quads[q])
pts = pd.GetPoints()
for i in range(n): pts.SetPoint(i, P[i][0], P[i][1], pd.GetPoint(i)[2])
w = vtkXMLPolyDataWriter(); w.SetFileName(out); w.SetInputData(pd); w.Write()
tool = os.environ.get('QUADSMOOTH', os.path.join(os.path.dirname(__file__), '..', 'build', 'bin', 'quadsmooth'))
subprocess.run([tool, '--quiet', '--max-sweeps', '0', '--metrics', out + '.json', out, out + '.m.vtp'], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
o = json.load(open(out + '.json'))['input']
print(inp.split('/')[-1], mode, tau, sweeps, 'moves', moved, 'p99 %.3f side %.2f%% growth %.2f inverted %d' % (o['P99OddyDistortion'], 100*o['MeanSideSizeError'], o['MeanAbsGrowthError'], o['InvertedCells']))
