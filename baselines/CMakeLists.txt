# OMPL baselines live here (OMPL is included nowhere else).
