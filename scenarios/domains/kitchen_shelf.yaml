# The kitchen-table domain plus a wall shelf over the back of the table.
#
# Why a domain of its own: every value of a domain must have a place in every scene that
# uses it (so each constraint the dialogue can propose can be evaluated), so adding the
# shelf to kitchen.yaml would put a shelf into every kitchen scenario and change their
# trees. `extends` takes every type, value, word and function of kitchen.yaml as it is
# and `add_values` adds to its discrete types (an added value's fields are those of
# kitchen.yaml's values: label, exact, similar, part_of).
name: kitchen-shelf
extends: kitchen.yaml
add_values:
  objects:
    shelf:
      label: the shelf
      exact: [shelf, shelves, ledge, rack]
      similar: [shelf.n.01, ledge.n.01]
