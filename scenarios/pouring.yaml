# Pouring: the bowl has moved since training; the robot pours where it used to be.
name: pouring
title: Pour the cup into the bowl
description: >
  The robot pours a cup into a bowl on the table. Since training the bowl has been
  moved, and the skill still pours at the old spot, onto the bare table.
domain: domains/kitchen.yaml
intended:
  - constraint: above(cup, bowl)
example_explanation: Pour into the bowl, the cup has to be over the bowl.
