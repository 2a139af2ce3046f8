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
