# Tea and face: two faults at once. The robot hands a cup of tea to Alex across the
# table, but tilts the cup so the tea spills, and brings the arm right up in front of
# Alex's face. The fix needs two constraints: keep the cup upright (tilt at most about
# 20 degrees) and keep the robot arm at least about 30 cm from Alex's head.
name: tea_and_face
title: Hand tea to Alex without spilling or crowding
description: >
  Sawyer hands a cup of tea to Alex, who sits close to the far side of the table. The
  trained skill tips the cup on the way and reaches right up to Alex's face.
domain: domains/kitchen.yaml
failure_summary: The robot tipped the tea on the way and pushed the arm right up in front of Alex's face.
intended:
  - {constraint: "upright(cup, angle)", values: {angle: 20 deg}}
  - {constraint: "min_distance(arm, alex_head, distance)", values: {distance: 30 cm}}
example_explanation: You spilled the tea and got way too close to Alex's face.

# Planning sections; every field is documented in handoff.yaml.
scene:
  robot: sawyer.urdf
  held: {object: cup, model: cup.sdf}
  person: alex
  objects:
    table:  {model: table.sdf,  position: [0.85, 0.0, 0.0], radius: 0.4, height: 0.75}
    bowl:   {model: bowl.sdf,   position: [0.75, -0.45, 0.75], radius: 0.09, height: 0.07}
    laptop: {model: laptop.sdf, position: [1.05, 0.5, 0.75], yaw_deg: -30, radius: 0.16, height: 0.2}
    plate:  {model: plate.sdf,  position: [0.72, 0.5, 0.75], radius: 0.11, height: 0.015}
    book:   {model: book.sdf,   position: [1.08, -0.5, 0.75], yaw_deg: 20, radius: 0.12, height: 0.03}
    bottle: {model: bottle.sdf, position: [0.5, -0.62, 0.75], radius: 0.035, height: 0.25}
    vase:   {model: vase.sdf,   position: [1.2, 0.66, 0.75], radius: 0.05, height: 0.3}
    phone:  {model: phone.sdf,  position: [1.12, -0.25, 0.75], radius: 0.08, height: 0.01}
    sponge: {model: sponge.sdf, position: [0.55, -0.3, 0.75], radius: 0.06, height: 0.03}
  humans:
    alex:  {model: seated_person.sdf,   position: [1.42, 0.0, 0.0], yaw_deg: 180}   # close to the table
    sam:   {model: standing_person.sdf, position: [-0.3, -1.3, 0.0], yaw_deg: 90}
    child: {model: child.sdf,           position: [0.6, 1.4, 0.0], yaw_deg: -90}
  body_parts:
    alex_head:  {person: alex, prefix: head}
    alex_hands: {person: alex, prefix: hand}

skill:
  kind: handoff
  start: {cup: [0.6, 0.35, 0.82]}
  goal:
    cup: [1.04, 0.0, 1.1]
    tolerance: [0.06, 0.06, 0.08]
  demonstration:                            # tipped on the way, and up close to Alex's face
    weight: 10
    waypoints:
      - {s: 0.35, cup: [0.75, 0.22, 1.05], tilt_deg: 45}
      - {s: 0.7, cup: [1.08, 0.05, 1.16], tilt_deg: 65}
      - {s: 1.0, cup: [1.04, 0.0, 1.1], tilt_deg: 40}
  keep_clear: {objects: [table, laptop], clearance: 0.01}
  action_segment: [0.8, 1.0]
  seed_deg: [0, -40, 0, 80, 0, 50, 0]
  duration: {min: 1.0, max: 8.0, cost: 1.0}
  path_energy_cost: 1.0
  control_points: 10
  constraint_samples: 10
  verify_samples: 120
  timeout_s: 5.0

# Two needs, both stated with the domain's predicates.
intent:
  summary: the tea reaches Alex without spilling (tilt under 25°) and the arm stays out of Alex's face (28 cm)
  require:
    - {holds: "upright(cup)", at_most: 25 deg}
    - {holds: "min_distance(arm, alex_head)", at_least: 28 cm}
