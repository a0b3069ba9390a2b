# A planetary (epicyclic) gear train run as a differential: a sun gear and a ring gear, each
# turned by a motor, drive the planet carrier, the output, through three planets.
#
#   top view (all axes along +z, out of the page):
#
#                 ring (internal, z_r = 60)
#             .-~~~~~~~~~~~~~~~~~-.
#           /     p2 ●              \          ● planet (z_p = 18) on a pin of the carrier
#          |            ○ sun        |         ○ sun (z_s = 24) on the central axis
#           \     p3 ●        ● p1  /          the carrier turns about the central axis
#             `-~~~~~~~~~~~~~~~~~-´
#
# Module 2 mm: pitch radii r_s = 0.024 m, r_p = 0.018 m, r_r = 0.060 m; z_r = z_s + 2 z_p,
# and the planets' pins sit r_s + r_p = r_r − r_p = 0.042 m from the central axis at 0°, 120°,
# 240° (equal spacing assembles: (z_s + z_r)/3 = 28 is a whole number).
#
# Relative to the carrier (Willis): the sun and a planet mesh externally, so their pitch points
# move together in opposite senses about their axes; the ring and a planet mesh internally,
# same sense:
#   r_s (ω_s − ω_c) = −r_p ω_p/c,   r_r (ω_r − ω_c) = +r_p ω_p/c
#   ⇒  (ω_s − ω_c)/(ω_r − ω_c) = −z_r/z_s = −2.5,
#   ⇒  ω_c = (z_s ω_s + z_r ω_r)/(z_s + z_r) = (2/7) ω_s + (5/7) ω_r,
#      ω_p/c = −(z_s/z_p)(ω_s − ω_c) = (10/7)(ω_r − ω_s)  (every planet alike).
# With the ring held (ω_r = 0) this is the classic reduction ω_c = ω_s/3.5.
#
# Levels: at kinematic, high and intermediate level only the frame and the carrier (main) are
# bodies and the output joint is driven directly; at the low level (this file's default) the
# two motors drive it through six meshes, three of which are redundant with the others (the
# constraint rank is 4 for 6 gear loops): 6 coordinates − 4 = 2 degrees of freedom.
# Masses: steel discs 15 mm thick at the pitch radius (the ring an annulus 60–75 mm), the
# carrier a 10 mm plate of radius 60 mm; I = m(3r² + h²)/12 across, m r²/2 about the axis.

module: planetary
ground: frame
level: low

links:
  - name: frame
    ports:
      - {name: center, xyz: [0, 0, 0]}

  - name: carrier
    mass: 0.887814
    com: [0, 0, 0]
    inertia: [0.000806431, 0.000806431, 0.00159807, 0, 0, 0]
    ports:
      - {name: pin1, xyz: [0.042, 0, 0]}
      - {name: pin2, xyz: [-0.021, 0.036373066958946424, 0]}     # 0.042 m at 120°
      - {name: pin3, xyz: [-0.021, -0.036373066958946424, 0]}    # 0.042 m at 240°

  - name: sun
    role: transmission
    host: frame
    mass: 0.213075
    com: [0, 0, 0]
    inertia: [3.4678e-05, 3.4678e-05, 6.13657e-05, 0, 0, 0]
    gear: {teeth: 24, module: 0.002}
    motor: {rotor_inertia: 1.2e-05}

  - name: ring
    role: transmission
    host: frame
    mass: 0.749093
    com: [0, 0, 0]
    inertia: [0.00174164, 0.00174164, 0.00345519, 0, 0, 0]
    gear: {teeth: 60, module: 0.002}

  - {name: p1, role: transmission, host: carrier, mass: 0.119855, com: [0, 0, 0],
     inertia: [1.19555e-05, 1.19555e-05, 1.94165e-05, 0, 0, 0], gear: {teeth: 18, module: 0.002}}
  - {name: p2, role: transmission, host: carrier, mass: 0.119855, com: [0, 0, 0],
     inertia: [1.19555e-05, 1.19555e-05, 1.94165e-05, 0, 0, 0], gear: {teeth: 18, module: 0.002}}
  - {name: p3, role: transmission, host: carrier, mass: 0.119855, com: [0, 0, 0],
     inertia: [1.19555e-05, 1.19555e-05, 1.94165e-05, 0, 0, 0], gear: {teeth: 18, module: 0.002}}

joints:
  - name: output                # ω_c: the carrier, driven through the train at the low level
    type: revolute
    parent: frame.center
    child: carrier
    axis: [0, 0, 1]
    actuation: transmission

  - name: sun                   # ω_s: motor 1
    type: revolute
    role: transmission
    host: frame
    parent: frame.center
    child: sun
    axis: [0, 0, 1]
    actuation: motor

  - name: ring                  # ω_r: motor 2
    type: revolute
    role: transmission
    host: frame
    parent: frame.center
    child: ring
    axis: [0, 0, 1]
    actuation: motor

  - {name: p1, type: revolute, role: transmission, host: carrier, parent: carrier.pin1, child: p1, axis: [0, 0, 1]}
  - {name: p2, type: revolute, role: transmission, host: carrier, parent: carrier.pin2, child: p2, axis: [0, 0, 1]}
  - {name: p3, type: revolute, role: transmission, host: carrier, parent: carrier.pin3, child: p3, axis: [0, 0, 1]}

meshes:
  - {name: sun_p1, type: spur, a: sun, b: p1}
  - {name: sun_p2, type: spur, a: sun, b: p2}
  - {name: sun_p3, type: spur, a: sun, b: p3}
  - {name: ring_p1, type: internal, a: ring, b: p1}
  - {name: ring_p2, type: internal, a: ring, b: p2}
  - {name: ring_p3, type: internal, a: ring, b: p3}

gateways:
  - {name: mount, port: frame}
  - {name: output, port: carrier}
