lint ../../pddl/deliver-domain.pddl ../../pddl/deliver-p1.pddl
