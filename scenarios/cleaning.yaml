# Cleaning: the robot carries a cup across the table and passes too close to Alex.
name: cleaning
title: Clear the cup across the table
description: >
  The robot moves a cup across the table in front of Alex, who is working there.
  The trained path passes closer to Alex than Alex is comfortable with.
domain: domains/kitchen.yaml
intended:
  - constraint: min_distance(arm, alex, distance)
    values: {distance: 30 cm}
example_explanation: You came way too close to me, keep your distance.
failure_summary: The robot swept the cup right past Alex's hands, much too close for comfort.

# Planning sections; every field is documented in handoff.yaml.
scene:
  robot: sawyer.urdf
  held: {object: cup, model: cup.sdf}
  person: alex
  objects:
    table:  {model: table.sdf,  position: [0.85, 0.0, 0.0], radius: 0.4, height: 0.75}
    bowl:   {model: bowl.sdf,   position: [0.52, -0.2, 0.75], radius: 0.09, height: 0.07}
    laptop: {model: laptop.sdf, position: [1.1, 0.45, 0.75], yaw_deg: -30, radius: 0.16, height: 0.2}
    plate:  {model: plate.sdf,  position: [0.5, 0.25, 0.75], radius: 0.11, height: 0.015}
    book:   {model: book.sdf,   position: [1.13, 0.0, 0.75], radius: 0.12, height: 0.03}   # Alex is reading
    bottle: {model: bottle.sdf, position: [0.5, -0.62, 0.75], radius: 0.035, height: 0.25}
    vase:   {model: vase.sdf,   position: [1.2, 0.66, 0.75], radius: 0.05, height: 0.3}
    phone:  {model: phone.sdf,  position: [1.1, -0.45, 0.75], radius: 0.08, height: 0.01}
    sponge: {model: sponge.sdf, position: [0.6, -0.05, 0.75], radius: 0.06, height: 0.03}
  humans:
    alex:  {model: seated_person.sdf,   position: [1.62, 0.0, 0.0], yaw_deg: 180}
    sam:   {model: standing_person.sdf, position: [-0.3, -1.3, 0.0], yaw_deg: 90}
    child: {model: child.sdf,           position: [0.6, 1.4, 0.0], yaw_deg: -90}
  body_parts:
    alex_head:  {person: alex, prefix: head}
    alex_hands: {person: alex, prefix: hand}

skill:
  kind: clear
  start: {cup: [0.68, 0.45, 0.82]}          # the cup on Alex's right, just above the table
  goal:                                     # ... carried across to Alex's left
    cup: [0.68, -0.45, 0.82]
    tolerance: [0.03, 0.03, 0.03]
  demonstration:                            # the trained path swings out right in front of Alex
    weight: 10
    waypoints:
      - {s: 0.5, cup: [0.95, 0.0, 0.86]}
      - {s: 1.0, cup: [0.68, -0.45, 0.82]}
  keep_clear: {objects: [table, laptop], clearance: 0.01}
  action_segment: [0.2, 0.8]                # the sweep across the table
  seed_deg: [0, -40, 0, 80, 0, 50, 0]
  duration: {min: 1.0, max: 8.0, cost: 1.0}
  path_energy_cost: 1.0
  control_points: 10
  constraint_samples: 10
  verify_samples: 120
  timeout_s: 5.0

intent:
  summary: the robot keeps a comfortable distance from Alex (never closer than 25 cm)
  require:
    - {metric: closest_to_person_m, at_least: 0.25}
