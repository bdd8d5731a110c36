# showme_planner (Panda model, FCL collision checking, OMPL planning) arrives with its issue.
