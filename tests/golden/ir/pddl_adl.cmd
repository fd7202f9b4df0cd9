ir ../../pddl/adl-domain.pddl ../../pddl/adl-p1.pddl
