# A pick-and-place cycle of the HR120 (scenes/hr120.yaml), 4.0 s, quintic point-to-point
# segments (at rest at every via point), angles in degrees, payload-free.
# Poses (tool flange pointing straight down: (q_L + q_U) + q_B = 90°; wrist centre W from the
# planar geometry of hr120_base.yaml, radius from the S axis / height above the floor):
#   above  q_L 28,   q_U 17,   q_B 45   W at 1.75 / 1.00 m, flange 0.80 m up
#   at     q_L 45.5, q_U 17.5, q_B 27   W at 1.75 / 0.55 m, flange 0.35 m up (the part)
# Cycle: down to the pick at S = −30°, up, swing 60° to the place at S = +30° turning the part
# 90° with R2, down, up, swing back. Peak speeds (quintic: 1.875 Δq/T) stay below the
# limits: S 102°/s (110), L 73°/s (110), R2 153°/s (260); peak accelerations 5.773 Δq/T²:
# L 8.7 rad/s² on the short vertical moves, S 5.0 rad/s².
# The start is the scene's `initial` pose, so the low level's assembly starts there.
joints: [base/S, base/L, base/U, wrist/R1, wrist/B, wrist/R2]
start_deg: [-30, 28, 17, 0, 45, 0]
segments:
  - {to_deg: [-30, 45.5, 17.5, 0, 27, 0], duration: 0.45}     # down to the pick
  - {to_deg: [-30, 28, 17, 0, 45, 0], duration: 0.45}         # up
  - {to_deg: [30, 28, 17, 0, 45, 90], duration: 1.1}          # swing to the place, turn the part
  - {to_deg: [30, 45.5, 17.5, 0, 27, 90], duration: 0.45}     # down to the place
  - {to_deg: [30, 28, 17, 0, 45, 90], duration: 0.45}         # up
  - {to_deg: [-30, 28, 17, 0, 45, 0], duration: 1.1}          # swing back
