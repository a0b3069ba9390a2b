# HR120: an HR120-class six-axis industrial robot (120 kg payload, ~2.5 m reach), the case
# study of the RSTATION paper (§4, Figures 9–20), built from its two design modules:
#   base   hr120_base.yaml   waist S, lower arm L, upper arm U; parallelogram drive of U from a
#                            motor and crank on the waist; gravity balancer; S, L, U reducers
#   wrist  hr120_wrist.yaml  R1, B, R2 driven from three motors at the rear of the upper arm
#                            through concentric shafts, bevel gears and planetary stages
# joined through their gateway ports (Figure 12): the base's `base_mount` is bolted to the
# floor, its `wrist_mount` (the upper arm's front flange) to the wrist's `mount`.
#
# Main joints (the motion files' names): base/S, base/L, base/U, wrist/R1, wrist/B, wrist/R2.
# Levels: high by default (Figure 15's kinematics, Figure 18's "high" curves); then e.g.
#   rstation info scenes/hr120.yaml --set base=low --set wrist=low      every gear, rotor, the
#                                                                       parallelogram closed
#   rstation dynamics scenes/hr120.yaml --profile scenes/motions/hr120_pick.yaml --level low
#   rstation dynamics scenes/hr120.yaml --profile ... --set wrist=low   "focused" (Figure 20)
# The balancer spring is in hr120_base.springs.yaml until the loader reads `springs:`.

module: hr120
ground: world
level: high

links:
  - name: world
    ports:
      - {name: floor, xyz: [0, 0, 0]}

joints:
  - {name: base_fix, type: fixed, parent: world.floor, child: base.base_mount}
  - {name: wrist_fix, type: fixed, parent: base.wrist_mount, child: wrist.mount}

modules:
  - {name: base, file: hr120_base.yaml}
  - {name: wrist, file: hr120_wrist.yaml}

gateways:
  - {name: tool, port: wrist.flange}

motions:
  - {name: pick, file: motions/hr120_pick.yaml}
