# A planar two-link arm in the xy plane for the workspace tests: l1 = 1.0 m, l2 = 0.6 m,
# both joints about z with full-turn limits. Its reachable set is the annulus
# l1 − l2 ≤ r ≤ l1 + l2 (0.4 m to 1.6 m), of area π((l1 + l2)² − (l1 − l2)²) = 2.4 π m², and
# Yoshikawa's manipulability of the tool point is w = l1 l2 |sin q2| (largest 0.6 m² at q2 = ±π/2).
module: two_link_planar
ground: base

links:
  - name: base
  - name: L1
    mass: 1.0
    com: [0.5, 0, 0]
    inertia: [0.001, 0.08, 0.08, 0, 0, 0]
    ports:
      - {name: tip, xyz: [1.0, 0, 0]}
  - name: L2
    mass: 0.6
    com: [0.3, 0, 0]
    inertia: [0.001, 0.02, 0.02, 0, 0, 0]
    ports:
      - {name: tool, xyz: [0.6, 0, 0]}

joints:
  - {name: j1, type: revolute, parent: base, child: L1, axis: [0, 0, 1],
     limits: {lower_deg: -180, upper_deg: 180}}
  - {name: j2, type: revolute, parent: L1.tip, child: L2, axis: [0, 0, 1],
     limits: {lower_deg: -180, upper_deg: 180}}
