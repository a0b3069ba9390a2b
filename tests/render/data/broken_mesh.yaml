# mesh_arm.yaml with the hand mesh replaced by a file assimp cannot read (tests of the error
# and of --stand-in).
module: broken_mesh
ground: base
level: high

links:
  - name: base
    mesh: {file: cube.obj, scale: [0.30, 0.30, 0.10], xyz: [0, 0, 0.05]}
    ports:
      - {name: top, xyz: [0, 0, 0.10]}

  - name: column
    mass: 1.0
    com: [0, 0, 0.2]
    inertia: [0.01, 0.01, 0.002, 0, 0, 0]
    mesh: {file: pyramid.gltf, scale: [0.16, 0.16, 0.40]}
    ports:
      - {name: top, xyz: [0, 0, 0.40]}

  - name: arm
    mass: 1.0
    com: [0.15, 0, 0]
    inertia: [0.002, 0.01, 0.01, 0, 0, 0]
    mesh: {file: wedge.dae, scale: [0.35, 0.10, 0.10], xyz: [0, -0.05, -0.05]}
    ports:
      - {name: end, xyz: [0.35, 0, 0]}

  - name: hand
    mass: 0.5
    com: [0.05, 0, 0]
    inertia: [0.001, 0.001, 0.001, 0, 0, 0]
    mesh: {file: broken.stl, scale: 0.12, rpy_deg: [0, 0, 45]}
    ports:
      - {name: tool, xyz: [0.10, 0, 0]}

  - name: finger
    mass: 0.1
    com: [0.03, 0, 0]
    inertia: [1e-4, 1e-4, 1e-4, 0, 0, 0]
    ports:
      - {name: tip, xyz: [0.08, 0, 0]}

joints:
  - {name: j1, type: revolute, parent: base.top, child: column, axis: [0, 0, 1]}
  - {name: j2, type: revolute, parent: column.top, child: arm, axis: [0, 1, 0], initial: 0}
  - {name: j3, type: revolute, parent: arm.end, child: hand, axis: [0, 1, 0]}
  - {name: j4, type: prismatic, parent: hand.tool, child: finger, axis: [1, 0, 0],
     limits: {lower: 0, upper: 0.05}}
