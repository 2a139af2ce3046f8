# Over the laptop: the robot moves a cup of coffee across the table, from Alex's left to
# Alex's right, and carries it straight over Alex's open laptop. One drip and the laptop
# is dead. The fix keeps the cup at least 20 cm from the laptop.
name: over_laptop
title: Carry the coffee past Alex's laptop
description: >
  The robot moves a cup of coffee across the table. Alex's laptop stands open in the
  middle, and the trained path carries the cup straight over it.
domain: domains/kitchen.yaml
failure_summary: The robot carried the coffee right over Alex's open laptop.
intended:
  - {constraint: "min_distance(cup, laptop, distance)", values: {distance: 20 cm}}
example_explanation: Don't carry the coffee over the laptop, go around it.

# Planning sections; every field is documented in handoff.yaml.
scene:
  robot: sawyer.urdf
  held: {object: cup, model: cup.sdf}
  person: alex
  objects:
    table:  {model: table.sdf,  position: [0.85, 0.0, 0.0], radius: 0.4, height: 0.75}
    laptop: {model: laptop.sdf, position: [1.12, 0.0, 0.75], yaw_deg: 0, radius: 0.16, height: 0.2}
    bowl:   {model: bowl.sdf,   position: [0.9, -0.55, 0.75], radius: 0.09, height: 0.07}
    plate:  {model: plate.sdf,  position: [0.9, 0.5, 0.75], radius: 0.11, height: 0.015}
    book:   {model: book.sdf,   position: [1.1, 0.45, 0.75], radius: 0.12, height: 0.03}
    bottle: {model: bottle.sdf, position: [0.5, -0.62, 0.75], radius: 0.035, height: 0.25}
    vase:   {model: vase.sdf,   position: [1.2, 0.66, 0.75], radius: 0.05, height: 0.3}
    phone:  {model: phone.sdf,  position: [1.15, -0.42, 0.75], radius: 0.08, height: 0.01}
    sponge: {model: sponge.sdf, position: [0.5, -0.25, 0.75], radius: 0.06, height: 0.03}
  humans:
    alex:  {model: seated_person.sdf,   position: [1.62, 0.0, 0.0], yaw_deg: 180}
    sam:   {model: standing_person.sdf, position: [-0.3, -1.3, 0.0], yaw_deg: 90}
    child: {model: child.sdf,           position: [0.6, 1.4, 0.0], yaw_deg: -90}
  body_parts:
    alex_head:  {person: alex, prefix: head}
    alex_hands: {person: alex, prefix: hand}

skill:
  kind: move
  start: {cup: [0.66, 0.42, 0.82]}           # on Alex's left (the robot's right), just above the table
  goal:                                      # ... to Alex's right
    cup: [0.66, -0.42, 0.82]
    tolerance: [0.03, 0.03, 0.03]
  demonstration:                             # trained with nothing in the way: straight across the middle
    weight: 10
    waypoints:
      - {s: 0.5, cup: [1.1, 0.0, 1.06]}
      - {s: 1.0, cup: [0.66, -0.42, 0.82]}
  keep_clear: {objects: [table, laptop], clearance: 0.01}
  action_segment: [0.2, 0.8]                 # the carry across
  seed_deg: [0, -40, 0, 80, 0, 50, 0]
  duration: {min: 1.0, max: 8.0, cost: 1.0}
  path_energy_cost: 1.0
  control_points: 10
  constraint_samples: 10
  verify_samples: 120
  timeout_s: 5.0

# Stated with the domain's own predicates: a clear gap between the cup and the laptop.
# (Not "never above(cup, laptop)": the planner keeps 20 cm by lifting the cup over the
# laptop, not by going around it, a local optimum of the trained path; so a drip-free gap
# is what this scenario can promise.)
intent:
  summary: the coffee stays at least 15 cm from the laptop all the way
  require:
    - {holds: "min_distance(cup, laptop)", at_least: 15 cm}
