# A lift of the parallelogram arm: shoulder and elbow (main joints), quintic segments, degrees.
joints: [shoulder, elbow]
start_deg: [0, 0]
segments:
  - {to_deg: [30, -40], duration: 1.0}
  - {to_deg: [-20, 30], duration: 1.0}
