# Child nearby: the robot hands a cup to Sam, who stands at its side, but on the way the
# arm swings out within a few centimetres of the head of a small child standing by the
# table. The fix keeps the robot arm at least 40 cm from the child.
name: child_nearby
title: Hand a cup to Sam with a child nearby
description: >
  Sam stands at the robot's side to take a cup from the table. A small child stands by
  the corner of the table, and the trained swing passes right by the child's head.
domain: domains/kitchen.yaml
failure_summary: On the way to Sam the arm swung within a few centimetres of the child's head.
intended:
  - {constraint: "min_distance(arm, child, distance)", values: {distance: 40 cm}}
example_explanation: You swung way too close to the kid, keep the arm away from the child.

# Planning sections; every field is documented in handoff.yaml.
scene:
  robot: sawyer.urdf
  held: {object: cup, model: cup.sdf}
  person: sam                               # the person handed to
  objects:
    table:  {model: table.sdf,  position: [0.85, 0.0, 0.0], radius: 0.4, height: 0.75}
    bowl:   {model: bowl.sdf,   position: [0.75, 0.1, 0.75], radius: 0.09, height: 0.07}
    laptop: {model: laptop.sdf, position: [1.1, 0.45, 0.75], yaw_deg: -30, radius: 0.16, height: 0.2}
    plate:  {model: plate.sdf,  position: [0.95, -0.25, 0.75], radius: 0.11, height: 0.015}
    book:   {model: book.sdf,   position: [1.15, 0.05, 0.75], yaw_deg: 20, radius: 0.12, height: 0.03}
    bottle: {model: bottle.sdf, position: [1.1, -0.5, 0.75], radius: 0.035, height: 0.25}
    vase:   {model: vase.sdf,   position: [1.2, 0.66, 0.75], radius: 0.05, height: 0.3}
    phone:  {model: phone.sdf,  position: [0.85, 0.3, 0.75], radius: 0.08, height: 0.01}
    sponge: {model: sponge.sdf, position: [0.55, -0.1, 0.75], radius: 0.06, height: 0.03}
  humans:
    alex:  {model: seated_person.sdf,   position: [1.62, 0.0, 0.0], yaw_deg: 180}
    sam:   {model: standing_person.sdf, position: [0.0, -0.95, 0.0], yaw_deg: 90}
    child: {model: child.sdf,           position: [0.62, -0.8, 0.0], yaw_deg: 90}
  body_parts:
    alex_head:  {person: alex, prefix: head}
    alex_hands: {person: alex, prefix: hand}

skill:
  kind: handoff
  start: {cup: [0.62, 0.3, 0.84]}           # the cup on the table
  goal:                                     # into Sam's hands at the robot's side
    cup: [0.12, -0.6, 1.02]
    tolerance: [0.04, 0.04, 0.04]
  demonstration:                            # trained with no child there: a wide swing out over the corner
    weight: 10
    waypoints:
      - {s: 0.5, cup: [0.62, -0.58, 1.2]}
      - {s: 1.0, cup: [0.12, -0.6, 1.02]}
  keep_clear: {objects: [table], clearance: 0.01}
  action_segment: [0.8, 1.0]                # the handover
  seed_deg: [0, -40, 0, 80, 0, 50, 0]
  duration: {min: 1.0, max: 8.0, cost: 1.0}
  path_energy_cost: 1.0
  control_points: 10
  constraint_samples: 16
  verify_samples: 120
  timeout_s: 5.0

intent:
  summary: the arm stays well clear of the child (never closer than 35 cm)
  require:
    - {holds: "min_distance(arm, child)", at_least: 35 cm}
