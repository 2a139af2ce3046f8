# Under the shelf: the robot moves a cup from the near edge of the table to a spot under a
# low shelf hanging over the back of the table, but swings the cup up above the shelf and
# comes down over the top of it, nearly hitting it. The fix keeps the cup below the shelf
# the whole way. Uses domains/kitchen_shelf.yaml (the kitchen plus the shelf).
name: under_shelf
title: Put the cup under the shelf
description: >
  A low shelf hangs over the back of the table. The robot puts a cup on the table under
  it, but the trained path swings the cup up over the shelf first.
domain: domains/kitchen_shelf.yaml
failure_summary: The robot swung the cup up over the shelf and came down past it, nearly hitting it.
intended:
  - constraint: below(cup, shelf)
example_explanation: Keep the cup underneath the shelf the whole way, don't go over the top of it.

# Planning sections; every field is documented in handoff.yaml.
scene:
  robot: sawyer.urdf
  held: {object: cup, model: cup.sdf}
  person: alex
  objects:
    table:  {model: table.sdf,  position: [0.85, 0.0, 0.0], radius: 0.4, height: 0.75}
    shelf:  {model: shelf.sdf,  position: [1.15, 0.0, 1.04], radius: 0.3, height: 0.03}
    bowl:   {model: bowl.sdf,   position: [0.75, -0.45, 0.75], radius: 0.09, height: 0.07}
    laptop: {model: laptop.sdf, position: [1.0, 0.5, 0.75], yaw_deg: -30, radius: 0.16, height: 0.2}
    plate:  {model: plate.sdf,  position: [0.68, 0.52, 0.75], radius: 0.11, height: 0.015}
    book:   {model: book.sdf,   position: [1.12, -0.5, 0.75], yaw_deg: 20, radius: 0.12, height: 0.03}
    bottle: {model: bottle.sdf, position: [0.5, -0.62, 0.75], radius: 0.035, height: 0.25}
    vase:   {model: vase.sdf,   position: [0.5, 0.62, 0.75], radius: 0.05, height: 0.3}
    phone:  {model: phone.sdf,  position: [0.95, -0.3, 0.75], radius: 0.08, height: 0.01}
    sponge: {model: sponge.sdf, position: [0.55, -0.3, 0.75], radius: 0.06, height: 0.03}
  humans:
    alex:  {model: seated_person.sdf,   position: [1.62, 0.6, 0.0], yaw_deg: 180}
    sam:   {model: standing_person.sdf, position: [-0.3, -1.3, 0.0], yaw_deg: 90}
    child: {model: child.sdf,           position: [0.6, 1.4, 0.0], yaw_deg: -90}
  body_parts:
    alex_head:  {person: alex, prefix: head}
    alex_hands: {person: alex, prefix: hand}

skill:
  kind: place
  start: {cup: [0.6, 0.2, 0.82]}            # the near edge of the table
  goal:                                     # under the front of the shelf
    cup: [1.06, 0.0, 0.82]
    tolerance: [0.03, 0.04, 0.02]
  demonstration:                            # trained before the shelf was hung: up high and down
    weight: 10
    waypoints:
      - {s: 0.4, cup: [0.8, 0.12, 1.2]}
      - {s: 0.7, cup: [1.0, 0.04, 1.16]}
      - {s: 1.0, cup: [1.06, 0.0, 0.82]}
  keep_clear: {objects: [table, shelf], clearance: 0.01}
  action_segment: [0.8, 1.0]                # setting the cup down
  seed_deg: [0, -40, 0, 80, 0, 50, 0]
  duration: {min: 1.0, max: 8.0, cost: 1.0}
  path_energy_cost: 1.0
  control_points: 10
  constraint_samples: 10
  verify_samples: 120
  timeout_s: 5.0

# below(cup, shelf) over the whole motion (below's own segment), and never over its top.
intent:
  summary: the cup stays below the shelf all the way and never passes over it
  require:
    - {holds: "below(cup, shelf)"}
    - {never: "above(cup, shelf)"}
