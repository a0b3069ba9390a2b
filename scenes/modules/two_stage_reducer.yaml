# A two-stage spur reduction in a housing (the RSTATION paper's Figure 2: a gearbox seen from
# outside only through its ports). Every element is a transmission element: at the low level
# its shafts and gears are bodies and its meshes gear loops; above it the gearbox is not in the
# model at all. It names no hosts: the including entry gives one (`host:` on the module entry).
#
#   top view (all shaft axes along +z; x to the right):
#
#       input (z1 = 14) ── middle (z2 = 56 | z3 = 15) ── output (z4 = 60)
#            x = 0              x = 0.0525                 x = 0.1275
#
#   stage 1 (module 1.5 mm, plane z = 0.01): r1 = 0.0105, r2 = 0.042, centres 0.0525 apart;
#   stage 2 (module 2 mm,   plane z = 0.04): r3 = 0.015,  r4 = 0.060, centres 0.075 apart.
#   Two external meshes: each reverses the sense, so the output turns the input's way at
#     ω_out / ω_in = (−z1/z2)(−z3/z4) = (−1/4)(−1/4) = +1/16 = 0.0625.
#
# The input shaft is the rotor of the motor flanged to the housing (its bearing is the motor
# joint, driven at the low level); the output shaft's bearing is passive, and the `output`
# port at its end is where the driven link is coupled.
# Masses: steel gears as discs at their pitch radii (12 mm and 16 mm faces); shafts neglected.

module: two_stage_reducer

links:
  - name: housing
    role: transmission
    ports:
      - {name: in, xyz: [0, 0, 0]}
      - {name: mid, xyz: [0.0525, 0, 0]}
      - {name: out, xyz: [0.1275, 0, 0]}

  - name: input_shaft           # z1, and the motor's rotor
    role: transmission
    mass: 0.0326272
    com: [0, 0, 0.01]
    inertia: [1.29081e-06, 1.29081e-06, 1.79857e-06, 0, 0, 0]
    gear: {teeth: 14, module: 0.0015, center: [0, 0, 0.01]}
    motor: {rotor_inertia: 3.0e-05}
    ports:
      - {name: end, xyz: [0, 0, -0.03]}

  - name: middle_shaft          # z2
    role: transmission
    mass: 0.522035
    com: [0, 0, 0.01]
    inertia: [0.000236482, 0.000236482, 0.000460435, 0, 0, 0]
    gear: {teeth: 56, module: 0.0015, center: [0, 0, 0.01]}

  - name: middle_pinion         # z3, on the middle shaft
    role: transmission
    mass: 0.0887814
    com: [0, 0, 0.04]
    inertia: [6.88796e-06, 6.88796e-06, 9.98791e-06, 0, 0, 0]
    gear: {teeth: 15, module: 0.002, axis: [0, 0, 1], center: [0, 0, 0.04]}

  - name: output_shaft          # z4
    role: transmission
    mass: 1.4205
    com: [0, 0, 0.04]
    inertia: [0.00130876, 0.00130876, 0.0025569, 0, 0, 0]
    gear: {teeth: 60, module: 0.002, center: [0, 0, 0.04]}
    ports:
      - {name: end, xyz: [0, 0, 0.07]}

joints:
  - {name: input, type: revolute, role: transmission, parent: housing.in, child: input_shaft,
     axis: [0, 0, 1], actuation: motor}
  - {name: middle, type: revolute, role: transmission, parent: housing.mid, child: middle_shaft, axis: [0, 0, 1]}
  - {name: middle_fix, type: fixed, role: transmission, parent: middle_shaft, child: middle_pinion}
  - {name: output, type: revolute, role: transmission, parent: housing.out, child: output_shaft, axis: [0, 0, 1]}

meshes:
  - {name: stage1, type: spur, a: input_shaft, b: middle_shaft}
  - {name: stage2, type: spur, a: middle_pinion, b: output_shaft}

gateways:
  - {name: mount, port: housing}
  - {name: input, port: input_shaft.end}
  - {name: output, port: output_shaft.end}
