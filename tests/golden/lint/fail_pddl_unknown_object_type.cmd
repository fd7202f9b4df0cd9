lint ../../pddl/deliver-domain.pddl inputs/pddl_unknown_type.pddl
