# Planar crank-rocker four-bar linkage in the x-y plane; every revolute axis is z.
#
#        B ●─────────── coupler b ────────────● C
#         /                                    \
#  crank a                                      rocker c
#       /                                        \
#    A ●════════════════ ground d ════════════════● D
#
# Lengths (pin to pin): ground d = |AD| = 0.40 m, crank a = |AB| = 0.10 m,
# coupler b = |BC| = 0.35 m, rocker c = |DC| = 0.30 m.
# Grashof: s + l = 0.10 + 0.40 = 0.50 ≤ p + q = 0.35 + 0.30 = 0.65, and the shortest link
# is the crank, adjacent to the ground: a crank-rocker (the crank turns fully, the rocker
# swings between 101.42° and 141.38°; transmission angle between 54.3° and 100.3°).
#
# Angles, all absolute and measured from +x (the line A→D) counter-clockwise:
#   θ2 crank (A→B), θ3 coupler (B→C), θ4 rocker (D→C).
# Closed form, for the assembly chosen here (C on the left of the directed diagonal B→D,
# i.e. C above the ground line at θ2 = 0: the open circuit):
#   f(θ2)  = sqrt(a² + d² − 2 a d cos θ2)                    (length of the diagonal BD)
#   φ(θ2)  = π − atan2(a sin θ2, d − a cos θ2)                (direction of D→B)
#   ψ(θ2)  = acos((c² + f² − b²) / (2 c f))                   (angle BDC of triangle BDC)
#   θ4     = φ − ψ                    (the crossed circuit, its mirror image, is θ4 = φ + ψ)
#   θ3     = atan2(c sin θ4 − a sin θ2, d + c cos θ4 − a cos θ2)
# Equivalently (Freudenstein's equation in half-angle form) with
#   K1 = d/a, K2 = d/c, K3 = (a² − b² + c² + d²)/(2ac), K4 = d/b, K5 = (c² − d² − a² − b²)/(2ab):
#   A = cos θ2 − K1 − K2 cos θ2 + K3,  B = −2 sin θ2,  C = K1 − (K2 + 1) cos θ2 + K3,
#   θ4 = 2 atan2(−B − sqrt(B² − 4AC), 2A);
#   D = cos θ2 − K1 + K4 cos θ2 + K5,  E = −2 sin θ2,  F = K1 + (K4 − 1) cos θ2 + K5,
#   θ3 = 2 atan2(−E − sqrt(E² − 4DF), 2D)            (minus signs: this branch).
# Joint coordinates: crank = θ2, B = θ3 − θ2, C = θ4 − θ3, D = θ4.
# At θ2 = 0: θ3 = 0.94796974138289370 rad (54.315°), θ4 = 1.8959394827657874 rad (108.63°),
# so B = 0.9479697413828937, C = 0.9479697413828937 (triangle BDC is isosceles there:
# |BD| = |DC| = 0.30 m), D = 1.8959394827657874 — the `initial` values below.
# C = (0.30416666666666667, 0.28428150172359480) m at θ2 = 0.
#
# Masses: steel bars (ρ = 7850 kg/m³), 20 mm wide in the plane (y) × 10 mm thick (z), as
# long as their pin-to-pin distance (pins and bearings neglected): m = ρ L w t, centre of
# mass at L/2 on the link's x axis, Ixx = m(w² + t²)/12, Iyy = m(L² + t²)/12,
# Izz = m(L² + w²)/12 about the centre of mass.
# Every link frame sits on the link's proximal pin with x along the bar towards its other pin.

module: fourbar
ground: ground
level: high

links:
  - name: ground
    ports:
      - {name: A, xyz: [0, 0, 0], rpy: [0, 0, 0]}
      - {name: D, xyz: [0.40, 0, 0], rpy: [0, 0, 0]}

  - name: crank                     # A → B
    mass: 0.157
    com: [0.05, 0, 0]
    inertia: [6.5416666666666666e-06, 1.3214166666666668e-04, 1.3606666666666668e-04, 0, 0, 0]
    ports:
      - {name: B, xyz: [0.10, 0, 0], rpy: [0, 0, 0]}

  - name: coupler                   # B → C
    mass: 0.5495
    com: [0.175, 0, 0]
    inertia: [2.2895833333333332e-05, 5.6140583333333320e-03, 5.6277958333333320e-03, 0, 0, 0]
    ports:
      - {name: C, xyz: [0.35, 0, 0], rpy: [0, 0, 0]}
      # coupler point for analysis (coupler curve), on a light bracket off the bar
      - {name: tip, xyz: [0.175, 0.10, 0], rpy: [0, 0, 0]}

  - name: rocker                    # D → C
    mass: 0.471
    com: [0.15, 0, 0]
    inertia: [1.9625000000000003e-05, 3.5364250000000006e-03, 3.5482000000000000e-03, 0, 0, 0]
    ports:
      - {name: C, xyz: [0.30, 0, 0], rpy: [0, 0, 0]}

joints:
  - name: crank                     # θ2, the input
    type: revolute
    parent: ground.A
    child: crank
    axis: [0, 0, 1]
    actuation: direct
    initial: 0.0

  - name: B                         # θ3 − θ2
    type: revolute
    parent: crank.B
    child: coupler
    axis: [0, 0, 1]
    actuation: passive
    initial: 0.9479697413828937

  - name: C                         # θ4 − θ3
    type: revolute
    parent: coupler.C
    child: rocker.C
    axis: [0, 0, 1]
    actuation: passive
    initial: 0.9479697413828937

  - name: D                         # θ4
    type: revolute
    parent: ground.D
    child: rocker
    axis: [0, 0, 1]
    actuation: passive
    initial: 1.8959394827657874

gateways:
  - {name: mount, port: ground}
  - {name: tip, port: coupler.tip}
