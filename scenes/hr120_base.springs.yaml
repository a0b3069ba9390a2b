# The HR120 base module's gravity balancer, in the `springs:` syntax the loader will read; to
# be merged into hr120_base.yaml (as its top-level `springs:` block) once it does. Kept apart so
# that hr120_base.yaml loads meanwhile. Not a module file: do not load it on its own.
#
# A spring unit in tension (a compression spring inside a cylinder, pulled out as the arm
# leans: KUKA/ABB-style balancers) between A = waist.bal_a, 0.60 m behind the shoulder O at O's
# height, and B = lower_arm.bal_b on a lever 0.15 m behind O (both in the plane y = −0.30).
# |AB|² = a² + b² − 2ab cos q_L (a = 0.60, b = 0.15), and with the tension
#   T = k (|AB| − rest_length) + preload,   rest_length = a − b = 0.45 m (|AB| at q_L = 0),
#   preload = k · rest_length  ⇒  T = k |AB|  (a zero-free-length spring),
# the torque about the shoulder is −k a b sin q_L. With the crank held, the L axis of the
# payload-free arm carries the gravity torque g C sin q_L,
#   C = 150 kg · 0.45 m + 1.05 m · (100 + 92.863) kg + 0.525 m · 12 kg (rod) = 276.31 kg·m,
# so k = g C/(a b) = 9.81 · 276.31/0.09 = 30 117 N/m and preload = 13 553 N: the spring
# cancels the arm's own gravity torque on L over its whole range (tools/hr120_check.py);
# tension 13.6 kN at q_L = 0, 16.3 kN at −60°, 17.8 kN at +80°; a stroke of 0.14 m.
# Damping 1 500 N·s/m (hydraulic end damping): at the unit's fastest, ~0.28 m/s (q̇_L
# 110°/s on the 0.15 m lever), 420 N, about 60 N·m at the shoulder.
# Host: the waist, which carries the unit's cylinder (a spring is a transmission element,
# present at the low level of its module).
springs:
  - {name: balancer, type: linear, a: waist.bal_a, b: lower_arm.bal_b, stiffness: 30117, damping: 1500,
     rest_length: 0.45, preload: 13553, host: waist}
