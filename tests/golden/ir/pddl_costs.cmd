ir ../../pddl/roads-domain.pddl ../../pddl/roads-p1.pddl
