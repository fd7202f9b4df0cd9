ir inputs/toggle-domain.pddl inputs/toggle-p1.pddl
