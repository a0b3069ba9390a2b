# A Bendix-type three-roll wrist: three roll joints whose axes meet at the wrist centre O, each
# inclined β = 45° to the next, driven from the forearm by three concentric input shafts
# through bevel gears (after the Bendix wrist analysed by L.-W. Tsai, "The kinematics of
# spatial robotic bevel-gear trains", IEEE J. Robotics and Automation 4(2), 1988; the numbers
# of teeth and the dimensions here are this file's own).
#
#   side view at q = 0 (the x-z plane; O at the origin, the forearm below O along −z):
#
#                    u3 (J3, L3's roll)                 u1 = z        (J1: L0 → L1)
#          u2 (J2)  /                                    u2 = Ry(β) z  (J2: L1 → L2, fixed in L1)
#             \    /                                     u3 = Ry(β) u2 (J3: L2 → L3, fixed in L2)
#              \  /
#      ─────────● O ──── x
#               │
#      ═══╤═══╤═╧═╤═══╤═══  three concentric shafts along z: shaft 1 = L1 (outer, the first
#         S3  S2  L1          roll housing itself), shaft 2 = S2 (middle), shaft 3 = S3 (inner)
#
# Gears (module 2 mm; every bevel pair has shaft angle Σ = β = 45°; each gear sits behind O
# on the "−" half of its axis, its pitch circle centre at distance d from O, so that both
# pitch cones share the apex O: d_a = (r_b + r_a cos Σ)/sin Σ and d_b = (r_a + r_b cos Σ)/sin Σ):
#   g2: A on S2 (30 teeth, r 0.030, axis z)  with B on L2 (20 teeth, r 0.020, axis u2);  carrier L1
#   g3: C on S3 (24 teeth, r 0.024, axis z)  with Ia on the idler (32 teeth, axis u2);   carrier L1
#   g4: Ib on the idler (28 teeth, axis u2)  with D on L3 (21 teeth, r 0.021, axis u3);  carrier L2
# The idler turns on L1 about u2 (coaxial with J2) and carries Ia and Ib rigidly (a fixed joint).
#
# Coordinates: q1, q2, q3 the wrist joints; φ1 = q1 (shaft 1 is L1), φ2, φ3 the shafts' angles
# about +z relative to the forearm; ψ the idler's angle about +u2 relative to L1.
#
# Hand derivation (Tsai's fundamental circuits: N_i θ_i/c = ±N_j θ_j/c for gears i, j on
# carrier c). Pair g2 in L1's frame: A's half-axis is −z, B's is −u2 = (−sin β, 0, −cos β), so
# the pitch point P lies between them in the x-z plane with x < 0: P = L(−sin δ_A, 0, −cos δ_A),
# δ_A + δ_B = β, L sin δ = r. A turning about +z at θ̇ moves P by θ̇ z × P = −θ̇ r_A y; B turning
# about +u2 moves P by θ̇ u2 × P = +θ̇ L sin(β − δ_A) y = +θ̇ r_B y. No slip:
#   r_B θ̇_B/L1 = −r_A θ̇_A/L1,  with θ_A/L1 = φ2 − q1 and θ_B/L1 = q2:
#   q2 = −(30/20)(φ2 − q1) = 1.5 q1 − 1.5 φ2.
# Pair g3 is the same figure (C on −z, Ia on −u2), with θ_C/L1 = φ3 − q1, θ_Ia/L1 = ψ:
#   ψ = −(24/32)(φ3 − q1) = 0.75 (q1 − φ3).
# Pair g4 in L2's frame is the same figure again (L2's z is u2, u3 = Ry(β) z there; Ib on −z,
# D on −u3), with θ_Ib/L2 = ψ − q2 (the idler and L2 both turn about u2 on L1) and θ_D/L2 = q3:
#   q3 = −(28/21)(ψ − q2) = (4/3)(q2 − ψ) = (4/3)(1.5 q1 − 1.5 φ2 − 0.75 q1 + 0.75 φ3)
#      = q1 − 2 φ2 + φ3.
# The coupling matrix from the inputs to the wrist joints, exact at every configuration:
#
#   [q1]   [ 1     0    0 ] [φ1]
#   [q2] = [ 1.5  −1.5  0 ] [φ2]          (q1 = φ1)
#   [q3]   [ 1    −2    1 ] [φ3]
#
# Turning shaft 1 alone (the wrist housing) turns all three joints: the bevel gears roll on the
# held shafts 2 and 3 (the paper's "gear interference"). Held shafts 2, 3 with φ1 = 1 rad give
# q2 = 1.5 rad and q3 = 1 rad.
#
# Levels: at kinematic, high and intermediate level J1, J2, J3 are driven directly; at the low
# level (this file's default) J1 and the motors of shafts 2 and 3 are, and J2, J3 follow
# through the three gear loops. Masses: aluminium housings, steel gears (8 mm face) as discs
# at their pitch radii; illustrative, not from a datasheet.

module: bendix_wrist
ground: L0
level: low

links:
  - name: L0                    # forearm
    ports:
      - {name: w, xyz: [0, 0, 0]}

  - name: L1                    # first roll housing = input shaft 1 (the outer shaft)
    mass: 2.12058
    com: [0, 0, -0.05]
    inertia: [0.00309251, 0.00309251, 0.00265072, 0, 0, 0]
    ports:
      - {name: j2, xyz: [0, 0, 0], rpy_deg: [0, 45, 0]}       # z of this port is u2
      - {name: idler, xyz: [0, 0, 0], rpy_deg: [0, 45, 0]}

  - name: L2                    # second roll housing, with bevel gear B (carried by J2)
    mass: 1.08573
    com: [0, 0, 0]
    inertia: [0.00101335, 0.00101335, 0.000868588, 0, 0, 0]
    gear: {teeth: 20, module: 0.002, center: [0, 0, -0.062426406871192865]}
    ports:
      - {name: j3, xyz: [0, 0, 0], rpy_deg: [0, 45, 0]}       # z of this port is u3

  - name: L3                    # the flange, with bevel gear D (carried by J3)
    mass: 0.519541
    com: [0, 0, 0.02]
    inertia: [0.000267347, 0.000267347, 0.000318219, 0, 0, 0]
    gear: {teeth: 21, module: 0.002, center: [0, 0, -0.060597979746446665]}
    ports:
      - {name: tool, xyz: [0, 0, 0.1]}

  - name: S2                    # input shaft 2 with bevel gear A
    role: transmission
    host: L0
    mass: 0.177563
    com: [0, 0, -0.058284271247461904]
    inertia: [4.08986e-05, 4.08986e-05, 7.99033e-05, 0, 0, 0]
    gear: {teeth: 30, module: 0.002, center: [0, 0, -0.058284271247461904]}

  - name: S3                    # input shaft 3 with bevel gear C
    role: transmission
    host: L0
    mass: 0.11364
    com: [0, 0, -0.069254833995939055]
    inertia: [1.69703e-05, 1.69703e-05, 3.27284e-05, 0, 0, 0]
    gear: {teeth: 24, module: 0.002, center: [0, 0, -0.069254833995939055]}

  - name: idler                 # Ia, on L1 about u2
    role: transmission
    host: L1
    mass: 0.202027
    com: [0, 0, -0.065941125496954286]
    inertia: [5.27964e-05, 5.27964e-05, 0.000103438, 0, 0, 0]
    gear: {teeth: 32, module: 0.002, center: [0, 0, -0.065941125496954286]}

  - name: idler_b               # Ib, fixed to the idler
    role: transmission
    host: L1
    mass: 0.154677
    com: [0, 0, -0.057698484809835006]
    inertia: [3.11416e-05, 3.11416e-05, 6.06334e-05, 0, 0, 0]
    gear: {teeth: 28, module: 0.002, axis: [0, 0, 1], center: [0, 0, -0.057698484809835006]}

joints:
  - name: J1                    # q1 = φ1: the outer input shaft is the first roll housing
    type: revolute
    parent: L0.w
    child: L1
    axis: [0, 0, 1]
    actuation: direct

  - name: J2                    # q2 = 1.5 φ1 − 1.5 φ2 at the low level
    type: revolute
    parent: L1.j2
    child: L2
    axis: [0, 0, 1]
    actuation: transmission

  - name: J3                    # q3 = φ1 − 2 φ2 + φ3 at the low level
    type: revolute
    parent: L2.j3
    child: L3
    axis: [0, 0, 1]
    actuation: transmission

  - name: S2                    # φ2
    type: revolute
    role: transmission
    host: L0
    parent: L0.w
    child: S2
    axis: [0, 0, 1]
    actuation: motor

  - name: S3                    # φ3
    type: revolute
    role: transmission
    host: L0
    parent: L0.w
    child: S3
    axis: [0, 0, 1]
    actuation: motor

  - name: idler                 # ψ = 0.75 (φ1 − φ3)
    type: revolute
    role: transmission
    host: L1
    parent: L1.idler
    child: idler
    axis: [0, 0, 1]

  - {name: idler_fix, type: fixed, role: transmission, host: L1, parent: idler, child: idler_b}

meshes:
  - {name: g2, type: bevel, a: S2, b: L2}
  - {name: g3, type: bevel, a: S3, b: idler}
  - {name: g4, type: bevel, a: idler_b, b: L3}

gateways:
  - {name: mount, port: L0}
  - {name: flange, port: L3.tool}
