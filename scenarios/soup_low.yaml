# Soup low: the robot carries a full bowl of soup from one end of the table to the other,
# but lifts it about half a metre above the table on the way. The fix keeps the bowl
# within about 15 cm of the table the whole way (max_distance: the gap between the bowl
# and the table top).
name: soup_low
title: Carry a bowl of soup along the table
description: >
  The robot carries a full bowl of hot soup from one end of the table to the other. The
  trained skill hoists it about half a metre up on the way.
domain: domains/kitchen.yaml
failure_summary: The robot lifted the bowl of soup half a metre above the table on the way across.
intended:
  - {constraint: "max_distance(bowl, table, distance)", values: {distance: 15 cm}}
example_explanation: Keep the soup bowl low, close to the table, while you carry it.

# Planning sections; every field is documented in handoff.yaml. The held object is the
# bowl (the skill fields still call the held thing "cup").
scene:
  robot: sawyer.urdf
  held: {object: bowl, model: bowl.sdf}
  person: alex
  objects:
    table:  {model: table.sdf,  position: [0.85, 0.0, 0.0], radius: 0.4, height: 0.75}
    cup:    {model: cup.sdf,    position: [1.05, 0.25, 0.8], radius: 0.04, height: 0.1}
    laptop: {model: laptop.sdf, position: [1.12, -0.4, 0.75], yaw_deg: 20, radius: 0.16, height: 0.2}
    plate:  {model: plate.sdf,  position: [1.1, 0.5, 0.75], radius: 0.11, height: 0.015}
    book:   {model: book.sdf,   position: [1.15, 0.0, 0.75], radius: 0.12, height: 0.03}
    bottle: {model: bottle.sdf, position: [0.5, -0.66, 0.75], radius: 0.035, height: 0.25}
    vase:   {model: vase.sdf,   position: [1.2, 0.66, 0.75], radius: 0.05, height: 0.3}
    phone:  {model: phone.sdf,  position: [0.95, -0.1, 0.75], radius: 0.08, height: 0.01}
    sponge: {model: sponge.sdf, position: [0.9, 0.12, 0.75], radius: 0.06, height: 0.03}
  humans:
    alex:  {model: seated_person.sdf,   position: [1.62, 0.0, 0.0], yaw_deg: 180}
    sam:   {model: standing_person.sdf, position: [-0.3, -1.3, 0.0], yaw_deg: 90}
    child: {model: child.sdf,           position: [0.6, 1.4, 0.0], yaw_deg: -90}
  body_parts:
    alex_head:  {person: alex, prefix: head}
    alex_hands: {person: alex, prefix: hand}

skill:
  kind: carry
  start: {cup: [0.68, 0.45, 0.84]}          # the bowl's origin (its base's centre), just above one end of the table
  goal:                                     # ... carried to the other end
    cup: [0.68, -0.45, 0.84]
    tolerance: [0.03, 0.03, 0.03]
  demonstration:                            # trained over a crowded table: up and over everything
    weight: 10
    waypoints:
      - {s: 0.5, cup: [0.68, 0.0, 1.28]}
      - {s: 1.0, cup: [0.68, -0.45, 0.84]}
  keep_clear: {objects: [table], clearance: 0.01}
  action_segment: [0.1, 0.9]                # the carry
  seed_deg: [0, -40, 0, 80, 0, 50, 0]
  duration: {min: 1.0, max: 8.0, cost: 1.0}
  path_energy_cost: 1.0
  control_points: 10
  constraint_samples: 10
  verify_samples: 120
  timeout_s: 5.0

intent:
  summary: the soup stays low over the table (never more than 20 cm above it)
  require:
    - {holds: "max_distance(bowl, table)", at_most: 20 cm}
