# A pick-and-place style move of the PUMA 560: three point-to-point segments with quintic
# time scaling (at rest at each via point), angles in degrees.
joints: [j1, j2, j3, j4, j5, j6]
start_deg: [0, -45, 45, 0, 30, 0]
segments:
  - {to_deg: [60, -20, 10, 45, -30, 90], duration: 1.2}
  - {to_deg: [-30, -60, 90, -60, 45, -45], duration: 1.5}
  - {to_deg: [0, -45, 45, 0, 30, 0], duration: 1.0}
