lint ../../pddl/deliver-domain.pddl inputs/pddl_no_goal.pddl
