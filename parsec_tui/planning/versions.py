"""The planner's declared versions, readable without Drake (a cache key is built in a
process that never imports pydrake: the TUI's, reading what its planner process cached)."""

from __future__ import annotations

# Bump when a change moves what plan() computes (the feasibility and start-up caches are keyed on it).
PLANNER_VERSION = 4  # 2: max_distance is the gap between geometries; 3: fault texts without the session's policy (cached previews kept the old wording); 4: a static object stands on its model's lowest point (a cup on the table was read 5 cm high)
