# A two-link arm in the vertical x-z plane whose elbow is driven through a parallelogram from
# a base-mounted crank, as on parallelogram industrial arms (ABB IRB 4400 and alike): the
# elbow motor sits on the base, not on the lower arm, so the lower arm carries no motor.
#
#   side view (x forward, z up; all revolute axes along +y, pointing into the page):
#
#        R ●━━━━━━━━━● E ━━━━━━━━━━━━━━━━━━━━━━━━● tip      upper_arm (extension E→R, r = 0.20)
#          ┃          ┃
#      rod ┃          ┃ lower_arm (L1 = 0.70)
#   (0.70) ┃          ┃
#        K ●━━━━━━━━━● O                                     crank (radius r = 0.20), base at O
#
#   O  shoulder axis, on the base at (0, 0, 0.50); the crank pivots on the same axis, offset
#      0.12 m along it (+y) so that the crank, the rod and the upper arm's rear lever run in a
#      plane beside the lower arm;
#   E  elbow, at the top of the lower arm;  K  crank tip;  R  end of the upper arm's rear lever.
#   O-E-R-K is a parallelogram: |OE| = |KR| = 0.70, |OK| = |ER| = 0.20.
#
# Joints (axis +y; a positive angle turns +z towards +x):
#   shoulder  base.shoulder → lower_arm          q_s: lower arm's lean forward from vertical
#   elbow     lower_arm.elbow → upper_arm        q_e: upper arm relative to the lower arm
#   crank     base.crank_pivot → crank           q_c: crank's absolute angle (the motor)
#   rod_K     crank.tip → rod                    q_K
#   rod_R     rod.end → upper_arm.rear           q_R
# At q = 0: lower arm vertical, upper arm horizontal forward, crank horizontal with its tip
# behind the shoulder, rod vertical — a rectangle. The upper arm's absolute angle (its x
# axis is Ry(q_s + q_e)·x, positive pointing downwards) is then kept equal to the crank's:
#
#   q_s + q_e = q_c      ⇔   elbow angle  q_e = q_c − q_s
#   rod parallel to the lower arm:  q_K = q_s − q_c = −q_e,   q_R = q_e.
#
# The parallelogram folds flat (singular) at q_e = ±90°; the elbow limits keep it away.
# `initial` below: q_s = 0.2, q_e = 0.3, q_c = 0.5, q_K = −0.3, q_R = 0.3 — an assembled
# configuration (loop-closure error 2e-16 through both chains of the joint model, checked
# with a script).
#
# Levels: the top level is high, where the crank and the rod (role transmission) are not
# bodies and the elbow (actuation: transmission) is driven directly. With
#   rstation ... --set parallelogram_arm=low
# every element is present, the loop base–crank–rod–upper_arm–lower_arm closes, the crank
# joint (actuation: motor) is driven and the elbow follows it: q_e = q_c − q_s.
# Hosts: the crank turns about a base-fixed axis, so its host is the base; the rod stays
# parallel to the lower arm, so its host is the lower arm (intermediate level lumps each
# rigidly into its host).
#
# Dimensions and masses are illustrative of a 1.5 m reach arm (no published source): each
# body is a uniform box, I = m/12·(diag of the other two box sides squared), about its centre.
# Velocity and effort limits are omitted (no source).

module: parallelogram_arm
ground: base
level: high

links:
  - name: base
    ports:
      - {name: shoulder, xyz: [0, 0, 0.50], rpy: [0, 0, 0]}
      - {name: crank_pivot, xyz: [0, 0.12, 0.50], rpy: [0, 0, 0]}

  # box 0.12 (x) × 0.10 (y) × 0.70 (z), 12 kg, shoulder at its bottom
  - name: lower_arm
    mass: 12.0
    com: [0, 0, 0.35]
    inertia: [0.49999999999999994, 0.5044, 0.0244, 0, 0, 0]
    ports:
      - {name: elbow, xyz: [0, 0, 0.70], rpy: [0, 0, 0]}

  # box 1.00 (x, from the rear lever at x = −0.20 to the tip at x = 0.80) × 0.10 × 0.10, 8 kg
  - name: upper_arm
    mass: 8.0
    com: [0.30, 0, 0]
    inertia: [0.013333333333333336, 0.6733333333333333, 0.6733333333333333, 0, 0, 0]
    ports:
      - {name: rear, xyz: [-0.20, 0.12, 0], rpy: [0, 0, 0]}   # behind the elbow, in the rod plane
      - {name: tip, xyz: [0.80, 0, 0], rpy: [0, 0, 0]}        # wrist centre

  # box 0.20 (x) × 0.06 × 0.03, 2 kg, from its pivot back to its tip
  - name: crank
    role: transmission
    host: base
    mass: 2.0
    com: [-0.10, 0, 0]
    inertia: [0.00074999999999999991, 0.0068166666666666680, 0.0072666666666666680, 0, 0, 0]
    ports:
      - {name: tip, xyz: [-0.20, 0, 0], rpy: [0, 0, 0]}

  # box 0.04 × 0.04 × 0.70 (z), 1.5 kg, crank tip to upper-arm lever
  - name: rod
    role: transmission
    host: lower_arm
    mass: 1.5
    com: [0, 0, 0.35]
    inertia: [0.061449999999999984, 0.061449999999999984, 0.0004, 0, 0, 0]
    ports:
      - {name: end, xyz: [0, 0, 0.70], rpy: [0, 0, 0]}

joints:
  - name: shoulder
    type: revolute
    parent: base.shoulder
    child: lower_arm
    axis: [0, 1, 0]
    actuation: direct
    initial: 0.2
    limits: {lower_deg: -80, upper_deg: 80}

  - name: elbow                 # q_e = q_c − q_s at the low level
    type: revolute
    parent: lower_arm.elbow
    child: upper_arm
    axis: [0, 1, 0]
    actuation: transmission
    initial: 0.3
    limits: {lower_deg: -70, upper_deg: 70}

  - name: crank                 # the elbow motor, on the base
    type: revolute
    role: transmission
    host: base
    parent: base.crank_pivot
    child: crank
    axis: [0, 1, 0]
    actuation: motor
    initial: 0.5
    limits: {lower_deg: -150, upper_deg: 150}

  - name: rod_K                 # q_K = −q_e
    type: revolute
    role: transmission
    host: lower_arm
    parent: crank.tip
    child: rod
    axis: [0, 1, 0]
    actuation: passive
    initial: -0.3

  - name: rod_R                 # q_R = q_e
    type: revolute
    role: transmission
    host: lower_arm
    parent: rod.end
    child: upper_arm.rear
    axis: [0, 1, 0]
    actuation: passive
    initial: 0.3

gateways:
  - {name: base_mount, port: base}
  - {name: tool, port: upper_arm.tip}

motions:
  - {name: lift, file: motions/parallelogram_lift.yaml}
