# The three-axis wrist of the RSTATION paper's Figure 4, in its three representations:
#   kinematic  a serial chain L0 → L1 → L2 → L3 of three joints whose axes meet at the wrist
#              centre O (roll J1 about z, pitch J2 about x, roll J3 about L2's z);
#   mid        the same chain with the masses of the transmission lumped into the main links
#              (intermediate level: --set three_axis_wrist=intermediate);
#   low        every gear of the three trains a_i, b_i, c_i, driven by three motors on the
#              forearm (this file's default level).
#
#   side view at q = 0 (x right, z up; O at the origin; the forearm L0 below O):
#
#                        L3 (flange)            c4 on L3 (+z side of J3's axis)
#                        │
#            c3b c3 ─────●───── b3              b3 on L2 (+x side of J2's axis); the idler
#          (idler on L1) │O                     c3 + c3b turns on L1 about J2's axis (−x side)
#                       b2b, c2b                bevels on the hollow shaft S_b and the inner
#                        │                      shaft S_c, both about z, below O
#            ═══a3═══════╪════                  a3: the spur wheel on L1 (the roll housing)
#     a1(M_a)─a2         │                      train a: motor pinion a1 → idler a2 → a3 on L1
#          b1(M_b)──b2 ──┤                      train b: motor pinion b1 → b2 on S_b
#          c1(M_c)──c2 ──┘                      train c: motor pinion c1 → c2 on S_c
#
# Trains (spur module 1 mm, bevel module 1.5 mm; every bevel pair has a 90° shaft angle, so a
# pitch circle centre sits at the other gear's pitch radius from O):
#   a: a1 (M_a, 15 teeth) → a2 (idler on L0, 25) → a3 (on L1, 75, axis z);   spur, plane z = −0.20
#   b: b1 (M_b, 16) → b2 (on S_b, 48);                                        spur, plane z = −0.25
#      b2b (on S_b, 30, centre −0.03 z) → b3 (on L2, 40, axis x, centre +0.0225 x);   bevel, carrier L1
#   c: c1 (M_c, 16) → c2 (on S_c, 40);                                        spur, plane z = −0.30
#      c2b (on S_c, 24, centre −0.018 z) → c3 (idler on L1 about x, 24, centre −0.018 x); bevel, carrier L1
#      c3b (on the idler, 30, centre −0.015 x) → c4 (on L3, 20, axis z, centre +0.0225 z); bevel, carrier L2
# The loop of c3b–c4 runs L3 – J3 – L2 – J2 – L1 – idler – c3 – c3b: more than four elements,
# the case where commercial packages need dummy joints (paper §4).
#
# Hand derivation (m_a, m_b, m_c motor angles; φ_b, φ_c shaft angles about z; ψ the idler's
# angle about x relative to L1; all relative angles):
#   a1–a2, a2–a3 external spur on L0: θ_a2 = −(15/25) m_a, q1 = θ_a3 = −(25/75) θ_a2 = m_a / 5.
#   b1–b2 external spur on L0: φ_b = −(16/48) m_b = −m_b / 3.
#   b2b–b3 on L1: the pitch point P lies between −z and +x (x > 0, z < 0). b2b turning about +z
#     moves P along +y (z × P = (0, P_x, 0)), b3 turning about +x moves P along +y too
#     (x × P = (0, −P_z, 0)): r_b2b (φ_b − q1) = r_b3 q2, q2 = 0.75 (φ_b − q1) = −0.15 m_a − 0.25 m_b.
#   c1–c2 external spur on L0: φ_c = −(16/40) m_c = −0.4 m_c.
#   c2b–c3 on L1: P between −z and −x (x < 0, z < 0); c2b about +z moves P along −y, c3 about +x
#     along +y: r_c2b (φ_c − q1) = −r_c3 ψ, ψ = q1 − φ_c = 0.2 m_a + 0.4 m_c.
#   c3b–c4 on L2: P between −x and +z (x < 0, z > 0); c3b about +x moves P along −y, c4 about +z
#     along −y too: r_c3b (ψ − q2) = r_c4 q3, q3 = 1.5 (ψ − q2) = 0.525 m_a + 0.375 m_b + 0.6 m_c.
#
#   [q1]   [  0.2     0      0   ] [m_a]
#   [q2] = [ −0.15   −0.25   0   ] [m_b]
#   [q3]   [  0.525   0.375  0.6 ] [m_c]
#
# Driving motor a alone moves all three wrist joints: the bevel trains b and c cross J1 (and c
# crosses J2), so their gears roll on the held shafts — the "gear interference" of the paper's
# Figure 16, which the kinematic and mid representations (joints driven directly) leave out.
# (The reductions are small for a real wrist, to keep the numbers readable.)
# Masses: aluminium housings and steel gears as discs at their pitch radii (8 mm face), motor
# rotors steel cylinders r 15 mm × 50 mm; illustrative, not from a datasheet.

module: three_axis_wrist
ground: L0
level: low

links:
  - name: L0                    # forearm
    ports:
      - {name: w, xyz: [0, 0, 0]}
      - {name: ma, xyz: [0.05, 0.02, -0.20]}
      - {name: a2, xyz: [0.05, 0, -0.20]}
      - {name: mb, xyz: [-0.032, 0, -0.25]}
      - {name: mc, xyz: [0, -0.028, -0.30]}

  - name: L1                    # roll housing
    mass: 3.07907
    com: [0, 0, -0.08]
    inertia: [0.00602344, 0.00602344, 0.0046571, 0, 0, 0]

  - name: L2                    # pitch housing
    mass: 1.5459
    com: [0, 0, 0.02]
    inertia: [0.00182609, 0.00182609, 0.00156522, 0, 0, 0]

  - name: L3                    # flange
    mass: 0.623449
    com: [0, 0, 0.06]
    inertia: [0.000377966, 0.000377966, 0.000381863, 0, 0, 0]
    ports:
      - {name: tool, xyz: [0, 0, 0.12]}

  # ---- train a
  - {name: M_a, role: transmission, host: L0, mass: 0.277442, com: [0, 0, 0],
     inertia: [7.34065e-05, 7.34065e-05, 3.12122e-05, 0, 0, 0],
     gear: {teeth: 15, module: 0.001}, motor: {rotor_inertia: 3.12122e-05}}
  - {name: a2, role: transmission, host: L0, mass: 0.0308269, com: [0, 0, 0],
     inertia: [1.36858e-06, 1.36858e-06, 2.40835e-06, 0, 0, 0], gear: {teeth: 25, module: 0.001}}
  - {name: a3, role: transmission, host: L1, mass: 0.277442, com: [0, 0, -0.2],
     inertia: [9.90179e-05, 9.90179e-05, 0.000195076, 0, 0, 0],
     gear: {teeth: 75, module: 0.001, axis: [0, 0, 1], center: [0, 0, -0.2]}}

  # ---- train b
  - {name: M_b, role: transmission, host: L0, mass: 0.277442, com: [0, 0, 0],
     inertia: [7.34065e-05, 7.34065e-05, 3.12122e-05, 0, 0, 0],
     gear: {teeth: 16, module: 0.001}, motor: {rotor_inertia: 3.12122e-05}}
  - {name: S_b, role: transmission, host: L0, mass: 0.11364, com: [0, 0, -0.25],
     inertia: [1.69703e-05, 1.69703e-05, 3.27284e-05, 0, 0, 0],
     gear: {teeth: 48, module: 0.001, center: [0, 0, -0.25]}}
  - {name: b2b, role: transmission, host: L0, mass: 0.0998791, com: [0, 0, -0.03],
     inertia: [1.31736e-05, 1.31736e-05, 2.52819e-05, 0, 0, 0],
     gear: {teeth: 30, module: 0.0015, axis: [0, 0, 1], center: [0, 0, -0.03]}}
  - {name: b3, role: transmission, host: L2, mass: 0.177563, com: [0.0225, 0, 0],
     inertia: [7.99033e-05, 4.08986e-05, 4.08986e-05, 0, 0, 0],
     gear: {teeth: 40, module: 0.0015, axis: [1, 0, 0], center: [0.0225, 0, 0]}}

  # ---- train c
  - {name: M_c, role: transmission, host: L0, mass: 0.277442, com: [0, 0, 0],
     inertia: [7.34065e-05, 7.34065e-05, 3.12122e-05, 0, 0, 0],
     gear: {teeth: 16, module: 0.001}, motor: {rotor_inertia: 3.12122e-05}}
  - {name: S_c, role: transmission, host: L0, mass: 0.0789168, com: [0, 0, -0.3],
     inertia: [8.31257e-06, 8.31257e-06, 1.57834e-05, 0, 0, 0],
     gear: {teeth: 40, module: 0.001, center: [0, 0, -0.3]}}
  - {name: c2b, role: transmission, host: L0, mass: 0.0639226, com: [0, 0, -0.018],
     inertia: [5.51865e-06, 5.51865e-06, 1.03555e-05, 0, 0, 0],
     gear: {teeth: 24, module: 0.0015, axis: [0, 0, 1], center: [0, 0, -0.018]}}
  - {name: c3, role: transmission, host: L1, mass: 0.0639226, com: [-0.018, 0, 0],
     inertia: [1.03555e-05, 5.51865e-06, 5.51865e-06, 0, 0, 0],
     gear: {teeth: 24, module: 0.0015, center: [-0.018, 0, 0]}}
  - {name: c3b, role: transmission, host: L1, mass: 0.0998791, com: [-0.015, 0, 0],
     inertia: [2.52819e-05, 1.31736e-05, 1.31736e-05, 0, 0, 0],
     gear: {teeth: 30, module: 0.0015, axis: [1, 0, 0], center: [-0.015, 0, 0]}}
  - {name: c4, role: transmission, host: L3, mass: 0.0443907, com: [0, 0, 0.0225],
     inertia: [2.73373e-06, 2.73373e-06, 4.99395e-06, 0, 0, 0],
     gear: {teeth: 20, module: 0.0015, axis: [0, 0, 1], center: [0, 0, 0.0225]}}

joints:
  - {name: J1, type: revolute, parent: L0.w, child: L1, axis: [0, 0, 1], actuation: transmission,
     limits: {lower_deg: -180, upper_deg: 180}}
  - {name: J2, type: revolute, parent: L1, child: L2, axis: [1, 0, 0], actuation: transmission,
     limits: {lower_deg: -110, upper_deg: 110}}
  - {name: J3, type: revolute, parent: L2, child: L3, axis: [0, 0, 1], actuation: transmission,
     limits: {lower_deg: -270, upper_deg: 270}}

  # ---- train a: motor a on the forearm, the idler a2, the wheel a3 fixed to L1
  - {name: motor_a, type: revolute, role: transmission, host: L0, parent: L0.ma, child: M_a,
     axis: [0, 0, 1], actuation: motor}
  - {name: a2, type: revolute, role: transmission, host: L0, parent: L0.a2, child: a2, axis: [0, 0, 1]}
  - {name: a3_fix, type: fixed, role: transmission, host: L1, parent: L1, child: a3}

  # ---- train b: motor b, the hollow shaft S_b (b2 and the bevel b2b), the bevel b3 fixed to L2
  - {name: motor_b, type: revolute, role: transmission, host: L0, parent: L0.mb, child: M_b,
     axis: [0, 0, 1], actuation: motor}
  - {name: S_b, type: revolute, role: transmission, host: L0, parent: L0.w, child: S_b, axis: [0, 0, 1]}
  - {name: b2b_fix, type: fixed, role: transmission, host: L0, parent: S_b, child: b2b}
  - {name: b3_fix, type: fixed, role: transmission, host: L2, parent: L2, child: b3}

  # ---- train c: motor c, the inner shaft S_c (c2 and c2b), the idler c3 + c3b on L1, c4 on L3
  - {name: motor_c, type: revolute, role: transmission, host: L0, parent: L0.mc, child: M_c,
     axis: [0, 0, 1], actuation: motor}
  - {name: S_c, type: revolute, role: transmission, host: L0, parent: L0.w, child: S_c, axis: [0, 0, 1]}
  - {name: c2b_fix, type: fixed, role: transmission, host: L0, parent: S_c, child: c2b}
  - {name: idler_c, type: revolute, role: transmission, host: L1, parent: L1, child: c3, axis: [1, 0, 0]}
  - {name: c3b_fix, type: fixed, role: transmission, host: L1, parent: c3, child: c3b}
  - {name: c4_fix, type: fixed, role: transmission, host: L3, parent: L3, child: c4}

meshes:
  - {name: a12, type: spur, a: M_a, b: a2}
  - {name: a23, type: spur, a: a2, b: a3}
  - {name: b12, type: spur, a: M_b, b: S_b}
  - {name: b23, type: bevel, a: b2b, b: b3}
  - {name: c12, type: spur, a: M_c, b: S_c}
  - {name: c23, type: bevel, a: c2b, b: c3}
  - {name: c34, type: bevel, a: c3b, b: c4}

gateways:
  - {name: mount, port: L0}
  - {name: flange, port: L3.tool}
