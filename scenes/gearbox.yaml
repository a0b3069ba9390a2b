# A test bench for the two-stage reducer of modules/two_stage_reducer.yaml: the reducer's
# housing is bolted to the bench, its output shaft is coupled to a swinging arm (the load), and
# the motor on its input shaft drives the arm through the two stages.
#
#   side view:     load arm ─────────●  (joint `load`, about +z, coaxial with the output shaft)
#                                    ║  output_coupling (fixed)
#                  ┌─ reducer ───────╨─┐
#                  │ in ── mid ── out  │  ω_out/ω_in = (−14/56)(−15/60) = +1/16
#                  └──────┬────────────┘
#                 bench ══╧═══ (mount, fixed)
#
# The reducer is a module: the bench sees only its gateways `mount`, `input`, `output`, and
# gives its transmission elements their host (`host: bench` on the module entry).
# Levels: at the low level (this file's default) the motor on the input shaft is the actuated
# coordinate and the arm follows, load = input / 16 — through the two gear loops and the joint
# loop bench – load – coupling – output shaft – housing – bench, whose two coaxial bearings
# (the arm's `load` joint and the reducer's `output`) turn together. Above the low level the
# reducer is not in the model and `load` is driven directly. Mixed levels work too:
#   rstation gears scenes/gearbox.yaml --set gearbox_bench=high --set reducer=low
# keeps the reducer's gears with the bench at the high level.
# The arm: aluminium bar 0.30 × 0.04 × 0.02 m, 0.648 kg, pivot at one end; I = m/12·(sides²).

module: gearbox_bench
ground: bench
level: low

links:
  - name: bench
    ports:
      - {name: reducer_seat, xyz: [0, 0, 0.1]}
      - {name: load_bearing, xyz: [0.1275, 0, 0.17]}

  - name: load
    mass: 0.648
    com: [0.15, 0, 0]
    inertia: [0.0001080, 0.0048816, 0.0048996, 0, 0, 0]
    ports:
      - {name: tip, xyz: [0.3, 0, 0]}

joints:
  - {name: mount, type: fixed, role: transmission, host: bench, parent: bench.reducer_seat, child: reducer.mount}
  - {name: load, type: revolute, parent: bench.load_bearing, child: load, axis: [0, 0, 1], actuation: transmission}
  - {name: output_coupling, type: fixed, role: transmission, host: load, parent: load, child: reducer.output}

modules:
  - {name: reducer, file: modules/two_stage_reducer.yaml, host: bench}

gateways:
  - {name: tip, port: load.tip}
