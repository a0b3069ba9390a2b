#!/usr/bin/env python3
"""Plain-math checks of the HR120 scene (scenes/hr120*.yaml), independent of RStation:
  1. the parallelogram's loop closure at the `initial` values, through both chains of the
     joint model (child port = parent port at q = 0, child moved by exp(axis·q) in the parent
     port frame), and along the pick motion with the closed-form q_c = q_L + q_U;
  2. the balancer: the L-axis gravity coefficient of the payload-free arm and the spring that
     cancels it;
  3. the pick motion: joint limits, peak speeds of the quintic segments.
Usage: python3 tools/hr120_check.py  (from the repository root). Needs PyYAML only."""
import math, os, sys, yaml

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
def load(name): return yaml.safe_load(open(os.path.join(ROOT, "scenes", name)))

# ---- rigid transforms (R as 3×3 lists, p as a 3-list)
def mm(A, B): return [[sum(A[i][k]*B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
def mv(A, v): return [sum(A[i][k]*v[k] for k in range(3)) for i in range(3)]
I3 = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
def mul(a, b): return (mm(a[0], b[0]), [x+y for x, y in zip(mv(a[0], b[1]), a[1])])
def inv(a):
    Rt = [list(r) for r in zip(*a[0])]
    return (Rt, [-x for x in mv(Rt, a[1])])
def trans(p): return (I3, list(p))
def rot(ax, q):
    n = math.sqrt(sum(x*x for x in ax)); x, y, z = (c/n for c in ax)
    c, s, C = math.cos(q), math.sin(q), 1-math.cos(q)
    return ([[c+x*x*C, x*y*C-z*s, x*z*C+y*s], [y*x*C+z*s, c+y*y*C, y*z*C-x*s], [z*x*C-y*s, z*y*C+x*s, c+z*z*C]], [0, 0, 0])
def residual(a, b):
    D = mul(inv(a), b); R = D[0]
    w = [(R[2][1]-R[1][2])/2, (R[0][2]-R[2][0])/2, (R[1][0]-R[0][1])/2]   # sin(angle)·axis
    ang = math.atan2(math.sqrt(sum(x*x for x in w)), (R[0][0]+R[1][1]+R[2][2]-1)/2)
    return ang, math.sqrt(sum(x*x for x in D[1]))

base = load("hr120_base.yaml")
links = {l["name"]: l for l in base["links"]}
joints = {j["name"]: j for j in base["joints"]}
def port(ref):
    link, _, name = ref.partition(".")
    if not name: return link, trans([0, 0, 0])
    for p in links[link].get("ports", []):
        if p["name"] == name: return link, trans(p["xyz"])   # every port here has rpy 0
    raise KeyError(ref)
def q0(j): return math.radians(j["initial_deg"]) if "initial_deg" in j else j.get("initial", 0.0)
def across(jname, q):
    """T_parent_child of a joint: P_parent · exp(axis q) · P_child⁻¹."""
    j = joints[jname]; _, Pp = port(j["parent"]); _, Pc = port(j["child"])
    return mul(mul(Pp, rot(j["axis"], q)), inv(Pc))

def loop_residual(qL, qU, qc, qK, qR):
    # chain 1: waist → lower_arm → upper_arm; chain 2: waist → crank → rod → upper_arm
    T1 = mul(across("L", qL), across("U", qU))
    T2 = mul(mul(across("crank", qc), across("rod_K", qK)), across("rod_R", qR))
    return residual(T1, T2)

print("1. parallelogram loop closure")
qs = {n: q0(joints[n]) for n in ("L", "U", "crank", "rod_K", "rod_R")}
ang, lin = loop_residual(qs["L"], qs["U"], qs["crank"], qs["rod_K"], qs["rod_R"])
print("   initial (deg):", {k: round(math.degrees(v), 6) for k, v in qs.items()})
print("   residual at `initial`: rotation %.3g rad, translation %.3g m" % (ang, lin))
assert ang < 1e-12 and lin < 1e-12
worst = 0.0
for qL in range(-60, 81, 5):
    for qU in range(-70, 71, 5):
        a, b = math.radians(qL), math.radians(qU)
        worst = max(worst, *loop_residual(a, b, a+b, -b, b))
print("   worst residual of q_c = q_L + q_U, q_K = −q_U, q_R = q_U over the L, U limits: %.3g" % worst)

print("2. balancer")
wrist = load("hr120_wrist.yaml")
m_wrist = sum(l.get("mass", 0.0) for l in wrist["links"])
m_la, c_la = links["lower_arm"]["mass"], links["lower_arm"]["com"][2]
m_carried = links["upper_arm"]["mass"] + m_wrist
m_rod = links["rod"]["mass"]
L2 = 1.05
C = m_la*c_la + L2*m_carried + 0.5*L2*m_rod   # the L_gear sits on the shoulder axis
g = 9.81
_, A = port("waist.bal_a"); _, Sh = port("waist.shoulder"); _, Bp = port("lower_arm.bal_b")
xz = lambda v: (v[0], v[2])                      # A and B share the plane y = −0.30
assert A[1][1] == Bp[1][1] and A[1][2] == Sh[1][2] and Bp[1][2] == 0.0
a = math.dist(xz(A[1]), xz(Sh[1])); b = math.dist(xz(Bp[1]), (0, 0))
k = g*C/(a*b); L0 = a - b
print("   wrist module %.3f kg, carried at the elbow %.3f kg" % (m_wrist, m_carried))
print("   C = %.4f kg·m, g·C = %.1f N·m; a = %.3f, b = %.3f m" % (C, g*C, a, b))
print("   k = %.1f N/m, rest length %.3f m, preload k·L0 = %.1f N" % (k, L0, k*L0))
frag = yaml.safe_load(open(os.path.join(ROOT, "scenes", "hr120_base.springs.yaml")))
sp = frag["springs"][0]
for qd in (-60, 0, 30, 80):
    q = math.radians(qd)
    Bq = [Sh[1][0] - b*math.cos(q), A[1][1], Sh[1][2] + b*math.sin(q)]
    Lq = math.dist(A[1], Bq)
    T = sp["stiffness"]*(Lq - sp["rest_length"]) + sp["preload"]
    tau_spring = -T*a*b*math.sin(q)/Lq          # moment of the tension about the shoulder
    print("   q_L %4d°: length %.4f m, tension %.0f N, spring %.1f N·m, gravity %+.1f N·m" %
          (qd, Lq, T, tau_spring, g*C*math.sin(q)))

print("3. pick motion")
mo = yaml.safe_load(open(os.path.join(ROOT, "scenes", "motions", "hr120_pick.yaml")))
lim = {"base/" + n: joints[n]["limits"] for n in ("S", "L", "U")}
lim.update({"wrist/" + j["name"]: j["limits"] for j in wrist["joints"] if j["name"] in ("R1", "B", "R2")})
prev = mo["start_deg"]; t = 0.0
for seg in mo["segments"]:
    T = seg["duration"]; t += T
    for n, q0d, q1d in zip(mo["joints"], prev, seg["to_deg"]):
        L = lim[n]
        assert L["lower_deg"] <= q1d <= L["upper_deg"], (n, q1d)
        v = 1.875*abs(q1d - q0d)/T; acc = 5.7735*abs(q1d - q0d)/T**2   # quintic peaks
        assert math.radians(v) <= L["velocity"] + 1e-9, (n, v)
    prev = seg["to_deg"]
print("   %d segments, %.2f s, every via point within the limits and every peak speed below them" % (len(mo["segments"]), t))
print("   peak speeds (deg/s) per segment:")
prev = mo["start_deg"]
for seg in mo["segments"]:
    print("    ", [round(1.875*abs(b - a)/seg["duration"], 1) for a, b in zip(prev, seg["to_deg"])], "over", seg["duration"], "s")
    prev = seg["to_deg"]
